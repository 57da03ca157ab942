// lgt eval: open-loop metrics of LGT and the physics baselines on held-out dataset shards.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "lgt/core/metric_keys.h"
#include "lgt/core/progress.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/dataset.h"
#include "lgt/predictor/factory.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/predictor.h"
#include "lgt/sim/metrics.h"
#include "lgt/sim/results.h"
#include "run_common.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

struct EvalArgs {
  std::vector<std::string> data{"data/lgt/test"};
  std::string model;  // "" = shipped
  std::vector<std::string> predictors = predictor::predictor_names();
  std::string json_out;
  std::size_t max_samples = 0;
  std::size_t every = 1;
  int threads = 1;
  bool quiet = false;
  double mode_nms_m = -1.0;       // < 0: the checkpoint's
  double mode_path_min_p = -1.0;  // < 0: the checkpoint's
};

nlohmann::json summary_json(const sim::MetricSummary& m) {
  namespace k = core::metric;
  return {{"count", m.count},
          {k::kBMinFde6.key, m.b_min_fde6},
          {k::kMinAde6.key, m.min_ade6},
          {k::kMinFde6.key, m.min_fde6},
          {k::kMr6.key, m.mr6},
          {k::kMinAde1.key, m.min_ade1},
          {k::kMinFde1.key, m.min_fde1},
          {k::kMr1.key, m.mr1}};
}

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

// The manoeuvre of a sample, from its true future alone (a shard records no lanes along
// the future): the heading at the end, taken over the last metre travelled, against the
// heading at t0 (+x of the target frame); a turn beyond 45 degrees either way, as the
// scorer's closed-loop classes; "stationary" when the vehicle moves less than 1 m.
std::string turn_class(const predictor::Sample& s) {
  const int h = s.horizon_steps();
  if (h < 2) return "stationary";
  const auto point = [&](int k) {  // the future's k-th point (k = -1: the origin, t0)
    if (k < 0) return Eigen::Vector2d(Eigen::Vector2d::Zero());
    const auto i = 2 * static_cast<std::size_t>(k);
    return Eigen::Vector2d(s.future[i], s.future[i + 1]);
  };
  const Eigen::Vector2d end = point(h - 1);
  for (int k = h - 2; k >= -1; --k) {
    const Eigen::Vector2d p = point(k);
    const Eigen::Vector2d d = end - p;
    if (d.norm() < 1.0) continue;
    constexpr double kTurnRad = 45.0 * 3.14159265358979323846 / 180.0;
    const double turn = std::atan2(d.y(), d.x());
    return turn > kTurnRad ? "turn_left" : turn < -kTurnRad ? "turn_right" : "straight";
  }
  return "stationary";
}

struct Scores {
  sim::MetricAccumulator overall;
  std::map<std::string, sim::MetricAccumulator> by_scenario, by_class, by_turn;
  sim::RunPlausibility plausibility;
  std::map<std::string, sim::RunPlausibility> plausibility_by_scenario;
  sim::CalibrationAccumulator calibration;
  double seconds = 0.0;
  // Grades one forecast of a sample: AV2 metrics, plausibility from the sample's t0
  // position (off-road when the checker has the lane graph), calibration.
  void add(const predictor::Sample& s, const std::vector<std::vector<Eigen::Vector2d>>& modes,
           const std::vector<double>& probabilities, const std::vector<Eigen::Vector2d>& truth,
           const sim::PlausibilityChecker& checker) {
    const sim::ForecastScore sc = sim::score_forecast(modes, probabilities, truth);
    overall.add(sc);
    by_scenario[s.meta.scenario].add(sc);
    by_class[sim::to_string(s.meta.cls)].add(sc);
    by_turn[turn_class(s)].add(sc);
    const auto p =
        sim::check_forecast(checker, s.features.origin_m, modes, probabilities, truth, s.meta.cls);
    plausibility.add(p);
    plausibility_by_scenario[s.meta.scenario].add(p);
    calibration.add(probabilities, sc.best_mode);
  }
};

void print_row(const std::string& name, const sim::MetricSummary& m) {
  std::printf("| %-10s | %8zu | %9.3f | %7.3f | %7.3f | %5.3f | %7.3f | %7.3f | %5.3f |\n",
              name.c_str(), m.count, m.b_min_fde6, m.min_ade6, m.min_fde6, m.mr6, m.min_ade1,
              m.min_fde1, m.mr1);
}

void print_plausibility_row(const std::string& name, const sim::PlausibilitySummary& s) {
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
  std::printf("| %-10s | %8zu | %8s | %8s | %6s | %8s | %11s | %6s |\n", name.c_str(), s.count,
              pct(s.accel_10hz).c_str(), pct(s.accel_2hz).c_str(), pct(s.yaw).c_str(),
              pct(s.off_road).c_str(), rad(s.wiggle_mean_rad).c_str(),
              rad(s.wiggle_median_rad).c_str());
}

