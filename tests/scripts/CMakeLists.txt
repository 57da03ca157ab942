# scripts/ tests: the scenario builders, run for real.
if(NOT TARGET lgt)
  return()
endif()
set(builder ${PROJECT_SOURCE_DIR}/scripts/real_scenarios.sh)
set(expect ${CMAKE_COMMAND} -DCMD=${builder})

# real_scenarios.sh builds a RiLSA network from sumo-tools that `lgt collect` takes; SKIPPED
# (exit 77), not passed, when sumo-tools is not installed. The exit code decides (the
# script stops at its first failed check); ExpectExit cannot pass a skip code through.
add_test(NAME scripts_real_scenarios
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/real_scenarios_test.sh $<TARGET_FILE:lgt> ${builder})
set_tests_properties(scripts_real_scenarios PROPERTIES ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}"
  SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS scripts)

# Bad input: one error line and exit 2, before anything is built.
add_test(NAME scripts_real_scenarios_no_tools
  COMMAND ${expect} -DARGS=${CMAKE_CURRENT_BINARY_DIR}/no_tools -DEXPECT_CODE=2
          "-DEXPECT_STDERR=error: /nonexistent/tools not found" -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
set_tests_properties(scripts_real_scenarios_no_tools PROPERTIES ENVIRONMENT "SUMO_HOME=/nonexistent"
  LABELS scripts)
add_test(NAME scripts_real_scenarios_unknown_network
  COMMAND ${expect} "-DARGS=${CMAKE_CURRENT_BINARY_DIR}/unknown|nowhere" -DEXPECT_CODE=2
          "-DEXPECT_STDERR=unknown network 'nowhere'" -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
set_tests_properties(scripts_real_scenarios_unknown_network PROPERTIES
  ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}" LABELS scripts)
