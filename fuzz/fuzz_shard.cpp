// Dataset shards (.lgtds: lgt train, lgt eval).
#include "fuzz_common.h"
#include "lgt/predictor/dataset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lgt::fuzz::ScratchFile file(".lgtds", data, size);
  lgt::fuzz::expect_clean([&] {
    lgt::predictor::read_shard_info(file.path());
    for (const auto& s : lgt::predictor::read_shard(file.path())) s.features.validate();
  });
  return 0;
}
