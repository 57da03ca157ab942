# maps/ tests: the library through its public headers, fixtures in data/, and `lgt map`.
lgt_test(maps_lane_graph_test NO_CLI SOURCES lane_graph_test.cpp LIBS lgt::maps)
lgt_test(maps_builder_test NO_CLI SOURCES builder_test.cpp LIBS lgt::maps)
lgt_test(maps_av2_json_test NO_CLI SOURCES av2_json_test.cpp LIBS lgt::maps nlohmann_json::nlohmann_json)

# The CLI itself: good nets convert (exit 0, summary printed), a missing file exits 2.
if(NOT TARGET lgt)
  return()
endif()
set(map_out ${CMAKE_CURRENT_BINARY_DIR}/cli_map_out)
lgt_cli_test(cli_map_converts 0 "segments +[0-9]+.*components +1 "
  $<TARGET_FILE:lgt> map ${CMAKE_CURRENT_SOURCE_DIR}/data/grid3_priority.net.xml
  -o ${map_out}/grid3.lanes.json --segment-length 25 --points 10 --spd-cap 8)
lgt_cli_test(cli_map_lefthand 0 "segments +[0-9]+"
  $<TARGET_FILE:lgt> map ${CMAKE_CURRENT_SOURCE_DIR}/data/three_lane_lefthand.net.xml
  -o ${map_out}/lefthand.lanes.json)
# A missing file: exit code 2 and a one-line message naming the file.
lgt_cli_test(cli_map_missing_file 2 "no_such.net.xml"
  $<TARGET_FILE:lgt> map ${CMAKE_CURRENT_SOURCE_DIR}/data/no_such.net.xml -o ${map_out}/x.json)
lgt_cli_test(cli_map_help 0 "--segment-length.*--points.*--spd-cap" $<TARGET_FILE:lgt> map --help)
