#include "lgt/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

struct ModeErrors {
  double ade = 0.0, fde = 0.0;
  std::array<float, kHorizonSeconds> ade_at{}, fde_at{};  // at 1, 2, ... s; NaN past the end
};

constexpr std::size_t kStepsPerSecond = 10;  // 1 s / kForecastStepS

// Throws for a distance that is not finite or beyond kMaxDisplacementM: such a number
// would never win the best-mode search (inf) or would swamp every mean it enters.
ModeErrors errors_of(const std::vector<Eigen::Vector2d>& mode,
                     const std::vector<Eigen::Vector2d>& truth, std::size_t k) {
  ModeErrors e;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    const double d = (mode[t] - truth[t]).norm();
    if (!std::isfinite(d) || d > kMaxDisplacementM) {
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    "mode %zu is %g m from the truth at step %zu (not finite or above %g m)", k, d,
                    t + 1, kMaxDisplacementM);
      throw InputError(buf);
    }
    e.ade += d;
    if ((t + 1) % kStepsPerSecond == 0 && (t + 1) / kStepsPerSecond <= kHorizonSeconds) {
      const std::size_t s = (t + 1) / kStepsPerSecond - 1;
      e.fde_at[s] = static_cast<float>(d);
      e.ade_at[s] = static_cast<float>(e.ade / static_cast<double>(t + 1));
    }
  }
  for (std::size_t s = truth.size() / kStepsPerSecond; s < kHorizonSeconds; ++s) {
    e.ade_at[s] = e.fde_at[s] = NAN;
  }
  e.ade /= static_cast<double>(truth.size());
  e.fde = (mode.back() - truth.back()).norm();
  return e;
}

}  // namespace

std::vector<int> ranked_modes(const std::vector<double>& probabilities, std::size_t k) {
  // Stable, so that ties keep the submitted order.
  std::vector<int> order(probabilities.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return probabilities[a] > probabilities[b]; });
  if (order.size() > k) order.resize(k);
  return order;
}

ForecastScore score_forecast(const std::vector<std::vector<Eigen::Vector2d>>& modes,
                             const std::vector<double>& probabilities,
                             const std::vector<Eigen::Vector2d>& truth) {
  if (modes.empty()) throw InputError("forecast has no modes");
  if (modes.size() != probabilities.size()) {
    throw InputError("forecast has " + std::to_string(modes.size()) + " modes but " +
                     std::to_string(probabilities.size()) + " probabilities");
  }
  if (truth.empty()) throw InputError("ground truth is empty");
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k].size() != truth.size()) {
      throw InputError("mode " + std::to_string(k) + " has " + std::to_string(modes[k].size()) +
                       " steps, the truth has " + std::to_string(truth.size()));
    }
    if (!std::isfinite(probabilities[k]) || probabilities[k] < 0.0) {
      throw InputError("mode " + std::to_string(k) + " has an invalid probability");
    }
  }
  const std::vector<int> order = ranked_modes(probabilities, kGradedModes);
  const std::size_t k6 = order.size();
  double mass = 0.0;
  for (std::size_t i = 0; i < k6; ++i) mass += probabilities[order[i]];
  if (!std::isfinite(mass)) throw InputError("forecast's probabilities sum to infinity");

  // Every graded mode's errors first (errors_of throws for a non-finite or absurd one), so
  // the reported mode is always one the search selected, never a default.
  std::vector<ModeErrors> errors(k6);
  for (std::size_t i = 0; i < k6; ++i) errors[i] = errors_of(modes[order[i]], truth, order[i]);
  std::size_t best = 0;
  for (std::size_t i = 1; i < k6; ++i) {
    if (errors[i].fde < errors[best].fde) best = i;
  }
  ForecastScore s;
  s.min_fde6 = errors[best].fde;
  s.min_ade6 = errors[best].ade;
  s.best_mode = order[best];
  s.ade6_at = errors[best].ade_at;
  s.fde6_at = errors[best].fde_at;
  // Zero total mass: every kept mode is equally likely.
  s.p_best = mass > 0.0 ? probabilities[order[best]] / mass : 1.0 / static_cast<double>(k6);
  s.miss6 = s.min_fde6 > kMissThresholdM;
  s.brier_min_fde6 = s.min_fde6 + (1.0 - s.p_best) * (1.0 - s.p_best);

  const ModeErrors& top = errors[0];
  s.min_ade1 = top.ade;
  s.min_fde1 = top.fde;
  s.ade1_at = top.ade_at;
  s.fde1_at = top.fde_at;
  s.miss1 = s.min_fde1 > kMissThresholdM;
  return s;
}

void MetricAccumulator::add(const ForecastScore& s) {
  ++n_;
  b6_ += s.brier_min_fde6;
  ade6_ += s.min_ade6;
  fde6_ += s.min_fde6;
  mr6_ += s.miss6 ? 1.0 : 0.0;
  ade1_ += s.min_ade1;
  fde1_ += s.min_fde1;
  mr1_ += s.miss1 ? 1.0 : 0.0;
}

void HorizonAccumulator::add(const ForecastScore& s) {
  for (int k = 0; k < kHorizonSeconds; ++k) {
    if (!std::isfinite(s.fde6_at[k])) continue;
    ++n_[k];
    sums_[0][k] += s.ade6_at[k];
    sums_[1][k] += s.fde6_at[k];
    sums_[2][k] += s.ade1_at[k];
    sums_[3][k] += s.fde1_at[k];
  }
}

HorizonSummary HorizonAccumulator::summary() const {
  HorizonSummary h;
  for (int k = 0; k < kHorizonSeconds; ++k) {
    h.count[k] = n_[k];
    const double n = static_cast<double>(n_[k]);
    h.min_ade6[k] = n_[k] ? sums_[0][k] / n : NAN;
    h.min_fde6[k] = n_[k] ? sums_[1][k] / n : NAN;
    h.min_ade1[k] = n_[k] ? sums_[2][k] / n : NAN;
    h.min_fde1[k] = n_[k] ? sums_[3][k] / n : NAN;
  }
  return h;
}

MetricSummary MetricAccumulator::summary() const {
  MetricSummary m;
  m.count = n_;
  if (n_ == 0) return m;
  const double n = static_cast<double>(n_);
  m.b_min_fde6 = b6_ / n;
  m.min_ade6 = ade6_ / n;
  m.min_fde6 = fde6_ / n;
  m.mr6 = mr6_ / n;
  m.min_ade1 = ade1_ / n;
  m.min_fde1 = fde1_ / n;
  m.mr1 = mr1_ / n;
  return m;
}

}  // namespace lgt::sim
