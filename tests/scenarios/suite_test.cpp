// Suite plans and summaries: the run grid, count-weighted pooling, deterministic output,
// the markdown tables and the density plot.
#include "lgt/scenarios/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sc = lgt::scenarios;
using nlohmann::json;

namespace {

sc::SuiteManifest two_by_two() {
  sc::SuiteManifest m;
  m.name = "t";
  m.scenarios = {{"a", "a", "a.sumocfg"}, {"b", "b", "b.sumocfg"}};
  m.seeds = {1, 2};
  m.scales = {0.5, 2};
  m.predictors = {"lane", "cv"};
  m.end_s = 30.0;
  return m;
}

json metrics(long long count, double fde6, double mr6) {
  json o = {{"count", count}, {"b_min_fde6", fde6 + 1}, {"min_ade6", fde6 / 2}, {"min_fde6", fde6},
            {"mr6", mr6},     {"min_ade1", fde6},       {"min_fde1", fde6 * 2}, {"mr1", mr6}};
  return {{"overall", o},
          {"unscorable", {{"left_network", 0}}},
          {"manifest", {{"forecasts", count}, {"wall_s", 1.234}, {"started_utc", "now"}}}};
}

std::vector<sc::RunOutcome> outcomes(const sc::SuiteManifest& m) {
  std::vector<sc::RunOutcome> out;
  int k = 0;
  for (const auto& r : sc::plan_runs(m)) {
    sc::RunOutcome o;
    o.spec = r;
    o.ok = true;
    o.metrics = metrics(10 + k, 1.0 + k, (k % 3) / 3.0);
    ++k;
    out.push_back(o);
  }
  return out;
}

}  // namespace

TEST(Suite, PlanIsTheFullGridInManifestOrder) {
  const auto m = two_by_two();
  const auto plan = sc::plan_runs(m);
  ASSERT_EQ(plan.size(), 16u);
  EXPECT_EQ(plan[0].id, "a-lane-s1-x0.5");
  EXPECT_EQ(plan[1].id, "a-cv-s1-x0.5");
  EXPECT_EQ(plan[2].id, "a-lane-s2-x0.5");
  EXPECT_EQ(plan[15].id, "b-cv-s2-x2");
  const auto args = sc::run_arguments(m, plan[0], "out/x", 1);
  const std::vector<std::string> expect = {
      "run", "a.sumocfg", "-p", "lane",        "-s", "1",     "--scale", "0.5",
      "-j",  "1",         "-q", "--overwrite", "-o", "out/x", "--end",   "30"};
  EXPECT_EQ(args, expect);
}

TEST(Suite, GroupsPoolForecastsWeightedByCount) {
  auto m = two_by_two();
  m.scales = {1};
  m.seeds = {1};
  m.scenarios.resize(1);
  m.predictors = {"lane"};
  sc::RunOutcome o;
  o.spec = sc::plan_runs(m)[0];
  o.ok = true;
  o.metrics = metrics(30, 2.0, 0.5);
  const json s1 = sc::make_summary(m, {o});
  EXPECT_DOUBLE_EQ(s1["overall"]["lane"]["min_fde6"].get<double>(), 2.0);

  m.seeds = {1, 2};
  const auto plan = sc::plan_runs(m);
  std::vector<sc::RunOutcome> os(2);
  os[0].spec = plan[0], os[0].ok = true, os[0].metrics = metrics(30, 2.0, 0.5);
  os[1].spec = plan[1], os[1].ok = true, os[1].metrics = metrics(10, 6.0, 1.0);
  const json s = sc::make_summary(m, os);
  const json& g = s["scenarios"]["a"]["lane"];
  EXPECT_EQ(g["count"], 40);
  EXPECT_EQ(g["runs"], 2);
  EXPECT_DOUBLE_EQ(g["min_fde6"].get<double>(), (30 * 2.0 + 10 * 6.0) / 40);
  EXPECT_DOUBLE_EQ(g["mr6"].get<double>(), (30 * 0.5 + 10 * 1.0) / 40);
  EXPECT_EQ(s["overall"]["lane"], g);
}

