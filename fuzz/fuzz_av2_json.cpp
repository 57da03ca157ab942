// Argoverse 2 map JSON -> lane graph (lgt map --from-av2 and the AV2 round trip).
#include "fuzz_common.h"
#include "lgt/maps/av2_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lgt::fuzz::expect_clean([&] { lgt::maps::from_av2_json(text, "fuzz.json"); });
  return 0;
}
