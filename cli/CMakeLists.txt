file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(lgt ${cli_srcs})
target_include_directories(lgt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lgt PRIVATE lgt::maps lgt::sim lgt::predictor lgt::render lgt::scenarios
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(lgt PRIVATE
  LGT_VERSION="${PROJECT_VERSION}" LGT_GIT_REVISION="${LGT_GIT_REVISION}"
  LGT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS lgt RUNTIME DESTINATION bin)
