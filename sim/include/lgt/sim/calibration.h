// Calibration of forecast probabilities: does a mode given probability p turn out to be
// the best mode (the min-FDE mode of the AV2 metrics) a fraction p of the time?
//
// Every graded mode (the top 6 by probability, probabilities renormalised over them as the
// metrics do) falls into one of kCalibrationBins equal bins of its probability ([0, 0.1),
// [0.1, 0.2), ..., [0.9, 1.0]); a bin reports its count, the mean probability of its modes
// and the fraction of them that were the best mode. ECE (expected calibration error) =
// sum over bins of count / total * |mean p - fraction best|. The same for the most probable
// mode of each forecast alone gives top_ece, and top_mean_p vs top_best_freq.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace lgt::sim {

inline constexpr int kCalibrationBins = 10;

struct CalibrationBin {
  std::size_t count = 0;
  double mean_p = 0.0, best_freq = 0.0;  // 0 when the bin is empty
};

struct CalibrationSummary {
  std::size_t forecasts = 0, modes = 0;
  std::array<CalibrationBin, kCalibrationBins> bins{}, top_bins{};
  double ece = 0.0, top_ece = 0.0;
  double top_mean_p = 0.0, top_best_freq = 0.0;
};

class CalibrationAccumulator {
 public:
  // probabilities: as submitted (any scale); best_mode: ForecastScore::best_mode (an index
  // into them). Throws lgt::InputError when best_mode is not among the top 6.
  void add(const std::vector<double>& probabilities, int best_mode);
  CalibrationSummary summary() const;
  std::size_t forecasts() const { return forecasts_; }

 private:
  struct Sums {
    std::size_t count = 0, best = 0;
    double p = 0.0;
  };
  std::size_t forecasts_ = 0;
  std::array<Sums, kCalibrationBins> all_{}, top_{};
};

}  // namespace lgt::sim
