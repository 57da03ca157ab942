// A real libsumo simulation: determinism, physics sanity, and bad input.
#include "lgt/sim/session.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/predictor.h"
#include "lgt/sim/closed_loop.h"
#include "lgt/sim/results.h"

namespace lgt::sim {
namespace {

namespace fs = std::filesystem;

std::string scenario(const std::string& name) {
  return std::string(LGT_SOURCE_DIR) + "/scenarios/" + name + "/" + name + ".sumocfg";
}

LoopResult run_with(std::unique_ptr<predictor::Predictor> p, const SessionOptions& so,
                    bool pipelined = true, const DriveSelection& drive = {}) {
  Session session(so);
  LoopOptions lo;
  lo.scenario = "test";
  lo.pipelined = pipelined;
  lo.drive = drive;
  const auto fn = [&](const SceneSnapshot& s, const History& h,
                      const std::vector<std::string>& targets) {
    return p->predict({&s, &h, nullptr, targets});
  };
  return run_closed_loop(session, fn, lo);
}

TEST(Session, ASumocfgNamingAnImpossiblePathIsBadInput) {
  // Found by fuzz_sumocfg: a net-file name longer than the file system allows made
  // std::filesystem throw (an internal error) instead of "not found".
  const std::string dir = ::testing::TempDir();
  const std::string cfg = dir + "/long_name.sumocfg";
  {
    std::ofstream out(cfg);
    out << "<configuration><input><net-file value=\"" << std::string(5000, 'n')
        << ".net.xml\"/></input></configuration>";
  }
  try {
    net_file_of_sumocfg(cfg);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(net_file_of_sumocfg(std::string(5000, 'c') + ".sumocfg"), InputError);
}

TEST(Session, ASecondLiveSessionIsRefused) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  Session first(so);
  EXPECT_THROW(Session second(so), Error);
}

TEST(Session, TheSameSeedTwiceGivesIdenticalMetrics) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 60.0;
  so.seed = 7;
  const auto a = run_with(predictor::make_constant_velocity(), so);
  const auto b = run_with(predictor::make_constant_velocity(), so);
  ASSERT_GT(a.metrics.overall.count(), 10u);
  EXPECT_EQ(to_json(a.metrics).dump(), to_json(b.metrics).dump());
  EXPECT_EQ(a.forecasts, b.forecasts);
}

// Issue 13.6: the same seed and selection drive the same vehicles the same way, in both
// drive modes.
TEST(Session, TheSameSeedAndSelectionTwiceGiveIdenticalDrivenRuns) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 90.0;
  so.seed = 3;
  for (const DriveMode mode : {DriveMode::kReplay, DriveMode::kFollow}) {
    DriveSelection d;
    d.share = 0.3;
    d.seed = 3;
    d.mode = mode;
    const auto a = run_with(predictor::make_constant_velocity(), so, true, d);
    const auto b = run_with(predictor::make_constant_velocity(), so, true, d);
    ASSERT_GT(a.driven.size(), 2u) << to_string(mode);
    ASSERT_GT(a.driven_steps, 100u) << to_string(mode);
    EXPECT_EQ(a.driven, b.driven) << to_string(mode);
    EXPECT_EQ(a.driven_steps, b.driven_steps) << to_string(mode);
    EXPECT_EQ(a.collided_vehicles, b.collided_vehicles) << to_string(mode);
    EXPECT_EQ(to_json(a.metrics).dump(), to_json(b.metrics).dump()) << to_string(mode);
  }
}

TEST(Session, PipelinedAndSerialLoopsGradeTheSameForecasts) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 90.0;
  const auto serial = run_with(predictor::make_constant_velocity(), so, /*pipelined=*/false);
  const auto piped = run_with(predictor::make_constant_velocity(), so, /*pipelined=*/true);
  ASSERT_GT(serial.metrics.overall.count(), 10u);
  EXPECT_FALSE(serial.pipelined);
  EXPECT_TRUE(piped.pipelined);
  EXPECT_EQ(to_json(serial.metrics).dump(), to_json(piped.metrics).dump());
  EXPECT_EQ(serial.forecasts, piped.forecasts);
  EXPECT_EQ(serial.steps, piped.steps);
}

