# Google Benchmark programs; `lgt bench` runs the end-to-end ones. Each bench_<x>.cpp is
# one program linked against everything it may need.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lgt::maps lgt::sim lgt::predictor lgt::render
    benchmark::benchmark nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE LGT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# Smoke runs: the benchmarks still build and run (numbers are taken by hand, on an idle
# machine, see results/).
add_test(NAME bench_render_smoke
  COMMAND bench_render --benchmark_filter=target_view_png_msaa4|EncodePng --benchmark_min_time=0.01)
