#include "lgt/render/demo.h"

#include <cmath>

namespace lgt::render {
namespace {

using maps::LaneMark;
using maps::LaneSegment;
using maps::Point2;

std::vector<Point2> resample(const std::vector<Point2>& ctrl, int n) {
  // Quadratic Bezier through ctrl (2 or 3 points), n samples.
  std::vector<Point2> out;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    if (ctrl.size() == 2) {
      out.emplace_back((1 - t) * ctrl[0] + t * ctrl[1]);
    } else {
      out.emplace_back((1 - t) * (1 - t) * ctrl[0] + 2 * (1 - t) * t * ctrl[1] + t * t * ctrl[2]);
    }
  }
  return out;
}

LaneSegment seg(int id, const char* lane, int piece, const std::vector<Point2>& ctrl,
                bool junction = false) {
  LaneSegment s;
  s.id = id;
  s.sumo_lane = lane;
  s.piece = piece;
  s.is_intersection = junction;
  s.centerline = resample(ctrl, 10);
  s.width_m = 3.2;
  for (std::size_t i = 1; i < s.centerline.size(); ++i) {
    s.length_m += (s.centerline[i] - s.centerline[i - 1]).norm();
  }
  return s;
}

}  // namespace

maps::LaneGraph demo_graph() {
  std::vector<LaneSegment> s;
  s.push_back(seg(0, "E0_0", 0, {{-60, -4.8}, {-30, -4.8}}));
  s.push_back(seg(1, "E0_0", 1, {{-30, -4.8}, {0, -4.8}}));
  s.push_back(seg(2, "E0_1", 0, {{-60, -1.6}, {-30, -1.6}}));
  s.push_back(seg(3, "E0_1", 1, {{-30, -1.6}, {0, -1.6}}));
  s.push_back(seg(4, "-E0_0", 0, {{0, 1.6}, {-30, 1.6}}));
  s.push_back(seg(5, "-E0_0", 1, {{-30, 1.6}, {-60, 1.6}}));
  s.push_back(seg(6, ":J_0_0", 0, {{0, -4.8}, {16, -4.8}}, true));
  s.push_back(seg(7, ":J_1_0", 0, {{0, -4.8}, {10, -4.8}, {12, -16.8}}, true));
  s.push_back(seg(8, ":J_2_0", 0, {{0, -1.6}, {16, -1.6}}, true));
  s.push_back(seg(9, "E2_0", 0, {{12, -16.8}, {12, -60}}));
  s.push_back(seg(10, "E1_0", 0, {{16, -4.8}, {60, -4.8}}));
  s.push_back(seg(11, "E1_1", 0, {{16, -1.6}, {60, -1.6}}));
  auto link = [&](int a, int b) {
    s[a].successors.push_back(b);
    s[b].predecessors.push_back(a);
  };
  link(0, 1);
  link(1, 6);
  link(1, 7);
  link(6, 10);
  link(7, 9);
  link(2, 3);
  link(3, 8);
  link(8, 11);
  link(4, 5);
  auto pair = [&](int right, int left, LaneMark seen_from_right, LaneMark seen_from_left) {
    s[right].left = left;
    s[left].right = right;
    s[right].left_mark = seen_from_right;
    s[left].right_mark = seen_from_left;
  };
  pair(0, 2, LaneMark::kDashed, LaneMark::kDashed);
  pair(1, 3, LaneMark::kSolid, LaneMark::kSolid);
  pair(10, 11, LaneMark::kDashedSolid, LaneMark::kSolidDashed);
  for (int i : {2, 3, 4, 5}) s[i].left_mark = LaneMark::kDoubleSolid;
  s[9].type = maps::LaneType::kVehicle;
  return maps::LaneGraph(std::move(s), maps::LaneGraphOptions{}, false);
}

ForecastScene demo_scene() {
  ForecastScene sc;
  sc.title = "demo@12.0";
  sc.time_s = 12.0;
  sc.target_id = "veh0";
  auto vehicle = [](const char* id, core::AgentClass cls, const Point2& c, double heading,
                    double len, double wid) {
    core::VehicleState v;
    v.id = id;
    v.cls = cls;
    v.center_m = c;
    v.heading_rad = heading;
    v.length_m = len;
    v.width_m = wid;
    v.speed_mps = 10.0;
    v.velocity_mps = 10.0 * Point2(std::cos(heading), std::sin(heading));
    return v;
  };
  sc.vehicles.push_back(vehicle("veh0", core::AgentClass::kCar, {-20, -1.6}, 0.0, 4.6, 1.9));
  sc.vehicles.push_back(vehicle("veh1", core::AgentClass::kTruck, {-38, -4.8}, 0.0, 9.0, 2.5));
  sc.vehicles.push_back(vehicle("veh2", core::AgentClass::kBus, {-8, 1.6}, M_PI, 12.0, 2.55));
  sc.vehicles.push_back(
      vehicle("veh3", core::AgentClass::kBicycle, {12, -40}, -M_PI / 2, 1.8, 0.7));
  sc.vehicles.push_back(vehicle("veh4", core::AgentClass::kCar, {30, -4.8}, 0.0, 4.4, 1.8));
  for (int i = 0; i <= 49; ++i) sc.history.emplace_back(-45.0 + 25.0 * i / 49.0, -1.6);
  for (int i = 1; i <= 60; ++i) sc.truth.emplace_back(-20.0 + 1.0 * i, -1.6);
  auto mode = [](auto f) {
    std::vector<Point2> m;
    for (int i = 1; i <= 60; ++i) m.push_back(f(i * 0.1));
    return m;
  };
  sc.modes.push_back(mode([](double t) { return Point2(-20 + 9.5 * t, -1.6); }));
  sc.modes.push_back(mode(
      [](double t) { return Point2(-20 + 8.0 * t, -1.6 - 3.2 / (1 + std::exp(-2.0 * (t - 3)))); }));
  sc.modes.push_back(mode([](double t) { return Point2(-20 + 6.5 * t, -1.6); }));
  sc.modes.push_back(mode([](double t) { return Point2(-20 + 11.5 * t, -1.6 + 0.15 * t); }));
  sc.modes.push_back(mode([](double t) {
    const double x = -20 + 7.0 * t;
    return x < 8 ? Point2(x, -1.6 - 3.2 * std::min(1.0, t / 4.0))
                 : Point2(12, -4.8 - (x - 8) * 1.4);
  }));
  sc.modes.push_back(mode([](double t) { return Point2(-20 + 4.0 * t, -1.6); }));
  sc.probabilities = {0.41, 0.22, 0.14, 0.11, 0.08, 0.04};
  sc.metrics =
      core::ForecastScore{0.62, 1.15, 1.15 + 0.59 * 0.59, false, 0.62, 1.15, false, 0.41, 0};
  return sc;
}

}  // namespace lgt::render
