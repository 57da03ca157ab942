#include "lgt/predictor/evaluate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "lgt/core/error.h"
#include "lgt/core/progress.h"
#include "lgt/maps/builder.h"
#include "lgt/predictor/factory.h"
#include "lgt/predictor/lgt_options.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/predictor.h"
#include "lgt/sim/results.h"
#include "lgt/sim/scorer.h"

namespace lgt::predictor {
namespace {

namespace fs = std::filesystem;

// Lane graphs by network file, each built once, with a plausibility checker on each. The
// baselines need the graph; for the off-road check a network file that is gone only means
// that check is skipped (noted once).
class Networks {
 public:
  struct Network {
    std::optional<maps::LaneGraph> graph;
    std::optional<sim::PlausibilityChecker> checker;
  };
  const Network& find(const std::string& net_file, bool graph_required) {
    auto it = networks_.find(net_file);
    if (it != networks_.end() && (it->second.graph || !graph_required)) return it->second;
    Network& n = networks_[net_file];
    if (graph_required || fs::exists(net_file)) {
      n.graph = maps::build_lane_graph(net_file);
    } else {
      std::fprintf(stderr, "lgt eval: note: %s is gone; no off-road check for its samples\n",
                   net_file.c_str());
    }
    n.checker.emplace(sim::PlausibilityLimits{}, n.graph ? &*n.graph : nullptr);
    return n;
  }

 private:
  std::map<std::string, Network> networks_;  // nodes stay put: checkers point at graphs
};

// A mode's final error against the truth's end, along the truth's direction over its last
// metre (positive: the mode ends ahead, too fast) and across it (positive: to its left); in
// the target frame at t0 when the truth moves less than a metre.
std::pair<double, double> end_error(const std::vector<Eigen::Vector2d>& mode,
                                    const std::vector<Eigen::Vector2d>& truth, double heading) {
  const Eigen::Vector2d& end = truth.back();
  Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  for (auto it = truth.rbegin(); it != truth.rend(); ++it) {
    if ((end - *it).norm() >= 1.0) {
      dir = (end - *it).normalized();
      break;
    }
  }
  const Eigen::Vector2d e = mode.back() - end;
  return {e.dot(dir), dir.x() * e.y() - dir.y() * e.x()};
}

// One row of --samples-csv (kSampleCsvHeader).
std::string sample_row(const std::string& predictor, const Sample& s,
                       const std::vector<std::vector<Eigen::Vector2d>>& modes,
                       const std::vector<double>& probabilities,
                       const std::vector<Eigen::Vector2d>& truth, const sim::ForecastScore& sc,
                       const sim::ForecastPlausibility& p) {
  const auto ranked = sim::ranked_modes(probabilities, sim::kGradedModes);
  int best_rank = -1;
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    if (ranked[k] == sc.best_mode) best_rank = static_cast<int>(k) + 1;
  }
  const double heading = s.features.heading_rad;
  const auto best = end_error(modes.at(static_cast<std::size_t>(sc.best_mode)), truth, heading);
  const auto top = end_error(modes.at(static_cast<std::size_t>(ranked.front())), truth, heading);
  int off = 0;
  for (const auto& m : p.modes) off += m.off_road_checked && m.off_road ? 1 : 0;
  const char* truth_off = !p.truth.off_road_checked ? "" : p.truth.off_road ? "1" : "0";
  char num[64];
  std::snprintf(num, sizeof(num), ",%g,%.1f,", s.meta.scale, s.meta.time_s);
  std::string row = predictor + "," + s.meta.scenario + "," + std::to_string(s.meta.seed) + num +
                    s.meta.vehicle_id + "," + sim::to_string(s.meta.cls) + "," + maneuver_of(s);
  std::snprintf(num, sizeof(num), ",%.3f,", s.meta.speed_mps);
  row += num + s.meta.lane_id + ",";
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "%zu,%.4f,%.4f,%.4f,%d,%.4f,%.4f,%d,%.4f,%d,%.3f,%.3f,%.3f,%.3f,%d,%s\n",
                ranked.size(), sc.min_ade6, sc.min_fde6, sc.brier_min_fde6, sc.miss6 ? 1 : 0,
                sc.min_ade1, sc.min_fde1, sc.miss1 ? 1 : 0, sc.p_best, best_rank, best.first,
                best.second, top.first, top.second, off, truth_off);
  return row + buf;
}

