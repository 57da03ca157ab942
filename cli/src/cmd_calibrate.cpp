// lgt calibrate: fit the temperature of an LGT checkpoint's mode probabilities on
// validation shards and write the checkpoint with it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.h"
#include "lgt/core/error.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/predictor/evaluate.h"
#include "lgt/predictor/factory.h"
#include "lgt/predictor/lgt_predictor.h"
#include "run_common.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

struct CalibrateArgs {
  predictor::EvalOptions eval;
  std::string out;
  std::string json_out;
  bool overwrite = false;
  bool quiet = false;
};

// The rows worth reading: a coarse grid, the checkpoint's own temperature and the fit.
bool shown(const predictor::TemperatureFit& fit, std::size_t i) {
  const double t = fit.rows[i].temperature;
  const auto near = [&](double v) { return std::abs(t - v) < 0.005; };
  if (i == fit.best || near(1.0) || near(fit.checkpoint_temperature)) return true;
  for (const double v : {0.5, 0.6, 0.7, 0.8, 0.9, 1.1, 1.25, 1.5, 2.0, 3.0}) {
    if (near(v)) return true;
  }
  return false;
}

int run(CalibrateArgs a) {
  a.eval.progress = !a.quiet;
  if (a.out.empty()) throw InputError("calibrate: -o/--out is required (the checkpoint to write)");
  prepare_output_file("--out", a.out);
  prepare_output_file("--json", a.json_out);
  if (fs::exists(a.out) && !a.overwrite) {
    throw InputError("--out " + a.out + ": exists; give --overwrite to replace it");
  }
  const predictor::TemperatureFit fit = predictor::calibrate_temperature(a.eval);
  const auto& best = fit.rows[fit.best];
  std::printf("lgt calibrate: %zu samples (%s), model %s (its temperature %.2f)\n", fit.samples,
              a.eval.data.front().c_str(), fit.model.c_str(), fit.checkpoint_temperature);
  std::printf(
      "the modes' probabilities p reported as p^(1/T), renormalised; the best mode = "
      "the min-FDE one\n");
  std::printf("|    T | -ln p(best) |   ECE | top ECE | top mean p | top best | b-minFDE6 |\n");
  std::printf("|-----:|------------:|------:|--------:|-----------:|---------:|----------:|\n");
  for (std::size_t i = 0; i < fit.rows.size(); ++i) {
    if (!shown(fit, i)) continue;
    const auto& r = fit.rows[i];
    std::printf("| %4.2f |      %6.4f | %5.3f |   %5.3f |      %5.3f |    %5.3f |     %5.3f |%s\n",
                r.temperature, r.nll, r.ece, r.top_ece, r.top_mean_p, r.top_best_freq,
                r.brier_min_fde6, i == fit.best ? " <- least -ln p(best)" : "");
  }
  predictor::write_checkpoint_with_temperature(fit.model, a.out, best.temperature);
  std::printf("\nwrote %s (mode_temperature %.2f)\n", a.out.c_str(), best.temperature);
  if (!a.json_out.empty()) {
    nlohmann::json j;
    j["manifest"] = base_manifest("calibrate");
    j["manifest"]["model"] = fit.model;
    j["manifest"]["data"] = a.eval.data;
    j["manifest"]["samples"] = fit.samples;
    j["manifest"]["every"] = a.eval.every;
    j["checkpoint_temperature"] = fit.checkpoint_temperature;
    j["temperature"] = best.temperature;
    j["out"] = a.out;
    for (const auto& r : fit.rows) {
      j["grid"].push_back({{"temperature", r.temperature},
                           {"nll_best", r.nll},
                           {"ece", r.ece},
                           {"top_ece", r.top_ece},
                           {"top_mean_p", r.top_mean_p},
                           {"top_best_freq", r.top_best_freq},
                           {"brier_min_fde6", r.brier_min_fde6}});
    }
    write_file_atomic(a.json_out, j.dump(2) + "\n");
    std::printf("wrote %s\n", a.json_out.c_str());
  }
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<CalibrateArgs>();
  a->eval.data = {"data/lgt/val"};
  auto* cmd = app.add_subcommand(
      "calibrate",
      "Fit the temperature T of an LGT checkpoint's mode probabilities on validation shards\n"
      "(lgt collect) and write the checkpoint with it. The six modes stay as they are; their\n"
      "probabilities p are reported as p^(1/T), renormalised. T is the one of 0.30, 0.31, ...,\n"
      "3.00 that gives the best mode (the min-FDE one) the highest mean log probability, a\n"
      "proper score; the table shows what that does to calibration (ECE) and b-minFDE6.\n"
      "Fit on validation shards, never on the ones you report.");
  cmd->add_option("data", a->eval.data, "shards or folders (default data/lgt/val)")
      ->capture_default_str();
  cmd->add_option("-m,--model", a->eval.model, "LGT checkpoint (default: the shipped one)");
  cmd->add_option("-o,--out", a->out, "the calibrated checkpoint to write (required)");
  cmd->add_flag("--overwrite", a->overwrite, "let --out name a file that exists (even -m's)");
  cmd->add_option("--json", a->json_out, "also write the whole grid as JSON (atomically)");
  cmd->add_option("--max-samples", a->eval.max_samples, "use at most this many samples (0 = all)");
  cmd->add_option("--every", a->eval.every, "use every n-th sample of each shard")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("-j,--threads", a->eval.threads,
                  "CPU threads for the network (lgt: N workers, each forecasting its part of "
                  "a batch of samples on one thread; torchscript: LibTorch's threads)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->callback([a] { exit_code() = run(*a); });
}

}  // namespace

LGT_REGISTER_COMMAND(63, add);

}  // namespace lgt::cli
