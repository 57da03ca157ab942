// lgt eval: open-loop metrics of LGT and the physics baselines on held-out dataset shards.
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/predictor/evaluate.h"
#include "lgt/predictor/factory.h"
#include "run_common.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

struct EvalArgs {
  predictor::EvalOptions eval;
  std::string json_out;
  std::string samples_out;
  bool quiet = false;
};

int run(EvalArgs a) {
  a.eval.progress = !a.quiet;
  prepare_output_file("--json", a.json_out);  // before minutes of evaluation
  prepare_output_file("--samples-csv", a.samples_out);
  a.eval.per_sample = !a.samples_out.empty();
  const predictor::EvalReport report = predictor::evaluate_open_loop(a.eval);
  predictor::print_eval_report(std::cout, report, a.eval.data.front());
  if (!a.json_out.empty()) {
    nlohmann::json j = predictor::to_json(report);
    j["manifest"] = base_manifest("eval");
    j["manifest"]["model"] = report.model;
    j["manifest"]["data"] = a.eval.data;
    j["manifest"]["samples"] = report.samples;
    j["manifest"]["every"] = a.eval.every;
    write_file_atomic(a.json_out, j.dump(2) + "\n");
    std::cout << "\nwrote " << a.json_out << "\n";
  }
  if (!a.samples_out.empty()) {
    write_file_atomic(a.samples_out, predictor::samples_csv(report));
    std::cout << (a.json_out.empty() ? "\n" : "") << "wrote " << a.samples_out << "\n";
  }
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  a->eval.data = {"data/lgt/test"};
  a->eval.predictors = predictor::predictor_names();
  auto* cmd = app.add_subcommand(
      "eval",
      "Open-loop metrics on held-out dataset shards (lgt collect) for LGT and the physics\n"
      "baselines, in the paper's Table I columns (b-minFDE6, minADE6, minFDE6, MR6, minADE1,\n"
      "minFDE1, MR1; Argoverse 2 definitions, miss = minFDE > 2 m), overall, by scenario, by\n"
      "vehicle class and by manoeuvre (turn_left / turn_right / straight / stationary, from\n"
      "the true future's heading change). Baselines see the scene rebuilt from the sample\n"
      "(target lane, speed, histories) and the scenario's lane graph.");
  cmd->add_option("data", a->eval.data, "shards or folders (default data/lgt/test)")
      ->capture_default_str();
  cmd->add_option("-m,--model", a->eval.model, "LGT checkpoint (default: the shipped one)");
  cmd->add_option("-p,--predictors", a->eval.predictors,
                  "which to evaluate (lgt, lane, cv, torchscript:FILE.pt; docs/plugins.md)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--json", a->json_out, "also write the metrics as JSON (atomically)");
  cmd->add_option("--samples-csv", a->samples_out,
                  "also write one row per predictor and sample (scenario, vehicle, time, "
                  "manoeuvre, its metrics, the best and the most probable mode's error along "
                  "and across the truth, off-road modes; docs/formats.md), to find the "
                  "samples a predictor misses");
  cmd->add_option("--max-samples", a->eval.max_samples,
                  "evaluate at most this many samples (0 = all)");
  cmd->add_option("--every", a->eval.every,
                  "use every n-th sample of each shard (an even subsample)")
      ->capture_default_str();
  cmd->add_option("-j,--threads", a->eval.threads,
                  "CPU threads for the network (lgt: N workers, each forecasting its part of "
                  "a batch of samples on one thread; torchscript: LibTorch's threads)")
      ->capture_default_str();
  cmd->add_option("--mode-nms", a->eval.mode_nms_m,
                  "lane decoder: merge candidates whose endings are closer than this (m, "
                  "0..50; default: the checkpoint's)")
      ->check(finite_in(0.0, 50.0));
  cmd->add_option("--mode-paths", a->eval.mode_path_min_p,
                  "lane decoder: a path with at least this probability gets its best "
                  "candidate among the modes before any path gets a second (0..2; above 1 = "
                  "by probability only; default: the checkpoint's)")
      ->check(finite_in(0.0, 2.0));
  cmd->add_option("--mode-select", a->eval.mode_select,
                  "lane decoder: how the six modes are chosen from the candidates: medoids "
                  "(least expected distance to the nearest mode, a miss costing "
                  "--mode-miss-cost more) or paths (each likely path first, then by "
                  "probability, merging endings within --mode-nms; default: the checkpoint's)")
      ->check(CLI::IsMember({"medoids", "paths"}));
  cmd->add_option("--mode-miss-cost", a->eval.mode_miss_cost_m,
                  "medoids: what a candidate ending more than --mode-nms from every mode "
                  "costs on top of its distance (m, 0..100; default: the checkpoint's)")
      ->check(finite_in(0.0, 100.0));
  cmd->add_option("--mode-min-gap", a->eval.mode_min_gap_m,
                  "medoids: no mode ends closer than this to a chosen one while a candidate "
                  "farther from all is left (m, 0..50; 0 = none; default: the checkpoint's)")
      ->check(finite_in(0.0, 50.0));
  cmd->add_option("--mode-swaps", a->eval.mode_swaps,
                  "medoids: after the greedy choice, at most this many swaps of a mode for "
                  "another candidate, each the one that lowers the expected cost most (0..1000; "
                  "0 = greedy only; default: the checkpoint's)")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--mode-refine", a->eval.mode_refine_m,
                  "medoids: move each mode to the mean of the candidates it owns, weighted by "
                  "probability and a Gaussian around its ending as wide as its distance from "
                  "the start, at most this (m, 0..50; 0 = the medoids themselves; default: the "
                  "checkpoint's)")
      ->check(finite_in(0.0, 50.0));
  cmd->add_option("--mode-temperature", a->eval.mode_temperature,
                  "lane decoder: report the six modes' probabilities p as p^(1/T), "
                  "normalised (T < 1 sharpens them; the modes and their order stay; "
                  "0.05..20; default: the checkpoint's)")
      ->check(finite_in(0.05, 20.0));
  cmd->add_flag("--keep-off-road-modes", a->eval.keep_off_road_modes,
                "lane decoder: keep candidates that leave the road among the modes (by "
                "default lgt drops them, by the off-road check on the scenario's lane graph, "
                "and chooses from the rest)");
  cmd->add_option("--rule-leader-trend", a->eval.rule_leader_trend,
                  "rule profiles: whether the rule's leader keeps the speed change of its last "
                  "second instead of its speed (on/off; default: the checkpoint's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->callback([a] { exit_code() = run(*a); });
}

}  // namespace

LGT_REGISTER_COMMAND(62, add);

}  // namespace lgt::cli