// The stop flag (set by lgt run's SIGINT/SIGTERM handler): the loop ends early, every grade
// it made reached on_graded, and the forecasts still waiting count as run_ended.
TEST(Session, AStopFlagEndsTheLoopEarlyWithWhatWasGraded) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 120.0;
  for (const bool pipelined : {false, true}) {
    auto p = predictor::make_constant_velocity();
    Session session(so);
    std::atomic<int> stop{0};
    std::size_t seen = 0;
    LoopOptions lo;
    lo.pipelined = pipelined;
    lo.stop = &stop;
    struct StopAfterFive : LoopObserver {
      std::size_t& seen;
      std::atomic<int>& stop;
      StopAfterFive(std::size_t& n, std::atomic<int>& s) : seen(n), stop(s) {}
      void on_graded(const GradedForecast&) override {
        if (++seen == 5) stop = 15;  // on the worker thread when pipelined
      }
    } stopper(seen, stop);
    lo.observers = {&stopper};
    const auto fn = [&](const SceneSnapshot& s, const History& h,
                        const std::vector<std::string>& targets) {
      return p->predict({&s, &h, nullptr, targets});
    };
    const LoopResult r = run_closed_loop(session, fn, lo);
    EXPECT_TRUE(r.stopped) << pipelined;
    EXPECT_GE(r.metrics.overall.count(), 5u);
    EXPECT_EQ(r.metrics.overall.count(), seen);
    EXPECT_LT(r.sim_time_s, 60.0) << "stopped long after the flag: " << r.sim_time_s;
    EXPECT_GT(r.metrics.unscorable[static_cast<int>(Unscorable::kRunEnded)], 0u);
  }
  // Set before the start: nothing is stepped, nothing graded.
  Session session(so);
  std::atomic<int> stop{2};
  LoopOptions lo;
  lo.stop = &stop;
  const LoopResult r = run_closed_loop(session, {}, lo);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.steps, 0u);
  EXPECT_EQ(r.metrics.overall.count(), 0u);
}

TEST(Session, AnErrorOnTheWorkerThreadReachesTheCaller) {
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 60.0;
  Session session(so);
  LoopOptions lo;
  lo.pipeline_depth = 2;  // the stepping thread has to wait for the failing worker
  auto cv = predictor::make_constant_velocity();
  int calls = 0;
  const auto fn = [&](const SceneSnapshot& s, const History& h,
                      const std::vector<std::string>& targets) {
    if (++calls == 3) throw InputError("predictor broke on its third tick");
    return cv->predict({&s, &h, nullptr, targets});
  };
  try {
    run_closed_loop(session, fn, lo);
    FAIL() << "the worker's error was lost";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "predictor broke on its third tick");
  }
  EXPECT_EQ(calls, 3);
}

// Constant velocity for every vehicle but `driven`, whose modes all follow `at(v, t)`: its
// position t seconds after the state v (what the tests below plan it to do).
ForecastFn planning(predictor::Predictor& cv, const std::string& driven,
                    std::function<Eigen::Vector2d(const VehicleState&, double)> at) {
  return [&cv, driven, at](const SceneSnapshot& s, const History& h,
                           const std::vector<std::string>& targets) {
    auto out = cv.predict({&s, &h, nullptr, targets});
    for (std::size_t i = 0; i < targets.size(); ++i) {
      if (targets[i] != driven) continue;
      for (const auto& v : s.vehicles) {
        if (v.id != driven) continue;
        for (auto& mode : out[i].modes) {
          for (int k = 0; k < kHorizonSteps; ++k) mode[k] = at(v, 0.1 * (k + 1));
        }
      }
    }
    return out;
  };
}

// Plans for the driven car: on at half its speed, or at 30 m/s (SUMO's cars keep 20).
Eigen::Vector2d half_speed(const VehicleState& v, double t) {
  return v.center_m + 0.5 * v.velocity_mps * t;
}
Eigen::Vector2d at_30_mps(const VehicleState& v, double t) {
  return v.center_m + 30.0 * t * Eigen::Vector2d(std::cos(v.heading_rad), std::sin(v.heading_rad));
}

