#include "lgt/sim/calibration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lgt/maps/error.h"
#include "lgt/sim/metrics.h"

namespace lgt::sim {
namespace {

int bin_of(double p) {
  return std::clamp(static_cast<int>(std::floor(p * kCalibrationBins)), 0, kCalibrationBins - 1);
}

// Fills bins from sums and returns their ECE over `total` entries.
template <typename Sums>
double to_bins(const Sums& sums, std::size_t total,
               std::array<CalibrationBin, kCalibrationBins>& bins) {
  double ece = 0.0;
  for (int b = 0; b < kCalibrationBins; ++b) {
    const auto& s = sums[b];
    if (s.count == 0) continue;
    const double n = static_cast<double>(s.count);
    bins[b] = {s.count, s.p / n, static_cast<double>(s.best) / n};
    ece += n / static_cast<double>(total) * std::abs(bins[b].mean_p - bins[b].best_freq);
  }
  return ece;
}

}  // namespace

void CalibrationAccumulator::add(const std::vector<double>& probabilities, int best_mode) {
  const std::vector<int> ranked = ranked_modes(probabilities, kGradedModes);
  if (std::find(ranked.begin(), ranked.end(), best_mode) == ranked.end()) {
    throw InputError("calibration: best mode " + std::to_string(best_mode) +
                     " is not among the top modes");
  }
  double mass = 0.0;
  for (int k : ranked) mass += probabilities[k];
  const double uniform = 1.0 / static_cast<double>(ranked.size());
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    const int k = ranked[i];
    // Renormalised as score_forecast does (zero mass: equally likely).
    const double p = mass > 0.0 ? probabilities[k] / mass : uniform;
    const bool best = k == best_mode;
    Sums& s = all_[bin_of(p)];
    ++s.count;
    s.p += p;
    s.best += best ? 1 : 0;
    if (i == 0) {
      Sums& t = top_[bin_of(p)];
      ++t.count;
      t.p += p;
      t.best += best ? 1 : 0;
    }
  }
  ++forecasts_;
}

CalibrationSummary CalibrationAccumulator::summary() const {
  CalibrationSummary s;
  s.forecasts = forecasts_;
  for (const auto& b : all_) s.modes += b.count;
  if (forecasts_ == 0) return s;
  s.ece = to_bins(all_, s.modes, s.bins);
  s.top_ece = to_bins(top_, forecasts_, s.top_bins);
  double p = 0.0;
  std::size_t best = 0;
  for (const auto& b : top_) {
    p += b.p;
    best += b.best;
  }
  s.top_mean_p = p / static_cast<double>(forecasts_);
  s.top_best_freq = static_cast<double>(best) / static_cast<double>(forecasts_);
  return s;
}

}  // namespace lgt::sim
