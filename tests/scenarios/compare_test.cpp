// lgt compare's engine: identical inputs are no regression; a metric worsened beyond both
// tolerances is, and is named; mismatched inputs are bad input.
#include "lgt/scenarios/compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lgt/maps/error.h"
#include "lgt/scenarios/suite.h"

namespace sc = lgt::scenarios;
using nlohmann::json;

namespace {

json group(double fde6, double mr6, long long count = 100) {
  return {{"count", count}, {"b_min_fde6", fde6 + 1}, {"min_ade6", fde6 / 2}, {"min_fde6", fde6},
          {"mr6", mr6},     {"min_ade1", fde6},       {"min_fde1", fde6 * 2}, {"mr1", mr6}};
}

sc::LoadedResult suite(double fde6 = 4.0, double mr6 = 0.4) {
  sc::SuiteManifest m;
  m.name = "t";
  m.scenarios = {{"a", "a", "a.sumocfg"}, {"b", "b", "b.sumocfg"}};
  m.seeds = {1};
  m.predictors = {"lane", "cv"};
  std::vector<sc::RunOutcome> os;
  for (const auto& r : sc::plan_runs(m)) {
    sc::RunOutcome o;
    o.spec = r;
    o.ok = true;
    o.metrics = {{"overall", group(fde6, mr6)}};
    os.push_back(o);
  }
  return {sc::ResultKind::kSuite, "summary.json", sc::make_summary(m, os)};
}

sc::LoadedResult run(const std::string& scenario = "a", double fde6 = 4.0) {
  json j = {{"overall", group(fde6, 0.4)},
            {"by_class", {{"car", group(fde6, 0.4)}}},
            {"by_maneuver", {{"keep_lane", group(fde6 - 1, 0.3)}}},
            {"manifest", {{"scenario", scenario}, {"predictor", "lane"}, {"seed", 1}}}};
  return {sc::ResultKind::kRun, "metrics.json", j};
}

}  // namespace

TEST(Compare, IdenticalSuitesAreNoRegression) {
  const auto r = sc::compare_results(suite(), suite(), {});
  EXPECT_FALSE(r.regression());
  const std::string text = sc::format_report(r, {}, "base", "new");
  EXPECT_NE(text.find("no regression"), std::string::npos) << text;
}

TEST(Compare, WorseBeyondBothTolerancesIsARegressionNamedInTheLastLine) {
  auto now = suite();
  now.doc["scenarios"]["b"]["cv"]["min_fde6"] = 4.5;  // +12.5 %, +0.5 m
  const auto r = sc::compare_results(suite(), now, {});
  ASSERT_TRUE(r.regression());
  EXPECT_EQ(r.regressed_metrics(), std::vector<std::string>{"minFDE6"});
  const std::string text = sc::format_report(r, {}, "base", "new");
  const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_NE(last.find("REGRESSION in minFDE6"), std::string::npos) << last;
  EXPECT_NE(last.find("b/cv minFDE6"), std::string::npos) << last;
}

TEST(Compare, ChangesWithinEitherToleranceDoNotCount) {
  auto now = suite();
  now.doc["overall"]["lane"]["mr6"] = 0.44;       // +10 % but only +0.04
  now.doc["overall"]["lane"]["min_fde6"] = 4.15;  // +0.15 m but only +3.75 %
  now.doc["overall"]["cv"]["min_fde6"] = 3.0;     // better
  const auto r = sc::compare_results(suite(), now, {});
  EXPECT_FALSE(r.regression());
  sc::CompareOptions strict;
  strict.tolerance = 0.01;
  strict.abs_tolerance = 0.01;
  const auto s = sc::compare_results(suite(), now, strict);
  EXPECT_EQ(s.regressed_metrics(), (std::vector<std::string>{"minFDE6", "MR6"}));
}

TEST(Compare, AMetricThatVanishedOrMoreFailedRunsIsARegression) {
  auto now = suite();
  now.doc["scenarios"]["a"]["lane"]["min_ade1"] = nullptr;
  now.doc["scenarios"]["a"]["lane"]["failed"] = 1;
  const auto r = sc::compare_results(suite(), now, {});
  EXPECT_EQ(r.regressed_metrics(), (std::vector<std::string>{"failed runs", "minADE1"}));
}