TEST(Session, ADrivenVehicleFollowsItsForecastAndIsNotGraded) {
  // On the straight road SUMO would keep every car at 20 m/s; the "predictor" here plans
  // the driven car at half its speed, so its track shows who drives it.
  SessionOptions so;
  so.sumocfg = scenario("straight_road");
  so.end_s = 40.0;
  Session session(so);
  auto cv = predictor::make_constant_velocity();
  const std::string driven = "cv.1";
  const auto fn = planning(*cv, driven, half_speed);
  LoopOptions lo;
  lo.drive.ids = {driven, "nobody"};
  std::vector<std::pair<double, double>> track;  // (t, x) of the driven car
  struct Tracker : LoopObserver {
    const std::string& id;
    std::vector<std::pair<double, double>>& track;
    Tracker(const std::string& i, std::vector<std::pair<double, double>>& t) : id(i), track(t) {}
    void on_step(const SceneSnapshot& s) override {
      for (const auto& v : s.vehicles) {
        if (v.id == id) track.push_back({s.time_s, v.center_m.x()});
      }
    }
    // Observers see which forecasts drive (the snapshots ring those vehicles).
    void on_forecasts(const std::vector<Forecast>& forecasts, const SceneSnapshot&,
                      const History&) override {
      for (const auto& f : forecasts) (f.driven == (f.vehicle_id == id) ? agree : disagree)++;
    }
    int agree = 0, disagree = 0;
  } tracker(driven, track);
  lo.observers = {&tracker};
  const LoopResult r = run_closed_loop(session, fn, lo);
  EXPECT_FALSE(r.pipelined) << "driving needs the serial loop";
  EXPECT_GT(r.driven_steps, 100u);
  EXPECT_EQ(r.drive_refused, 0u);
  EXPECT_EQ(r.never_driven, std::vector<std::string>{"nobody"});
  EXPECT_GT(r.metrics.unscorable[static_cast<int>(Unscorable::kDriven)], 10u);
  ASSERT_GT(track.size(), 200u);
  // Once driven (after its first forecast, at >= 1 s of history), the car moves at about
  // 10 m/s, not SUMO's 20 m/s.
  int slow = 0, fast = 0;
  for (std::size_t k = 30; k + 10 < track.size(); k += 10) {
    const double v =
        (track[k + 10].second - track[k].second) / (track[k + 10].first - track[k].first);
    (v < 14.0 ? slow : fast)++;
  }
  EXPECT_GT(slow, 3 * fast) << slow << " slow vs " << fast << " fast seconds";
  EXPECT_EQ(r.collided_vehicles, 0u);
  EXPECT_GT(tracker.agree, 50);
  EXPECT_EQ(tracker.disagree, 0);
}

// Issue 13.2: the driven car planned at 30 m/s on the straight road where SUMO's cars keep
// 20, 200 m apart. Replay places it along the plan, ignoring car following: it runs into
// the one ahead after about 20 s (on one lane SUMO's own check sees it and removes the car
// hit within that step, so no box overlap is observed there; the box overlap counts what
// SUMO's check does not see: other lanes, junctions; DriveController tests). Follow asks
// SUMO for the plan's speed, which SUMO's safe speed caps: the car closes up and stays
// behind.
TEST(Session, AVehicleDrivenTooFastCollidesInReplayButNotInFollow) {
  for (const DriveMode mode : {DriveMode::kReplay, DriveMode::kFollow}) {
    SessionOptions so;
    so.sumocfg = scenario("straight_road");
    so.end_s = 60.0;
    Session session(so);
    auto cv = predictor::make_constant_velocity();
    const std::string driven = "cv.2";
    const auto fn = planning(*cv, driven, at_30_mps);
    LoopOptions lo;
    lo.drive.mode = mode;
    lo.drive.ids = {driven};
    const maps::LaneGraph graph = maps::build_lane_graph(session.net_file());
    lo.lane_graph = &graph;
    const LoopResult r = run_closed_loop(session, fn, lo);
    EXPECT_EQ(r.drive_mode, mode);
    // On one straight road every box centre stays on the lane, driven or not.
    const DriveRealism& m = r.drive_realism;
    EXPECT_TRUE(m.off_road_checked);
    EXPECT_GT(m.driven.steps, 50u);
    EXPECT_GT(m.sumo.steps, 50u);
    EXPECT_EQ(m.driven.off_road, 0u);
    EXPECT_EQ(m.sumo.off_road, 0u);
    EXPECT_GT(r.driven_steps, 50u) << to_string(mode);
    if (mode == DriveMode::kReplay) {
      EXPECT_GE(r.collided_vehicles + r.drive_overlaps, 1u);
    } else {
      EXPECT_EQ(r.drive_refused, 0u);
      EXPECT_EQ(r.collided_vehicles, 0u);
      EXPECT_EQ(r.drive_overlaps, 0u);
      EXPECT_EQ(r.drive_off_route, 0u);  // one road: the mode never leaves the route
    }
  }
}

