// lgt score: a forecasts CSV, a truth CSV and optionally a tracks CSV. The input is all of
// them, split at lines "----" (a run folder's files, joined: see fuzz/corpus/score_csv);
// with a third part, the scorer reads it as --tracks (t0 positions, history groups).
#include "fuzz_common.h"
#include "lgt/sim/results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string sep = "\n----\n";
  std::vector<std::string> parts;
  for (std::size_t from = 0; parts.size() < 3;) {
    const auto at = parts.size() == 2 ? std::string::npos : text.find(sep, from);
    if (at == std::string::npos) {
      parts.push_back(text.substr(std::min(from, text.size())));
      break;
    }
    parts.push_back(text.substr(from, at + 1 - from));
    from = at + sep.size();
  }
  parts.resize(3);
  const auto file = [&](const char* suffix, const std::string& s) {
    return lgt::fuzz::ScratchFile(suffix, reinterpret_cast<const std::uint8_t*>(s.data()),
                                  s.size());
  };
  const auto f = file(".forecasts.csv", parts[0]);
  const auto t = file(".truth.csv", parts[1]);
  const auto k = file(".tracks.csv", parts[2]);
  lgt::sim::ScoreFilesOptions o;
  if (!parts[2].empty()) o.tracks_csv = k.path();
  lgt::fuzz::expect_clean([&] { lgt::sim::score_files(f.path(), t.path(), o); });
  return 0;
}