// How long the target had been seen at t0: its observed history steps, as lgt run bins them.
sim::HistoryBin history_of(const Sample& s) {
  const auto& f = s.features;
  std::size_t observed = 0;
  for (int t = 0; t < f.history_steps; ++t) {
    if (f.agent(0, t, AgentFeature::kObserved) > 0.5f) ++observed;
  }
  return sim::history_bin(observed, static_cast<std::size_t>(f.history_steps), 0.1);
}

// Grades one forecast of a sample: AV2 metrics, plausibility from the sample's t0 position
// (off-road when the checker has the lane graph), calibration.
void add(EvalScores& r, const std::string& predictor, bool per_sample, const Sample& s,
         const std::vector<std::vector<Eigen::Vector2d>>& modes,
         const std::vector<double>& probabilities, const std::vector<Eigen::Vector2d>& truth,
         const sim::PlausibilityChecker& checker) {
  const sim::ForecastScore sc = sim::score_forecast(modes, probabilities, truth);
  r.overall.add(sc);
  r.by_scenario[s.meta.scenario].add(sc);
  r.by_class[sim::to_string(s.meta.cls)].add(sc);
  r.by_maneuver[maneuver_of(s)].add(sc);
  r.by_history[sim::to_string(history_of(s))].add(sc);
  const auto p =
      sim::check_forecast(checker, s.features.origin_m, modes, probabilities, truth, s.meta.cls,
                          sim::VehicleBody{s.meta.length_m, s.features.heading_rad});
  r.plausibility.add(p);
  r.plausibility_by_scenario[s.meta.scenario].add(p);
  r.calibration.add(probabilities, sc.best_mode);
  if (per_sample) {
    r.sample_rows.push_back(sample_row(predictor, s, modes, probabilities, truth, sc, p));
  }
}

// LGT drops modes off the road (LgtForecaster::forecast); a TorchScript module chooses its own.
std::vector<Forecast> forecast_on_roads(LgtForecaster& fc,
                                        const std::vector<const SceneFeatures*>& scenes,
                                        const std::vector<const sim::PlausibilityChecker*>& roads) {
  return fc.forecast(scenes, roads);
}
std::vector<Forecast> forecast_on_roads(TorchScriptForecaster& fc,
                                        const std::vector<const SceneFeatures*>& scenes,
                                        const std::vector<const sim::PlausibilityChecker*>&) {
  return fc.forecast(scenes);
}

// Forecasts every sample from its own prebuilt features in batches of 256 (the LGT network,
// a TorchScript module) and hands each forecast to on_forecast(sample, forecast, its road
// check); `label` names the predictor in the progress line.
template <typename Forecaster, typename OnForecast>
void forecast_batched(Forecaster& fc, const std::string& label, const std::vector<Sample>& samples,
                      Networks& networks, core::Progress& progress, OnForecast&& on_forecast) {
  constexpr std::size_t kBatch = 256;
  for (std::size_t start = 0; start < samples.size(); start += kBatch) {
    std::vector<const SceneFeatures*> scenes;
    const std::size_t end = std::min(samples.size(), start + kBatch);
    std::vector<const sim::PlausibilityChecker*> roads;
    for (std::size_t i = start; i < end; ++i) {
      scenes.push_back(&samples[i].features);
      roads.push_back(&*networks.find(samples[i].meta.net_file, false).checker);
    }
    const auto out = forecast_on_roads(fc, scenes, roads);
    for (std::size_t i = start; i < end; ++i) {
      on_forecast(samples[i], out[i - start], *roads[i - start]);
    }
    progress.update(double(end) / samples.size(), label + " " + std::to_string(end) + " samples");
  }
}

// forecast_batched, each forecast graded.
template <typename Forecaster>
void grade_batched(EvalScores& r, Forecaster& fc, const std::string& label, bool per_sample,
                   const std::vector<Sample>& samples, Networks& networks,
                   core::Progress& progress) {
  forecast_batched(fc, label, samples, networks, progress,
                   [&](const Sample& s, const Forecast& f, const sim::PlausibilityChecker& road) {
                     add(r, label, per_sample, s, f.modes, f.probabilities, truth_world(s), road);
                   });
}

