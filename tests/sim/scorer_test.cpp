// The online scorer: pending forecasts, grading at the horizon, unscorable causes.
#include "lgt/sim/scorer.h"

#include <gtest/gtest.h>

namespace lgt::sim {
namespace {

VehicleState car_at(const std::string& id, double x, const std::string& road = "e1",
                    int lane_index = 0) {
  VehicleState v;
  v.id = id;
  v.center_m = {x, 0.0};
  v.velocity_mps = {10.0, 0.0};
  v.speed_mps = 10.0;
  v.road_id = road;
  v.lane_id = road + "_" + std::to_string(lane_index);
  v.lane_index = lane_index;
  return v;
}

// A forecast that is the truth of a car moving at 10 m/s along +x from x0.
Forecast exact_forecast(const std::string& id, double t0, double x0) {
  Forecast f{id, t0, {std::vector<Eigen::Vector2d>(kHorizonSteps)}, {1.0}};
  for (int t = 0; t < kHorizonSteps; ++t) f.modes[0][t] = {x0 + 1.0 * (t + 1), 0.0};
  return f;
}

SceneSnapshot at_step(int step, std::vector<VehicleState> vs) {
  SceneSnapshot s;
  s.step = step;
  s.time_s = step * 0.1;
  s.vehicles = std::move(vs);
  return s;
}

TEST(Scorer, GradesWhenTheHorizonEndsAndNotBefore) {
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("a", 1.0, 10.0), car_at("a", 10.0));
  for (int k = 1; k <= kHorizonSteps; ++k) {
    const auto done = scorer.observe(at_step(10 + k, {car_at("a", 10.0 + k)}));
    if (k < kHorizonSteps) {
      ASSERT_TRUE(done.empty()) << "graded early at step " << k;
    } else {
      ASSERT_EQ(done.size(), 1u);
      EXPECT_NEAR(done[0].score.min_fde6, 0.0, 1e-9);
      EXPECT_EQ(done[0].scenario_id, "test@1.0");
      EXPECT_EQ(done[0].maneuver, Maneuver::kKeepLane);
      EXPECT_EQ(done[0].truth.size(), static_cast<std::size_t>(kHorizonSteps));
    }
  }
  EXPECT_EQ(scorer.pending(), 0u);
  EXPECT_EQ(scorer.metrics().overall.count(), 1u);
}

TEST(Scorer, ForecastsAreGroupedByHowLongTheVehicleHadBeenSeen) {
  // The bins at 0.1 s steps and a 50-step window: 11 and 20 points (seen 1.0 and 1.9 s)
  // are under 2 s, 21 and 49 are 2 s up to the window, 50 the full window.
  EXPECT_EQ(history_bin(11, 50, 0.1), HistoryBin::kUnder2s);
  EXPECT_EQ(history_bin(20, 50, 0.1), HistoryBin::kUnder2s);
  EXPECT_EQ(history_bin(21, 50, 0.1), HistoryBin::k2sToFull);
  EXPECT_EQ(history_bin(49, 50, 0.1), HistoryBin::k2sToFull);
  EXPECT_EQ(history_bin(50, 50, 0.1), HistoryBin::kFull);
  EXPECT_EQ(history_bin(10, 10, 0.1), HistoryBin::kFull);  // a short window, full
  EXPECT_EQ(history_bin(11, 50, 0.2), HistoryBin::k2sToFull);
  EXPECT_EQ(history_bin(10, 50, 0.2), HistoryBin::kUnder2s);
  // Three forecasts, one per bin, the under-2 s one 3 m off at 6 s (a miss).
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("a", 1.0, 10.0), car_at("a", 10.0), HistoryBin::kUnder2s);
  scorer.submit(exact_forecast("b", 1.0, 10.0), car_at("b", 10.0), HistoryBin::k2sToFull);
  scorer.submit(exact_forecast("c", 1.0, 10.0), car_at("c", 10.0));
  for (int k = 1; k <= kHorizonSteps; ++k) {
    const double x = 10.0 + k;
    scorer.observe(at_step(10 + k, {car_at("a", x + 0.05 * k), car_at("b", x), car_at("c", x)}));
  }
  const auto& m = scorer.metrics();
  ASSERT_EQ(m.overall.count(), 3u);
  for (int h = 0; h < kNumHistoryBins; ++h) EXPECT_EQ(m.by_history[h].count(), 1u) << h;
  const auto under = m.by_history[static_cast<int>(HistoryBin::kUnder2s)].summary();
  EXPECT_NEAR(under.min_fde6, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(under.mr6, 1.0);
  EXPECT_DOUBLE_EQ(m.by_history[static_cast<int>(HistoryBin::kFull)].summary().mr6, 0.0);
  EXPECT_STREQ(to_string(HistoryBin::k2sToFull), "2s_to_full");
}

TEST(Scorer, AVehicleThatLeavesIsUnscorableNotGraded) {
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("a", 0.0, 0.0), car_at("a", 0.0));
  scorer.observe(at_step(1, {car_at("a", 1.0)}));
  scorer.observe(at_step(2, {}));  // gone
  EXPECT_EQ(scorer.pending(), 0u);
  EXPECT_EQ(scorer.metrics().overall.count(), 0u);
  EXPECT_EQ(scorer.metrics().unscorable[static_cast<int>(Unscorable::kLeftNetwork)], 1u);
}

