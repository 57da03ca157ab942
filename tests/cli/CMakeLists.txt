# The CLI itself, with real arguments: exit codes, one-line errors, outputs.
# cli_test(NAME CODE PATTERN CMD...): lgt_cli_test (cmake/LgtTargets.cmake), labelled cli.
set(LGT $<TARGET_FILE:lgt>)
set(SCN ${PROJECT_SOURCE_DIR}/scenarios)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

function(cli_test name code pattern cmd)
  lgt_cli_test(${name} ${code} "${pattern}" ${cmd} ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS cli)
endfunction()

cli_test(cli_help 0 "Exit codes" ${LGT} --help)
cli_test(cli_run_help 0 "--predict-every" ${LGT} run --help)
cli_test(cli_version 0 "lgt [0-9]+\\.[0-9]+" ${LGT} --version)
cli_test(cli_no_command 2 "subcommand" ${LGT})
cli_test(cli_unknown_option 2 "no-such-option" ${LGT} run --no-such-option)
cli_test(cli_unknown_command 2 "frobnicate" ${LGT} frobnicate)
cli_test(cli_run_missing_scenario 2 "x.sumocfg" ${LGT} run /nonexistent/x.sumocfg)
cli_test(cli_run_unknown_predictor 2 "unknown predictor 'nope'" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p nope -q --overwrite -o ${OUT}/bad)
cli_test(cli_run_bad_scale 2 "scale" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --scale -1)
cli_test(cli_run_malformed_cfg 2 "malformed.sumocfg: malformed XML" ${LGT} run ${DATA}/malformed.sumocfg -q --overwrite -o ${OUT}/malformed)
cli_test(cli_run_bad_routes 2 "no_such_route" ${LGT} run ${DATA}/bad_routes.sumocfg -q --overwrite -o ${OUT}/bad_routes)
cli_test(cli_run_no_vehicles 0 "all +0 " ${LGT} run ${DATA}/no_vehicles.sumocfg -q --overwrite -o ${OUT}/empty)
# A net without junction lanes (netgenerate --no-internal-links): a note, and the run goes on.
cli_test(cli_run_no_internal_links 0 "all +[1-9].*note: .*no_internal.net.xml has 8 lane-to-lane links without a junction lane" ${LGT} run ${DATA}/no_internal.sumocfg -p cv -q --overwrite -o ${OUT}/no_internal)
cli_test(cli_map_no_internal_links 0 "no junction lanes +8 links" ${LGT} map ${DATA}/no_internal.net.xml)
cli_test(cli_collect_no_internal_links 0 "note: .*no_internal.net.xml has 8 lane-to-lane links without a junction lane" ${LGT} collect ${DATA}/no_internal.sumocfg --end 30 -q -o ${OUT}/no_internal_data)
# The table ends with the plausibility rows (modes, most probable, truth) and calibration.
cli_test(cli_run_ci_small 0 "modes \\(top 6\\).*most probable.*truth.*calibration: ECE.*results: .*ci_small" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --save-forecasts -q --overwrite -o ${OUT}/ci_small)
# liblgt_torch.so (LibTorch) is loaded only when a network is needed: cv runs without it,
# and -p lgt says which library it could not load.
cli_test(cli_run_cv_without_torch 0 "all +[1-9].*results: " ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 20 -q --overwrite -o ${OUT}/no_torch)
cli_test(cli_run_lgt_torch_missing 2 "LGT_TORCH_LIBRARY=/nonexistent/liblgt_torch.so: cannot load" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lgt --end 20 -q --overwrite -o ${OUT}/torch_missing)
set_tests_properties(cli_run_cv_without_torch cli_run_lgt_torch_missing PROPERTIES
  ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR};LGT_TORCH_LIBRARY=/nonexistent/liblgt_torch.so")
