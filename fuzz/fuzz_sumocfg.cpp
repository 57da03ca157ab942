// .sumocfg -> the net file it names (what lgt itself reads of a configuration before SUMO
// loads it; SUMO's own parser is SUMO's).
#include "fuzz_common.h"
#include "lgt/sim/session.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  lgt::fuzz::ScratchFile file(".sumocfg", data, size);
  lgt::fuzz::expect_clean([&] { lgt::sim::net_file_of_sumocfg(file.path()); });
  return 0;
}
