// LGT checkpoints (lgt run -p lgt -m, lgt eval -m, lgt train --resume).
#include "fuzz_common.h"
#include "lgt/predictor/lgt_predictor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lgt::fuzz::ScratchFile file(".pt", data, size);
  lgt::fuzz::expect_clean([&] { lgt::predictor::LgtForecaster forecaster(file.path()); });
  return 0;
}
