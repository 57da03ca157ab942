// The lane-following baseline's paths against the plausibility checks: its modes must be
// drivable where the lanes are (no constant-speed corners or bends, no start lag, no kink
// where the start offset is blended out). A test of predictor/src/baselines.cpp through the
// checker.
#include <gtest/gtest.h>

#include <cmath>

#include "lgt/predictor/predictor.h"
#include "lgt/sim/plausibility.h"

namespace lgt::sim {
namespace {

using Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

maps::LaneSegment piece(maps::SegmentId id, const std::string& lane, std::vector<Vector2d> pts,
                        double speed_mps, bool internal = false) {
  maps::LaneSegment s;
  s.id = id;
  s.sumo_lane = lane;
  s.is_intersection = internal;
  s.speed_limit_mps = speed_mps;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) s.length_m += (pts[i + 1] - pts[i]).norm();
  s.centerline = std::move(pts);
  return s;
}

std::vector<Vector2d> line(Vector2d a, Vector2d b, int n = 10) {
  std::vector<Vector2d> out;
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / (n - 1)));
  return out;
}

// An approach, a right turn of radius 8 m through a junction (limit 6.5 m/s, as netconvert
// limits such turns), and an exit:
//
//   (-100,0) ==== in_0 (13.89 m/s) ====> (0,0)
//                                          \  :j_0_0, r = 8 m, 6.5 m/s
//                                           (8,-8)
//                                            ||  out_0 (13.89 m/s)
//                                            \/ (8,-108)
maps::LaneGraph junction() {
  std::vector<Vector2d> arc;
  for (int i = 0; i <= 30; ++i) {
    const double a = 0.5 * kPi * i / 30.0;
    arc.push_back({8.0 * std::sin(a), -8.0 + 8.0 * std::cos(a)});
  }
  std::vector<maps::LaneSegment> s = {piece(0, "in_0", line({-100, 0}, {0, 0}), 13.89),
                                      piece(1, ":j_0_0", arc, 6.5, true),
                                      piece(2, "out_0", line({8, -8}, {8, -108}), 13.89)};
  s[0].successors = {1};
  s[1].predecessors = {0};
  s[1].successors = {2};
  s[2].predecessors = {1};
  return maps::LaneGraph(s, {}, false);
}

// A road with a left bend of radius 10 m and no lower limit through it (a roundabout's
// ring is like this):
//
//             (50,20)
//               ||  b_2
//     _______/ (50,10)       b_1: a quarter circle, centre (40,10)
//   (-60,0) b_0 (40,0)
maps::LaneGraph bend() {
  std::vector<Vector2d> arc;
  for (int i = 0; i <= 20; ++i) {
    const double a = 0.5 * kPi * i / 20.0;
    arc.push_back({40.0 + 10.0 * std::sin(a), 10.0 - 10.0 * std::cos(a)});
  }
  std::vector<maps::LaneSegment> s = {piece(0, "b_0", line({-60, 0}, {40, 0}), 13.89),
                                      piece(1, "b_1", arc, 13.89),
                                      piece(2, "b_2", line({50, 10}, {50, 110}), 13.89)};
  s[0].successors = {1};
  s[1].predecessors = {0};
  s[1].successors = {2};
  s[2].predecessors = {1};
  return maps::LaneGraph(s, {}, false);
}

VehicleState on_approach(double centre_x, double y, double speed_mps) {
  VehicleState v;
  v.id = "v";
  v.length_m = 4.5;
  v.center_m = {centre_x, y};
  v.velocity_mps = {speed_mps, 0.0};
  v.speed_mps = speed_mps;
  v.lane_id = "in_0";
  v.road_id = "in";
  v.lane_pos_m = centre_x + 100.0 + 0.5 * v.length_m;  // the front bumper
  return v;
}

Forecast follow(const maps::LaneGraph& g, const VehicleState& v) {
  SceneSnapshot snap;
  snap.vehicles = {v};
  History history;
  history.push(snap);
  auto p = predictor::make_lane_following();
  auto out = p->predict({&snap, &history, &g, {v.id}});
  return out.at(0);
}

double max_second_difference_mps2(const Vector2d& origin, const std::vector<Vector2d>& pts) {
  std::vector<Vector2d> p = {origin};
  p.insert(p.end(), pts.begin(), pts.end());
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    worst = std::max(worst,
                     (p[k + 1] - 2.0 * p[k] + p[k - 1]).norm() / (kForecastStepS * kForecastStepS));
  }
  return worst;
}

