# lgt_predictor: features, batches, dataset shards, training / evaluation entry points and
# the physics baselines, without LibTorch. predictor.h exposes sim's snapshot types, so
# predictor links lgt::sim; sim does not know the predictor.
lgt_library(predictor PUBLIC lgt::maps lgt::sim PRIVATE nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# liblgt_torch.so: the LGT network, TorchScript modules and training (LibTorch), loaded by
# torch_backend() on first use (torch_backend.h), so commands without a network start
# without LibTorch. Only predictor/torch/*.cpp include <torch/torch.h>.
add_library(lgt_torch SHARED torch/lgt_model.cpp torch/lgt_runtime.cpp)
target_include_directories(lgt_torch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/torch
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lgt_torch PUBLIC lgt::predictor ${TORCH_LIBRARIES}
                      PRIVATE nlohmann_json::nlohmann_json)
# Its copies of lgt's static libraries stay its own (no interposition with the
# executable's); only lgt_torch_backend() and the detail:: model API of the tests are used.
target_link_options(lgt_torch PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(lgt_torch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Data-parallel training (train.h, DistributedOptions): c10d's Gloo process group.
set_source_files_properties(torch/lgt_runtime.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
install(TARGETS lgt_torch LIBRARY DESTINATION lib/lgt)
add_library(lgt::torch ALIAS lgt_torch)