TEST(Suite, FailedRunsAreCountedAndListed) {
  auto m = two_by_two();
  auto os = outcomes(m);
  os[3].ok = false;
  os[3].exit_code = 2;
  os[3].metrics = nullptr;
  const json s = sc::make_summary(m, os);
  ASSERT_EQ(s["failed_runs"].size(), 1u);
  EXPECT_EQ(s["failed_runs"][0], os[3].spec.id);
  EXPECT_EQ(s["runs"][3]["status"], "failed");
  EXPECT_EQ(s["scenarios"]["a"]["cv"]["failed"], 1);
  EXPECT_NE(sc::summary_markdown(s).find("## Failed runs"), std::string::npos);
}

TEST(Suite, SummaryIsDeterministicAndHasNoTiming) {
  const auto m = two_by_two();
  auto os = outcomes(m);
  const std::string a = sc::make_summary(m, os).dump(2);
  std::reverse(os.begin(), os.end());  // completion order must not matter
  const std::string b = sc::make_summary(m, os).dump(2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("wall_s"), std::string::npos);
  EXPECT_EQ(a.find("started_utc"), std::string::npos);
}

TEST(Suite, MarkdownHasScenarioTablesAndDensityTables) {
  const auto m = two_by_two();
  const json s = sc::make_summary(m, outcomes(m));
  const std::string md = sc::summary_markdown(s);
  EXPECT_NE(md.find("| scenario | lane n | lane b-minFDE6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cv n | cv b-minFDE6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| **overall** |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Metric versus density"), std::string::npos) << md;
  EXPECT_NE(md.find("| scale | lane n | lane minFDE6 | lane MR6 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("density.png"), std::string::npos) << md;
}

TEST(Suite, DensityPlotIsAPng) {
  const auto m = two_by_two();
  const json s = sc::make_summary(m, outcomes(m));
  const auto path = std::filesystem::temp_directory_path() / "lgt_suite_test_density.png";
  sc::write_density_plot(s, path.string());
  std::ifstream in(path, std::ios::binary);
  char sig[8] = {};
  in.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(path), 2000u);
  std::filesystem::remove(path);
}

TEST(Suite, PlausibilityPoolsEachShareOverItsOwnCount) {
  auto m = two_by_two();
  m.scales = {1};
  m.scenarios.resize(1);
  m.predictors = {"lane"};
  const auto plan = sc::plan_runs(m);
  const auto entry = [](long long count, double share, long long off_count, long long wiggles,
                        double wiggle) {
    return json{
        {"count", count},          {"accel_share_10hz", share},   {"accel_share_2hz", share / 2},
        {"yaw_share", 0.0},        {"off_road_count", off_count}, {"off_road_share", share},
        {"wiggle_count", wiggles}, {"wiggle_mean_rad", wiggle},   {"wiggle_median_rad", wiggle}};
  };
  std::vector<sc::RunOutcome> os(2);
  for (int i = 0; i < 2; ++i) {
    os[i].spec = plan[i];
    os[i].ok = true;
    os[i].metrics = metrics(10, 2.0, 0.5);
  }
  os[0].metrics["plausibility"] = {{"modes", entry(60, 0.5, 60, 50, 0.1)},
                                   {"top_mode", entry(10, 0.2, 10, 10, 0.1)},
                                   {"truth", entry(10, 0.1, 10, 10, 0.01)},
                                   {"limits", {{"max_accel_mps2", 10}}}};
  os[1].metrics["plausibility"] = {{"modes", entry(20, 0.1, 0, 10, 0.7)},
                                   {"top_mode", entry(10, 0.4, 0, 10, 0.3)},
                                   {"truth", entry(10, 0.3, 0, 0, 0.0)}};
  const json s = sc::make_summary(m, os);
  const json& p = s["scenarios"]["a"]["lane"]["plausibility"];
  EXPECT_EQ(p["modes"]["count"], 80);
  EXPECT_NEAR(p["modes"]["accel_share_10hz"].get<double>(), (60 * 0.5 + 20 * 0.1) / 80, 1e-6);
  EXPECT_NEAR(p["modes"]["accel_share_2hz"].get<double>(), (60 * 0.25 + 20 * 0.05) / 80, 1e-6);
  EXPECT_EQ(p["modes"]["off_road_count"], 60);  // the second run had no lane graph
  EXPECT_NEAR(p["modes"]["off_road_share"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(p["modes"]["wiggle_mean_rad"].get<double>(), (50 * 0.1 + 10 * 0.7) / 60, 1e-6);
  EXPECT_FALSE(p["modes"].contains("wiggle_median_rad"));  // medians do not pool
  EXPECT_NEAR(p["top_mode"]["accel_share_10hz"].get<double>(), 0.3, 1e-6);
  EXPECT_NEAR(p["truth"]["wiggle_mean_rad"].get<double>(), 0.01, 1e-6);
  // Runs keep their own entries, without the limits (metrics.json has them).
  EXPECT_EQ(s["runs"][0]["plausibility"]["modes"]["wiggle_median_rad"], 0.1);
  EXPECT_FALSE(s["runs"][0]["plausibility"].contains("limits"));
  const std::string md = sc::summary_markdown(s);
  EXPECT_NE(md.find("## Plausibility"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | lane | 80 | 40.0% | 20.0% | 0.0% | 50.0% | 0.200 |"), std::string::npos)
      << md;
}

// Driven vehicles: km and collisions add up, shares weigh by steps, progress is km driven
// over km undriven of the runs with a counterfactual; a run that drove nobody adds nothing.
TEST(Suite, DriveRealismPoolsOverTheDrivenSteps) {
  auto m = two_by_two();
  m.scales = {1};
  m.scenarios.resize(1);
  m.predictors = {"cv"};
  m.seeds = {1, 2, 3};
  const auto plan = sc::plan_runs(m);
  const auto motion = [](long long steps, double km, long long collisions, double share) {
    return json{{"steps", steps},           {"km", km},
                {"collisions", collisions}, {"hard_brake_share", share},
                {"jerk_share", share / 2},  {"yaw_rate_share", 0.0},
                {"low_ttc_share", share},   {"off_road_share", 0.0},
                {"standstill_share", 0.0}};
  };
  std::vector<sc::RunOutcome> os(3);
  for (int i = 0; i < 3; ++i) {
    os[i].spec = plan[i];
    os[i].ok = true;
    os[i].metrics = metrics(10, 2.0, 0.5);
  }
  os[0].metrics["manifest"]["drive_realism"] = {
      {"driven", motion(300, 2.0, 1, 0.1)},
      {"undriven", motion(300, 4.0, 0, 0.0)},
      {"against_undriven", {{"progress_ratio", 0.5}, {"speed_w1_mps", 3.0}, {"accel_w1_mps2", 1}}}};
  os[1].metrics["manifest"]["drive_realism"] = {{"driven", motion(100, 1.0, 2, 0.5)},
                                                {"undriven", nullptr}};  // no counterfactual
  const json s = sc::make_summary(m, os);
  const json& d = s["scenarios"]["a"]["cv"]["drive_realism"];
  EXPECT_EQ(d["runs"], 2);
  EXPECT_EQ(d["steps"], 400);
  EXPECT_NEAR(d["km"].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(d["collisions"], 3);
  EXPECT_NEAR(d["collisions_per_km"].get<double>(), 1.0, 1e-6);
  EXPECT_NEAR(d["hard_brake_share"].get<double>(), (300 * 0.1 + 100 * 0.5) / 400, 1e-6);
  EXPECT_NEAR(d["progress_ratio"].get<double>(), 0.5, 1e-6);  // the first run only
  EXPECT_NEAR(d["speed_w1_mps"].get<double>(), 3.0, 1e-6);
  const std::string md = sc::summary_markdown(s);
  EXPECT_NE(md.find("## Driven vehicles"), std::string::npos) << md;
  EXPECT_NE(md.find("| a | cv | 2 | 3.0 | 1.000 | 20.0% | 10.0% | 0.0% | 20.0% | 0.0% | 0.500 | "
                    "3.000 |"),
            std::string::npos)
      << md;
  // Without driven runs there is no such section.
  os[0].metrics["manifest"].erase("drive_realism");
  os[1].metrics["manifest"].erase("drive_realism");
  EXPECT_EQ(sc::summary_markdown(sc::make_summary(m, os)).find("## Driven vehicles"),
            std::string::npos);
}

// --resume keeps a run only when it is complete and made with the suite's settings.
TEST(Suite, OnlyACompleteRunWithTheSameSettingsCountsAsFinished) {
  const sc::SuiteManifest m = two_by_two();
  const sc::RunSpec r = sc::plan_runs(m)[0];
  json run = metrics(10, 1.0, 0.1);
  run["manifest"].update({{"command", "run"},
                          {"sumocfg", std::filesystem::absolute(r.sumocfg).string()},
                          {"seed", r.seed},
                          {"scale", r.scale},
                          {"predictor", r.predictor},
                          {"end_s", 30.0},
                          {"predict_every_s", 1.0},
                          {"interrupted", false},
                          {"git_revision", "abc"}});
  EXPECT_TRUE(sc::is_finished_run(run, m, r, "abc"));
  EXPECT_TRUE(sc::is_finished_run(run, m, r, ""));
  EXPECT_FALSE(sc::is_finished_run(run, m, r, "def"));  // another binary
  EXPECT_FALSE(sc::is_finished_run(json(nullptr), m, r, ""));
  const auto changed = [&](const char* key, const json& value) {
    json j = run;
    j["manifest"][key] = value;
    return sc::is_finished_run(j, m, r, "abc");
  };
  const auto without = [&](const char* key) {
    json j = run;
    j["manifest"].erase(key);
    return sc::is_finished_run(j, m, r, "abc");
  };
  EXPECT_FALSE(changed("interrupted", true));
  EXPECT_FALSE(without("interrupted"));  // written by an lgt that did not record it
  EXPECT_FALSE(without("end_s"));
  EXPECT_FALSE(changed("seed", r.seed + 1));
  EXPECT_FALSE(changed("scale", r.scale * 2));
  EXPECT_FALSE(changed("predictor", "lgt"));
  EXPECT_FALSE(changed("end_s", nullptr));
  EXPECT_FALSE(changed("predict_every_s", 0.5));
  EXPECT_FALSE(changed("sumocfg", "/elsewhere/a.sumocfg"));
  json no_overall = run;
  no_overall.erase("overall");
  EXPECT_FALSE(sc::is_finished_run(no_overall, m, r, "abc"));
  // Drive settings: a suite that drives keeps only runs that drove the same way.
  sc::SuiteManifest driven = m;
  driven.drive_share = 0.2;
  driven.drive_mode = "follow";
  EXPECT_FALSE(sc::is_finished_run(run, driven, r, "abc"));
  json d = run;
  d["manifest"]["drive_share"] = 0.2;
  d["manifest"]["drive_mode"] = "follow";
  EXPECT_TRUE(sc::is_finished_run(d, driven, r, "abc"));
  d["manifest"]["drive_mode"] = "replay";
  EXPECT_FALSE(sc::is_finished_run(d, driven, r, "abc"));
  EXPECT_FALSE(sc::is_finished_run(d, m, r, "abc"));  // it drove; the suite does not
}
