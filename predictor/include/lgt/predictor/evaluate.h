// Open-loop evaluation (`lgt eval`): LGT and the baselines on dataset shards, graded as the
// closed loop grades (AV2 metrics, plausibility, calibration), overall and by scenario,
// class and manoeuvre.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "lgt/predictor/dataset.h"
#include "lgt/sim/calibration.h"
#include "lgt/sim/metrics.h"
#include "lgt/sim/plausibility.h"

namespace lgt::predictor {

struct EvalOptions {
  std::vector<std::string> data;        // shards or folders of shards
  std::string model;                    // LGT checkpoint; "" = the shipped one
  std::vector<std::string> predictors;  // lgt, lane, cv (predictor_names())
  std::size_t max_samples = 0;          // 0 = all
  std::size_t every = 1;                // every n-th sample of each shard
  int threads = 1;                      // LibTorch threads
  double mode_nms_m = -1.0;             // < 0: the checkpoint's
  double mode_path_min_p = -1.0;        // < 0: the checkpoint's
  std::string mode_select;              // "": the checkpoint's
  double mode_miss_cost_m = -1.0;       // < 0: the checkpoint's
  double mode_min_gap_m = -1.0;         // < 0: the checkpoint's
  int mode_swaps = -1;                  // < 0: the checkpoint's
  double mode_refine_m = -1.0;          // < 0: the checkpoint's
  double mode_temperature = -1.0;       // <= 0: the checkpoint's
  bool keep_off_road_modes = false;     // LgtPredictorOptions::keep_off_road_modes
  std::string rule_leader_trend;        // LgtPredictorOptions::rule_leader_trend
  bool progress = true;                 // a progress line on stderr
  bool per_sample = false;              // keep a row per sample (EvalScores::sample_rows)
};

// What one predictor scored.
struct EvalScores {
  sim::MetricAccumulator overall;
  std::map<std::string, sim::MetricAccumulator> by_scenario, by_class, by_maneuver;
  // By how long the target had been seen at t0 (sim::HistoryBin's names).
  std::map<std::string, sim::MetricAccumulator> by_history;
  sim::RunPlausibility plausibility;
  std::map<std::string, sim::RunPlausibility> plausibility_by_scenario;
  sim::CalibrationAccumulator calibration;
  double seconds = 0.0;
  // With EvalOptions::per_sample: one CSV row per sample (kSampleCsvHeader's columns).
  std::vector<std::string> sample_rows;
};

// The columns of `lgt eval --samples-csv` (docs/formats.md, "Per-sample evaluation").
inline constexpr const char* kSampleCsvHeader =
    "predictor,scenario,seed,scale,time_s,vehicle_id,class,maneuver,speed_mps,lane_id,modes,"
    "min_ade6,min_fde6,brier_min_fde6,miss6,min_ade1,min_fde1,miss1,p_best,best_rank,"
    "best_along_m,best_across_m,top_along_m,top_across_m,modes_off_road,truth_off_road";

struct EvalReport {
  std::size_t samples = 0;
  std::string model;                    // the checkpoint used
  std::vector<std::string> predictors;  // in the order asked for
  std::map<std::string, EvalScores> scores;
};

// The manoeuvre of a sample from its true future alone (a shard records no lanes along the
// future): the heading over the future's last metre against the heading at t0, a turn
// beyond 45 degrees either way ("turn_left", "turn_right"), else "straight"; "stationary"
// when the vehicle moves less than 1 m.
std::string maneuver_of(const Sample& s);

// Reads the shards and grades every predictor on the same samples. Throws lgt::InputError
// for unreadable shards, no samples, an unknown predictor or a bad checkpoint.
EvalReport evaluate_open_loop(const EvalOptions& options);

// `lgt calibrate`: the temperature T of the lane decoder's mode probabilities (p ->
// p^(1/T), renormalised over the six modes; LgtModelOptions::mode_temperature) that gives
// the best mode, the min-FDE one, the highest mean log probability on the samples: the log
// score, a proper score (brier-minFDE6 is not: it only ever gains from a surer top mode).
struct TemperatureRow {
  double temperature = 1.0;
  double nll = 0.0;  // mean -ln p(best mode)
  // As sim::CalibrationSummary's fields of the same names.
  double ece = 0.0, top_ece = 0.0, top_mean_p = 0.0, top_best_freq = 0.0;
  double brier_min_fde6 = 0.0;  // minFDE6 + (1 - p(best mode))^2, averaged
};
struct TemperatureFit {
  std::size_t samples = 0;
  std::string model;                    // the checkpoint used
  double checkpoint_temperature = 1.0;  // what the checkpoint had (the fit starts from 1)
  std::vector<TemperatureRow> rows;     // the grid's temperatures (below), ascending
  std::size_t best = 0;                 // the row with the least nll (the first of equals)
};
// The grid: 0.30 to 3.00 in steps of 0.01.
inline constexpr double kTemperatureMin = 0.30, kTemperatureMax = 3.00, kTemperatureStep = 0.01;
// The fit on given forecasts: per sample its modes' probabilities (any scale, tempered
// as given), the index of its best mode and its minFDE6. Throws lgt::InputError when
// there are none or the sizes differ.
TemperatureFit fit_temperature(const std::vector<std::vector<double>>& probabilities,
                               const std::vector<int>& best_mode,
                               const std::vector<double>& min_fde6);
// Forecasts the samples of options.data (every, max_samples, threads, the mode options)
// with the checkpoint's decoding at temperature 1 and fits on them. Throws lgt::InputError
// as evaluate_open_loop does, and for a checkpoint whose decoder is not "lane".
TemperatureFit calibrate_temperature(const EvalOptions& options);

// {"predictors": {name: {"overall", "by_scenario", "by_class", "by_maneuver",
// "plausibility", "plausibility_by_scenario", "calibration", "seconds"}}} (docs/formats.md).
nlohmann::json to_json(const EvalReport& report);
// Every predictor's sample rows under kSampleCsvHeader, in the order of report.predictors.
std::string samples_csv(const EvalReport& report);
// The tables `lgt eval` prints: Table I columns, by scenario, by manoeuvre, plausibility,
// calibration. `data` names where the samples came from.
void print_eval_report(std::ostream& os, const EvalReport& report, const std::string& data);

}  // namespace lgt::predictor
