# predictor/ tests. lgt_model_test is the one test TU that sees LibTorch (the model's
# internal header, linking liblgt_torch.so); the others use the public, torch-free headers
# (and load the library through torch_backend() like lgt does).
lgt_test(predictor_model_test NO_CLI SOURCES lgt_model_test.cpp
  LIBS lgt::torch lgt::predictor lgt::sim LABELS predictor)
target_include_directories(predictor_model_test PRIVATE ${PROJECT_SOURCE_DIR}/predictor/src)
lgt_test(predictor_training_test NO_CLI SOURCES training_test.cpp
  LIBS lgt::predictor lgt::sim LABELS predictor)
lgt_test(predictor_features_test NO_CLI SOURCES features_test.cpp dataset_test.cpp
  lane_paths_test.cpp LIBS lgt::predictor lgt::sim lgt::maps LABELS predictor)
# lane_paths_test reads the internal lane_paths.h (torch-free).
target_include_directories(predictor_features_test PRIVATE ${PROJECT_SOURCE_DIR}/predictor/src)