// Issue 11.2: a run with zero graded forecasts wrote 0.0 for every metric and compared as
// "7 better". Its metrics are null now; null, missing or a count that drops beyond the
// tolerance is a regression.
TEST(Compare, AnEmptyRunOrACountThatDropsIsARegression) {
  auto empty = run();
  empty.doc["overall"] = {{"count", 0}};
  for (const auto& m : sc::suite_metrics()) empty.doc["overall"][m.key] = nullptr;
  const auto r = sc::compare_results(run(), empty, {});
  EXPECT_TRUE(r.regression());
  const auto regressed = r.regressed_metrics();
  EXPECT_NE(std::find(regressed.begin(), regressed.end(), "n"), regressed.end());
  EXPECT_NE(std::find(regressed.begin(), regressed.end(), "minFDE6"), regressed.end());
  const std::string text = sc::format_report(r, {}, "base", "new");
  EXPECT_NE(text.find("REGRESSION in n, "), std::string::npos) << text;
  // Even against an empty BASE, an empty NEW is no pass.
  EXPECT_TRUE(sc::compare_results(empty, empty, {}).regression());

  auto fewer = run();
  fewer.doc["overall"]["count"] = 90;  // -10 % > 5 %
  EXPECT_EQ(sc::compare_results(run(), fewer, {}).regressed_metrics(),
            std::vector<std::string>{"n"});
  fewer.doc["overall"]["count"] = 97;  // -3 %: within
  EXPECT_FALSE(sc::compare_results(run(), fewer, {}).regression());
}

TEST(Compare, RunsCompareOverallAndPerGroup) {
  const auto r = sc::compare_results(run(), run("a", 5.0), {});
  EXPECT_TRUE(r.regression());
  bool saw_class = false;
  for (const auto& row : r.rows) saw_class |= row.scope == "class car";
  EXPECT_TRUE(saw_class);
  EXPECT_FALSE(sc::compare_results(run(), run(), {}).regression());
}

TEST(Compare, HistoryGroupsAreComparedAndOnesOnlyOneSideHasAreNotes) {
  auto base = run(), now = run();
  base.doc["by_history"] = {{"under_2s", group(3.0, 0.3)}, {"full", group(4.0, 0.4)}};
  now.doc["by_history"] = {{"under_2s", group(3.6, 0.3)}};  // +20 %, +0.6 m
  const auto r = sc::compare_results(base, now, {});
  ASSERT_TRUE(r.regression());
  bool saw = false;
  for (const auto& row : r.rows) saw |= row.scope == "seen under_2s";
  EXPECT_TRUE(saw);
  const auto text = sc::format_report(r, {}, "base", "new");
  EXPECT_NE(text.find("seen full has forecasts only in BASE"), std::string::npos) << text;
  // A run written before the groups: notes only.
  EXPECT_FALSE(sc::compare_results(run(), base, {}).regression());
}

TEST(Compare, MismatchedInputsAreBadInput) {
  EXPECT_THROW(sc::compare_results(run(), suite(), {}), lgt::InputError);
  EXPECT_THROW(sc::compare_results(run("a"), run("b"), {}), lgt::InputError);
  auto other = suite();
  other.doc["suite"]["scenarios"][1]["name"] = "c";
  try {
    sc::compare_results(suite(), other, {});
    FAIL() << "different scenario sets compared";
  } catch (const lgt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("only in BASE: b; only in NEW: c"), std::string::npos)
        << e.what();
  }
}

namespace {

// A plausibility entry with `share` for every share and 0.01 rad of wiggle.
json plausibility_entry(double share, long long count = 600) {
  return {{"count", count},        {"accel_share_10hz", share}, {"accel_share_2hz", share},
          {"yaw_share", share},    {"off_road_count", count},   {"off_road_share", share},
          {"wiggle_count", count}, {"wiggle_mean_rad", 0.01},   {"wiggle_median_rad", 0.01}};
}

sc::LoadedResult run_with_plausibility(double modes, double truth) {
  auto r = run();
  r.doc["plausibility"] = {{"modes", plausibility_entry(modes)},
                           {"top_mode", plausibility_entry(modes, 100)},
                           {"truth", plausibility_entry(truth, 100)}};
  return r;
}

}  // namespace

