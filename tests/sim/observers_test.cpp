// The loop's library observers without a simulation: the drive planner, the CSV recorder
// and the progress line, on hand-made forecasts and states.
#include "lgt/sim/observers.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lgt/sim/drive.h"
#include "lgt/sim/metrics.h"

namespace lgt::sim {
namespace {

namespace fs = std::filesystem;

VehicleState car(const std::string& id, Eigen::Vector2d at, double heading) {
  VehicleState v;
  v.id = id;
  v.center_m = at;
  v.heading_rad = heading;
  v.length_m = 4.5;
  return v;
}

// Mode m goes along +x at speed (m + 1) m/s, or stands still when speed is 0.
Forecast forecast_of(const VehicleState& v, std::vector<double> speeds, std::vector<double> p) {
  Forecast f;
  f.vehicle_id = v.id;
  f.time_s = 10.0;
  for (double s : speeds) {
    std::vector<Eigen::Vector2d> mode;
    for (int k = 1; k <= kHorizonSteps; ++k)
      mode.push_back(v.center_m + Eigen::Vector2d(s * 0.1 * k, 0.0));
    f.modes.push_back(mode);
  }
  f.probabilities = std::move(p);
  return f;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DrivePlan, FollowsTheMostProbableModeWithTheHeadingOfItsChord) {
  const VehicleState v = car("a", {5.0, 2.0}, 1.0);
  const DrivePlan p = plan_of(v, forecast_of(v, {3.0, 10.0, 1.0}, {0.2, 0.7, 0.1}));
  ASSERT_EQ(p.centers.size(), static_cast<std::size_t>(kHorizonSteps));
  EXPECT_NEAR(p.centers.back().x(), 5.0 + 10.0 * 6.0, 1e-9);  // the 0.7 mode
  EXPECT_DOUBLE_EQ(p.length_m, 4.5);
  EXPECT_EQ(p.next, 0u);
  for (double h : p.headings) EXPECT_NEAR(h, 0.0, 1e-12);  // along +x, not the car's 1 rad
}

TEST(DrivePlan, AStandingModeKeepsTheVehiclesHeadingAndNoModesGiveNoPlan) {
  const VehicleState v = car("a", {0.0, 0.0}, 0.7);
  const DrivePlan p = plan_of(v, forecast_of(v, {0.0}, {1.0}));
  ASSERT_EQ(p.headings.size(), static_cast<std::size_t>(kHorizonSteps));
  for (double h : p.headings) EXPECT_DOUBLE_EQ(h, 0.7);
  EXPECT_TRUE(plan_of(v, Forecast{}).centers.empty());
}

TEST(DriveController, PlansOnlyItsVehiclesAndNamesTheOnesNeverForecast) {
  DriveController d({"a", "ghost", "a"});
  EXPECT_FALSE(d.empty());
  EXPECT_TRUE(d.drives("a"));
  EXPECT_FALSE(d.drives("b"));
  SceneSnapshot s;
  s.vehicles = {car("a", {0, 0}, 0), car("b", {10, 0}, 0)};
  const History h;
  d.on_forecasts(
      {forecast_of(s.vehicles[0], {5.0}, {1.0}), forecast_of(s.vehicles[1], {5.0}, {1.0})}, s, h);
  EXPECT_EQ(d.never_driven(), std::vector<std::string>{"ghost"});  // once, in the given order
  EXPECT_TRUE(DriveController(std::vector<std::string>{}).empty());
}

// Issue 13.1: a seeded share of the departures, optionally of some classes or edges only.
TEST(DriveController, AShareIsDrawnOncePerVehicleFromTheSeedAndItsId) {
  SceneSnapshot s;
  for (int i = 0; i < 2000; ++i) {
    VehicleState v = car("v" + std::to_string(i), {0, 0}, 0);
    v.cls = i % 4 == 0 ? AgentClass::kTruck : AgentClass::kCar;
    v.road_id = i % 2 == 0 ? "north" : "south";
    s.vehicles.push_back(v);
  }
  const auto selected = [&](DriveSelection sel) {
    DriveController d(std::move(sel));
    d.on_step(s);
    d.on_step(s);  // seen before: not drawn again
    return d.selected();
  };
  const auto a = selected({{}, 0.3, 1, {}, {}});
  EXPECT_GT(a.size(), 520u);  // 600 expected, binomial sd 20
  EXPECT_LT(a.size(), 680u);
  EXPECT_EQ(selected({{}, 0.3, 1, {}, {}}), a) << "the same seed gives the same vehicles";
  EXPECT_NE(selected({{}, 0.3, 2, {}, {}}), a);
  for (const auto& id : a) EXPECT_LT(drive_draw(1, id), 0.3);
  // Filters: trucks only (every 4th), north only (every 2nd); listed ids come first.
  const auto trucks = selected({{"v1"}, 1.0, 1, {AgentClass::kTruck}, {}});
  EXPECT_EQ(trucks.size(), 1u + 500u);
  EXPECT_EQ(trucks.front(), "v1");
  const auto north = selected({{}, 1.0, 1, {}, {"north"}});
  EXPECT_EQ(north.size(), 1000u);
  EXPECT_TRUE(DriveSelection{}.empty());
  EXPECT_FALSE((DriveSelection{{}, 0.1, 0, {}, {}}).empty());
  const double u = drive_draw(7, "veh3");
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
  EXPECT_EQ(u, drive_draw(7, "veh3"));
}

TEST(BoxesOverlap, SeparatingAxesOfTwoRectangles) {
  VehicleState a = car("a", {0, 0}, 0.0), b = car("b", {4.0, 0}, 0.0);  // 4.5 x 1.8 each
  EXPECT_TRUE(boxes_overlap(a, b));                                     // 4.0 < 4.5 end to end
  b.center_m = {4.6, 0};
  EXPECT_FALSE(boxes_overlap(a, b));  // a 0.1 m gap
  b.center_m = {0, 1.7};
  EXPECT_TRUE(boxes_overlap(a, b));  // side by side, 1.7 < 1.8
  b.center_m = {0, 3.2};
  EXPECT_FALSE(boxes_overlap(a, b));  // the next lane
  // Rotated 90 degrees: b's half length along a's lateral axis is 2.25 + 0.9 = 3.15.
  b.heading_rad = M_PI / 2;
  b.center_m = {0, 3.0};
  EXPECT_TRUE(boxes_overlap(a, b));
  b.center_m = {0, 3.2};
  EXPECT_FALSE(boxes_overlap(a, b));
  // Corner to corner at 45 degrees: only the rotated axes separate them.
  b.heading_rad = M_PI / 4;
  b.center_m = {3.9, 2.6};
  EXPECT_FALSE(boxes_overlap(a, b));
}

TEST(DriveController, CountsEachContactOfAPlacedVehicleOnce) {
  DriveController d({"a"});
  SceneSnapshot touching;
  touching.vehicles = {car("a", {0, 0}, 0), car("b", {4.0, 0}, 0)};
  SceneSnapshot apart = touching;
  apart.vehicles[1].center_m = {20.0, 0};
  d.on_step(touching);  // no plan yet: SUMO drives it, nothing is counted
  EXPECT_EQ(d.counts().overlaps, 0u);
  d.on_forecasts({forecast_of(touching.vehicles[0], {5.0}, {1.0})}, touching, History{});
  d.on_step(touching);
  d.on_step(touching);  // still in contact: the same overlap
  EXPECT_EQ(d.counts().overlaps, 1u);
  d.on_step(apart);
  d.on_step(touching);  // in contact again
  EXPECT_EQ(d.counts().overlaps, 2u);
  EXPECT_EQ(d.counts().overlapping_vehicles, 1u);
}

// Issue 13.3 (the part measured so far): how driven vehicles move against SUMO's own, on
// hand-made steps with known distances, accelerations and one collision.
TEST(DriveController, SummarisesTheMotionOfDrivenAndSumoVehicles) {
  DriveController d({"a"});
  const auto step = [](double t, double ax, double a_speed, bool with_b) {
    SceneSnapshot s;
    s.time_s = t;
    s.vehicles = {car("a", {ax, 0}, 0)};
    s.vehicles[0].speed_mps = a_speed;
    if (with_b) {
      s.vehicles.push_back(car("b", {10.0 * t, 5.0}, 0));
      s.vehicles[1].speed_mps = 10.0;
    }
    return s;
  };
  const SceneSnapshot s0 = step(0.0, 0.0, 0.0, true);
  d.on_step(s0);
  d.on_forecasts({forecast_of(s0.vehicles[0], {5.0}, {1.0})}, s0, History{});
  d.on_step(step(0.1, 2.0, 2.0, true));  // a planned now, SUMO drove it in the step before
  d.on_step(step(0.2, 4.0, 0.0, true));  // a driven: -20 m/s², standing
  SceneSnapshot s3 = step(0.3, 6.0, 2.0, false);
  s3.collided = {"b"};
  d.on_step(s3);  // a driven: +20 m/s²; b hit (SUMO removed it)
  const DriveRealism& r = d.realism();
  EXPECT_EQ(r.driven.steps, 2u);
  EXPECT_NEAR(r.driven.km, 0.004, 1e-12);
  EXPECT_EQ(r.driven.accel_over, 2u);
  EXPECT_EQ(r.driven.decel_over, 1u);
  EXPECT_EQ(r.driven.standstill, 1u);
  EXPECT_EQ(r.driven.collisions, 0u);
  EXPECT_EQ(r.sumo.steps, 3u);  // b twice, a's step before its plan
  EXPECT_NEAR(r.sumo.km, 0.004, 1e-12);
  EXPECT_EQ(r.sumo.accel_over, 1u);
  EXPECT_EQ(r.sumo.collisions, 1u);
  EXPECT_NEAR(r.sumo.collisions_per_km(), 250.0, 1e-9);
}

TEST(RunRecorder, WritesTheRunFilesOnlyOnCommit) {
  const fs::path dir = fs::temp_directory_path() / ("lgt_recorder_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  SceneSnapshot s;
  s.time_s = 10.0;
  s.vehicles = {car("a", {0, 0}, 0)};
  const Forecast f = forecast_of(s.vehicles[0], {5.0, 6.0}, {0.6, 0.4});
  GradedForecast g;
  g.scenario_id = make_scenario_id("unit", 10.0);
  g.forecast = f;
  g.truth = f.modes[0];
  g.score = score_forecast(f.modes, f.probabilities, g.truth);
  {
    RunRecorder r(dir, "unit", /*save_forecasts=*/true);
    r.on_step(s);
    r.on_forecasts({f}, s, History{});
    r.on_graded(g);
    EXPECT_FALSE(fs::exists(dir / "graded.csv"));
  }  // destroyed without commit: nothing left, not even temporaries
  EXPECT_TRUE(fs::is_empty(dir));
  RunRecorder r(dir, "unit", true);
  r.on_step(s);
  r.on_forecasts({f}, s, History{});
  r.on_graded(g);
  r.commit();
  const std::string graded = slurp(dir / "graded.csv");
  EXPECT_NE(graded.find("unit@10.0"), std::string::npos) << graded;
  EXPECT_EQ(std::count(graded.begin(), graded.end(), '\n'), 2);  // header + one grade
  const std::string forecasts = slurp(dir / "forecasts.csv");
  EXPECT_EQ(std::count(forecasts.begin(), forecasts.end(), '\n'), 3);  // header + a row per mode
  const std::string tracks = slurp(dir / "tracks.csv");
  EXPECT_EQ(std::count(tracks.begin(), tracks.end(), '\n'), 2);  // header + the one vehicle
  const std::string truth = slurp(dir / "truth.csv");
  EXPECT_NE(truth.find("unit@10.0"), std::string::npos) << truth;
  fs::remove_all(dir);
}

TEST(ProgressPrinter, PrintsTimeVehiclesGradesAndTheRunningMinFde) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  core::Progress progress(true, out, /*tty=*/false, /*line_every_s=*/0.0);
  ProgressPrinter printer(progress);
  printer.on_progress({30.0, 60.0, 12, 40, 7, 1.234});
  printer.on_progress({45.0, 0.0, 3, 41, 2, 2.0});  // no known end: no bar
  progress.done();
  std::rewind(out);
  char buf[512] = {};
  const std::size_t n = std::fread(buf, 1, sizeof(buf) - 1, out);
  std::fclose(out);
  const std::string text(buf, n);
  EXPECT_NE(text.find("[############............]  50% t=30s  vehicles 12  graded 40  pending 7  "
                      "minFDE6 1.23 m\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\nt=45s  vehicles 3  graded 41  pending 2  minFDE6 2.00 m\n"),
            std::string::npos)
      << text;
}

TEST(ProgressPrinter, ADisabledProgressPrintsNothing) {
  std::FILE* out = std::tmpfile();
  core::Progress progress(false, out, false, 0.0);
  ProgressPrinter(progress).on_progress({1.0, 2.0, 1, 1, 1, 1.0});
  EXPECT_EQ(std::ftell(out), 0);
  std::fclose(out);
}

}  // namespace
}  // namespace lgt::sim