# Grading the run's own forecasts and truth from outside gives the run's numbers.
cli_test(cli_score_roundtrip 0 "roundtrip ok" ${CMAKE_CURRENT_SOURCE_DIR}/score_roundtrip.sh ${LGT} ${OUT}/ci_small)
set_tests_properties(cli_score_roundtrip PROPERTIES DEPENDS cli_run_ci_small)
cli_test(cli_score_missing_file 2 "nonexistent.csv" ${LGT} score /nonexistent.csv /nonexistent2.csv)
cli_test(cli_bench_small 0 "overhead ratio" ${LGT} bench ${SCN}/ci_small/ci_small.sumocfg --end 20 --reps 1 --scale 1)
cli_test(cli_run_snapshots 0 "snapshots: 3 pictures" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --snapshots --snapshot-worst 3 --snapshot-size 256 -q --overwrite -o ${OUT}/snapshots)
cli_test(cli_run_snapshot_bad_view 2 "snapshot-view" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --snapshots --snapshot-view upside)
cli_test(cli_map_png 0 "picture +.*lanes.png" ${LGT} map ${SCN}/ci_small/ci_small.net.xml --png ${OUT}/lanes.png --png-size 512)
# The predictor drives a vehicle: placed steps are reported, its forecasts are not graded.
cli_test(cli_run_drive 0 "driven by the predictor \\(replay\\): 1 vehicle\\(s\\), [1-9][0-9]* placed steps" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --drive veh2 -q --overwrite -o ${OUT}/drive)
cli_test(cli_run_drive_unknown_id 0 "vehicle nobody was never forecast" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 30 --drive nobody -q --overwrite -o ${OUT}/drive_nobody)
# Issue 13.1: a seeded share of the vehicles drives; unknown classes and edges are bad input.
cli_test(cli_run_drive_share 0 "driven by the predictor \\(replay\\): [1-9][0-9]* vehicle\\(s\\), [1-9][0-9]* placed steps" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --drive-share 0.3 -q --overwrite -o ${OUT}/drive_share)
# Follow mode: the planned speeds go through SUMO's safe speed, so a fifth of the cars
# driven by constant velocity through ci_small's junction collide with nobody.
cli_test(cli_run_drive_follow 0 "driven by the predictor \\(follow\\): [1-9][0-9]* vehicle\\(s\\), [1-9][0-9]* steps at the planned speed, .* 0 box overlaps with other vehicles \\(0 driven vehicles\\); 0 vehicles in collisions" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 120 --drive-share 0.2 --drive-mode follow -q --overwrite -o ${OUT}/drive_follow)
cli_test(cli_run_drive_mode_unknown 2 "--drive-mode: steer not in" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 10 --drive-mode steer -q --overwrite -o ${OUT}/drive_bad3)
cli_test(cli_run_drive_class_unknown 2 "--drive-class: unknown class 'plane'" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 10 --drive-class car,plane -q --overwrite -o ${OUT}/drive_bad)
cli_test(cli_run_drive_from_unknown 2 "has no edge 'nowhere' with a drivable lane" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 10 --drive-from nowhere -q --overwrite -o ${OUT}/drive_bad2)
cli_test(cli_run_serial 0 "all +[1-9][0-9]* " ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --serial -q --overwrite -o ${OUT}/serial)
# Pictures every N seconds are drawn while the run grades (an OSMesa context per thread:
# such runs stay on one thread; this once crashed when they did not).
cli_test(cli_run_snapshot_every 0 "snapshots: [1-9][0-9]* pictures" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lane --end 90 --snapshot-every 20 --snapshot-size 256 -q --overwrite -o ${OUT}/snapshot_every)
# libgomp reads OMP_WAIT_POLICY before main(): without a policy lgt execs itself with
# PASSIVE (core/omp_policy.h), so its OpenMP threads sleep instead of spinning; a user's
# choice stands. libgomp prints PASSIVE for an unset policy too: the spin count tells them
# apart (0 passive, 300000 unset, 30000000000 active).
cli_test(cli_omp_passive_by_default 0 "GOMP_SPINCOUNT = .0." env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose ${LGT} --version)
cli_test(cli_omp_user_policy_kept 0 "GOMP_SPINCOUNT = .30000000000." env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=ACTIVE OMP_DISPLAY_ENV=verbose ${LGT} --version)
# scripts/test.sh sets the policy for the suite; one real run goes through the exec.
cli_test(cli_omp_reexec_run 0 "all +[1-9][0-9]* .*GOMP_SPINCOUNT = .0." env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 30 -q --overwrite -o ${OUT}/omp_reexec)