TEST(Compare, APlausibilityShareThatRisesBeyondTheToleranceIsARegression) {
  const auto base = run_with_plausibility(0.10, 0.18);
  EXPECT_FALSE(sc::compare_results(base, base, {}).regression());
  // +0.03: within the 0.05 absolute tolerance.
  EXPECT_FALSE(sc::compare_results(base, run_with_plausibility(0.13, 0.18), {}).regression());
  auto now = run_with_plausibility(0.10, 0.18);
  now.doc["plausibility"]["top_mode"]["accel_share_10hz"] = 0.30;  // +0.2
  const auto r = sc::compare_results(base, now, {});
  EXPECT_EQ(r.regressed_metrics(), std::vector<std::string>{"acc@0.1s"});
  const std::string text = sc::format_report(r, {}, "base", "new");
  EXPECT_NE(text.find("overall [top mode]/lane acc@0.1s"), std::string::npos) << text;
  // Fewer implausible modes is better, not a regression.
  EXPECT_FALSE(sc::compare_results(base, run_with_plausibility(0.0, 0.18), {}).regression());
}

TEST(Compare, TheTruthsPlausibilityIsANoteNeverARegression) {
  const auto r =
      sc::compare_results(run_with_plausibility(0.1, 0.18), run_with_plausibility(0.1, 0.40), {});
  EXPECT_FALSE(r.regression());
  bool noted = false;
  for (const auto& n : r.notes)
    noted |= n.find("the truth's acc@0.1s changed") != std::string::npos;
  EXPECT_TRUE(noted);
  for (const auto& row : r.rows) EXPECT_EQ(row.scope.find("truth"), std::string::npos);
}

TEST(Compare, PlausibilityIsComparedOnlyWhereEitherSideHasIt) {
  // Old results without plausibility: no rows, no regression.
  const auto r = sc::compare_results(run(), run(), {});
  for (const auto& row : r.rows) EXPECT_EQ(row.scope.find("["), std::string::npos) << row.scope;
  // Present in BASE, gone in NEW: a regression, as for any metric.
  EXPECT_TRUE(sc::compare_results(run_with_plausibility(0.1, 0.1), run(), {}).regression());
  // New in NEW: reported, not a regression.
  EXPECT_FALSE(sc::compare_results(run(), run_with_plausibility(0.1, 0.1), {}).regression());
}

TEST(Compare, SuitesGatePlausibilityPerGroup) {
  auto with = [](double share) {
    auto s = suite();
    for (auto& [name, preds] : s.doc["scenarios"].items()) {
      for (auto& [p, g] : preds.items()) {
        g["plausibility"] = {{"modes", plausibility_entry(share)},
                             {"top_mode", plausibility_entry(share, 100)},
                             {"truth", plausibility_entry(0.2, 100)}};
      }
    }
    return s;
  };
  EXPECT_FALSE(sc::compare_results(with(0.1), with(0.1), {}).regression());
  auto now = with(0.1);
  now.doc["scenarios"]["b"]["lane"]["plausibility"]["modes"]["off_road_share"] = 0.5;
  const auto r = sc::compare_results(with(0.1), now, {});
  EXPECT_EQ(r.regressed_metrics(), std::vector<std::string>{"off-road"});
}

TEST(Compare, AMetricsFileWithANumberBeyondDoubleIsBadInput) {
  // nlohmann throws out_of_range, not parse_error, for 1e999: it escaped as an internal
  // error (the same class of bug fuzz_manifest found in the manifest reader).
  const auto dir = std::filesystem::path(::testing::TempDir()) / "compare_huge";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "metrics.json") << R"({"overall": {"count": 1e99999}})";
  try {
    sc::load_result(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const lgt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}
