# The CLI itself, with real arguments: exit codes, one-line errors, outputs.
# cli_test(NAME CODE PATTERN CMD...) passes when CMD exits with CODE and its output matches
# the regex PATTERN (cmake/ExpectExit.cmake: also no crash, and an error line for 1 and 2).
set(LGT $<TARGET_FILE:lgt>)
set(SCN ${PROJECT_SOURCE_DIR}/scenarios)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

function(cli_test name code pattern cmd)
  list(JOIN ARGN "|" args)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCMD=${cmd} "-DARGS=${args}" -DEXPECT_CODE=${code}
            "-DEXPECT_OUTPUT=${pattern}" -P ${PROJECT_SOURCE_DIR}/cmake/ExpectExit.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}" TIMEOUT 300
                                          LABELS cli)
endfunction()

cli_test(cli_help 0 "Exit codes" ${LGT} --help)
cli_test(cli_run_help 0 "--predict-every" ${LGT} run --help)
cli_test(cli_version 0 "lgt [0-9]+\\.[0-9]+" ${LGT} --version)
cli_test(cli_no_command 2 "subcommand" ${LGT})
cli_test(cli_unknown_option 2 "no-such-option" ${LGT} run --no-such-option)
cli_test(cli_unknown_command 2 "frobnicate" ${LGT} frobnicate)
cli_test(cli_run_missing_scenario 2 "x.sumocfg" ${LGT} run /nonexistent/x.sumocfg)
cli_test(cli_run_unknown_predictor 2 "unknown predictor 'nope'" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p nope -q -o ${OUT}/bad)
cli_test(cli_run_bad_scale 2 "scale" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --scale -1)
cli_test(cli_run_malformed_cfg 2 "malformed.sumocfg: malformed XML" ${LGT} run ${DATA}/malformed.sumocfg -q -o ${OUT}/malformed)
cli_test(cli_run_bad_routes 2 "no_such_route" ${LGT} run ${DATA}/bad_routes.sumocfg -q -o ${OUT}/bad_routes)
cli_test(cli_run_no_vehicles 0 "all +0 " ${LGT} run ${DATA}/no_vehicles.sumocfg -q -o ${OUT}/empty)
# The table ends with the plausibility rows (modes, most probable, truth) and calibration.
cli_test(cli_run_ci_small 0 "modes \\(top 6\\).*most probable.*truth.*calibration: ECE.*results: .*ci_small" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --save-forecasts -q -o ${OUT}/ci_small)
# Grading the run's own forecasts and truth from outside gives the run's numbers.
cli_test(cli_score_roundtrip 0 "roundtrip ok" ${CMAKE_CURRENT_SOURCE_DIR}/score_roundtrip.sh ${LGT} ${OUT}/ci_small)
set_tests_properties(cli_score_roundtrip PROPERTIES DEPENDS cli_run_ci_small)
cli_test(cli_score_missing_file 2 "nonexistent.csv" ${LGT} score /nonexistent.csv /nonexistent2.csv)
cli_test(cli_bench_small 0 "overhead ratio" ${LGT} bench ${SCN}/ci_small/ci_small.sumocfg --end 20 --reps 1 --scale 1)
cli_test(cli_run_snapshots 0 "snapshots: 3 pictures" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --snapshots --snapshot-worst 3 --snapshot-size 256 -q -o ${OUT}/snapshots)
cli_test(cli_run_snapshot_bad_view 2 "snapshot-view" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --snapshots --snapshot-view upside)
cli_test(cli_map_png 0 "picture +.*lanes.png" ${LGT} map ${SCN}/ci_small/ci_small.net.xml --png ${OUT}/lanes.png --png-size 512)
# The predictor drives a vehicle: placed steps are reported, its forecasts are not graded.
cli_test(cli_run_drive 0 "driven by the predictor: 1 vehicle\\(s\\), [1-9][0-9]* placed steps" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --drive veh2 -q -o ${OUT}/drive)
cli_test(cli_run_drive_unknown_id 0 "vehicle nobody was never forecast" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 30 --drive nobody -q -o ${OUT}/drive_nobody)
cli_test(cli_run_serial 0 "all +[1-9][0-9]* " ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --serial -q -o ${OUT}/serial)
# Pictures every N seconds are drawn while the run grades (an OSMesa context per thread:
# such runs stay on one thread; this once crashed when they did not).
cli_test(cli_run_snapshot_every 0 "snapshots: [1-9][0-9]* pictures" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --end 90 --snapshot-every 20 --snapshot-size 256 -q -o ${OUT}/snapshot_every)
# libgomp reads OMP_WAIT_POLICY before main(): lgt sets PASSIVE earlier still (predictor's
# .preinit_array), so its OpenMP threads sleep instead of spinning; a user's choice stands.
cli_test(cli_omp_passive_by_default 0 "OMP_WAIT_POLICY = .PASSIVE." env -u OMP_WAIT_POLICY OMP_DISPLAY_ENV=true ${LGT} --version)
cli_test(cli_omp_user_policy_kept 0 "OMP_WAIT_POLICY = .ACTIVE." env OMP_WAIT_POLICY=ACTIVE OMP_DISPLAY_ENV=true ${LGT} --version)
