// Compares two results — two run folders (metrics.json) or two suite folders
// (summary.json) — metric by metric. Lower is better for every metric (suite_metrics()).
//
// A change counts only when it exceeds both tolerances: |new - base| > max(abs_tolerance,
// tolerance * |base|). So 0.010 -> 0.020 (+100%, +0.01) is within the defaults, and so is
// 20.00 -> 20.90 (+0.9, +4.5%). Worse beyond that is a regression; so is a metric that has a
// value in BASE and none in NEW, and a suite group with more failed runs.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lgt::scenarios {

enum class ResultKind { kRun, kSuite };

struct LoadedResult {
  ResultKind kind = ResultKind::kRun;
  std::string file;  // the metrics.json or summary.json read
  nlohmann::json doc;
};

// A folder holding summary.json (a suite) or metrics.json (a run), or either file itself.
// Throws lgt::InputError when there is neither or it is not valid JSON of that kind.
LoadedResult load_result(const std::string& path);

struct CompareOptions {
  double tolerance = 0.05;      // relative, of |base|
  double abs_tolerance = 0.05;  // absolute, in the metric's unit
};

enum class Verdict { kEqual, kWithin, kBetter, kWorse, kAdded };

struct CompareRow {
  std::string scope;      // "ci_small", "ci_small @x2", "overall", "class car", ...
  std::string predictor;  // "lane" ("lane -> cv" when two runs differ)
  std::string metric;     // "minFDE6", or "n" / "failed runs"
  std::optional<double> base, now;
  Verdict verdict = Verdict::kEqual;
};

struct CompareReport {
  ResultKind kind = ResultKind::kRun;
  std::vector<CompareRow> rows;
  std::vector<std::string> notes;  // differences that are not regressions (seeds, groups)
  std::vector<std::string> regressed_metrics() const;  // metric labels, in metric order
  bool regression() const;
};

// Throws lgt::InputError when the two cannot be compared: a run against a suite, different
// scenarios (or, for suites, different predictors or scales).
CompareReport compare_results(const LoadedResult& base, const LoadedResult& now,
                              const CompareOptions& options);

// The table, the notes and a last line naming the regressed metrics (or "no regression").
std::string format_report(const CompareReport& report, const CompareOptions& options,
                          const std::string& base_name, const std::string& new_name);

}  // namespace lgt::scenarios
