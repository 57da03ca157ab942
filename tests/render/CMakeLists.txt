lgt_test(render_test
  SOURCES scene_renderer_test.cpp png_test.cpp run_reader_test.cpp snapshots_test.cpp canvas_test.cpp
  LIBS lgt::render)

# Linked with libGL first (kept even if unused): the situation inside the lgt executable.
lgt_test(render_libgl_test SOURCES libgl_coexistence_test.cpp LIBS -Wl,--no-as-needed GL lgt::render)

# `lgt render` on a hand-made run folder (tests/render/data/run_fixture, on ci_small's net).
set(fixture ${CMAKE_CURRENT_SOURCE_DIR}/data/run_fixture)
add_test(NAME render_cli_target_view
  COMMAND lgt render ${fixture} --vehicle v1 --time 20 --size 512 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_v1.png)
add_test(NAME render_cli_scene_view
  COMMAND lgt render ${fixture} --vehicle v1 --time 20.0 --view scene -o ${CMAKE_CURRENT_BINARY_DIR}/cli_v1_scene.png)
# A bad-input case: exit code 2 and a message that contains `expect`.
function(render_cli_bad name expect)
  lgt_cli_test(render_cli_bad_${name} 2 "${expect}" $<TARGET_FILE:lgt> render ${ARGN})
endfunction()
set(ok_args ${fixture} --vehicle v1 --time 20 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_bad.png)
render_cli_bad(size_0 8192 ${ok_args} --size 0)
render_cli_bad(size_big 8192 ${ok_args} --size 9000)
render_cli_bad(vehicle "v1, v2" ${fixture} --vehicle nobody --time 20)
render_cli_bad(time "20.0, 21.0" ${fixture} --vehicle v1 --time 99)
render_cli_bad(folder no_such_run ${fixture}/no_such_run --vehicle v1 --time 20)

lgt_test(render_snapshot_taker_test NO_CLI SOURCES snapshot_taker_test.cpp LIBS lgt::render_loop)