# Issue 11: silently wrong results and exit codes, each pinned.
# 1, 5: huge coordinates, a file without its header, a row twice: exit 2 with file:line.
cli_test(cli_score_huge_coordinates 2 "score_huge_forecasts.csv:3: coordinate '1e200' is outside" ${LGT} score ${DATA}/score_huge_forecasts.csv ${DATA}/score_truth.csv)
cli_test(cli_score_no_header 2 "score_no_header_forecasts.csv:1: header column 1 is 's@1.0'" ${LGT} score ${DATA}/score_no_header_forecasts.csv ${DATA}/score_truth.csv)
cli_test(cli_score_duplicate_forecast 2 "score_dup_forecasts.csv:4: s@1.0 track v1 already has rows from line 2" ${LGT} score ${DATA}/score_dup_forecasts.csv ${DATA}/score_truth.csv)
# 4: NaN and inf are no tolerance; ranges print readably.
cli_test(cli_compare_nan_tolerance 2 "'nan' is not a finite number" ${LGT} compare ${DATA}/score_truth.csv ${DATA}/score_truth.csv --tolerance nan)
cli_test(cli_compare_inf_abs_tolerance 2 "'inf' is not a finite number" ${LGT} compare ${DATA}/score_truth.csv ${DATA}/score_truth.csv --abs-tolerance inf)
cli_test(cli_run_readable_range 2 "-1 is outside \\(0, 100\\]" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --scale -1)
# 8: bounds.
cli_test(cli_run_scale_huge 2 "1e9 is outside" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --scale 1e9)
cli_test(cli_run_end_zero 2 "--end: 0 is outside" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --end 0)
cli_test(cli_run_end_negative 2 "--end: -5 is outside" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --end -5)
cli_test(cli_run_end_nan 2 "--end: 'nan' is not a finite number" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --end nan)
cli_test(cli_run_min_history_negative 2 "--min-history: -5 is outside" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --min-history -5)
cli_test(cli_run_snapshot_worst_negative 2 "snapshot-worst" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg --snapshot-worst -1)
cli_test(cli_run_model_with_cv 2 "predictor 'cv' uses no checkpoint" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv -m ${DATA}/score_truth.csv)
cli_test(cli_map_tiny_segments 2 "segment-length: 1e-9 is outside" ${LGT} map ${SCN}/ci_small/ci_small.net.xml --segment-length 1e-9)
# 10: output paths that cannot be written and checkpoints that are folders: bad input.
cli_test(cli_run_model_is_folder 2 "is a folder, not an LGT checkpoint" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p lgt -m ${DATA})
cli_test(cli_run_out_is_file 2 "exists and is not a folder" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv -q -o ${DATA}/score_truth.csv)
cli_test(cli_map_out_is_folder 2 "-o .*: is a folder; give a file name" ${LGT} map ${SCN}/ci_small/ci_small.net.xml -o ${DATA})
cli_test(cli_map_png_is_folder 2 "--png .*: is a folder; give a file name" ${LGT} map ${SCN}/ci_small/ci_small.net.xml --png ${DATA})
# Refused before any sample is evaluated (a missing shard would be the first error otherwise).
cli_test(cli_eval_mode_select_unknown 2 "--mode-select: nearest not in \\{medoids,paths\\}" ${LGT} eval ${DATA}/no_such_shard.lgtds --mode-select nearest)
cli_test(cli_eval_json_is_folder 2 "--json .*: is a folder; give a file name" ${LGT} eval ${DATA}/no_such_shard.lgtds --json ${DATA})
cli_test(cli_train_out_is_folder 2 "-o .*: is a folder; give a file name" ${LGT} train --data ${DATA} -o ${DATA})
cli_test(cli_calibrate_needs_out 2 "-o/--out is required" ${LGT} calibrate ${DATA}/no_such_shard.lgtds)
cli_test(cli_calibrate_out_exists 2 "--out .*score_truth.csv: exists; give --overwrite" ${LGT} calibrate ${DATA}/no_such_shard.lgtds -o ${DATA}/score_truth.csv)
cli_test(cli_calibrate_roundtrip 0 "calibrate roundtrip ok" ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_roundtrip.sh ${LGT} ${SCN}/ci_small/ci_small.sumocfg)
# 6, 10: -o reuse and --overwrite; a run SUMO stops after loading leaves no folder.
add_test(NAME cli_run_folder_reuse_and_failure
  COMMAND ${CMAKE_COMMAND} -DLGT=${LGT} -DCFG=${SCN}/ci_small/ci_small.sumocfg
          -DBAD_CFG=${DATA}/late_bad_lane.sumocfg -DOUT=${OUT} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_folder.cmake)