TEST(Scorer, TeleportsAndCollisionsAreCountedByCause) {
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("a", 0.0, 0.0), car_at("a", 0.0));
  scorer.submit(exact_forecast("b", 0.0, 0.0), car_at("b", 0.0));
  SceneSnapshot s = at_step(1, {car_at("a", 500.0), car_at("b", 1.0)});
  s.teleported = {"a"};
  scorer.observe(s);
  SceneSnapshot s2 = at_step(2, {car_at("a", 501.0)});
  s2.collided = {"b"};
  scorer.observe(s2);
  const auto& u = scorer.metrics().unscorable;
  EXPECT_EQ(u[static_cast<int>(Unscorable::kTeleported)], 1u);
  EXPECT_EQ(u[static_cast<int>(Unscorable::kCollided)], 1u);
  EXPECT_EQ(u[static_cast<int>(Unscorable::kLeftNetwork)], 0u);
  EXPECT_EQ(scorer.metrics().overall.count(), 0u);
}

TEST(Scorer, FinishCountsWhatIsStillPending) {
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("a", 0.0, 0.0), car_at("a", 0.0));
  scorer.observe(at_step(1, {car_at("a", 1.0)}));
  scorer.finish();
  EXPECT_EQ(scorer.metrics().unscorable[static_cast<int>(Unscorable::kRunEnded)], 1u);
}

TEST(Scorer, LaneChangeAndJunctionAreRecognised) {
  Scorer scorer("test", 0.1);
  scorer.submit(exact_forecast("lc", 0.0, 0.0), car_at("lc", 0.0, "e1", 0));
  scorer.submit(exact_forecast("jn", 0.0, 0.0), car_at("jn", 0.0, "e1", 0));
  std::vector<GradedForecast> all;
  for (int k = 1; k <= kHorizonSteps; ++k) {
    const auto lc = car_at("lc", k, "e1", k > 30 ? 1 : 0);
    const auto jn = car_at("jn", k, k < 20 ? "e1" : (k < 30 ? ":j0_0" : "e2"), 0);
    for (auto& g : scorer.observe(at_step(k, {lc, jn}))) all.push_back(std::move(g));
  }
  ASSERT_EQ(all.size(), 2u);
  for (const auto& g : all) {
    if (g.forecast.vehicle_id == "lc") {
      EXPECT_EQ(g.maneuver, Maneuver::kLaneChange);
    }
    if (g.forecast.vehicle_id == "jn") {
      EXPECT_EQ(g.maneuver, Maneuver::kJunctionStraight);
    }
  }
}

TEST(Scorer, AtHalfTheForecastStepTruthIsEveryOtherStep) {
  // 0.05 s steps: the 60 truth points are the states at t0 + 0.1 s, 0.2 s, ...; the ones in
  // between must not be graded as forecast points.
  Scorer scorer("test", 0.05);
  const auto at = [](int step, double x) {
    SceneSnapshot s;
    s.step = step;
    s.time_s = step * 0.05;
    s.vehicles = {car_at("a", x)};
    return s;
  };
  // Moving 0.5 m per 0.05 s step = 1 m per forecast step, as exact_forecast expects.
  scorer.observe(at(20, 10.0));
  scorer.submit(exact_forecast("a", 1.0, 10.0), car_at("a", 10.0));
  std::vector<GradedForecast> graded;
  for (int k = 1; k <= 2 * kHorizonSteps; ++k) {
    auto g = scorer.observe(at(20 + k, 10.0 + 0.5 * k));
    graded.insert(graded.end(), g.begin(), g.end());
    if (k < 2 * kHorizonSteps) {
      ASSERT_TRUE(graded.empty()) << "graded early at step " << k;
    }
  }
  ASSERT_EQ(graded.size(), 1u);
  EXPECT_NEAR(graded[0].score.min_fde6, 0.0, 1e-9);
  EXPECT_NEAR(graded[0].score.min_ade6, 0.0, 1e-9);
  EXPECT_EQ(graded[0].truth.size(), static_cast<std::size_t>(kHorizonSteps));
}

