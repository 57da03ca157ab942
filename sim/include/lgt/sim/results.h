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
// {"t_s": [1, ..., 6], "count": [...], "min_ade6": [...], "min_fde6", "min_ade1",
//  "min_fde1"}: error against the horizon, null where no truth reaches that far.
nlohmann::json to_json(const HorizonSummary& h);
// {"count", "accel_share_10hz", "accel_share_2hz", "yaw_share", "off_road_count",
//  "off_road_share", "wiggle_count", "wiggle_mean_rad", "wiggle_median_rad"}; null where
// there is nothing to share over.
nlohmann::json to_json(const PlausibilitySummary& s);
// {"modes", "top_mode", "truth", "limits"} (docs/formats.md).
nlohmann::json plausibility_json(const RunPlausibility& p, const PlausibilityLimits& limits,
                                 bool from_t0_position);
// {"forecasts", "modes", "ece", "top_ece", "top_mean_p", "top_best_freq", "bins",
//  "top_bins"}; a bin is {"p_lo", "p_hi", "count", "mean_p", "best_freq"}.
nlohmann::json to_json(const CalibrationSummary& c);
// {"overall", "by_class", "by_maneuver", "unscorable", "plausibility", "calibration"};
// empty groups are left out.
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
// Plausibility: from each forecast's t0 position when tracks_csv (a run's tracks.csv) is
// given (a forecast whose vehicle it lacks at t0 is an error), else from the first point;
// off-road only with a lane graph.
// Throws lgt::InputError naming the file, the line and what is wrong.
struct ScoreFilesOptions {
  std::string tracks_csv;                       // "" = no t0 positions
  const maps::LaneGraph* lane_graph = nullptr;  // not owned
  PlausibilityLimits plausibility;
};
struct ExternalScoreResult {
  RunMetrics metrics;
  std::vector<GradedForecast> graded;
  std::size_t forecasts_without_truth = 0;
};
ExternalScoreResult score_files(const std::string& forecasts_csv, const std::string& truth_csv,
                                const ScoreFilesOptions& options = {});

// Prints the metric table (Table I columns), overall then per class and manoeuvre, then
// the plausibility table and the calibration line (when anything was graded).
void print_metric_table(std::ostream& os, const RunMetrics& m);
// The plausibility rows alone: all graded modes, the most probable mode, the truth.
void print_plausibility_table(std::ostream& os, const RunPlausibility& p);
// One line: ECE over all graded modes, and the most probable mode's mean p vs how often
// it is the best mode.
void print_calibration_line(std::ostream& os, const CalibrationSummary& c);

}  // namespace lgt::sim