set_tests_properties(cli_run_folder_reuse_and_failure PROPERTIES ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}"
                     TIMEOUT 300 LABELS cli)
# 2: a run with nothing graded has null metrics, and compare never calls it better (exit 3).
cli_test(cli_compare_empty_run 3 "REGRESSION in n, " ${LGT} compare ${OUT}/empty ${OUT}/empty)
set_tests_properties(cli_compare_empty_run PROPERTIES DEPENDS cli_run_no_vehicles)
# 9: SIGTERM/SIGINT while a run grades: exit 143/130 and a complete folder marked
# interrupted; after SIGKILL the next run into the folder removes the stale temporaries.
cli_test(cli_run_interrupted 0 "interrupted runs ok" python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupted.py ${LGT} ${SCN}/default/default.sumocfg ${OUT}/interrupted)
# SIGTERM while lgt train trains: the epoch so far is saved, exit 143, --resume accepts it.
cli_test(cli_train_interrupted 0 "interrupted training ok" python3 ${CMAKE_CURRENT_SOURCE_DIR}/train_interrupted.py ${LGT} ${SCN}/ci_small/ci_small.sumocfg ${OUT}/train_interrupted)
# Issue 15: data-parallel training over Gloo on loopback (2 ranks = one process on equal
# shards, identical weights on different ones, resume in one process, SIGTERM).
cli_test(cli_train_data_parallel 0 "data-parallel training ok" python3 ${CMAKE_CURRENT_SOURCE_DIR}/train_data_parallel.py ${LGT} ${SCN}/ci_small/ci_small.sumocfg ${OUT}/train_data_parallel)
# Issue 14.1: -p torchscript:FILE with modules exported from Python (exit 77 = skipped
# without python3-torch): a scripted cv = the built-in cv, a traced 3-mode module, and
# contract violations as exit 2.
add_test(NAME cli_run_torchscript COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/torchscript_test.py
         ${LGT} ${SCN}/ci_small/ci_small.sumocfg ${OUT}/torchscript)
set_tests_properties(cli_run_torchscript PROPERTIES SKIP_RETURN_CODE 77 LABELS cli TIMEOUT 300
                     ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}")
# The shipped LGT exported by scripts/export_lgt.py: -p torchscript:lgt.pt gives -p lgt's
# metrics and forecasts.csv; a file that is no checkpoint is exit 2 (77 = skipped).
add_test(NAME cli_run_torchscript_lgt COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/torchscript_lgt_test.py ${LGT} ${SCN} ${OUT}/torchscript_lgt)
set_tests_properties(cli_run_torchscript_lgt PROPERTIES SKIP_RETURN_CODE 77 LABELS cli
                     TIMEOUT 300 ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}")
