lgt_test(sim_metrics_test SOURCES metrics_test.cpp LIBS lgt::sim)
lgt_test(sim_scorer_test SOURCES scorer_test.cpp LIBS lgt::sim)
lgt_test(sim_history_test SOURCES history_test.cpp LIBS lgt::sim)
lgt_test(sim_session_test SOURCES session_test.cpp LIBS lgt::sim lgt::predictor)
lgt_test(sim_results_test SOURCES results_test.cpp LIBS lgt::sim)
lgt_test(sim_plausibility_test NO_CLI SOURCES plausibility_test.cpp calibration_test.cpp LIBS lgt::sim)
lgt_test(sim_lane_following_plausibility_test NO_CLI SOURCES lane_following_plausibility_test.cpp
  LIBS lgt::sim lgt::predictor)
lgt_test(sim_observers_test NO_CLI SOURCES observers_test.cpp motion_test.cpp LIBS lgt::sim)
