// Argoverse 2 motion-forecasting metrics for one forecast and their aggregates.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "lgt/core/forecast.h"

namespace lgt::sim {

using core::kMissThresholdM;                    // a miss is minFDE strictly above 2 m
inline constexpr std::size_t kGradedModes = 6;  // K of the AV2 metrics
// A forecast point farther than this from its truth point (1000 km) is not a forecast in
// the truth's frame: grading it would give an infinite or meaningless mean.
inline constexpr double kMaxDisplacementM = 1e6;

// Indices of the (at most) k most probable modes, highest first; ties keep the lower index
// first. The modes the metrics grade.
std::vector<int> ranked_modes(const std::vector<double>& probabilities, std::size_t k);

using core::ForecastScore;  // the grade of one forecast against its truth

// AV2 conventions: keep the top-K modes by probability (ties: lower index first),
// renormalise their probabilities to sum to 1, pick the mode with the smallest final
// displacement; minADE is that mode's average displacement; brier adds (1 - p_best)^2.
// K = 1 uses the most probable mode. Throws lgt::InputError when modes and probabilities
// disagree in count, a mode's length differs from the truth's, or probabilities are
// negative / not finite, or a graded mode's point is farther than kMaxDisplacementM from
// the truth or its distance is not finite (the message names the mode and step).
ForecastScore score_forecast(const std::vector<std::vector<Eigen::Vector2d>>& modes,
                             const std::vector<double>& probabilities,
                             const std::vector<Eigen::Vector2d>& truth);

// Means over graded forecasts, in the paper's Table I columns.
struct MetricSummary {
  std::size_t count = 0;
  double b_min_fde6 = 0.0, min_ade6 = 0.0, min_fde6 = 0.0, mr6 = 0.0;
  double min_ade1 = 0.0, min_fde1 = 0.0, mr1 = 0.0;
};

class MetricAccumulator {
 public:
  void add(const ForecastScore& s);
  MetricSummary summary() const;
  std::size_t count() const { return n_; }

 private:
  std::size_t n_ = 0;
  double b6_ = 0, ade6_ = 0, fde6_ = 0, mr6_ = 0, ade1_ = 0, fde1_ = 0, mr1_ = 0;
};

using core::kHorizonSeconds;

// Error against the horizon (ForecastScore::*_at): means at 1, 2, ..., 6 s over the
// forecasts whose truth reaches that far (count); NaN where none does.
struct HorizonSummary {
  std::array<std::size_t, kHorizonSeconds> count{};
  std::array<double, kHorizonSeconds> min_ade6{}, min_fde6{}, min_ade1{}, min_fde1{};
};

class HorizonAccumulator {
 public:
  void add(const ForecastScore& s);
  HorizonSummary summary() const;

 private:
  std::array<std::size_t, kHorizonSeconds> n_{};
  std::array<std::array<double, kHorizonSeconds>, 4> sums_{};  // ade6, fde6, ade1, fde1
};

}  // namespace lgt::sim
