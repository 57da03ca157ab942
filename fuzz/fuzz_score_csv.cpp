// lgt score: a forecasts CSV and a truth CSV. The input is both, split at the first line
// "----" (a run folder's files, joined: see fuzz/corpus/score_csv).
#include "fuzz_common.h"
#include "lgt/sim/results.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string sep = "\n----\n";
  const auto at = text.find(sep);
  const std::string forecasts = at == std::string::npos ? text : text.substr(0, at + 1);
  const std::string truth = at == std::string::npos ? std::string() : text.substr(at + sep.size());
  lgt::fuzz::ScratchFile f(
      ".forecasts.csv", reinterpret_cast<const std::uint8_t*>(forecasts.data()), forecasts.size());
  lgt::fuzz::ScratchFile t(".truth.csv", reinterpret_cast<const std::uint8_t*>(truth.data()),
                           truth.size());
  lgt::fuzz::expect_clean([&] { lgt::sim::score_files(f.path(), t.path()); });
  return 0;
}
