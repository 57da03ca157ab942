// Run-folder files: what `lgt run` writes, `lgt score` reads back to the same grades.
#include "lgt/sim/results.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

namespace fs = std::filesystem;

GradedForecast make_graded(const std::string& vid, double t0, double offset) {
  GradedForecast g;
  g.scenario_id = make_scenario_id("unit", t0);
  g.cls = AgentClass::kTruck;
  g.maneuver = Maneuver::kTurnLeft;
  g.truth.resize(kHorizonSteps);
  for (int t = 0; t < kHorizonSteps; ++t) g.truth[t] = {100.0 + t, 50.0};
  g.forecast.vehicle_id = vid;
  g.forecast.time_s = t0;
  for (int k = 0; k < 2; ++k) {
    auto mode = g.truth;
    for (auto& p : mode) p.y() += offset * (k + 1);
    g.forecast.modes.push_back(mode);
  }
  g.forecast.probabilities = {0.75, 0.25};
  g.score = score_forecast(g.forecast.modes, g.forecast.probabilities, g.truth);
  return g;
}

// forecasts.csv and truth.csv of `gs` in `dir`, as a run folder holds them.
void write_forecasts_and_truth(const fs::path& dir, const std::vector<GradedForecast>& gs) {
  AtomicFile f((dir / "forecasts.csv").string());
  AtomicFile t((dir / "truth.csv").string());
  write_forecast_header(f.stream());
  write_truth_header(t.stream());
  for (const auto& g : gs) {
    write_forecast_rows(f.stream(), g.scenario_id, g.forecast);
    write_truth_row(t.stream(), g);
  }
  f.commit();
  t.commit();
}

TEST(Results, WrittenForecastsAndTruthScoreBackToTheSameGrades) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_test";
  fs::create_directories(dir);
  const std::vector<GradedForecast> gs = {make_graded("v1", 3.0, 0.5), make_graded("v2", 4.0, 3.0)};
  write_forecasts_and_truth(dir, gs);
  const auto r = score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string());
  ASSERT_EQ(r.graded.size(), 2u);
  RunMetrics direct;
  for (const auto& g : gs) direct.add(g);
  EXPECT_NEAR(r.metrics.overall.summary().min_fde6, direct.overall.summary().min_fde6, 1e-3);
  EXPECT_NEAR(r.metrics.overall.summary().b_min_fde6, direct.overall.summary().b_min_fde6, 1e-3);
  EXPECT_EQ(r.metrics.by_class[static_cast<int>(AgentClass::kTruck)].count(), 2u);
  EXPECT_EQ(r.metrics.by_maneuver[static_cast<int>(Maneuver::kTurnLeft)].count(), 2u);
}

TEST(Results, MalformedFilesNameTheFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_bad";
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "f.csv");
    write_forecast_header(f);
    f << "unit@1.0,v1,0.5,1,2\n";
    std::ofstream t(dir / "t.csv");
    write_truth_header(t);
  }
  try {
    score_files((dir / "f.csv").string(), (dir / "t.csv").string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(score_files((dir / "missing.csv").string(), (dir / "t.csv").string()), InputError);
}

// Writes forecasts.csv and truth.csv of `gs` into `dir`; `edit` may change the forecast text.
void write_pair(const fs::path& dir, const std::vector<GradedForecast>& gs,
                const std::function<std::string(std::string)>& edit_forecasts = nullptr) {
  fs::create_directories(dir);
  std::ostringstream f, t;
  write_forecast_header(f);
  write_truth_header(t);
  for (const auto& g : gs) {
    write_forecast_rows(f, g.scenario_id, g.forecast);
    write_truth_row(t, g);
  }
  std::ofstream(dir / "forecasts.csv") << (edit_forecasts ? edit_forecasts(f.str()) : f.str());
  std::ofstream(dir / "truth.csv") << t.str();
}

std::string score_error(const fs::path& dir) {
  try {
    score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Issue 11.1: huge coordinates are bad input with file:line, never a perfect score.
TEST(Results, HugeCoordinatesAreRejectedWithFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_huge";
  auto g = make_graded("v1", 3.0, 0.5);
  for (auto& p : g.forecast.modes[1]) p = {1e200, 1e200};
  write_pair(dir, {g});
  EXPECT_NE(score_error(dir).find("forecasts.csv:3"), std::string::npos) << score_error(dir);
  // Finite coordinates whose distance is absurd: rejected when graded, at the first row.
  g = make_graded("v1", 3.0, 0.5);
  for (auto& p : g.forecast.modes[1]) p.y() += 5e6;
  write_pair(dir, {g});
  EXPECT_NE(score_error(dir).find("forecasts.csv:2: unit@3.0 track v1: mode 1"), std::string::npos)
      << score_error(dir);
}

// Issue 11.5: a file without its header lost its first row; a forecast twice became extra
// modes. (Identical modes in one block stay legal: lgt's lane predictor repeats modes.)
TEST(Results, HeadersAreCheckedAndDuplicateRowsAreAnError) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_header";
  const std::vector<GradedForecast> gs = {make_graded("v1", 3.0, 0.5), make_graded("v2", 3.0, 1.0)};
  write_pair(dir, gs, [](std::string s) { return s.substr(s.find('\n') + 1); });
  EXPECT_NE(score_error(dir).find("forecasts.csv:1: header column 1 is 'unit@3.0'"),
            std::string::npos)
      << score_error(dir);
  write_pair(dir, gs, [](std::string s) {
    const auto second = s.find('\n', s.find('\n') + 1) + 1;  // the first data row
    return s + s.substr(s.find('\n') + 1, second - s.find('\n') - 1);
  });
  // v1's first row again after v2's rows (lines 2-3 v1, 4-5 v2): a second copy, line 6.
  EXPECT_NE(
      score_error(dir).find("forecasts.csv:6: unit@3.0 track v1 already has rows from line 2"),
      std::string::npos)
      << score_error(dir);
  write_pair(dir, gs);
  std::ofstream(dir / "truth.csv") << "scenario_id,track_id,class\n";
  EXPECT_NE(score_error(dir).find("truth.csv:1: header"), std::string::npos) << score_error(dir);
  write_pair(dir, gs);
  EXPECT_EQ(score_error(dir), "no error");
}

TEST(Results, AnUncommittedAtomicFileLeavesNothingBehind) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    AtomicFile f((dir / "x.csv").string());
    f.stream() << "half";
  }
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
  EXPECT_TRUE(fs::is_empty(dir));
  write_file_atomic((dir / "y.txt").string(), "whole\n");
  std::ifstream in(dir / "y.txt");
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "whole");
}

// What an AtomicFile of a killed process leaves ("<name>.tmp.<pid>.<n>") is removed; a
// live writer's temporary file and anything not named like one of `names` stay.
TEST(Results, StaleTemporariesOfDeadWritersAreRemoved) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_stale";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A pid that is certainly gone: a child that has exited and been reaped.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  ASSERT_GT(child, 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  const std::string dead = std::to_string(child);
  const std::vector<std::string> kept = {"notes.txt.tmp." + dead + ".0", "graded.csv.tmp.x.0",
                                         "graded.csv.tmp." + dead, "graded.csv"};
  for (const auto& name : kept) std::ofstream(dir / name) << "x";
  for (const std::string& name :
       {"graded.csv.tmp." + dead + ".0", "metrics.json.tmp." + dead + ".3"}) {
    std::ofstream(dir / name) << "x";
  }
  AtomicFile live((dir / "metrics.json").string());  // this process: alive
  EXPECT_EQ(remove_stale_temporaries(dir.string(), {"graded.csv", "metrics.json"}), 2u);
  EXPECT_FALSE(fs::exists(dir / ("graded.csv.tmp." + dead + ".0")));
  EXPECT_FALSE(fs::exists(dir / ("metrics.json.tmp." + dead + ".3")));
  for (const auto& name : kept) EXPECT_TRUE(fs::exists(dir / name)) << name;
  std::size_t own = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    own +=
        e.path().filename().string().rfind("metrics.json.tmp." + std::to_string(getpid()), 0) == 0;
  }
  EXPECT_EQ(own, 1u);
  EXPECT_EQ(remove_stale_temporaries((dir / "missing").string(), {"graded.csv"}), 0u);
}

TEST(Results, JsonHoldsEveryGroupAndTheUnscorableCounts) {
  RunMetrics m;
  GradedForecast g = make_graded("v1", 1.0, 0.1);
  g.history = HistoryBin::kFull;
  m.add(g);
  m.add(make_graded("v2", 1.0, 0.1));  // history not known (lgt score): in no group
  m.unscorable[static_cast<int>(Unscorable::kTeleported)] = 3;
  const auto j = to_json(m);
  EXPECT_EQ(j["overall"]["count"], 2);
  EXPECT_TRUE(j["by_class"].contains("truck"));
  EXPECT_TRUE(j["by_maneuver"].contains("turn_left"));
  EXPECT_EQ(j["by_history"]["full"]["count"], 1);
  EXPECT_FALSE(j["by_history"].contains("under_2s"));
  EXPECT_EQ(j["unscorable"]["teleported"], 3);
}

