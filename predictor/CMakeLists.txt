# lgt_predictor: features, dataset shards, the LGT model (LibTorch, behind lgt_model.cpp and
# lgt_runtime.cpp only), training / evaluation entry points, and the physics baselines.
# predictor.h exposes sim's snapshot types, so predictor links lgt::sim; sim does not
# know the predictor.
lgt_library(predictor PUBLIC lgt::maps lgt::sim PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
# Data-parallel training (train.h, DistributedOptions): c10d's Gloo process group.
set_source_files_properties(src/lgt_runtime.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
