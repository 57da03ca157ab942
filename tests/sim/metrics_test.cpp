// The AV2 metric conventions, against values computed by hand.
#include "lgt/sim/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

using Path = std::vector<Eigen::Vector2d>;
constexpr int kHorizon = 60;

// A straight truth along +x at 1 m per step.
Path truth_line() {
  Path p(kHorizon);
  for (int t = 0; t < kHorizon; ++t) p[t] = {t + 1.0, 0.0};
  return p;
}
Path shifted(const Path& p, double dy) {
  Path q = p;
  for (auto& v : q) v.y() += dy;
  return q;
}

TEST(Metrics, ForecastEqualToTruthScoresZero) {
  const Path truth = truth_line();
  const ForecastScore s = score_forecast({truth}, {1.0}, truth);
  EXPECT_DOUBLE_EQ(s.min_fde6, 0.0);
  EXPECT_DOUBLE_EQ(s.min_ade6, 0.0);
  EXPECT_DOUBLE_EQ(s.brier_min_fde6, 0.0);
  EXPECT_DOUBLE_EQ(s.min_fde1, 0.0);
  EXPECT_FALSE(s.miss6);
  EXPECT_DOUBLE_EQ(s.p_best, 1.0);
}

TEST(Metrics, KOneUsesTheMostProbableModeAndBrierUsesItsProbability) {
  const Path truth = truth_line();
  // Mode 0 is exact but unlikely; mode 1 is 3 m off and likely.
  const ForecastScore s = score_forecast({truth, shifted(truth, 3.0)}, {0.2, 0.8}, truth);
  EXPECT_DOUBLE_EQ(s.min_fde6, 0.0);
  EXPECT_EQ(s.best_mode, 0);
  EXPECT_NEAR(s.p_best, 0.2, 1e-12);
  EXPECT_NEAR(s.brier_min_fde6, 0.0 + 0.8 * 0.8, 1e-12);
  EXPECT_NEAR(s.min_ade1, 3.0, 1e-12);
  EXPECT_NEAR(s.min_fde1, 3.0, 1e-12);
  EXPECT_TRUE(s.miss1);
  EXPECT_FALSE(s.miss6);
}

TEST(Metrics, OnlyTheTopSixModesCountAndTheirProbabilitiesAreRenormalised) {
  const Path truth = truth_line();
  // Mode i is (i + 1) m off, except mode 6 (rank 7 by probability) which is exact.
  std::vector<Path> modes;
  for (int i = 0; i < 8; ++i) modes.push_back(shifted(truth, i + 1.0));
  modes[6] = truth;
  const std::vector<double> p = {0.3, 0.2, 0.1, 0.1, 0.1, 0.1, 0.05, 0.05};
  const ForecastScore s = score_forecast(modes, p, truth);
  EXPECT_NEAR(s.min_fde6, 1.0, 1e-12);  // the exact 7th mode is dropped
  EXPECT_EQ(s.best_mode, 0);
  EXPECT_NEAR(s.p_best, 0.3 / 0.9, 1e-12);
  EXPECT_NEAR(s.brier_min_fde6, 1.0 + (1.0 - 1.0 / 3.0) * (1.0 - 1.0 / 3.0), 1e-12);
}

TEST(Metrics, MinAdeIsTheAdeOfTheMinFdeModeNotTheSmallestAde) {
  const Path truth = truth_line();
  // Mode 0: 5 m off at the start, exact at the end (ADE large, FDE 0).
  Path ramp = truth;
  for (int t = 0; t < kHorizon; ++t) ramp[t].y() += 5.0 * (kHorizon - 1 - t) / (kHorizon - 1);
  // Mode 1: 0.5 m off everywhere (ADE 0.5, FDE 0.5).
  const ForecastScore s = score_forecast({ramp, shifted(truth, 0.5)}, {0.5, 0.5}, truth);
  EXPECT_NEAR(s.min_fde6, 0.0, 1e-12);
  EXPECT_NEAR(s.min_ade6, 2.5, 1e-12);  // mean of 5 * (59 - t) / 59 over t = 0..59
}

TEST(Metrics, MissIsStrictlyAboveTwoMetres) {
  const Path truth = truth_line();
  EXPECT_FALSE(score_forecast({shifted(truth, 2.0)}, {1.0}, truth).miss6);
  EXPECT_TRUE(score_forecast({shifted(truth, 2.001)}, {1.0}, truth).miss6);
  EXPECT_TRUE(score_forecast({shifted(truth, 2.001)}, {1.0}, truth).miss1);
}

TEST(Metrics, ProbabilitiesThatDoNotSumToOneAreRenormalised) {
  const Path truth = truth_line();
  const ForecastScore s = score_forecast({truth, shifted(truth, 4.0)}, {2.0, 6.0}, truth);
  EXPECT_NEAR(s.p_best, 0.25, 1e-12);
}

