// Events files (lgt run --events): JSON with line-accurate checks; the network's ids are
// checked later, against a loaded SUMO, so only the file itself is fuzzed.
#include "fuzz_common.h"
#include "lgt/scenarios/events_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lgt::fuzz::expect_clean([&] { lgt::scenarios::parse_events(text, "fuzz.json"); });
  return 0;
}