TEST(LaneFollowingPlausibility, SlowsForATurnLaneInsteadOfTakingItAtFullSpeed) {
  const maps::LaneGraph g = junction();
  const VehicleState v = on_approach(-60.0, 0.0, 13.89);
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  const auto& m = f.modes[0];
  const auto t = PlausibilityChecker({}, &g).check(v.center_m, m, AgentClass::kCar);
  // At 13.89 m/s the 8 m turn is 24 m/s² sideways; at its 6.5 m/s limit 5.3.
  EXPECT_FALSE(t.accel_10hz);
  EXPECT_FALSE(t.accel_2hz);
  EXPECT_FALSE(t.yaw);
  EXPECT_FALSE(t.off_road);
  bool turned = false;
  const auto in_turn = [](const Vector2d& p) { return p.x() > 0.0 && p.y() > -8.0; };
  for (int k = 1; k < kHorizonSteps; ++k) {
    if (in_turn(m[k - 1]) && in_turn(m[k])) {
      turned = true;
      EXPECT_LE((m[k] - m[k - 1]).norm(), (6.5 + 0.05) * kForecastStepS) << "step " << k;
    }
  }
  EXPECT_TRUE(turned);
  // Braking at 4.5 m/s², then 5.3 m/s² sideways plus the corners of the turn's polyline.
  EXPECT_LE(max_second_difference_mps2(v.center_m, m), 8.0);
  EXPECT_NEAR(m[0].x() - v.center_m.x(), 13.89 * kForecastStepS, 1e-6);
}

TEST(LaneFollowingPlausibility, SlowsForABendItsLaneLimitDoesNotCover) {
  // Radius 10 m at 13.89 m/s would be 19 m/s² sideways; the bend allows sqrt(5.5 * 10) =
  // 7.4 m/s.
  const maps::LaneGraph g = bend();
  VehicleState v = on_approach(-20.0, 0.0, 13.89);
  v.lane_id = "b_0";
  v.lane_pos_m = 40.0 + 0.5 * v.length_m;
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  const auto& m = f.modes[0];
  const auto in_bend = [](const Vector2d& p) {  // its middle, 15 to 75 degrees round
    const double a = std::atan2(p.x() - 40.0, 10.0 - p.y());
    return p.x() > 40.0 && a > 15.0 * kPi / 180.0 && a < 75.0 * kPi / 180.0;
  };
  bool bent = false;
  for (int k = 1; k < kHorizonSteps; ++k) {
    if (in_bend(m[k - 1]) && in_bend(m[k])) {
      bent = true;
      EXPECT_LE((m[k] - m[k - 1]).norm(), 7.5 * kForecastStepS) << "step " << k;
    }
  }
  EXPECT_TRUE(bent);
  const auto t = PlausibilityChecker({}, &g).check(v.center_m, m, AgentClass::kCar);
  EXPECT_FALSE(t.accel_10hz);
  EXPECT_FALSE(t.yaw);
}

TEST(LaneFollowingPlausibility, AVehicleWhoseCentreIsBehindItsLaneStartKeepsItsSpeed) {
  // The front bumper is 1 m into in_0, the centre 1.25 m before its start: the mode moves
  // on at the vehicle's speed from where it is (it used to lag 1.25 m behind, blended out
  // over 3 s, and then jump to speed).
  const maps::LaneGraph g = junction();
  const VehicleState v = on_approach(-101.25, 0.0, 10.0);
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  for (int k = 1; k <= 30; ++k) {
    EXPECT_NEAR(f.modes[0][k - 1].x(), -101.25 + 1.0 * k, 1e-6) << "step " << k;
    EXPECT_NEAR(f.modes[0][k - 1].y(), 0.0, 1e-9);
  }
  EXPECT_LT(max_second_difference_mps2(v.center_m, f.modes[0]), 1e-6);
}

TEST(LaneFollowingPlausibility, ATruckLeavingATurnFollowsTheCurveItsCentreIsOn) {
  // A 12 m truck at 10 m/s, its front 0.5 m into out_0: its centre is 5.5 m back on the
  // turn (radius 8 m round (0, -8)), heading along the curve. The mode goes on along the
  // curve from there at its speed; it used to start from out_0 extended straight back,
  // 1.8 m beside the truck, leaving straight down (39 degrees off its heading) and sliding
  // across over 3 s.
  const maps::LaneGraph g = junction();
  const double a = (0.5 * kPi * 8.0 - 5.5) / 8.0;  // angle round the turn's centre
  VehicleState v;
  v.id = "truck";
  v.length_m = 12.0;
  v.center_m = {8.0 * std::sin(a), -8.0 + 8.0 * std::cos(a)};
  const Vector2d heading(std::cos(a), -std::sin(a));
  v.velocity_mps = 10.0 * heading;
  v.speed_mps = 10.0;
  v.heading_rad = std::atan2(heading.y(), heading.x());
  v.lane_id = "out_0";
  v.road_id = "out";
  v.lane_pos_m = 0.5;
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  const auto& m = f.modes[0];
  // The first 1 m chord of an 8 m radius turns 1/16 rad off the tangent.
  const Vector2d first = (m[0] - v.center_m).normalized();
  EXPECT_GT(first.dot(heading), std::cos(0.1));
  for (int k = 1; k <= 4; ++k) {  // 4 m along, still on the turn
    EXPECT_NEAR((m[k - 1] - Vector2d(0.0, -8.0)).norm(), 8.0, 0.1) << "step " << k;
  }
  // The turn's 6.5 m/s limit and its bend are behind the front: no braking for them.
  EXPECT_NEAR((m[9] - m[8]).norm(), 10.0 * kForecastStepS, 0.02);
  EXPECT_NEAR(m[59].x(), 8.0, 1e-6);  // on out_0 by then
  EXPECT_FALSE(PlausibilityChecker({}, &g).check(v.center_m, m, AgentClass::kTruck).off_road);
}