TEST(Metrics, BadForecastsAreRejected) {
  const Path truth = truth_line();
  EXPECT_THROW(score_forecast({truth}, {0.5, 0.5}, truth), InputError);
  EXPECT_THROW(score_forecast({Path(10)}, {1.0}, truth), InputError);
  EXPECT_THROW(score_forecast({truth}, {-1.0}, truth), InputError);
  EXPECT_THROW(score_forecast({}, {}, truth), InputError);
}

// Issue 11.1: coordinates of 1e200 made every distance inf; the best-mode search never
// accepted one and the zero defaults were reported as a perfect forecast.
TEST(Metrics, NonFiniteOrAbsurdDistancesAreRejectedNotScoredZero) {
  const Path truth = truth_line();
  Path huge = truth;
  for (auto& v : huge) v = {1e200, 1e200};
  EXPECT_THROW(score_forecast({huge}, {1.0}, truth), InputError);
  EXPECT_THROW(score_forecast({truth, huge}, {0.5, 0.5}, truth), InputError);
  Path far = shifted(truth, 2.0 * kMaxDisplacementM);
  EXPECT_THROW(score_forecast({far}, {1.0}, truth), InputError);
  Path nan = truth;
  nan[30].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(score_forecast({nan}, {1.0}, truth), InputError);
  EXPECT_THROW(score_forecast({truth, truth}, {1e308, 1e308}, truth), InputError);
}

// The reported mode is always one the search selected: its errors are the reported ones.
TEST(Metrics, TheReportedModeIsTheSelectedOne) {
  const Path truth = truth_line();
  for (int far_first = 0; far_first < 2; ++far_first) {
    const Path a = shifted(truth, far_first ? 900.0 : 3.0),
               b = shifted(truth, far_first ? 3.0 : 900.0);
    const ForecastScore s = score_forecast({a, b}, {0.5, 0.5}, truth);
    ASSERT_GE(s.best_mode, 0);
    EXPECT_EQ(s.best_mode, far_first ? 1 : 0);
    EXPECT_DOUBLE_EQ(s.min_fde6, 3.0);
    EXPECT_DOUBLE_EQ(s.min_ade6, 3.0);
    EXPECT_TRUE(s.miss6);
  }
}

TEST(Metrics, ErrorAgainstTheHorizonIsTakenAtEverySecond) {
  const Path truth = truth_line();
  Path drift = truth;  // 0.1 m further off the truth every step
  for (int t = 0; t < kHorizon; ++t) drift[t].y() += 0.1 * (t + 1);
  // The most probable mode drifts; the min-FDE mode is 0.5 m off all along.
  const ForecastScore s = score_forecast({drift, shifted(truth, 0.5)}, {0.7, 0.3}, truth);
  ASSERT_EQ(s.best_mode, 1);
  for (int k = 0; k < kHorizonSeconds; ++k) {
    const int steps = 10 * (k + 1);
    EXPECT_NEAR(s.fde6_at[k], 0.5, 1e-6) << k;
    EXPECT_NEAR(s.ade6_at[k], 0.5, 1e-6) << k;
    EXPECT_NEAR(s.fde1_at[k], 0.1 * steps, 1e-5) << k;
    EXPECT_NEAR(s.ade1_at[k], 0.1 * (steps + 1) / 2.0, 1e-5) << k;
  }
  EXPECT_NEAR(s.fde1_at[5], s.min_fde1, 1e-5);  // 6 s is the final step
  EXPECT_NEAR(s.ade1_at[5], s.min_ade1, 1e-5);

  // A truth of 2.5 s: seconds 3 to 6 are not known, and the means leave them out.
  const Path short_truth(truth.begin(), truth.begin() + 25);
  const ForecastScore t =
      score_forecast({Path(drift.begin(), drift.begin() + 25)}, {1.0}, short_truth);
  EXPECT_NEAR(t.fde6_at[1], 2.0, 1e-5);
  EXPECT_TRUE(std::isnan(t.fde6_at[2]));
  EXPECT_TRUE(std::isnan(t.ade1_at[5]));
  HorizonAccumulator acc;
  acc.add(s);
  acc.add(t);
  const HorizonSummary h = acc.summary();
  EXPECT_EQ(h.count[1], 2u);
  EXPECT_EQ(h.count[2], 1u);
  EXPECT_NEAR(h.min_fde6[1], (0.5 + 2.0) / 2.0, 1e-5);
  EXPECT_NEAR(h.min_fde6[2], 0.5, 1e-5);
  EXPECT_TRUE(std::isnan(HorizonAccumulator().summary().min_ade1[0]));
}

TEST(Metrics, AccumulatorAveragesInTableColumns) {
  const Path truth = truth_line();
  MetricAccumulator acc;
  acc.add(score_forecast({truth}, {1.0}, truth));
  acc.add(score_forecast({shifted(truth, 3.0)}, {1.0}, truth));
  const MetricSummary m = acc.summary();
  EXPECT_EQ(m.count, 2u);
  EXPECT_NEAR(m.min_fde6, 1.5, 1e-12);
  EXPECT_NEAR(m.mr6, 0.5, 1e-12);
  EXPECT_NEAR(m.b_min_fde6, 1.5, 1e-12);
}

}  // namespace
}  // namespace lgt::sim
