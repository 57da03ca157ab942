# maps/ tests: the library through its public headers, fixtures in data/, and `lgt map`.
lgt_test(maps_lane_graph_test NO_CLI SOURCES lane_graph_test.cpp LIBS lgt::maps)
lgt_test(maps_builder_test NO_CLI SOURCES builder_test.cpp LIBS lgt::maps)
lgt_test(maps_av2_json_test NO_CLI SOURCES av2_json_test.cpp LIBS lgt::maps nlohmann_json::nlohmann_json)

# The CLI itself: a good net converts (exit 0, summary printed), a missing file exits 2.
if(NOT TARGET lgt)
  return()
endif()
set(map_out ${CMAKE_CURRENT_BINARY_DIR}/cli_map_out)
add_test(NAME cli_map_converts
  COMMAND $<TARGET_FILE:lgt> map ${CMAKE_CURRENT_SOURCE_DIR}/data/grid3_priority.net.xml
          -o ${map_out}/grid3.lanes.json --segment-length 25 --points 10 --spd-cap 8)
set_tests_properties(cli_map_converts PROPERTIES
  PASS_REGULAR_EXPRESSION "segments +[0-9]+.*components +1 ")
# Exit code 0 is checked separately: PASS_REGULAR_EXPRESSION alone ignores the exit code.
add_test(NAME cli_map_exit_zero
  COMMAND $<TARGET_FILE:lgt> map ${CMAKE_CURRENT_SOURCE_DIR}/data/three_lane_lefthand.net.xml
          -o ${map_out}/lefthand.lanes.json)
# A missing file: exit code 2 and a one-line message naming the file.
add_test(NAME cli_map_missing_file
  COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:lgt>
          -DARGS=map|${CMAKE_CURRENT_SOURCE_DIR}/data/no_such.net.xml|-o|${map_out}/x.json
          -DEXPECT_CODE=2 -DEXPECT_STDERR=no_such.net.xml
          -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
add_test(NAME cli_map_help COMMAND $<TARGET_FILE:lgt> map --help)
set_tests_properties(cli_map_help PROPERTIES
  PASS_REGULAR_EXPRESSION "--segment-length.*--points.*--spd-cap")
