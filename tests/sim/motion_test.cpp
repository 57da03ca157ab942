// Realism of driven vehicles (issue 13.3): time to collision, jerk, yaw rate and the
// distribution distance on hand-made vehicles and steps with known answers.
#include "lgt/sim/motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lgt::sim {
namespace {

VehicleState car(const std::string& id, Eigen::Vector2d at, double heading, double speed) {
  VehicleState v;
  v.id = id;
  v.center_m = at;
  v.heading_rad = heading;
  v.speed_mps = speed;
  v.length_m = 5.0;
  v.width_m = 2.0;
  return v;
}

std::optional<double> ttc(const VehicleState& a, const std::vector<VehicleState>& others) {
  std::vector<const VehicleState*> p;
  for (const auto& o : others) p.push_back(&o);
  return time_to_collision(a, p);
}

TEST(TimeToCollision, IsTheGapOverTheClosingSpeedOfTheVehicleAhead) {
  const VehicleState a = car("a", {0, 0}, 0.0, 15.0);
  // Centres 15 m apart, half lengths 2.5 + 2.5: a 10 m gap closing at 10 m/s.
  EXPECT_NEAR(*ttc(a, {a, car("b", {15, 0}, 0.0, 5.0)}), 1.0, 1e-12);
  // The nearer of two leaders counts; the one behind does not.
  EXPECT_NEAR(*ttc(a, {car("far", {45, 0}, 0.0, 0.0), car("b", {15, 0}, 0.0, 5.0),
                       car("behind", {-10, 0}, 0.0, 40.0)}),
              1.0, 1e-12);
  // Opening gap, the next lane (3.2 m sideways), oncoming and crossing traffic: none.
  EXPECT_FALSE(ttc(a, {car("b", {15, 0}, 0.0, 20.0)}));
  EXPECT_FALSE(ttc(a, {car("b", {15, 3.2}, 0.0, 0.0)}));
  EXPECT_FALSE(ttc(a, {car("b", {15, 0}, M_PI, 10.0)}));
  EXPECT_FALSE(ttc(a, {car("b", {15, 0}, M_PI / 2, 10.0)}));
  // Boxes already touching: 0.
  EXPECT_EQ(*ttc(a, {car("b", {4, 0}, 0.0, 15.0)}), 0.0);
  // Headed along +y: the frame turns with the vehicle.
  const VehicleState up = car("a", {0, 0}, M_PI / 2, 10.0);
  EXPECT_NEAR(*ttc(up, {car("b", {0.5, 25}, M_PI / 2, 0.0)}), 2.0, 1e-12);
}

TEST(Wasserstein1, IsTheDistanceTheMassMoves) {
  std::array<std::size_t, 5> a{}, b{}, c{};
  a[0] = 4;
  b[3] = 2;
  EXPECT_NEAR(*wasserstein1(a, b, 0.5), 1.5, 1e-12);  // every unit moves 3 bins of 0.5
  EXPECT_NEAR(*wasserstein1(a, a, 0.5), 0.0, 1e-12);
  c[0] = 1;
  c[2] = 1;  // half stays, half moves 2 bins
  EXPECT_NEAR(*wasserstein1(a, c, 1.0), 1.0, 1e-12);
  EXPECT_FALSE(wasserstein1(a, std::array<std::size_t, 5>{}, 1.0));
}

TEST(MotionMeter, CountsJerkYawRateAndLowTimeToCollisionPerGroup) {
  MotionMeter meter(2, 10.0, nullptr);
  const auto group = [](const std::string& id, double) { return id == "a" ? 0 : 1; };
  // a: speeds 10, 10, 12, 12 (accelerations 0, +20, 0: jerk 200 then -200 m/s³, both over),
  // then turns by 0.2 rad in 0.1 s (2 rad/s, over the yaw-rate limit).
  // b: 12 m ahead of a, standing (gap 7 m at 10-12 m/s: TTC 0.7 then 0.58 s, both low).
  const double speeds[] = {10, 10, 12, 12, 12};
  const double headings[] = {0, 0, 0, 0, 0.2};
  double x = 0.0;
  for (int k = 0; k < 5; ++k) {
    SceneSnapshot s;
    s.time_s = 0.1 * k;
    s.vehicles = {car("a", {x, 0}, headings[k], speeds[k]), car("b", {x + 12, 0}, 0.0, 0.0)};
    meter.measure(s, group);
    x += 0.1 * speeds[k];
  }
  const MotionSummary& a = meter.group(0);
  EXPECT_EQ(a.steps, 4u);
  EXPECT_EQ(a.accel_over, 1u);  // +20 m/s²
  EXPECT_EQ(a.jerk_over, 2u);   // into and out of the +20 m/s² step
  EXPECT_EQ(a.yaw_over, 1u);
  EXPECT_EQ(a.low_ttc, 3u);  // turned by 0.2 rad, b is 2.4 m off a's corridor (half widths: 2)
  EXPECT_EQ(a.speed_hist[10] + a.speed_hist[12], 4u);
  const MotionSummary& b = meter.group(1);
  EXPECT_EQ(b.steps, 4u);
  EXPECT_EQ(b.low_ttc, 0u);  // nobody ahead of b
  EXPECT_EQ(b.standstill, 4u);
}

TEST(MotionMeter, AStepBetweenTwoGroupsCountsInTheMixedGroupOnly) {
  MotionMeter dropped(1, 10.0, nullptr);            // mixed steps in none
  MotionMeter kept(2, 10.0, nullptr, /*mixed=*/1);  // mixed steps in group 1
  for (int k = 0; k < 4; ++k) {
    SceneSnapshot s;
    s.time_s = 0.1 * k;
    s.vehicles = {car("a", {1.0 * k, 0}, 0.0, 10.0)};
    const int g = k >= 2 ? 0 : -1;  // in group 0 from t = 0.2
    dropped.measure(s, [&](const std::string&, double) { return g; });
    kept.measure(s, [&](const std::string&, double) { return k >= 2 ? 0 : 1; });
  }
  EXPECT_EQ(dropped.group(0).steps, 1u);  // (0.2, 0.3] only
  EXPECT_EQ(kept.group(0).steps, 1u);
  EXPECT_EQ(kept.group(1).steps, 2u);  // (0, 0.1] and the mixed (0.1, 0.2]
}

}  // namespace
}  // namespace lgt::sim