// The LGT forecaster's options as `lgt eval`'s (and `lgt calibrate`'s) command line sets them.
LgtPredictorOptions lgt_options_of(const EvalOptions& o) {
  LgtPredictorOptions po;
  po.threads = o.threads;
  po.mode_nms_m = o.mode_nms_m;
  po.mode_path_min_p = o.mode_path_min_p;
  po.mode_select = o.mode_select;
  po.mode_miss_cost_m = o.mode_miss_cost_m;
  po.mode_min_gap_m = o.mode_min_gap_m;
  po.mode_swaps = o.mode_swaps;
  po.mode_refine_m = o.mode_refine_m;
  po.mode_temperature = o.mode_temperature;
  po.keep_off_road_modes = o.keep_off_road_modes;
  po.rule_leader_trend = o.rule_leader_trend;
  return po;
}

void grade_lgt(EvalScores& r, const std::vector<Sample>& samples, const EvalOptions& o,
               const std::string& model, Networks& networks, core::Progress& progress) {
  LgtForecaster fc(model, lgt_options_of(o));
  grade_batched(r, fc, "lgt", o.per_sample, samples, networks, progress);
}

// A TorchScript module (-p torchscript:FILE) gets each sample's own features, as LGT does.
void grade_torchscript(EvalScores& r, const std::string& name, const std::vector<Sample>& samples,
                       const EvalOptions& o, Networks& networks, core::Progress& progress) {
  TorchScriptForecaster fc(name.substr(name.find(':') + 1), o.threads);
  grade_batched(r, fc, name, o.per_sample, samples, networks, progress);
}

// A baseline sees the scene rebuilt from the sample and the scenario's lane graph.
void grade_baseline(EvalScores& r, const std::string& name, bool per_sample,
                    const std::vector<Sample>& samples, Networks& networks,
                    core::Progress& progress) {
  std::unique_ptr<Predictor> p;
  if (name == "cv") {
    p = make_constant_velocity();
  } else if (name == "lane") {
    p = make_lane_following();
  } else {
    throw InputError("eval: unknown predictor '" + name +
                     "' (choose lgt, lane, cv or torchscript:FILE.pt)");
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& s = samples[i];
    const auto& net = networks.find(s.meta.net_file, true);
    const auto scene = reconstruct_scene(s);
    PredictionRequest req;
    req.snapshot = &scene.snapshot;
    req.history = &scene.history;
    req.graph = &*net.graph;
    req.targets = {s.meta.vehicle_id};
    const auto out = p->predict(req);
    add(r, name, per_sample, s, out.at(0).modes, out.at(0).probabilities, scene.truth_world,
        *net.checker);
    if (i % 500 == 0) {
      progress.update(double(i) / samples.size(), name + " " + std::to_string(i) + " samples");
    }
  }
}

// printf into a stream.
void say(std::ostream& os, const char* format, ...) __attribute__((format(printf, 2, 3)));
void say(std::ostream& os, const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  os << buf;
}

void print_plausibility_row(std::ostream& os, const std::string& name,
                            const sim::PlausibilitySummary& s) {
  const auto pct = [](std::optional<double> v) {
    char buf[16] = "-";
    if (v) std::snprintf(buf, sizeof(buf), "%.1f%%", 100.0 * *v);
    return std::string(buf);
  };
  const auto rad = [](std::optional<double> v) {
    char buf[16] = "-";
    if (v) std::snprintf(buf, sizeof(buf), "%.3f", *v);
    return std::string(buf);
  };
  say(os, "| %-10s | %8zu | %8s | %8s | %6s | %8s | %11s | %6s |\n", name.c_str(), s.count,
      pct(s.accel_10hz).c_str(), pct(s.accel_2hz).c_str(), pct(s.yaw).c_str(),
      pct(s.off_road).c_str(), rad(s.wiggle_mean_rad).c_str(), rad(s.wiggle_median_rad).c_str());
}

}  // namespace

