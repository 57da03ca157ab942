// Run-folder files: what `lgt run` writes, `lgt score` reads back to the same grades.
#include "lgt/sim/results.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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

TEST(Results, WrittenForecastsAndTruthScoreBackToTheSameGrades) {
  const fs::path dir = fs::temp_directory_path() / "lgt_results_test";
  fs::create_directories(dir);
  const std::vector<GradedForecast> gs = {make_graded("v1", 3.0, 0.5), make_graded("v2", 4.0, 3.0)};
  {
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
  std::ofstream(dir / "f.csv") << "scenario_id,track_id,probability\nunit@1.0,v1,0.5,1,2\n";
  std::ofstream(dir / "t.csv") << "scenario_id,track_id,class,maneuver\n";
  try {
    score_files((dir / "f.csv").string(), (dir / "t.csv").string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(score_files((dir / "missing.csv").string(), (dir / "t.csv").string()), InputError);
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

TEST(Results, JsonHoldsEveryGroupAndTheUnscorableCounts) {
  RunMetrics m;
  m.add(make_graded("v1", 1.0, 0.1));
  m.unscorable[static_cast<int>(Unscorable::kTeleported)] = 3;
  const auto j = to_json(m);
  EXPECT_EQ(j["overall"]["count"], 1);
  EXPECT_TRUE(j["by_class"].contains("truck"));
  EXPECT_TRUE(j["by_maneuver"].contains("turn_left"));
  EXPECT_EQ(j["unscorable"]["teleported"], 3);
}

}  // namespace
}  // namespace lgt::sim