TEST(Results, TheTableShowsTheHistoryRowsOnlyWhenSomeVehiclesWereSeenLess) {
  RunMetrics m;
  GradedForecast old = make_graded("v1", 1.0, 0.1);
  old.history = HistoryBin::kFull;
  m.add(old);
  const auto table = [&] {
    std::ostringstream os;
    print_metric_table(os, m);
    return os.str();
  };
  const std::string all_full = table();
  EXPECT_EQ(all_full.find("seen"), std::string::npos) << all_full;
  GradedForecast young = make_graded("v2", 1.0, 0.1);
  young.history = HistoryBin::kUnder2s;
  m.add(young);
  const std::string mixed = table();
  EXPECT_NE(mixed.find("  seen under_2s"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("  seen full"), std::string::npos) << mixed;
  EXPECT_EQ(mixed.find("2s_to_full"), std::string::npos) << mixed;
}

}  // namespace
}  // namespace lgt::sim

namespace lgt::sim {
namespace {

// One straight lane along y = 50 from x = 50 to x = 250, 3.2 m wide (make_graded's truth
// drives along it; an offset of 3 m or more leaves it).
maps::LaneGraph lane_at_y50() {
  maps::LaneSegment s;
  s.id = 0;
  s.sumo_lane = "e_0";
  for (int i = 0; i < 10; ++i) s.centerline.push_back({50.0 + 200.0 * i / 9.0, 50.0});
  s.length_m = 200.0;
  return maps::LaneGraph({s}, {}, false);
}

// Issue 11.2: no graded forecast means no metric value, never a perfect 0.
TEST(Results, AnEmptyRunHasNullMetricsNotZeros) {
  const nlohmann::json j = to_json(RunMetrics{});
  EXPECT_EQ(j["overall"]["count"], 0);
  for (const char* k : {"b_min_fde6", "min_ade6", "min_fde6", "mr6", "min_ade1", "min_fde1", "mr1"})
    EXPECT_TRUE(j["overall"][k].is_null()) << k;
  std::ostringstream table;
  print_metric_table(table, RunMetrics{});
  EXPECT_EQ(table.str().find("0.00"), std::string::npos) << table.str();
}

TEST(Results, JsonHoldsPlausibilityAndCalibration) {
  RunMetrics m;
  GradedForecast g = make_graded("v1", 1.0, 3.0);
  g.origin_m = Eigen::Vector2d(99.0, 50.0);
  g.plausibility = check_forecast(PlausibilityChecker(), g.origin_m, g.forecast.modes,
                                  g.forecast.probabilities, g.truth, g.cls);
  m.add(g);
  const auto j = to_json(m);
  ASSERT_TRUE(j.contains("plausibility"));
  EXPECT_EQ(j["plausibility"]["modes"]["count"], 2);
  EXPECT_EQ(j["plausibility"]["top_mode"]["count"], 1);
  EXPECT_EQ(j["plausibility"]["truth"]["count"], 1);
  // Both modes start 3 m and 6 m to the side of the t0 position: a jump at 0.1 s.
  EXPECT_EQ(j["plausibility"]["modes"]["accel_share_10hz"], 1.0);
  EXPECT_EQ(j["plausibility"]["truth"]["accel_share_10hz"], 0.0);
  EXPECT_TRUE(j["plausibility"]["modes"]["off_road_share"].is_null());  // no lane graph
  EXPECT_EQ(j["plausibility"]["limits"]["max_accel_mps2"], 10.0);
  EXPECT_EQ(j["plausibility"]["limits"]["classes"]["truck"]["min_turn_radius_m"], 6.0);
  EXPECT_EQ(j["calibration"]["forecasts"], 1);
  EXPECT_EQ(j["calibration"]["bins"].size(), 10u);
  EXPECT_EQ(j["calibration"]["bins"][7]["count"], 1);  // p = 0.75, the best mode
  EXPECT_EQ(j["calibration"]["bins"][7]["best_freq"], 1.0);
}

TEST(Results, ScoreFilesChecksPlausibilityFromTracksAndTheLaneGraph) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_plausibility";
  fs::create_directories(dir);
  const std::vector<GradedForecast> gs = {make_graded("v1", 3.0, 0.5), make_graded("v2", 4.0, 3.0)};
  write_forecasts_and_truth(dir, gs);
  // The vehicles at t0, one step before the truth's first point (x = 100).
  std::ofstream(dir / "tracks.csv") << "time_s,track_id,class,x,y,heading_rad,length_m,width_m,"
                                       "lane_id\n3.0,v1,truck,99.000,50.000,0.0,7.1,2.4,e_0\n"
                                       "3.0,v2,truck,10.000,10.000,0.0,7.1,2.4,e_0\n"
                                       "4.0,v2,truck,99.000,50.000,0.0,7.1,2.4,e_0\n";
  const maps::LaneGraph graph = lane_at_y50();
  ScoreFilesOptions o;
  o.tracks_csv = (dir / "tracks.csv").string();
  o.lane_graph = &graph;
  const auto r = score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string(), o);
  EXPECT_TRUE(r.metrics.plausibility_has_origin);
  const auto modes = r.metrics.plausibility.modes.summary();
  EXPECT_EQ(modes.count, 4u);
  // v1's modes: 0.5 and 1 m to the side (1 m is 100 m/s² out of the t0 position; 0.5 m is
  // 50), v2's 3 m and 6 m: every mode jumps; the 3 m and 6 m modes are off the lane.
  EXPECT_DOUBLE_EQ(modes.accel_10hz, 1.0);
  ASSERT_TRUE(modes.off_road);
  EXPECT_DOUBLE_EQ(*modes.off_road, 0.5);
  const auto truth = r.metrics.plausibility.truth.summary();
  EXPECT_DOUBLE_EQ(truth.accel_10hz, 0.0);
  EXPECT_DOUBLE_EQ(*truth.off_road, 0.0);

