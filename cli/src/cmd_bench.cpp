// lgt bench: the closed-loop overhead benchmark — what history, forecasting and scoring add
// to bare SUMO stepping, as a ratio measured in one process (target: at most 1.25 with the
// constant-velocity baseline at ~200 simultaneous vehicles, forecasting everyone at 1 Hz);
// with --drive-share, what driving vehicles adds (scenarios::run_bench).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/scenarios/bench.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

struct BenchArgs {
  scenarios::BenchRequest request;
  std::string out;
};

int bench(const BenchArgs& a) {
  const scenarios::BenchOutcome o = scenarios::run_bench(a.request);
  scenarios::print_bench(stdout, o);
  if (!a.out.empty()) {
    nlohmann::json j = base_manifest("bench");
    j.update(scenarios::to_json(o));
    write_file_atomic(a.out, j.dump(2) + "\n");
  }
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<BenchArgs>();
  scenarios::BenchRequest& r = opts->request;
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure what history, forecasting and scoring add to bare SUMO stepping: bare and\n"
      "closed-loop runs of one scenario alternate in this process; prints the ratio.");
  cmd->add_option("scenario", r.sumocfg,
                  "SUMO .sumocfg (default: scenarios/grid_signalized, ~200 vehicles at scale 2)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-p,--predictor", r.predictor, "lgt, lane or cv")->capture_default_str();
  cmd->add_option("-m,--model", r.model, "LGT checkpoint (default: the shipped one)");
  cmd->add_option("--scale", r.scale, "demand scale")
      ->capture_default_str()
      ->check(finite_in(0.0, 100.0, true));
  cmd->add_option("--end", r.end_s, "simulated seconds per run")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("--reps", r.reps, "repetitions of each (best is kept)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_option("-j,--threads", r.threads,
                  "CPU threads for the network (lgt: N workers, each forecasting its part of "
                  "a tick's vehicles on one thread; torchscript: LibTorch's threads)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--serial", r.serial,
                "measure the serial loop (everything on the stepping thread) instead of the "
                "default pipelined one");
  cmd->add_option("--drive-share", r.drive_share,
                  "measure the cost of driving this share of the vehicles instead: the same "
                  "closed loop undriven and driven alternate (lgt run --drive-share)")
      ->check(finite_in(0.0, 1.0));
  cmd->add_option("--drive-mode", r.drive_mode, "with --drive-share: replay or follow")
      ->capture_default_str()
      ->check(CLI::IsMember({"replay", "follow"}));
  cmd->add_option("-o,--out", opts->out, "also write the numbers as JSON to this file");
  cmd->callback([opts] { exit_code() = bench(*opts); });
}

LGT_REGISTER_COMMAND(90, add);

}  // namespace
}  // namespace lgt::cli
