// lgt compare's engine: identical inputs are no regression; a metric worsened beyond both
// tolerances is, and is named; mismatched inputs are bad input.
#include "lgt/scenarios/compare.h"

#include <gtest/gtest.h>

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

TEST(Compare, RunsCompareOverallAndPerGroup) {
  const auto r = sc::compare_results(run(), run("a", 5.0), {});
  EXPECT_TRUE(r.regression());
  bool saw_class = false;
  for (const auto& row : r.rows) saw_class |= row.scope == "class car";
  EXPECT_TRUE(saw_class);
  EXPECT_FALSE(sc::compare_results(run(), run(), {}).regression());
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
