// lgt collect: run SUMO scenarios and write LGT training samples as dataset shards
// (scenarios::collect_dataset).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "lgt/maps/error.h"
#include "lgt/scenarios/collect_dataset.h"
#include "run_common.h"
#include "slurm_args.h"

namespace lgt::cli {
namespace {

struct CollectArgs {
  scenarios::CollectRequest request;
  std::string out = "data/lgt";
  bool quiet = false;
  SlurmArgs slurm;
};

int run(CollectArgs& a, const CLI::App& cmd) {
  scenarios::CollectRequest& r = a.request;
  r.out = a.out;
  r.progress = !a.quiet;
  r.slurm = slurm_options(cmd, a.slurm);
  if (r.slurm) print_queue_changes(*r.slurm, "lgt collect");
  // Slurm: the first signal cancels the array job. Local runs end at the signal as before.
  std::optional<InterruptGuard> interrupt;
  if (r.slurm) r.stop = &interrupt.emplace("lgt collect").flag();
  const scenarios::CollectReport report = scenarios::collect_dataset(r);
  if (report.dry_run) {
    std::printf("job script: %s\nsubmit it with: sbatch %s\n", report.slurm_script.c_str(),
                scenarios::shell_quote(report.slurm_script).c_str());
    return 0;
  }
  if (report.interrupted) return interrupt->exit_code();
  if (r.slurm && report.shards > 0) {
    std::printf("lgt collect: %zu samples written below %s by %zu Slurm tasks, %zu failed\n",
                report.samples, a.out.c_str(), report.shards, report.failed);
    return report.failed > 0 ? 1 : 0;
  }
  std::printf("lgt collect: %zu samples written below %s (%zu dropped)\n", report.samples,
              a.out.c_str(), report.dropped);
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<CollectArgs>();
  scenarios::CollectRequest& r = a->request;
  auto* cmd = app.add_subcommand(
      "collect",
      "Run SUMO scenarios and write LGT training samples: every vehicle once per --period\n"
      "whose full 6 s future then happens in the simulation (vehicles that leave or teleport\n"
      "earlier are dropped and counted), with its 5 s history (shorter ones padded and\n"
      "flagged), its neighbours and nearby lane segments in its own frame. One shard per\n"
      "(scenario, seed, scale) in <out>/<split>/; splits are by scenario and seed, never by\n"
      "sample: --test scenarios go to test/ whole, --val-seeds to val/, the rest to train/.\n"
      "--backend slurm: one Slurm array task per shard (docs/cluster.md).");
  cmd->add_option("scenarios", r.scenarios,
                  "scenario names (scenarios/<name>/<name>.sumocfg) or .sumocfg paths")
      ->required();
  cmd->add_option("--seeds", r.seeds, "SUMO seeds, one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scale", r.scales, "demand scales (SUMO --scale), one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("-o,--out", a->out, "dataset folder")->capture_default_str();
  cmd->add_option("--test", r.test_scenarios, "scenarios held out whole for test/")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--val-seeds", r.val_seeds, "seeds whose runs go to val/ (non-test scenarios)")
      ->delimiter(',');
  cmd->add_option("--end", r.end_s,
                  "stop each run after this many simulated seconds (default: the scenario's end)");
  cmd->add_option("--period", r.period_s, "seconds between two samples of one vehicle")
      ->capture_default_str();
  cmd->add_option("--min-history", r.min_history_s, "skip vehicles observed for less than this (s)")
      ->capture_default_str();
  cmd->add_option("--max-agents", r.features.max_agents, "agents per sample (target included)")
      ->capture_default_str();
  cmd->add_option("--max-lanes", r.features.max_lanes, "lane segments per sample")
      ->capture_default_str();
  cmd->add_flag("--skip-existing", r.skip_existing,
                "keep shards that already exist (resume a collection)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->add_option("-j,--jobs", r.slurm_jobs,
                  "with --backend slurm: shards collected at once (default: no limit)")
      ->check(CLI::Range(1, 100000));
  add_slurm_options(*cmd, a->slurm);
  cmd->callback([a, cmd] {
    if (a->slurm.backend != "slurm" && cmd->count("--jobs") > 0) {
      throw InputError("-j is an option of --backend slurm (collect runs one shard at a time)");
    }
    exit_code() = run(*a, *cmd);
  });
}

}  // namespace

LGT_REGISTER_COMMAND(60, add);

}  // namespace lgt::cli
