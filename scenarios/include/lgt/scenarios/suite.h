// A suite: the runs a manifest asks for, and the summary of their results.
//
// summary.json is deterministic: the same manifest, seeds and binary give the same bytes
// (runs are pooled in a fixed order; no timestamps, wall times, hosts or absolute paths —
// those go to timing.json). Layout (docs in scenarios/README.md, "Suites"):
//   {"format": "lgt-suite-summary/1",
//    "suite": {name, description, scenarios: [{name, entry}], seeds, scales, predictors,
//              end_s, predict_every_s},
//    "runs": [{id, scenario, seed, scale, predictor, status, exit_code, overall, unscorable,
//              plausibility, forecasts, max_vehicles, simulated_s}],
//    "scenarios": {<scenario>: {<predictor>: group}},
//    "scenarios_by_scale": {<scenario>: {<scale>: {<predictor>: group}}},
//    "overall": {<predictor>: group},
//    "overall_by_scale": {<scale>: {<predictor>: group}},
//    "failed_runs": [id, ...]}
// A group pools the graded forecasts of its runs (means weighted by count):
//   {runs, failed, count, b_min_fde6, min_ade6, min_fde6, mr6, min_ade1, min_fde1, mr1,
//    plausibility: {modes, top_mode, truth}},
// the metric fields null when no run of the group produced a forecast. A plausibility
// entry pools the runs' metrics.json entries of that name, each share weighted by its own
// count: {count, accel_share_10hz, accel_share_2hz, yaw_share, off_road_count,
// off_road_share, wiggle_count, wiggle_mean_rad} (medians do not pool: runs keep theirs).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lgt/core/metric_keys.h"
#include "lgt/scenarios/manifest.h"

namespace lgt::scenarios {

// The metrics of metrics.json / summary groups, lower is better for all of them.
using MetricInfo = core::MetricKey;
const std::vector<MetricInfo>&
suite_metrics();  // b-minFDE6, minADE6, minFDE6, MR6, minADE1, minFDE1, MR1
// The plausibility figures of a plausibility entry (metrics.json / summary groups), lower
// is better for all: acc@0.1s, acc@0.5s, yaw, off-road (shares), wiggle (mean, rad).
const std::vector<MetricInfo>& plausibility_metrics();
// The plausibility entries: the predictor's ("modes", "top_mode") and the truth's.
inline constexpr const char* kPlausibilityModes = "modes";
inline constexpr const char* kPlausibilityTopMode = "top_mode";
inline constexpr const char* kPlausibilityTruth = "truth";

struct RunSpec {
  std::string id;  // "<scenario>-<predictor>-s<seed>-x<scale>", also its folder under runs/
  std::string scenario;
  std::string sumocfg;
  int seed = 0;
  double scale = 1.0;
  std::string predictor;
};

// Every scenario x scale x seed x predictor, in that nesting order (manifest order inside).
std::vector<RunSpec> plan_runs(const SuiteManifest& m);

// Arguments of `lgt run` (without the program) that make one run write into `out_dir`,
// quietly, with `threads` LibTorch threads.
std::vector<std::string> run_arguments(const SuiteManifest& m, const RunSpec& r,
                                       const std::string& out_dir, int threads);

// Whether a run folder's metrics.json (parsed) is a finished run of `r` that a resumed
// suite can keep: complete (it has "overall" and is not "interrupted") and made with the
// same scenario file (its absolute path), seed, scale, predictor, end_s and
// predict_every_s (the manifest's, else lgt run's default of 1 s), and by the same
// `git_revision` when that is not empty. Anything else is run again.
bool is_finished_run(const nlohmann::json& metrics, const SuiteManifest& m, const RunSpec& r,
                     const std::string& git_revision);

struct RunOutcome {
  RunSpec spec;
  int exit_code = 0;       // of the `lgt run` process; != 0 (or a signal) = failed
  bool ok = false;         // exit 0 and a readable metrics.json
  nlohmann::json metrics;  // the run's metrics.json (null when it failed)
};

// summary.json for the outcomes (one per plan_runs entry, in any order).
nlohmann::json make_summary(const SuiteManifest& m, const std::vector<RunOutcome>& outcomes);

// summary.md: a table per scenario and overall (one column group per predictor), and with
// more than one scale the metric-versus-density tables.
std::string summary_markdown(const nlohmann::json& summary);

// The density plot (minFDE6 and MR6 vs scale, one line per predictor, pooled over
// scenarios) as PNG. Throws lgt::Error when the file cannot be written.
void write_density_plot(const nlohmann::json& summary, const std::string& png_path);

}  // namespace lgt::scenarios