// Follow mode drives by the plan's speed: planned at half its speed, the car is slow.
TEST(Session, AFollowedVehicleTakesThePlannedSpeed) {
  SessionOptions so;
  so.sumocfg = scenario("straight_road");
  so.end_s = 40.0;
  Session session(so);
  auto cv = predictor::make_constant_velocity();
  const std::string driven = "cv.1";
  const auto fn = planning(*cv, driven, half_speed);
  LoopOptions lo;
  lo.drive.mode = DriveMode::kFollow;
  lo.drive.ids = {driven};
  struct Speeds : LoopObserver {
    std::string id;
    std::vector<double> v;
    void on_step(const SceneSnapshot& s) override {
      for (const auto& x : s.vehicles) {
        if (x.id == id) v.push_back(x.speed_mps);
      }
    }
  } speeds;
  speeds.id = driven;
  lo.observers = {&speeds};
  const LoopResult r = run_closed_loop(session, fn, lo);
  EXPECT_GT(r.driven_steps, 100u);
  ASSERT_GT(speeds.v.size(), 200u);
  // Each forecast halves the speed it starts from: after a few seconds the car crawls.
  const double late = speeds.v[speeds.v.size() - 1];
  EXPECT_LT(late, 5.0) << "SUMO's own cars keep 20 m/s";
  EXPECT_EQ(r.collided_vehicles, 0u);
}

TEST(Session, VehiclesComeSortedByIdAndLanePositionsOnlyWhenAsked) {
  // Session::read_state reuses class and size from the previous step by walking both id
  // lists in order; SUMO lists vehicles sorted by id. Should that change, the reads stay
  // correct but slower, and this test says why.
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  Session session(so);
  std::size_t seen = 0;
  for (int i = 0; i < 300; ++i) {
    const auto& s = session.step(/*lane_positions=*/i % 10 == 0);
    for (std::size_t k = 1; k < s.vehicles.size(); ++k) {
      ASSERT_LT(s.vehicles[k - 1].id, s.vehicles[k].id) << "at t=" << s.time_s;
    }
    for (const auto& v : s.vehicles) {
      EXPECT_EQ(std::isnan(v.lane_pos_m), i % 10 != 0) << v.id << " at t=" << s.time_s;
      EXPECT_GT(v.length_m, 0.0) << v.id;
      EXPECT_EQ(v.road_id + "_" + std::to_string(v.lane_index), v.lane_id);
    }
    seen += s.vehicles.size();
  }
  EXPECT_GT(seen, 100u);
}

TEST(Session, SnapshotsCarryTheTrafficLightOfEachSignalisedLink) {
  // ci_small's junction C: one programme of 14 links (42 s green one way, 3 s amber, ...).
  SessionOptions so;
  so.sumocfg = scenario("ci_small");
  so.end_s = 50.0;
  Session session(so);
  std::set<char> seen_first;
  std::set<std::string> lanes;
  for (int i = 0; i < 480; ++i) {
    const auto& s = session.step(false);
    ASSERT_NE(s.signal_lanes, nullptr);
    ASSERT_EQ(s.signal_lanes->size(), 14u);
    ASSERT_EQ(s.signal_states.size(), 14u);
    seen_first.insert(s.signal_states[0]);
    for (const auto& l : *s.signal_lanes) lanes.insert(l);
  }
  // Link 0: red in the first two phases (0-45 s), green in the third.
  EXPECT_EQ(seen_first, (std::set<char>{'r', 'G'}));
  // Every link enters one of the junction's internal lanes, each named once.
  EXPECT_EQ(lanes.size(), 14u);
  for (const auto& l : lanes) EXPECT_EQ(l.rfind(":C_", 0), 0u) << l;
  EXPECT_EQ(signal_aspect('r'), SignalAspect::kRed);
  EXPECT_EQ(signal_aspect('u'), SignalAspect::kRed);
  EXPECT_EQ(signal_aspect('y'), SignalAspect::kAmber);
  EXPECT_EQ(signal_aspect('g'), SignalAspect::kGreen);
  EXPECT_EQ(signal_aspect('O'), SignalAspect::kNone);
}

