// Calibration of forecast probabilities: reliability bins and ECE worked out by hand.
#include "lgt/sim/calibration.h"

#include <gtest/gtest.h>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

TEST(Calibration, BinsAndEceByHand) {
  CalibrationAccumulator c;
  c.add({0.75, 0.25}, 0);
  c.add({3.0, 1.0}, 0);  // renormalised: the same 0.75 / 0.25
  c.add({0.75, 0.25}, 1);
  c.add({0.5, 0.5}, 1);  // a tie: mode 0 ranks first, so it is the most probable
  const CalibrationSummary s = c.summary();
  EXPECT_EQ(s.forecasts, 4u);
  EXPECT_EQ(s.modes, 8u);
  // p = 0.75: three modes, two of them best; p = 0.25: three, one best; p = 0.5: two, one.
  EXPECT_EQ(s.bins[7].count, 3u);
  EXPECT_NEAR(s.bins[7].mean_p, 0.75, 1e-12);
  EXPECT_NEAR(s.bins[7].best_freq, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(s.bins[2].count, 3u);
  EXPECT_NEAR(s.bins[2].best_freq, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(s.bins[5].count, 2u);
  EXPECT_NEAR(s.bins[5].best_freq, 0.5, 1e-12);
  EXPECT_EQ(s.bins[0].count, 0u);
  // 3/8 * 1/12 + 3/8 * 1/12 + 2/8 * 0
  EXPECT_NEAR(s.ece, 0.0625, 1e-12);
  // Most probable modes: 0.75 three times (best twice), 0.5 once (not best).
  EXPECT_NEAR(s.top_mean_p, (3 * 0.75 + 0.5) / 4.0, 1e-12);
  EXPECT_NEAR(s.top_best_freq, 0.5, 1e-12);
  EXPECT_NEAR(s.top_ece, 3.0 / 4.0 / 12.0 + 1.0 / 4.0 * 0.5, 1e-12);
}

TEST(Calibration, OneModeForecastsArePerfectlyCalibrated) {
  CalibrationAccumulator c;
  for (int i = 0; i < 5; ++i) c.add({1.0}, 0);
  const auto s = c.summary();
  EXPECT_EQ(s.bins[9].count, 5u);  // p = 1 falls into the last bin
  EXPECT_DOUBLE_EQ(s.ece, 0.0);
  EXPECT_DOUBLE_EQ(s.top_best_freq, 1.0);
}

TEST(Calibration, OnlyTheTopSixCount) {
  CalibrationAccumulator c;
  const std::vector<double> p = {0.3, 0.2, 0.1, 0.1, 0.1, 0.1, 0.05, 0.05};
  c.add(p, 0);
  EXPECT_EQ(c.summary().modes, 6u);
  EXPECT_THROW(c.add(p, 7), InputError);  // the 8th mode is never graded
  EXPECT_EQ(CalibrationAccumulator().summary().forecasts, 0u);
}

}  // namespace
}  // namespace lgt::sim
