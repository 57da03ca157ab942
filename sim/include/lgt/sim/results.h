// Run results on disk (docs/formats.md): metrics.json and the CSV files of a run folder.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "lgt/sim/scorer.h"

namespace lgt::sim {

// {"count", "b_min_fde6", "min_ade6", ...} of one summary.
nlohmann::json to_json(const MetricSummary& m);
// {"overall", "by_class", "by_maneuver", "unscorable"}; empty groups are left out.
nlohmann::json to_json(const RunMetrics& m);

// CSV headers and rows, exactly as docs/formats.md describes.
void write_graded_header(std::ostream& os);
void write_graded_row(std::ostream& os, const GradedForecast& g);
void write_forecast_header(std::ostream& os);
void write_forecast_rows(std::ostream& os, const std::string& scenario_id, const Forecast& f);
void write_truth_header(std::ostream& os);
void write_truth_row(std::ostream& os, const GradedForecast& g);
void write_tracks_header(std::ostream& os);
void write_tracks_rows(std::ostream& os, const SceneSnapshot& s);

// Grades forecasts.csv against truth.csv (as `lgt score` does). Rows of forecasts without
// truth are counted as unscorable (run_ended); truth without forecasts is an error.
// Throws lgt::InputError naming the file, the line and what is wrong.
struct ExternalScoreResult {
  RunMetrics metrics;
  std::vector<GradedForecast> graded;
  std::size_t forecasts_without_truth = 0;
};
ExternalScoreResult score_files(const std::string& forecasts_csv, const std::string& truth_csv);

// Prints the metric table (Table I columns), overall then per class and manoeuvre.
void print_metric_table(std::ostream& os, const RunMetrics& m);

}  // namespace lgt::sim