// Lane changes and turns are signalled: SUMO blinks before them, and lgt reads the blinkers
// (the predictor's turn-signal input).
TEST(Session, SnapshotsCarryTheTurnSignalsSumoShows) {
  const auto blinking = [](const std::string& name) {
    SessionOptions so;
    so.sumocfg = scenario(name);
    Session session(so);
    std::set<std::string> left, right;
    for (int i = 0; i < 600; ++i) {
      for (const auto& v : session.step(false).vehicles) {
        EXPECT_EQ(v.blinkers & ~(kLeftBlinker | kRightBlinker), 0) << v.id;
        if ((v.blinkers & kLeftBlinker) != 0) left.insert(v.id);
        if ((v.blinkers & kRightBlinker) != 0) right.insert(v.id);
      }
    }
    return std::make_pair(left.size(), right.size());
  };
  // ci_small's cross: vehicles turn both ways at junction C.
  const auto [left, right] = blinking("ci_small");
  EXPECT_GE(left, 3u);
  EXPECT_GE(right, 3u);
  // One road, one lane: nothing to signal.
  EXPECT_EQ(blinking("straight_road"), std::make_pair(std::size_t{0}, std::size_t{0}));
}

TEST(Session, ConstantVelocityOnAStraightRoadAtConstantSpeedScoresNearZero) {
  SessionOptions so;
  so.sumocfg = scenario("straight_road");
  const auto r = run_with(predictor::make_constant_velocity(), so);
  const auto m = r.metrics.overall.summary();
  ASSERT_GT(m.count, 20u);
  EXPECT_LT(m.min_fde6, 0.05);
  EXPECT_LT(m.min_ade6, 0.05);
  EXPECT_EQ(m.mr6, 0.0);
}

TEST(Session, SnapshotReportsTheBoxCentreAndMathHeading) {
  SessionOptions so;
  so.sumocfg = scenario("straight_road");
  Session session(so);
  for (int i = 0; i < 100 && session.snapshot().vehicles.empty(); ++i) session.step();
  for (int i = 0; i < 20; ++i) session.step();
  ASSERT_FALSE(session.snapshot().vehicles.empty());
  const VehicleState& v = session.snapshot().vehicles.front();
  // The straight road runs east (+x): heading 0, velocity along +x, centre behind the front.
  EXPECT_NEAR(v.heading_rad, 0.0, 1e-6);
  EXPECT_GT(v.velocity_mps.x(), 1.0);
  EXPECT_NEAR(v.velocity_mps.y(), 0.0, 1e-6);
  EXPECT_NEAR(v.lane_pos_m - v.center_m.x(), 0.5 * v.length_m, 0.5);
  EXPECT_NEAR(session.time_s(), 0.1 * session.snapshot().step, 1e-9);
}

TEST(Session, BadInputIsAnInputErrorAndTheProcessCanLoadAgain) {
  SessionOptions missing;
  missing.sumocfg = "/nonexistent/x.sumocfg";
  EXPECT_THROW(Session s(missing), InputError);

  const fs::path dir = fs::temp_directory_path() / "lgt_session_test";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.rou.xml") << "<routes><vehicle id=\"v\" depart=\"0\" route=\"nope\"/>";
  SessionOptions bad_routes;
  bad_routes.net_file =
      std::string(LGT_SOURCE_DIR) + "/scenarios/straight_road/straight_road.net.xml";
  bad_routes.route_files = {(dir / "bad.rou.xml").string()};
  EXPECT_THROW(Session s(bad_routes), InputError);

  std::ofstream(dir / "bad.net.xml") << "<net><edge id=";
  SessionOptions bad_net;
  bad_net.net_file = (dir / "bad.net.xml").string();
  EXPECT_THROW(Session s(bad_net), InputError);

  SessionOptions good;
  good.sumocfg = scenario("ci_small");
  good.end_s = 5.0;
  EXPECT_NO_THROW({
    Session s(good);
    s.step();
  });
}

TEST(Session, AScenarioWithNoVehiclesGivesACleanEmptyResult) {
  SessionOptions so;
  so.net_file = std::string(LGT_SOURCE_DIR) + "/scenarios/straight_road/straight_road.net.xml";
  const auto r = run_with(predictor::make_constant_velocity(), so);
  EXPECT_EQ(r.metrics.overall.count(), 0u);
  EXPECT_EQ(r.forecasts, 0u);
}

}  // namespace
}  // namespace lgt::sim