// All graded modes and the most probable mode of each predictor, then the truth of the
// same samples (the same for every predictor: printed once).
void print_plausibility(const std::vector<std::string>& predictors,
                        std::map<std::string, Scores>& results) {
  std::printf(
      "\nplausibility (share of trajectories over a limit, docs/formats.md; all = the graded "
      "modes, top = the most probable; truth = the samples' real futures):\n");
  std::printf(
      "| trajectory |    count | acc@0.1s | acc@0.5s |    yaw | off-road | wiggle mean | median "
      "|\n");
  std::printf(
      "|------------|---------:|---------:|---------:|-------:|---------:|------------:|-------:"
      "|\n");
  for (const auto& name : predictors) {
    print_plausibility_row(name + " all", results[name].plausibility.modes.summary());
    print_plausibility_row(name + " top", results[name].plausibility.top_mode.summary());
  }
  print_plausibility_row("truth", results[predictors.front()].plausibility.truth.summary());
}

// ECE and the reliability bins (mean p -> fraction best, count) of each predictor.
void print_calibration(const std::vector<std::string>& predictors,
                       std::map<std::string, Scores>& results) {
  std::printf(
      "\ncalibration (the graded modes binned by probability: mean p -> fraction that is the "
      "min-FDE mode, count):\n");
  for (const auto& name : predictors) {
    const auto c = results[name].calibration.summary();
    std::printf(
        "  %-6s ECE %.3f; most probable mode: mean p %.3f, best %.3f of the time (ECE %.3f)\n",
        name.c_str(), c.ece, c.top_mean_p, c.top_best_freq, c.top_ece);
    std::string bins;
    for (int b = 0; b < sim::kCalibrationBins; ++b) {
      if (c.bins[b].count == 0) continue;
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%s%.2f->%.2f (%zu)", bins.empty() ? "" : " | ",
                    c.bins[b].mean_p, c.bins[b].best_freq, c.bins[b].count);
      bins += buf;
    }
    std::printf("         %s\n", bins.c_str());
  }
}