std::string maneuver_of(const Sample& s) {
  const int h = s.horizon_steps();
  if (h < 2) return "stationary";
  const auto point = [&](int k) {  // the future's k-th point (k = -1: the origin, t0)
    if (k < 0) return Eigen::Vector2d(Eigen::Vector2d::Zero());
    const auto i = 2 * static_cast<std::size_t>(k);
    return Eigen::Vector2d(s.future[i], s.future[i + 1]);
  };
  const Eigen::Vector2d end = point(h - 1);
  for (int k = h - 2; k >= -1; --k) {
    const Eigen::Vector2d d = end - point(k);
    if (d.norm() < 1.0) continue;
    constexpr double kTurnRad = 45.0 * M_PI / 180.0;
    const double turn = std::atan2(d.y(), d.x());
    return turn > kTurnRad ? "turn_left" : turn < -kTurnRad ? "turn_right" : "straight";
  }
  return "stationary";
}

namespace {

// The samples of o.data: every o.every-th of each shard, at most o.max_samples.
std::vector<Sample> load_eval_samples(const EvalOptions& o, const char* command) {
  std::vector<Sample> samples;
  for (const auto& d : o.data) {
    for (const auto& shard : find_shards(d)) {
      auto part = read_shard(shard);
      for (std::size_t i = 0; i < part.size(); i += std::max<std::size_t>(1, o.every)) {
        if (o.max_samples > 0 && samples.size() >= o.max_samples) break;
        samples.push_back(std::move(part[i]));
      }
    }
  }
  if (samples.empty()) throw InputError(std::string(command) + ": the shards hold no samples");
  return samples;
}

}  // namespace