TEST(Scorer, OverlappingForecastsOfOneVehicleAreGradedInTurn) {
  // A vehicle forecast every second has six forecasts open at once; each is graded when
  // its own horizon ends, against its own window of the shared track.
  Scorer scorer("test", 0.1);
  std::vector<GradedForecast> graded;
  for (int step = 10; step <= 200; ++step) {
    SceneSnapshot s = at_step(step, {car_at("a", step * 1.0)});
    auto g = scorer.observe(s);
    graded.insert(graded.end(), g.begin(), g.end());
    if (step % 10 == 0 && step <= 120) {
      scorer.submit(exact_forecast("a", step * 0.1, step * 1.0), s.vehicles[0]);
    }
  }
  ASSERT_EQ(graded.size(), 12u);
  for (std::size_t i = 0; i < graded.size(); ++i) {
    EXPECT_NEAR(graded[i].forecast.time_s, 1.0 + static_cast<double>(i), 1e-9);
    EXPECT_NEAR(graded[i].score.min_fde6, 0.0, 1e-9) << "forecast " << i;
  }
  EXPECT_EQ(scorer.pending(), 0u);
}

TEST(Scorer, RejectsAStepThatDoesNotDivideTheForecastStep) {
  EXPECT_THROW(Scorer("x", 0.3), std::exception);
  EXPECT_NO_THROW(Scorer("x", 0.05));
}

TEST(Scorer, GradedForecastsCarryTheirPlausibilityFromTheT0Position) {
  // One lane along y = 0 (x from -10 to 200, 3.2 m wide).
  maps::LaneSegment lane;
  lane.id = 0;
  lane.sumo_lane = "e1_0";
  for (int i = 0; i < 10; ++i) lane.centerline.push_back({-10.0 + 210.0 * i / 9.0, 0.0});
  lane.length_m = 210.0;
  const maps::LaneGraph graph({lane}, {}, false);
  Scorer scorer("test", 0.1, PlausibilityChecker({}, &graph));
  Forecast f = exact_forecast("a", 0.0, 0.0);
  f.modes.push_back(f.modes[0]);
  for (auto& p : f.modes[1]) p.y() += 4.0;  // beside the lane, and a jump out of t0
  f.probabilities = {0.4, 0.6};
  scorer.submit(std::move(f), car_at("a", 0.0));
  std::vector<GradedForecast> done;
  for (int k = 1; k <= kHorizonSteps; ++k) done = scorer.observe(at_step(k, {car_at("a", k)}));
  ASSERT_EQ(done.size(), 1u);
  ASSERT_TRUE(done[0].origin_m);
  EXPECT_EQ(*done[0].origin_m, Eigen::Vector2d(0.0, 0.0));
  const auto& p = done[0].plausibility;
  ASSERT_EQ(p.modes.size(), 2u);
  EXPECT_TRUE(p.modes[0].off_road);  // the most probable (0.6) is the shifted one
  EXPECT_TRUE(p.modes[0].accel_10hz);
  EXPECT_FALSE(p.modes[1].off_road);
  EXPECT_FALSE(p.modes[1].accel_10hz);
  EXPECT_FALSE(p.truth.off_road);
  const auto& m = scorer.metrics();
  EXPECT_DOUBLE_EQ(*m.plausibility.modes.summary().off_road, 0.5);
  EXPECT_DOUBLE_EQ(*m.plausibility.top_mode.summary().off_road, 1.0);
  EXPECT_DOUBLE_EQ(*m.plausibility.truth.summary().off_road, 0.0);
  EXPECT_EQ(m.calibration.forecasts(), 1u);
}

}  // namespace
}  // namespace lgt::sim