TEST(LaneFollowingPlausibility, AStartOffsetIsBlendedOutWithoutAKink) {
  // 1 m beside the centerline: back on it after 3 s along a cosine, its largest second
  // difference 1 m * pi² / (2 * 3²) = 0.55 m/s² (a linear blend stepped by 3.3 m/s² at 3 s).
  const maps::LaneGraph g = junction();
  const VehicleState v = on_approach(-90.0, 1.0, 10.0);
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  EXPECT_LT(max_second_difference_mps2(v.center_m, f.modes[0]), 0.6);
  EXPECT_NEAR(f.modes[0][29].y(), 0.0, 1e-9);                               // at 3.0 s
  EXPECT_NEAR(f.modes[0][9].y(), 0.5 * (1.0 + std::cos(kPi / 3.0)), 1e-9);  // at 1.0 s
}

TEST(LaneFollowingPlausibility, StopsAtTheEndOfAnAccelerationLane) {
  // acc_0 ends at x = 0 beside acc_1, which goes on into exit_1: SUMO stops a vehicle that
  // has not changed lanes with its front bumper at the end. The follower on acc_0 at
  // 12 m/s brakes to stop there (it used to drive on past the end, off the road).
  //
  //   (-100,3.2) ==== acc_1 ====> (0,3.2) ==== exit_1 ====> (100,3.2)
  //   (-100,0)   ==== acc_0 ====> (0,0)   (ends)
  std::vector<maps::LaneSegment> s = {piece(0, "acc_0", line({-100, 0}, {0, 0}), 13.89),
                                      piece(1, "acc_1", line({-100, 3.2}, {0, 3.2}), 13.89),
                                      piece(2, "exit_1", line({0, 3.2}, {100, 3.2}), 13.89)};
  s[0].left = 1;
  s[1].right = 0;
  s[1].successors = {2};
  s[2].predecessors = {1};
  const maps::LaneGraph g(s, {}, false);
  VehicleState v = on_approach(-40.0, 0.0, 12.0);
  v.lane_id = "acc_0";
  v.road_id = "acc";
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  const auto& m = f.modes[0];
  const auto t = PlausibilityChecker({}, &g).check(v.center_m, m, AgentClass::kCar);
  EXPECT_FALSE(t.off_road);
  EXPECT_FALSE(t.accel_10hz);
  for (const auto& p : m) EXPECT_LE(p.x(), -0.5 * v.length_m + 1e-9);
  EXPECT_NEAR(m.back().x(), -0.5 * v.length_m, 0.05);  // stopped at the end by 6 s
  EXPECT_LE(max_second_difference_mps2(v.center_m, m), 4.5 + 0.1);
}

TEST(LaneFollowingPlausibility, EndsAtTheEdgeOfTheNetwork) {
  // in_0 ends the network at x = 0 (no successor, no lane beside): a vehicle 30 m before
  // it at 12 m/s leaves the network there; its mode ends at the lane's end, on the road,
  // instead of driving on straight beyond it. Before reaching the end it drives as before.
  std::vector<maps::LaneSegment> s = {piece(0, "in_0", line({-100, 0}, {0, 0}), 13.89)};
  const maps::LaneGraph g(s, {}, false);
  const VehicleState v = on_approach(-30.0, 0.0, 12.0);
  const Forecast f = follow(g, v);
  ASSERT_EQ(f.modes.size(), 1u);
  const auto& m = f.modes[0];
  for (const auto& p : m) EXPECT_LE(p.x(), 1e-9);
  EXPECT_NEAR(m.back().x(), 0.0, 1e-6);
  EXPECT_NEAR(m[9].x(), -30.0 + 12.0, 0.2);  // 1 s on, at its speed
  EXPECT_FALSE(PlausibilityChecker({}, &g).check(v.center_m, m, AgentClass::kCar).off_road);
}

}  // namespace
}  // namespace lgt::sim