int run(const EvalArgs& a) {
  std::vector<predictor::Sample> samples;
  for (const auto& d : a.data) {
    for (const auto& shard : predictor::find_shards(d)) {
      auto part = predictor::read_shard(shard);
      for (std::size_t i = 0; i < part.size(); i += std::max<std::size_t>(1, a.every)) {
        if (a.max_samples > 0 && samples.size() >= a.max_samples) break;
        samples.push_back(std::move(part[i]));
      }
    }
  }
  if (samples.empty()) throw InputError("eval: the shards hold no samples");
  const std::string model = a.model.empty() ? predictor::default_model_path() : a.model;
  std::map<std::string, Scores> results;
  Networks networks;
  for (const auto& name : a.predictors) {
    Scores& sc = results[name];
    const auto t0 = std::chrono::steady_clock::now();
    core::Progress progress(!a.quiet);
    if (name == "lgt") {
      predictor::LgtPredictorOptions po;
      po.threads = a.threads;
      po.mode_nms_m = a.mode_nms_m;
      po.mode_path_min_p = a.mode_path_min_p;
      predictor::LgtForecaster fc(model, po);
      const std::size_t batch = 256;
      for (std::size_t start = 0; start < samples.size(); start += batch) {
        std::vector<const predictor::SceneFeatures*> scenes;
        const std::size_t end = std::min(samples.size(), start + batch);
        for (std::size_t i = start; i < end; ++i) scenes.push_back(&samples[i].features);
        const auto out = fc.forecast(scenes);
        for (std::size_t i = start; i < end; ++i) {
          const auto& f = out[i - start];
          sc.add(samples[i], f.modes, f.probabilities, predictor::truth_world(samples[i]),
                 *networks.find(samples[i].meta.net_file, false).checker);
        }
        progress.update(double(end) / samples.size(), "lgt " + std::to_string(end) + " samples");
      }
    } else {
      std::unique_ptr<predictor::Predictor> p;
      if (name == "cv") {
        p = predictor::make_constant_velocity();
      } else if (name == "lane") {
        p = predictor::make_lane_following();
      } else {
        throw InputError("eval: unknown predictor '" + name + "' (choose lgt, lane, cv)");
      }
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const auto& s = samples[i];
        const auto& net = networks.find(s.meta.net_file, true);
        const auto scene = predictor::reconstruct_scene(s);
        predictor::PredictionRequest req;
        req.snapshot = &scene.snapshot;
        req.history = &scene.history;
        req.graph = &*net.graph;
        req.targets = {s.meta.vehicle_id};
        const auto out = p->predict(req);
        sc.add(s, out.at(0).modes, out.at(0).probabilities, scene.truth_world, *net.checker);
        if (i % 500 == 0) {
          progress.update(double(i) / samples.size(), name + " " + std::to_string(i) + " samples");
        }
      }
    }
    progress.done();
    sc.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  std::printf("lgt eval: %zu held-out samples (%s), model %s\n", samples.size(),
              a.data.front().c_str(), model.c_str());
  std::printf(
      "| predictor  |  samples | b-minFDE6 | minADE6 | minFDE6 |   MR6 | minADE1 | minFDE1 |   MR1 "
      "|\n");
  std::printf(
      "|------------|---------:|----------:|--------:|--------:|------:|--------:|--------:|------:"
      "|\n");
  for (const auto& name : a.predictors) print_row(name, results[name].overall.summary());
  std::printf("\nby scenario (minFDE6 / minFDE1 / MR6):\n");
  for (const auto& name : a.predictors) {
    for (const auto& [scn, acc] : results[name].by_scenario) {
      const auto m = acc.summary();
      std::printf("  %-6s %-20s n=%6zu  %.3f / %.3f / %.3f\n", name.c_str(), scn.c_str(), m.count,
                  m.min_fde6, m.min_fde1, m.mr6);
    }
  }
  std::printf(
      "\nby manoeuvre, from the true future's heading change (> 45 degrees = a turn; "
      "minFDE6 / b-minFDE6 / minFDE1 / MR6 / MR1):\n");
  for (const auto& name : a.predictors) {
    for (const auto& [turn, acc] : results[name].by_turn) {
      const auto m = acc.summary();
      std::printf("  %-6s %-12s n=%6zu  %.3f / %.3f / %.3f / %.3f / %.3f\n", name.c_str(),
                  turn.c_str(), m.count, m.min_fde6, m.b_min_fde6, m.min_fde1, m.mr6, m.mr1);
    }
  }
  print_plausibility(a.predictors, results);
  print_calibration(a.predictors, results);
  if (!a.json_out.empty()) {
    nlohmann::json j;
    j["manifest"] = base_manifest("eval");
    j["manifest"]["model"] = model;
    j["manifest"]["data"] = a.data;
    j["manifest"]["samples"] = samples.size();
    j["manifest"]["every"] = a.every;
    for (const auto& name : a.predictors) {
      const auto& r = results[name];
      nlohmann::json pj;
      pj["overall"] = summary_json(r.overall.summary());
      for (const auto& [k, v] : r.by_scenario) pj["by_scenario"][k] = summary_json(v.summary());
      for (const auto& [k, v] : r.by_class) pj["by_class"][k] = summary_json(v.summary());
      for (const auto& [k, v] : r.by_turn) pj["by_maneuver"][k] = summary_json(v.summary());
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
    const fs::path parent = fs::path(a.json_out).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    write_file_atomic(a.json_out, j.dump(2) + "\n");
    std::printf("\nwrote %s\n", a.json_out.c_str());
  }
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  auto* cmd = app.add_subcommand(
      "eval",
      "Open-loop metrics on held-out dataset shards (lgt collect) for LGT and the physics\n"
      "baselines, in the paper's Table I columns (b-minFDE6, minADE6, minFDE6, MR6, minADE1,\n"
      "minFDE1, MR1; Argoverse 2 definitions, miss = minFDE > 2 m), overall, by scenario, by\n"
      "vehicle class and by manoeuvre (turn_left / turn_right / straight / stationary, from\n"
      "the true future's heading change). Baselines see the scene rebuilt from the sample\n"
      "(target lane, speed, histories) and the scenario's lane graph.");
  cmd->add_option("data", a->data, "shards or folders (default data/lgt/test)")
      ->capture_default_str();
  cmd->add_option("-m,--model", a->model, "LGT checkpoint (default: the shipped one)");
  cmd->add_option("-p,--predictors", a->predictors, "which to evaluate")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--json", a->json_out, "also write the metrics as JSON (atomically)");
  cmd->add_option("--max-samples", a->max_samples, "evaluate at most this many samples (0 = all)");
  cmd->add_option("--every", a->every, "use every n-th sample of each shard (an even subsample)")
      ->capture_default_str();
  cmd->add_option("-j,--threads", a->threads, "LibTorch CPU threads")->capture_default_str();
  cmd->add_option("--mode-nms", a->mode_nms_m,
                  "lane decoder: merge candidates whose endings are closer than this (m, "
                  "0..50; default: the checkpoint's)")
      ->check(finite_in(0.0, 50.0));
  cmd->add_option("--mode-paths", a->mode_path_min_p,
                  "lane decoder: a path with at least this probability gets its best "
                  "candidate among the modes before any path gets a second (0..2; above 1 = "
                  "by probability only; default: the checkpoint's)")
      ->check(finite_in(0.0, 2.0));
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->callback([a] { exit_code() = run(*a); });
}

}  // namespace

LGT_REGISTER_COMMAND(62, add);

}  // namespace lgt::cli