  // Without tracks the modes start at their first point: smooth, no jump.
  const auto plain = score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string());
  EXPECT_FALSE(plain.metrics.plausibility_has_origin);
  EXPECT_DOUBLE_EQ(plain.metrics.plausibility.modes.summary().accel_10hz, 0.0);
  EXPECT_FALSE(plain.metrics.plausibility.modes.summary().off_road);

  // A forecast whose vehicle the tracks lack at t0 is an error naming it.
  std::ofstream(dir / "short_tracks.csv") << "time_s,track_id,class,x,y\n3.0,v1,car,99,50\n";
  o.tracks_csv = (dir / "short_tracks.csv").string();
  try {
    score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string(), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no state of track v2 at t0 of unit@4.0"),
              std::string::npos)
        << e.what();
  }
}

// With tracks, lgt score puts each forecast in the history group `lgt run` would: how long
// its track had been seen at t0, from its rows up to t0 without a gap (at 0.1 s steps, 50
// rows are the full window). Four vehicles at t0 = 6 s: seen from 0.1 s (60 rows, full),
// from 1.1 s (50 rows, full), from 1.2 s (49 rows, not full), and from 0.1 s to 2.0 s and
// again from 4.1 s (the last 20 rows count: 1.9 s, under 2 s).
TEST(Results, ScoreFilesBinsHistoriesFromTheTracks) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_history";
  fs::create_directories(dir);
  std::vector<GradedForecast> gs;
  for (const char* v : {"v1", "v2", "v3", "v4"}) gs.push_back(make_graded(v, 6.0, 0.5));
  write_forecasts_and_truth(dir, gs);
  std::ofstream tracks(dir / "tracks.csv");
  tracks << "time_s,track_id,class,x,y\n";
  const auto rows = [&](const char* id, int from, int to) {  // tenths of a second
    for (int t = from; t <= to; ++t) {
      char line[64];
      std::snprintf(line, sizeof(line), "%.1f,%s,truck,99.000,50.000\n", t / 10.0, id);
      tracks << line;
    }
  };
  rows("v1", 1, 60);
  rows("v2", 11, 60);
  rows("v3", 12, 60);
  rows("v4", 1, 20);
  rows("v4", 41, 60);
  tracks.close();
  ScoreFilesOptions o;
  o.tracks_csv = (dir / "tracks.csv").string();
  const auto r = score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string(), o);
  std::map<std::string, HistoryBin> bin;
  for (const auto& g : r.graded) {
    ASSERT_TRUE(g.history.has_value()) << g.forecast.vehicle_id;
    bin[g.forecast.vehicle_id] = *g.history;
  }
  EXPECT_EQ(bin.at("v1"), HistoryBin::kFull);
  EXPECT_EQ(bin.at("v2"), HistoryBin::kFull);
  EXPECT_EQ(bin.at("v3"), HistoryBin::k2sToFull);
  EXPECT_EQ(bin.at("v4"), HistoryBin::kUnder2s);
  EXPECT_EQ(r.metrics.by_history[static_cast<int>(HistoryBin::kFull)].count(), 2u);
  // Without tracks nothing says how long a vehicle had been seen: no history group.
  const auto plain = score_files((dir / "forecasts.csv").string(), (dir / "truth.csv").string());
  for (const auto& g : plain.graded) EXPECT_FALSE(g.history.has_value());
}

}  // namespace
}  // namespace lgt::sim