EvalReport evaluate_open_loop(const EvalOptions& o) {
  const std::vector<Sample> samples = load_eval_samples(o, "eval");
  EvalReport report;
  report.samples = samples.size();
  report.model = o.model.empty() ? default_model_path() : o.model;
  report.predictors = o.predictors;
  Networks networks;
  for (const auto& name : o.predictors) {
    EvalScores& r = report.scores[name];
    const auto t0 = std::chrono::steady_clock::now();
    core::Progress progress(o.progress);
    if (name == "lgt") {
      grade_lgt(r, samples, o, report.model, networks, progress);
    } else if (name.rfind("torchscript:", 0) == 0) {
      const std::string path = name.substr(12);
      if (!fs::is_regular_file(path)) throw InputError(path + ": TorchScript module not found");
      grade_torchscript(r, name, samples, o, networks, progress);
    } else {
      grade_baseline(r, name, o.per_sample, samples, networks, progress);
    }
    progress.done();
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return report;
}

std::string samples_csv(const EvalReport& report) {
  std::string out = std::string(kSampleCsvHeader) + "\n";
  for (const auto& name : report.predictors) {
    for (const auto& row : report.scores.at(name).sample_rows) out += row;
  }
  return out;
}

nlohmann::json to_json(const EvalReport& report) {
  nlohmann::json j;
  for (const auto& name : report.predictors) {
    const auto& r = report.scores.at(name);
    nlohmann::json pj;
    pj["overall"] = sim::to_json(r.overall.summary());
    for (const auto& [k, v] : r.by_scenario) pj["by_scenario"][k] = sim::to_json(v.summary());
    for (const auto& [k, v] : r.by_class) pj["by_class"][k] = sim::to_json(v.summary());
    for (const auto& [k, v] : r.by_maneuver) pj["by_maneuver"][k] = sim::to_json(v.summary());
    for (const auto& [k, v] : r.by_history) pj["by_history"][k] = sim::to_json(v.summary());
    pj["plausibility"] = sim::plausibility_json(r.plausibility, {}, true);
    for (const auto& [k, v] : r.plausibility_by_scenario) {
      auto e = sim::plausibility_json(v, {}, true);
      e.erase("limits");
      pj["plausibility_by_scenario"][k] = e;
    }
    pj["calibration"] = sim::to_json(r.calibration.summary());
    pj["seconds"] = r.seconds;
    j["predictors"][name] = pj;
  }
  return j;
}

void print_eval_report(std::ostream& os, const EvalReport& report, const std::string& data) {
  const auto& names = report.predictors;
  say(os, "lgt eval: %zu held-out samples (%s), model %s\n", report.samples, data.c_str(),
      report.model.c_str());
  os << "| predictor  |  samples | b-minFDE6 | minADE6 | minFDE6 |   MR6 | minADE1 | minFDE1 |   "
        "MR1 |\n"
        "|------------|---------:|----------:|--------:|--------:|------:|--------:|--------:|---"
        "---:|\n";
  for (const auto& name : names) {
    const auto m = report.scores.at(name).overall.summary();
    say(os, "| %-10s | %8zu | %9.3f | %7.3f | %7.3f | %5.3f | %7.3f | %7.3f | %5.3f |\n",
        name.c_str(), m.count, m.b_min_fde6, m.min_ade6, m.min_fde6, m.mr6, m.min_ade1, m.min_fde1,
        m.mr1);
  }
  os << "\nby scenario (minFDE6 / minFDE1 / MR6):\n";
  for (const auto& name : names) {
    for (const auto& [scn, acc] : report.scores.at(name).by_scenario) {
      const auto m = acc.summary();
      say(os, "  %-6s %-20s n=%6zu  %.3f / %.3f / %.3f\n", name.c_str(), scn.c_str(), m.count,
          m.min_fde6, m.min_fde1, m.mr6);
    }
  }
  os << "\nby manoeuvre, from the true future's heading change (> 45 degrees = a turn; "
        "minFDE6 / b-minFDE6 / minFDE1 / MR6 / MR1):\n";
  for (const auto& name : names) {
    for (const auto& [turn, acc] : report.scores.at(name).by_maneuver) {
      const auto m = acc.summary();
      say(os, "  %-6s %-12s n=%6zu  %.3f / %.3f / %.3f / %.3f / %.3f\n", name.c_str(), turn.c_str(),
          m.count, m.min_fde6, m.b_min_fde6, m.min_fde1, m.mr6, m.mr1);
    }
  }
  os << "\nby how long the vehicle had been seen at t0 (minFDE6 / b-minFDE6 / minFDE1 / MR6 / "
        "MR1):\n";
  for (const auto& name : names) {
    const auto& groups = report.scores.at(name).by_history;
    for (int h = 0; h < sim::kNumHistoryBins; ++h) {
      const auto it = groups.find(sim::to_string(static_cast<sim::HistoryBin>(h)));
      if (it == groups.end()) continue;
      const auto m = it->second.summary();
      say(os, "  %-6s %-12s n=%6zu  %.3f / %.3f / %.3f / %.3f / %.3f\n", name.c_str(),
          it->first.c_str(), m.count, m.min_fde6, m.b_min_fde6, m.min_fde1, m.mr6, m.mr1);
    }
  }
  // All graded modes and the most probable mode of each predictor, then the truth of the
  // same samples (the same for every predictor: printed once).
  os << "\nplausibility (share of trajectories over a limit, docs/formats.md; all = the graded "
        "modes, top = the most probable; truth = the samples' real futures):\n"
        "| trajectory |    count | acc@0.1s | acc@0.5s |    yaw | off-road | wiggle mean | "
        "median |\n"
        "|------------|---------:|---------:|---------:|-------:|---------:|------------:|------"
        "-:|\n";
  for (const auto& name : names) {
    const auto& p = report.scores.at(name).plausibility;
    print_plausibility_row(os, name + " all", p.modes.summary());
    print_plausibility_row(os, name + " top", p.top_mode.summary());
  }
  if (!names.empty()) {
    print_plausibility_row(os, "truth",
                           report.scores.at(names.front()).plausibility.truth.summary());
  }
  // ECE and the reliability bins (mean p -> fraction best, count) of each predictor.
  os << "\ncalibration (the graded modes binned by probability: mean p -> fraction that is the "
        "min-FDE mode, count):\n";
  for (const auto& name : names) {
    const auto c = report.scores.at(name).calibration.summary();
    say(os, "  %-6s ECE %.3f; most probable mode: mean p %.3f, best %.3f of the time (ECE %.3f)\n",
        name.c_str(), c.ece, c.top_mean_p, c.top_best_freq, c.top_ece);
    std::string bins;
    for (int b = 0; b < sim::kCalibrationBins; ++b) {
      if (c.bins[b].count == 0) continue;
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%s%.2f->%.2f (%zu)", bins.empty() ? "" : " | ",
                    c.bins[b].mean_p, c.bins[b].best_freq, c.bins[b].count);
      bins += buf;
    }
    os << "         " << bins << "\n";
  }
}

