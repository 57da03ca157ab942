// SUMO .net.xml -> lane graph (lgt map, every run's map).
#include "fuzz_common.h"
#include "lgt/maps/builder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lgt::fuzz::expect_clean(
      [&] { lgt::maps::build_lane_graph_from_string(text, {}, "fuzz.net.xml"); });
  return 0;
}
