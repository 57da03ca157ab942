// Plausibility checks on hand-made trajectories with counts and values worked out by hand.
#include "lgt/sim/plausibility.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "lgt/maps/error.h"
#include "lgt/sim/forecast.h"

namespace lgt::sim {
namespace {

using Path = std::vector<Eigen::Vector2d>;
using Eigen::Vector2d;
const Vector2d kOrigin(0.0, 0.0);

// Points at t = 0.1 s ... 6.0 s of x(t), y(t).
template <typename F>
Path sampled(F f) {
  Path p(kHorizonSteps);
  for (int k = 1; k <= kHorizonSteps; ++k) p[k - 1] = f(k * kForecastStepS);
  return p;
}

// Straight along +x from the origin at speed v.
Path straight(double v) {
  return sampled([&](double t) { return Vector2d(v * t, 0.0); });
}

// From 20 m/s, braking at `decel` until standing.
Path braking(double decel) {
  const double stop_s = 20.0 / decel;
  return sampled([&](double t) {
    const double u = std::min(t, stop_s);
    return Vector2d(20.0 * u - 0.5 * decel * u * u, 0.0);
  });
}

// Counter-clockwise on a circle of radius r through the origin (centre (0, r)) at speed v.
Path circle(double r, double v) {
  return sampled([&](double t) {
    const double a = v * t / r;
    return Vector2d(r * std::sin(a), r - r * std::cos(a));
  });
}

// One straight lane along +x from x = -50 to x = 250, 3.2 m wide.
//
//   y = 1.6  -------------------------------------------
//   y = 0    =========== centerline ===================>   (+ 0.5 m tolerance each side)
//   y = -1.6 -------------------------------------------
maps::LaneGraph straight_lane() {
  maps::LaneSegment s;
  s.id = 0;
  s.sumo_lane = "e_0";
  s.width_m = 3.2;
  for (int i = 0; i < 10; ++i) s.centerline.push_back({-50.0 + 300.0 * i / 9.0, 0.0});
  s.length_m = 300.0;
  return maps::LaneGraph({s}, {}, false);
}

TEST(Plausibility, AStraightLineAtConstantSpeedIsPlausible) {
  const PlausibilityChecker checker;
  for (const double v : {0.0, 1.0, 10.0, 40.0}) {
    const auto t = checker.check(kOrigin, straight(v), AgentClass::kCar);
    EXPECT_FALSE(t.accel_10hz) << v;
    EXPECT_FALSE(t.accel_2hz) << v;
    EXPECT_FALSE(t.yaw) << v;
    EXPECT_FALSE(t.off_road_checked);
    if (v < 2.0) {
      EXPECT_FALSE(t.wiggle_rad) << "steps under 0.2 m carry no heading";
    } else {
      ASSERT_TRUE(t.wiggle_rad);
      EXPECT_NEAR(*t.wiggle_rad, 0.0, 1e-12);
    }
  }
}

TEST(Plausibility, AZigzagFailsAccelerationAndYawAndItsWiggleIsItsTurn) {
  // 10 m/s along +x, every other point 0.5 m to the left: turns of 2 atan(0.5) each.
  Path zig = straight(10.0);
  for (int k = 1; k <= kHorizonSteps; k += 2) zig[k - 1].y() = 0.5;
  const auto t = PlausibilityChecker().check(kOrigin, zig, AgentClass::kCar);
  EXPECT_TRUE(t.accel_10hz);  // |second difference| = 1 m / 0.01 s² = 100 m/s²
  // Every 5th point (p0, p5, p10, ...) alternates 0 and 0.5 m: 1 m / 0.25 s² = 4 m/s².
  EXPECT_FALSE(t.accel_2hz);
  EXPECT_TRUE(t.yaw);  // curvature 0.93 / 1.12 m = 0.83 /m, a radius of 1.2 m
  ASSERT_TRUE(t.wiggle_rad);
  EXPECT_NEAR(*t.wiggle_rad, 2.0 * std::atan(0.5), 1e-12);
}

TEST(Plausibility, AFifteenMetrePerSecondSquaredBrakeExceedsTheLimitAtBothResolutions) {
  const PlausibilityChecker checker;
  const auto hard = checker.check(kOrigin, braking(15.0), AgentClass::kCar);
  EXPECT_TRUE(hard.accel_10hz);
  EXPECT_TRUE(hard.accel_2hz);
  EXPECT_FALSE(hard.yaw);
  const auto soft = checker.check(kOrigin, braking(5.0), AgentClass::kCar);
  EXPECT_FALSE(soft.accel_10hz);
  EXPECT_FALSE(soft.accel_2hz);
  // The limit is configurable: 15 m/s² is within 16.
  PlausibilityLimits lenient;
  lenient.max_accel_mps2 = 16.0;
  EXPECT_FALSE(
      PlausibilityChecker(lenient).check(kOrigin, braking(15.0), AgentClass::kCar).accel_10hz);
}

TEST(Plausibility, HalfSecondResolutionSmoothsAOneStepJumpButNotAJumpFromTheOrigin) {
  // A 1 m sideways jump between 3.0 s and 3.1 s at 10 m/s (a SUMO lane change does this).
  Path jump = straight(10.0);
  for (int k = 31; k <= kHorizonSteps; ++k) jump[k - 1].y() = 1.0;
  const PlausibilityChecker checker;
  const auto j = checker.check(kOrigin, jump, AgentClass::kCar);
  EXPECT_TRUE(j.accel_10hz);  // 1 m / 0.01 s² = 100 m/s²
  EXPECT_FALSE(j.accel_2hz);  // p30 -> p35 carries it: 1 m / 0.25 s² = 4 m/s²
  EXPECT_TRUE(j.yaw);         // a 45 degree turn within 1.2 m

  // A mode that starts 5 m ahead of where the vehicle is: a jump out of the current
  // position p0, seen at both resolutions (p0 is the first point of both) ...
  Path ahead = straight(10.0);
  for (auto& p : ahead) p.x() += 5.0;
  const auto a = checker.check(kOrigin, ahead, AgentClass::kCar);
  EXPECT_TRUE(a.accel_10hz);  // |p2 - 2 p1 + p0| = |7 - 12 + 0| = 5 m -> 500 m/s²
  EXPECT_TRUE(a.accel_2hz);   // |p10 - 2 p5 + p0| = |15 - 20| = 5 m -> 20 m/s²
  // ... and invisible without it: the trajectory then starts at p1.
  const auto b = checker.check(std::nullopt, ahead, AgentClass::kCar);
  EXPECT_FALSE(b.accel_10hz);
  EXPECT_FALSE(b.accel_2hz);
}

TEST(Plausibility, YawLimitsDependOnTheClassAndTheSpeed) {
  const PlausibilityChecker checker;
  // Radius 10 m at 5 m/s: 2.5 m/s² sideways, wide enough for a car and a truck.
  EXPECT_FALSE(checker.check(kOrigin, circle(10.0, 5.0), AgentClass::kCar).yaw);
  EXPECT_FALSE(checker.check(kOrigin, circle(10.0, 5.0), AgentClass::kTruck).yaw);
  // Radius 3 m at 2.5 m/s: tighter than a car can turn (4.5 m), fine for a motorcycle.
  EXPECT_TRUE(checker.check(kOrigin, circle(3.0, 2.5), AgentClass::kCar).yaw);
  EXPECT_FALSE(checker.check(kOrigin, circle(3.0, 2.5), AgentClass::kMotorcycle).yaw);
  // Radius 20 m at 12 m/s: 7.2 m/s² sideways, within a car's 8, beyond a truck's 4; not an
  // acceleration-limit case either (7.2 < 10).
  const auto car = checker.check(kOrigin, circle(20.0, 12.0), AgentClass::kCar);
  EXPECT_FALSE(car.yaw);
  EXPECT_FALSE(car.accel_10hz);
  EXPECT_TRUE(checker.check(kOrigin, circle(20.0, 12.0), AgentClass::kTruck).yaw);
  // The wiggle of a circle is its constant turn per step: 1.2 m / 20 m.
  ASSERT_TRUE(car.wiggle_rad);
  EXPECT_NEAR(*car.wiggle_rad, 12.0 * 0.1 / 20.0, 1e-9);
}

TEST(Plausibility, APolylineCornerAtWalkingPaceIsNoTightCircleButAOneStepJumpIs) {
  // 3 m/s along +x, then a 10 degree corner at 3 s (a joint of lane polylines): between
  // 0.3 m steps the heading changes by 0.17 rad within 0.3 m (a 1.7 m radius), but over
  // the 1.2 m chords the check uses it is a 6.9 m radius.
  const double turn = 10.0 * 3.14159265358979323846 / 180.0;
  const Path corner = sampled([&](double t) {
    if (t <= 3.0) return Vector2d(3.0 * t, 0.0);
    return Vector2d(9.0 + 3.0 * (t - 3.0) * std::cos(turn), 3.0 * (t - 3.0) * std::sin(turn));
  });
  const auto c = PlausibilityChecker().check(kOrigin, corner, AgentClass::kCar);
  EXPECT_FALSE(c.yaw);
  EXPECT_FALSE(c.accel_10hz);  // 3 m/s * 0.17 rad / 0.1 s = 5.2 m/s²
  // The same corner as a 30 degree jog is a 2.3 m radius even over 1.2 m chords.
  const double jog = 30.0 * 3.14159265358979323846 / 180.0;
  const Path sharp = sampled([&](double t) {
    if (t <= 3.0) return Vector2d(3.0 * t, 0.0);
    return Vector2d(9.0 + 3.0 * (t - 3.0) * std::cos(jog), 3.0 * (t - 3.0) * std::sin(jog));
  });
  EXPECT_TRUE(PlausibilityChecker().check(kOrigin, sharp, AgentClass::kCar).yaw);
}

TEST(Plausibility, StepsTooShortForAHeadingAreSkipped) {
  // 1 m/s (0.1 m per step) with 1 cm of zigzag: no turn is measured, nothing is flagged.
  Path slow = straight(1.0);
  for (int k = 1; k <= kHorizonSteps; k += 2) slow[k - 1].y() = 0.01;
  const auto t = PlausibilityChecker().check(kOrigin, slow, AgentClass::kCar);
  EXPECT_FALSE(t.yaw);
  EXPECT_FALSE(t.wiggle_rad);
  EXPECT_FALSE(t.accel_10hz);  // 2 cm / 0.01 s² = 2 m/s²
}

TEST(Plausibility, APointOffTheLanesIsOffRoad) {
  const maps::LaneGraph graph = straight_lane();
  const PlausibilityChecker checker({}, &graph);
  ASSERT_TRUE(checker.has_graph());
  EXPECT_TRUE(checker.on_road({100.0, 2.0}));  // 1.6 + 0.5 = 2.1 m of the centerline
  EXPECT_FALSE(checker.on_road({100.0, 2.2}));
  EXPECT_FALSE(checker.on_road({400.0, 0.0}));  // beyond the lane's end

  const auto on = checker.check(kOrigin, straight(10.0), AgentClass::kCar);
  EXPECT_TRUE(on.off_road_checked);
  EXPECT_FALSE(on.off_road);

  Path one_off = straight(10.0);
  one_off[40].y() = 3.0;  // one point 3 m to the side
  const auto t = checker.check(kOrigin, one_off, AgentClass::kCar);
  EXPECT_TRUE(t.off_road);

  // Smooth and parallel to the lane, but beside it: off-road and nothing else.
  const auto beside =
      checker.check(Vector2d(0.0, 3.0), sampled([](double t) { return Vector2d(10.0 * t, 3.0); }),
                    AgentClass::kCar);
  EXPECT_TRUE(beside.off_road);
  EXPECT_FALSE(beside.accel_10hz);
  EXPECT_FALSE(beside.yaw);
}

// A trajectory from off the road (a long vehicle's centre outside the lanes in a sharp
// turn) counts from its first point back on, when at most off_road_return_steps (10) come
// before it. Along the straight lane at 10 m/s, 3 m beside it (off) for the first `off`
// points, then on the centerline; `again` puts one later point off the road.
TEST(Plausibility, ATrajectoryFromOffTheRoadCountsFromItsReturn) {
  const maps::LaneGraph graph = straight_lane();
  const PlausibilityChecker checker({}, &graph);
  const Vector2d beside(0.0, 3.0);
  ASSERT_FALSE(checker.on_road(beside));
  const auto back_after = [](int off, int again = -1) {
    Path p = straight(10.0);
    for (int k = 0; k < off; ++k) p[k].y() = 3.0;
    if (again >= 0) p[again].y() = 3.0;
    return p;
  };
  const auto off_road = [&](const std::optional<Vector2d>& origin, const Path& p,
                            const PlausibilityChecker& c) {
    return c.check(origin, p, AgentClass::kCar).off_road;
  };
  EXPECT_FALSE(off_road(beside, back_after(4), checker));     // p5 on
  EXPECT_FALSE(off_road(beside, back_after(10), checker));    // p11 on: 10 points before it
  EXPECT_TRUE(off_road(beside, back_after(11), checker));     // p12: too late
  EXPECT_TRUE(off_road(beside, back_after(60), checker));     // never back
  EXPECT_TRUE(off_road(beside, back_after(4, 30), checker));  // back, then off again at p31
  // From a p0 on the road, and without p0, every point counts.
  EXPECT_TRUE(off_road(kOrigin, back_after(1), checker));
  EXPECT_TRUE(off_road(std::nullopt, back_after(1), checker));
  EXPECT_FALSE(off_road(std::nullopt, back_after(0), checker));
  // With 0 steps p1 must be on the road: the definition before the lead-in.
  PlausibilityLimits strict;
  strict.off_road_return_steps = 0;
  const PlausibilityChecker old(strict, &graph);
  EXPECT_FALSE(off_road(beside, back_after(0), old));
  EXPECT_TRUE(off_road(beside, back_after(1), old));
  // Fewer points than the lead-in allows, none of them back on: off the road.
  EXPECT_TRUE(off_road(beside, Path(3, Vector2d(1.0, 3.0)), checker));
  EXPECT_FALSE(off_road(beside, {Vector2d(1.0, 3.0), Vector2d(2.0, 0.0)}, checker));
  // leaves_road, the decoder's check, is check()'s verdict alone.
  for (const int off : {0, 4, 10, 11, 60}) {
    for (const auto& origin : {std::optional<Vector2d>(beside), std::optional<Vector2d>(kOrigin),
                               std::optional<Vector2d>()}) {
      EXPECT_EQ(checker.leaves_road(origin, back_after(off)),
                off_road(origin, back_after(off), checker))
          << off;
    }
  }
  Path bad = straight(10.0);
  bad[7].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(checker.leaves_road(kOrigin, bad));
  EXPECT_FALSE(PlausibilityChecker().leaves_road(beside, back_after(60)));  // no lane graph
}

// SUMO puts a vehicle's centre on the chord between its front and its back, both on its
// lanes. A 12 m truck on a ring lane of radius 9 m (3.2 m wide): its centre runs on a circle
// of sqrt(9^2 - 6^2) = 6.7 m, 2.3 m inside the centerline, beyond the 1.6 + 0.5 m a centre
// may be off it. Its box ends along its heading are on the ring: on the road when the body
// is known. A car whose centre leaves the road straight on has its front off it too.
TEST(Plausibility, ALongVehiclesCentreOnTheChordOfATurnIsOnTheRoad) {
  maps::LaneSegment ring;
  ring.id = 0;
  ring.sumo_lane = "ring_0";
  ring.width_m = 3.2;
  constexpr double R = 9.0;
  for (int i = 0; i <= 72; ++i) {
    const double a = 2.0 * M_PI * i / 72.0;
    ring.centerline.push_back({R * std::cos(a), R * std::sin(a)});
  }
  ring.length_m = 2.0 * M_PI * R;
  const maps::LaneGraph graph({ring}, {}, false);
  const PlausibilityChecker checker({}, &graph);
  const double r = std::sqrt(R * R - 36.0);
  const auto on_circle = [](double radius) {  // counter-clockwise at 3 m/s from angle 0
    return [radius](double t) {
      const double a = 3.0 * t / radius;
      return Vector2d(radius * std::cos(a), radius * std::sin(a));
    };
  };
  const auto on_chord = on_circle(r);
  const Path truck = sampled(on_chord);
  const Vector2d p0 = on_chord(0.0);
  ASSERT_FALSE(checker.on_road(p0));
  const VehicleBody body{12.0, M_PI / 2};  // heading along the chord: +y at angle 0
  EXPECT_FALSE(checker.check(p0, truck, AgentClass::kTruck, body).off_road);
  EXPECT_TRUE(checker.check(p0, truck, AgentClass::kTruck).off_road);  // the centre alone
  // A 5 m car on a circle of 6 m: its box ends 9 - sqrt(6^2 + 2.5^2) = 2.5 m inside the
  // ring, off the road (on the truck's circle they would be 1.84 m inside, on it).
  EXPECT_TRUE(checker
                  .check(Vector2d(6.0, 0.0), sampled(on_circle(6.0)), AgentClass::kCar,
                         VehicleBody{5.0, M_PI / 2})
                  .off_road);
  EXPECT_FALSE(checker.check(p0, truck, AgentClass::kCar, VehicleBody{5.0, M_PI / 2}).off_road);
  // Straight on from the ring's rightmost point, along +y: its front leaves with it.
  const Path straight_off = sampled([&](double t) { return Vector2d(R, 5.0 * t); });
  EXPECT_TRUE(
      checker.check(Vector2d(R, 0.0), straight_off, AgentClass::kCar, VehicleBody{5.0, M_PI / 2})
          .off_road);
}

// A junction's outline is ground vehicles drive over between lanes: a long vehicle's centre
// in a turn, or a net without internal lanes, whose vehicles cross on no lane at all. The
// lane ends at x = 250; a square junction outline from x = 250 to 270 beyond it.
TEST(Plausibility, APointInAJunctionOutlineIsOnTheRoad) {
  maps::LaneGraph graph = straight_lane();
  const PlausibilityChecker checker({}, &graph);
  EXPECT_FALSE(checker.on_road({260.0, 5.0}));
  graph.set_junction_areas({{{250.0, -10.0}, {270.0, -10.0}, {270.0, 10.0}, {250.0, 10.0}}});
  EXPECT_TRUE(checker.on_road({260.0, 5.0}));   // inside
  EXPECT_TRUE(checker.on_road({270.4, 0.0}));   // within the 0.5 m tolerance of its edge
  EXPECT_FALSE(checker.on_road({270.6, 0.0}));  // beyond it
  EXPECT_FALSE(checker.on_road({240.0, 5.0}));  // beside the lane, outside the outline
  // A trajectory that leaves the lane's end into the junction stays on the road; one that
  // goes on past the junction does not.
  const auto into = checker.check(Vector2d(200.0, 0.0),
                                  sampled([](double t) { return Vector2d(200.0 + 10.0 * t, 0.0); }),
                                  AgentClass::kCar);
  EXPECT_FALSE(into.off_road);
  const auto past = checker.check(Vector2d(200.0, 0.0),
                                  sampled([](double t) { return Vector2d(200.0 + 15.0 * t, 0.0); }),
                                  AgentClass::kCar);
  EXPECT_TRUE(past.off_road);  // x = 290 at 6 s
  // Outlines with fewer than 3 points or a non-finite one are no area.
  graph.set_junction_areas(
      {{{250.0, -10.0}, {270.0, 10.0}}, {{250.0, -10.0}, {270.0, -10.0}, {270.0, std::nan("")}}});
  EXPECT_TRUE(graph.junction_areas().empty());
  EXPECT_FALSE(checker.on_road({260.0, 5.0}));
}

TEST(Plausibility, CheckForecastRanksModesAndKeepsTheTopSix) {
  // Eight modes; mode 7 is the most probable, modes 0 and 1 the least and are dropped.
  std::vector<Path> modes(8, straight(10.0));
  Path zig = straight(10.0);
  for (int k = 1; k <= kHorizonSteps; k += 2) zig[k - 1].y() = 0.5;
  modes[0] = zig;  // dropped: never counted
  modes[7] = braking(15.0);
  const std::vector<double> p = {0.01, 0.01, 0.1, 0.1, 0.1, 0.1, 0.1, 0.48};
  const auto f =
      check_forecast(PlausibilityChecker(), kOrigin, modes, p, straight(10.0), AgentClass::kCar);
  ASSERT_EQ(f.modes.size(), 6u);
  EXPECT_TRUE(f.modes[0].accel_10hz);  // the most probable comes first
  for (std::size_t i = 1; i < 6; ++i) EXPECT_FALSE(f.modes[i].accel_10hz) << i;
  EXPECT_FALSE(f.truth.accel_10hz);
  EXPECT_THROW(check_forecast(PlausibilityChecker(), kOrigin, modes, {1.0}, straight(10.0),
                              AgentClass::kCar),
               InputError);
}

TEST(Plausibility, AccumulatorSharesAndMedianByHand) {
  RunPlausibility run;
  ForecastPlausibility a, b;
  TrajectoryPlausibility fine, jerky;
  fine.wiggle_rad = 0.1;
  jerky.accel_10hz = true;
  jerky.wiggle_rad = 0.5;
  a.modes = {jerky, fine, fine};  // the most probable is jerky
  a.truth = fine;
  b.modes = {fine};
  TrajectoryPlausibility standing;  // no wiggle: left out of the wiggle figures
  b.truth = standing;
  run.add(a);
  run.add(b);
  const auto m = run.modes.summary();
  EXPECT_EQ(m.count, 4u);
  EXPECT_DOUBLE_EQ(m.accel_10hz, 0.25);
  EXPECT_DOUBLE_EQ(m.accel_2hz, 0.0);
  EXPECT_FALSE(m.off_road);  // nothing was checked against a lane graph
  EXPECT_EQ(m.wiggle_count, 4u);
  EXPECT_NEAR(*m.wiggle_mean_rad, 0.2, 1e-12);    // (0.5 + 0.1 * 3) / 4
  EXPECT_NEAR(*m.wiggle_median_rad, 0.1, 1e-12);  // of 0.1 0.1 0.1 0.5
  const auto top = run.top_mode.summary();
  EXPECT_EQ(top.count, 2u);
  EXPECT_DOUBLE_EQ(top.accel_10hz, 0.5);
  EXPECT_NEAR(*top.wiggle_median_rad, 0.3, 1e-12);  // of 0.1 0.5: the mean of the middle two
  const auto truth = run.truth.summary();
  EXPECT_EQ(truth.count, 2u);
  EXPECT_EQ(truth.wiggle_count, 1u);
  EXPECT_DOUBLE_EQ(truth.accel_10hz, 0.0);
}

TEST(Plausibility, ALongRunKeepsAFixedWiggleHistogramAndANearExactMedian) {
  // A 4-hour soak run grew ~30 MB per simulated hour while every wiggle was kept for the
  // median. Beyond 65 536 values the accumulator bins them: the mean stays exact, the
  // median within half a bin (2.4e-5 rad) of the exact one.
  PlausibilityAccumulator acc;
  std::vector<double> all;
  for (long long i = 0; i < 300000; ++i) {
    TrajectoryPlausibility t;
    t.wiggle_rad = 0.002 + 0.5 * std::pow(static_cast<double>(i * 7919 % 300000) / 3e5, 3.0);
    all.push_back(*t.wiggle_rad);
    acc.add(t);
  }
  const auto s = acc.summary();
  EXPECT_EQ(s.wiggle_count, all.size());
  double sum = 0.0;
  for (const double w : all) sum += w;
  EXPECT_NEAR(*s.wiggle_mean_rad, sum / all.size(), 1e-12);
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  EXPECT_NEAR(*s.wiggle_median_rad, all[all.size() / 2], 2.5e-5);
}

TEST(Plausibility, OffRoadShareIsOverTheCheckedTrajectoriesOnly) {
  PlausibilityAccumulator acc;
  TrajectoryPlausibility unchecked, off, on;
  off.off_road_checked = on.off_road_checked = true;
  off.off_road = true;
  acc.add(unchecked);
  acc.add(off);
  acc.add(on);
  const auto s = acc.summary();
  EXPECT_EQ(s.count, 3u);
  EXPECT_EQ(s.off_road_count, 2u);
  EXPECT_DOUBLE_EQ(*s.off_road, 0.5);
}

TEST(Plausibility, BadInputIsRejected) {
  Path bad = straight(10.0);
  bad[3].x() = std::nan("");
  EXPECT_THROW(PlausibilityChecker().check(kOrigin, bad, AgentClass::kCar), InputError);
  PlausibilityLimits l;
  l.max_accel_mps2 = 0.0;
  EXPECT_THROW(PlausibilityChecker{l}, InputError);
  PlausibilityLimits lead;
  lead.off_road_return_steps = -1;
  EXPECT_THROW(PlausibilityChecker{lead}, InputError);
}

}  // namespace
}  // namespace lgt::sim