TemperatureFit fit_temperature(const std::vector<std::vector<double>>& probabilities,
                               const std::vector<int>& best_mode,
                               const std::vector<double>& min_fde6) {
  const std::size_t n = probabilities.size();
  if (n == 0) throw InputError("calibrate: no forecasts to fit the temperature on");
  if (best_mode.size() != n || min_fde6.size() != n) {
    throw InputError("calibrate: " + std::to_string(n) + " forecasts but " +
                     std::to_string(best_mode.size()) + " best modes and " +
                     std::to_string(min_fde6.size()) + " minFDE6 values");
  }
  TemperatureFit fit;
  fit.samples = n;
  const int steps =
      static_cast<int>(std::lround((kTemperatureMax - kTemperatureMin) / kTemperatureStep));
  std::vector<double> tempered;
  for (int k = 0; k <= steps; ++k) {
    TemperatureRow row;
    row.temperature = kTemperatureMin + k * kTemperatureStep;
    sim::CalibrationAccumulator cal;
    double nll = 0.0, brier = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& p = probabilities[i];
      double total = 0.0;
      for (const double v : p) total += v;
      tempered = p;
      temper_probabilities(tempered, total, row.temperature);
      const int b = best_mode[i];
      if (b < 0 || static_cast<std::size_t>(b) >= p.size()) {
        throw InputError("calibrate: forecast " + std::to_string(i) + " has best mode " +
                         std::to_string(b) + " of " + std::to_string(p.size()));
      }
      const double pb = tempered[static_cast<std::size_t>(b)];
      nll -= std::log(std::max(1e-12, pb));
      brier += min_fde6[i] + (1.0 - pb) * (1.0 - pb);
      cal.add(tempered, b);
    }
    row.nll = nll / double(n);
    row.brier_min_fde6 = brier / double(n);
    const auto c = cal.summary();
    row.ece = c.ece;
    row.top_ece = c.top_ece;
    row.top_mean_p = c.top_mean_p;
    row.top_best_freq = c.top_best_freq;
    if (fit.rows.empty() || row.nll < fit.rows[fit.best].nll) fit.best = fit.rows.size();
    fit.rows.push_back(row);
  }
  return fit;
}

TemperatureFit calibrate_temperature(const EvalOptions& o) {
  LgtPredictorOptions po = lgt_options_of(o);
  po.mode_temperature = 1.0;  // the fit starts from the owned masses
  const std::string model = o.model.empty() ? default_model_path() : o.model;
  LgtForecaster fc(model, po);
  if (fc.model_options().decoder != "lane") {
    throw InputError("calibrate: " + model + " has the '" + fc.model_options().decoder +
                     "' decoder; only the lane decoder's probabilities take a temperature");
  }
  const double checkpoint_temperature = LgtForecaster(model, {}).model_options().mode_temperature;
  const std::vector<Sample> samples = load_eval_samples(o, "calibrate");
  Networks networks;
  core::Progress progress(o.progress);
  std::vector<std::vector<double>> probabilities;
  std::vector<int> best;
  std::vector<double> min_fde6;
  forecast_batched(fc, "lgt", samples, networks, progress,
                   [&](const Sample& s, const Forecast& f, const sim::PlausibilityChecker&) {
                     const auto sc = sim::score_forecast(f.modes, f.probabilities, truth_world(s));
                     probabilities.push_back(f.probabilities);
                     best.push_back(sc.best_mode);
                     min_fde6.push_back(sc.min_fde6);
                   });
  progress.done();
  TemperatureFit fit = fit_temperature(probabilities, best, min_fde6);
  fit.model = model;
  fit.checkpoint_temperature = checkpoint_temperature;
  return fit;
}

}  // namespace lgt::predictor
