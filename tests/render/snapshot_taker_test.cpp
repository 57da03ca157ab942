// The snapshot taker as the loop drives it: forecasts on ticks, grades later, pictures of
// the chosen ones drawn by the background writer (real OSMesa).
#include "lgt/render/snapshot_taker.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "lgt/render/demo.h"
#include "lgt/sim/metrics.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

sim::SceneSnapshot tick(double t, const std::vector<std::string>& ids) {
  sim::SceneSnapshot s;
  s.time_s = t;
  s.step = static_cast<std::int64_t>(t * 10);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    sim::VehicleState v;
    v.id = ids[i];
    v.center_m = {10.0 * i, 0.0};
    v.velocity_mps = {10.0, 0.0};
    v.speed_mps = 10.0;
    s.vehicles.push_back(v);
  }
  return s;
}

sim::Forecast forecast(const sim::VehicleState& v, double t) {
  sim::Forecast f;
  f.vehicle_id = v.id;
  f.time_s = t;
  std::vector<Eigen::Vector2d> mode;
  for (int k = 1; k <= sim::kHorizonSteps; ++k) mode.push_back(v.center_m + Eigen::Vector2d(k, 0));
  f.modes = {mode};
  f.probabilities = {1.0};
  return f;
}

// The grade of `f` against a truth `off_m` to the side of its mode.
sim::GradedForecast grade(const sim::Forecast& f, double off_m) {
  sim::GradedForecast g;
  g.scenario_id = sim::make_scenario_id("unit", f.time_s);
  g.forecast = f;
  for (const auto& p : f.modes[0]) g.truth.push_back(p + Eigen::Vector2d(0, off_m));
  g.score = sim::score_forecast(f.modes, f.probabilities, g.truth);
  return g;
}

TEST(SnapshotTaker, DrawsTheWorstGradedForecastsAndForgetsTheRest) {
  const fs::path run = fs::temp_directory_path() / ("lgt_taker_" + std::to_string(::getpid()));
  fs::remove_all(run);
  const auto graph = demo_graph();
  SnapshotPolicy policy;
  policy.worst_k = 2;
  SnapshotOptions options;
  options.size_px = 96;
  SnapshotTaker taker(run, graph, policy, options);
  std::vector<sim::GradedForecast> grades;
  const double off[] = {0.5, 6.0, 1.0, 9.0, 3.0, 0.2};
  int n = 0;
  for (double t : {1.0, 2.0, 3.0}) {
    const sim::SceneSnapshot s = tick(t, {"a", "b"});
    sim::History h;
    h.push(s);
    std::vector<sim::Forecast> fs;
    for (const auto& v : s.vehicles) fs.push_back(forecast(v, t));
    taker.on_forecasts(fs, s, h);
    for (const auto& f : fs) grades.push_back(grade(f, off[n++]));
  }
  EXPECT_EQ(taker.kept(), 6u);
  for (const auto& g : grades) taker.on_graded(g);
  EXPECT_EQ(taker.kept(), 0u) << "a graded forecast is no longer kept";
  const auto done = taker.finish("unit");
  EXPECT_EQ(done.pictures, 2u);
  EXPECT_FALSE(done.animation_written);
  // The two worst: b at 2 s (9 m) and b at 1 s (6 m).
  EXPECT_TRUE(fs::exists(run / "snapshots" / "b_2.0.png"));
  EXPECT_TRUE(fs::exists(run / "snapshots" / "b_1.0.png"));
  EXPECT_FALSE(fs::exists(run / "snapshots" / "a_3.0.png"));
  EXPECT_TRUE(fs::exists(run / "snapshots" / "index.html"));
  fs::remove_all(run);
}

TEST(SnapshotTaker, ForecastsThatAreNeverGradedAreDroppedOnceTheirHorizonIsPast) {
  const fs::path run = fs::temp_directory_path() / ("lgt_taker2_" + std::to_string(::getpid()));
  fs::remove_all(run);
  const auto graph = demo_graph();
  SnapshotTaker taker(run, graph, SnapshotPolicy{}, SnapshotOptions{});
  for (double t = 0.0; t <= 30.0; t += 1.0) {
    const sim::SceneSnapshot s = tick(t, {"gone" + std::to_string(static_cast<int>(t))});
    sim::History h;
    h.push(s);
    taker.on_forecasts({forecast(s.vehicles[0], t)}, s, h);
  }
  // Swept every 10 s of simulated time: what is older than 6 s + 2 s at the last sweep
  // (t = 30) is gone, the rest (t >= 22) is still waiting for a grade.
  EXPECT_EQ(taker.kept(), 9u);
  EXPECT_EQ(taker.finish("unit").pictures, 0u);
  fs::remove_all(run);
}

}  // namespace
}  // namespace lgt::render
