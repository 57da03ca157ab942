# scenarios/ tests: manifests, summaries and comparison through the public headers, then
# `lgt suite` / `lgt compare` / `lgt run` on real scenarios.
lgt_test(scenarios_unit_test NO_CLI
  SOURCES manifest_test.cpp suite_test.cpp compare_test.cpp plot_test.cpp slurm_script_test.cpp
          events_file_test.cpp
  LIBS lgt::scenarios lgt::render)

if(NOT TARGET lgt)
  return()
endif()
# run_suite with the real binary (each run an lgt process).
lgt_test(scenarios_run_suite_test SOURCES run_suite_test.cpp LIBS lgt::scenarios)

set(lgt_bin $<TARGET_FILE:lgt>)
set(work ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(golden ${PROJECT_SOURCE_DIR}/results/golden/ci)
set(expect ${CMAKE_COMMAND} -DCMD=${lgt_bin})
set(env ENVIRONMENT SUMO_HOME=${SUMO_HOME_DIR})

# The CI suite against its committed golden summary (a fixture: run once, compared after).
add_test(NAME cli_suite_ci
  COMMAND ${lgt_bin} suite ${PROJECT_SOURCE_DIR}/scenarios/suites/ci.json -j 2 -o ${work}/ci)
set_tests_properties(cli_suite_ci PROPERTIES ${env} FIXTURES_SETUP ci_suite TIMEOUT 300)
lgt_cli_test(cli_suite_ci_matches_golden 0 "no regression"
  ${lgt_bin} compare ${golden} ${work}/ci --tolerance 0.001 --abs-tolerance 0.001)
set_tests_properties(cli_suite_ci_matches_golden PROPERTIES FIXTURES_REQUIRED ci_suite)
lgt_cli_test(cli_suite_report 0 "suite report ok" ${CMAKE_COMMAND} -DLGT=${lgt_bin}
  -DSUITE=${work}/ci -DGOLDEN=${golden} -P ${CMAKE_CURRENT_SOURCE_DIR}/suite_report.cmake)
set_tests_properties(cli_suite_report PROPERTIES FIXTURES_REQUIRED ci_suite)
# The same page in headless Chromium (exit 77 = skipped without chromium).
add_test(NAME cli_suite_report_chromium
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/suite_report_test.py ${work}/ci)
set_tests_properties(cli_suite_report_chromium PROPERTIES FIXTURES_REQUIRED ci_suite
                     SKIP_RETURN_CODE 77 TIMEOUT 300)

# lgt compare: identical inputs exit 0; a planted regression exits 3 naming the metric;
# a suite against a run, or a missing folder, is bad input (exit 2).
add_test(NAME cli_compare_identical
  COMMAND ${expect} -DARGS=compare|${golden}|${golden} -DEXPECT_CODE=0
          -DEXPECT_LAST_LINE=^no\ regression -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
add_test(NAME cli_compare_planted_regression
  COMMAND ${CMAKE_COMMAND} -DLGT=${lgt_bin} -DGOLDEN=${golden} -DWORK=${work}/planted
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plant_regression.cmake)
add_test(NAME cli_compare_suite_vs_run
  COMMAND ${expect} -DARGS=compare|${golden}|${data}/run_ci_small -DEXPECT_CODE=2
          "-DEXPECT_STDERR=cannot compare a suite .* with a run"
          -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
add_test(NAME cli_compare_missing
  COMMAND ${expect} -DARGS=compare|${golden}|${work}/no_such_suite -DEXPECT_CODE=2
          -DEXPECT_STDERR=no_such_suite -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)

# lgt suite: the same seeds twice (-j 2 and -j 1) give byte-identical summaries; a bad
# manifest is rejected with file, line and key; one failing run fails the suite (exit 1)
# but the other run still finishes.
add_test(NAME cli_suite_rerun_identical
  COMMAND ${CMAKE_COMMAND} -DLGT=${lgt_bin} -DMANIFEST=${data}/tiny_suite.json
          -DWORK=${work}/rerun -P ${CMAKE_CURRENT_SOURCE_DIR}/rerun_identical.cmake)
set_tests_properties(cli_suite_rerun_identical PROPERTIES ${env} TIMEOUT 300)
add_test(NAME cli_suite_bad_manifest
  COMMAND ${expect} -DARGS=suite|${data}/bad_manifest.json|-o|${work}/bad -DEXPECT_CODE=2
          "-DEXPECT_STDERR=bad_manifest.json:4: key 'seeds': expected a list.*bad_manifest.json:5: key 'predictors\\[1\\]': unknown predictor 'kalman'.*bad_manifest.json:6: key 'end': unknown key \\(did you mean 'end_s'"
          -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
add_test(NAME cli_suite_failed_run
  COMMAND ${expect} -DARGS=suite|${data}/failing_suite.json|-j|2|-o|${work}/failing -DEXPECT_CODE=1
          "-DEXPECT_STDERR=FAILED broken-cv-s1-x1 \\(exit code 2\\).*missing.net.xml.*2/2 runs done, 1 failed"
          -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
set_tests_properties(cli_suite_failed_run PROPERTIES ${env} TIMEOUT 120)

# Issue 11.9: SIGTERM to a suite is forwarded and waited for (no process of its session
# is left), --resume keeps the finished run; SIGKILL of the suite still stops its run.
lgt_cli_test(cli_suite_interrupted 0 "suite interruption ok"
  python3 ${CMAKE_CURRENT_SOURCE_DIR}/suite_interrupted.py ${lgt_bin}
  ${data}/interrupt_suite.json ${work}/interrupted)
set_tests_properties(cli_suite_interrupted PROPERTIES TIMEOUT 600)

# Issue 15: --backend slurm on a single-node cluster started and stopped by the test
# (scripts/slurm_local.sh; exit 77 = skipped without slurm-wlm/munge or root).
add_test(NAME cli_suite_slurm_backend
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_backend.py ${lgt_bin} ${PROJECT_SOURCE_DIR}
          ${work}/slurm)
set_tests_properties(cli_suite_slurm_backend PROPERTIES ${env} SKIP_RETURN_CODE 77 TIMEOUT 600
                     RESOURCE_LOCK slurm_cluster)

# A user's own scenario, unchanged: an OpenStreetMap extract (with a footway, a railway
# and a level crossing) through netconvert + randomTrips (data/osm_small/build.sh).
foreach(p lane cv)
  lgt_cli_test(cli_run_osm_small_${p} 0 "all +[1-9][0-9]* .*results: "
    ${lgt_bin} run ${data}/osm_small/osm_small.sumocfg -p ${p} -q --overwrite -o ${work}/osm_${p})
  set_tests_properties(cli_run_osm_small_${p} PROPERTIES TIMEOUT 120)
endforeach()