# Issue 14.3: a run's report.html renders in headless Chromium with every image loaded.
# (The script's own exit code: 0 passed, 77 skipped without chromium, else failed.)
add_test(NAME cli_run_report COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_test.py ${LGT}
         ${SCN}/ci_small/ci_small.sumocfg ${OUT}/report)
set_tests_properties(cli_run_report PROPERTIES SKIP_RETURN_CODE 77 LABELS cli
                     ENVIRONMENT "SUMO_HOME=${SUMO_HOME_DIR}")
# 14: the same scenario, seed and predictor give the same metrics.json (apart from the clock)
# and a byte-identical graded.csv: the physics baselines and the shipped LGT weights.
foreach(p cv lane lgt)
  cli_test(cli_run_deterministic_${p} 0 "identical: ${p}" ${CMAKE_COMMAND} -DLGT=${LGT}
           -DSCENARIO=${SCN}/ci_small/ci_small.sumocfg -DPREDICTOR=${p}
           -DWORK=${OUT}/deterministic_${p} -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism.cmake)
endforeach()
# Issue "thin CLI" 4: an installed lgt finds its scenarios and weights in <prefix>/share/lgt,
# also after the prefix is moved.
cli_test(cli_install_relocatable 0 "relocatable install ok"
         ${CMAKE_CURRENT_SOURCE_DIR}/install_relocatable.sh ${CMAKE_BINARY_DIR})
# Scripted events (lgt run --events): a hard brake on the straight road degrades and then
# recovers the forecasts around it (recovery time within the physics' tolerance), the run
# is deterministic, the bundled example runs, bad files are one line with file:line.
cli_test(cli_run_events 0 "events ok" /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/events_test.py
         ${LGT} ${SCN} ${OUT}/events)
# The counterfactual (issue 13.3): the same run left to SUMO. On the straight road every
# car drives at a constant 20 m/s, so constant velocity in follow mode drives them exactly
# as SUMO does: progress 1.000 x and speed distributions within 0.05 m/s.
cli_test(cli_run_drive_counterfactual 0 "the counterfactual, [0-9.]+ s\\): progress 1\\.00[0-9] x, speed distribution W1 0\\.0[0-4] m/s" ${LGT} run ${SCN}/straight_road/straight_road.sumocfg -p cv --end 200 --drive-share 0.5 --drive-mode follow -q --overwrite -o ${OUT}/drive_counterfactual)
cli_test(cli_run_drive_no_counterfactual 0 "\\(undriven: no counterfactual run\\)" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --drive-share 0.3 --no-counterfactual -q --overwrite -o ${OUT}/drive_no_counterfactual)
# lgt compare gates the driven vehicles' realism: the same cars driven in replay mode (placed
# on their modes, through the queue) collide where follow mode's do not.
cli_test(cli_run_drive_replay_120 0 "driven by the predictor \\(replay\\)" ${LGT} run ${SCN}/ci_small/ci_small.sumocfg -p cv --end 120 --drive-share 0.2 --drive-mode replay -q --overwrite -o ${OUT}/drive_replay_120)
cli_test(cli_compare_drive_realism 3 "driving \\[driven\\] +cv +collisions/km +0\\.000 +[1-9][0-9.]* .*WORSE" ${LGT} compare ${OUT}/drive_follow ${OUT}/drive_replay_120)
set_tests_properties(cli_compare_drive_realism PROPERTIES DEPENDS "cli_run_drive_follow;cli_run_drive_replay_120")
# The cost of driving (issue 13): undriven and driven closed loops alternate in one process.
cli_test(cli_bench_drive 0 "driving 20 % of the vehicles \\(follow\\), [1-9][0-9]* driven.*drive cost ratio +[0-9.]+ +\\(wall time: driven / undriven\\)" ${LGT} bench ${SCN}/ci_small/ci_small.sumocfg -p cv --end 60 --reps 1 --scale 1 --drive-share 0.2)
