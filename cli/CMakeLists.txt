file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(lgt ${cli_srcs})
target_include_directories(lgt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lgt PRIVATE lgt::maps lgt::sim lgt::predictor lgt::render lgt::render_loop lgt::scenarios
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(lgt PRIVATE
  LGT_VERSION="${PROJECT_VERSION}")
# lgt_git_revision.h: rewritten by every build when HEAD or the tree's cleanliness changed.
set(lgt_generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(lgt_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${lgt_generated}/lgt_git_revision.h -P ${PROJECT_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${lgt_generated}/lgt_git_revision.h
  COMMENT "git revision for run manifests")
add_dependencies(lgt lgt_git_revision)
target_include_directories(lgt PRIVATE ${lgt_generated})
install(TARGETS lgt RUNTIME DESTINATION bin)
