// lgt collect: run SUMO scenarios and write LGT training samples as dataset shards.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "commands.h"
#include "interrupt.h"
#include "lgt/core/resources.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/dataset.h"
#include "lgt/scenarios/process_pool.h"
#include "lgt/scenarios/slurm.h"
#include "run_common.h"
#include "slurm_args.h"

namespace lgt::cli {
namespace {
namespace fs = std::filesystem;

struct CollectArgs {
  std::vector<std::string> scenarios;
  std::vector<int> seeds{1};
  std::vector<double> scales{1.0};
  std::string out = "data/lgt";
  std::vector<std::string> test_scenarios{"roundabout", "lefthand", "random_net"};
  std::vector<int> val_seeds;
  double end_s = -1.0;
  double period_s = 1.0;
  double min_history_s = 1.0;
  bool skip_existing = false;
  bool quiet = false;
  predictor::FeatureOptions features;  // with the lane decoder's candidate paths
  SlurmArgs slurm;
  int slurm_jobs = 0;  // -j with --backend slurm: the array's limit (0 = none)
};

// A bare name means the bundled scenarios/<name>/<name>.sumocfg.
std::string resolve_scenario(const std::string& s) {
  if (s.size() > 8 && s.rfind(".sumocfg") == s.size() - 8) return s;
  const fs::path p = core::resource_dir() / "scenarios" / s / (s + ".sumocfg");
  if (!fs::exists(p)) {
    throw InputError("collect: no scenario '" + s + "' (looked for " + p.string() + ")");
  }
  return p.string();
}

std::string scale_tag(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", s);
  return buf;
}

// One shard to collect: (scenario, seed, scale) and where it goes.
struct ShardPlan {
  std::string cfg, name, split;
  int seed = 0;
  double scale = 1.0;
  fs::path path;
};

std::vector<ShardPlan> plan_shards(const CollectArgs& a) {
  const std::set<std::string> test(a.test_scenarios.begin(), a.test_scenarios.end());
  const std::set<int> val(a.val_seeds.begin(), a.val_seeds.end());
  std::vector<ShardPlan> plan;
  for (const auto& sc : a.scenarios) {
    const std::string cfg = resolve_scenario(sc);
    const std::string name = core::scenario_name(cfg);
    for (int seed : a.seeds) {
      for (double scale : a.scales) {
        ShardPlan p{cfg,  name,  test.count(name) ? "test" : val.count(seed) ? "val" : "train",
                    seed, scale, {}};
        p.path = fs::path(a.out) / p.split /
                 (name + "-s" + std::to_string(seed) + "-x" + scale_tag(scale) +
                  predictor::kShardExtension);
        plan.push_back(std::move(p));
      }
    }
  }
  return plan;
}

// Runs one shard in this process.
predictor::CollectRunResult collect_shard(const CollectArgs& a, const ShardPlan& p) {
  predictor::CollectRunOptions co;
  co.sumocfg = p.cfg;
  co.scenario = p.name;
  co.seed = p.seed;
  co.scale = p.scale;
  co.end_s = a.end_s;
  co.collector.features = a.features;
  co.collector.sample_period_s = a.period_s;
  co.collector.min_history_steps =
      std::max(1, static_cast<int>(std::lround(a.min_history_s / 0.1)));
  co.collector.history_capacity = static_cast<std::size_t>(a.features.history_steps);
  co.label = p.split;
  co.progress = !a.quiet;
  predictor::CollectRunResult run = predictor::collect_run(co);
  predictor::write_shard(p.path.string(), run.samples, a.features, p.split);
  return run;
}

// `lgt collect` arguments that make a Slurm task collect exactly shard p.
std::vector<std::string> shard_arguments(const CollectArgs& a, const ShardPlan& p) {
  const auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    return std::string(buf);
  };
  std::vector<std::string> args = {"collect",
                                   p.cfg,
                                   "--seeds",
                                   std::to_string(p.seed),
                                   "--scale",
                                   scale_tag(p.scale),
                                   "-o",
                                   fs::absolute(a.out).lexically_normal().string(),
                                   "--period",
                                   num(a.period_s),
                                   "--min-history",
                                   num(a.min_history_s),
                                   "--max-agents",
                                   std::to_string(a.features.max_agents),
                                   "--max-lanes",
                                   std::to_string(a.features.max_lanes),
                                   "-q"};
  // The split is the planner's: the task's own scenario is test, or its seed val, or neither.
  if (p.split == "test") args.insert(args.end(), {"--test", p.name});
  if (p.split != "test") args.insert(args.end(), {"--test", ""});
  if (p.split == "val") args.insert(args.end(), {"--val-seeds", std::to_string(p.seed)});
  if (a.end_s > 0.0) args.insert(args.end(), {"--end", num(a.end_s)});
  return args;
}

int collect_on_slurm(const CollectArgs& a, const std::vector<ShardPlan>& plan,
                     scenarios::SlurmOptions so) {
  if (so.work_dir.empty()) so.work_dir = (fs::absolute(a.out) / "slurm-collect").string();
  if (so.job_name == scenarios::SlurmOptions{}.job_name) so.job_name = "lgt-collect";
  print_queue_changes(so, "lgt collect");
  std::vector<scenarios::Job> jobs;
  for (const auto& p : plan) {
    const std::string base = (fs::path(so.work_dir) / p.path.stem()).string();
    jobs.push_back({shard_arguments(a, p), base + ".out", base + ".err"});
  }
  std::fprintf(stderr, "lgt collect: %zu shards as one Slurm array job -> %s\n", plan.size(),
               a.out.c_str());
  std::size_t done = 0, failed = 0;
  const auto on_done = [&](std::size_t i, const scenarios::JobResult& r) {
    ++done;
    if (!r.ok()) {
      ++failed;
      std::fprintf(
          stderr, "FAILED %s (%s); last lines of %s:\n%s", plan[i].path.string().c_str(),
          r.error.empty() ? ("exit code " + std::to_string(r.exit_code)).c_str() : r.error.c_str(),
          jobs[i].stderr_path.c_str(), scenarios::tail_of_file(jobs[i].stderr_path, 8).c_str());
    }
    std::fprintf(stderr, "[%zu/%zu shards done, %zu failed] %s %s (%.1f s)\n", done, plan.size(),
                 failed, r.ok() ? "ok" : "FAILED", plan[i].path.filename().string().c_str(),
                 r.wall_s);
  };
  const InterruptGuard interrupt("lgt collect");
  const auto results = scenarios::run_jobs_slurm(scenarios::self_executable(), jobs, a.slurm_jobs,
                                                 on_done, &interrupt.flag(), {}, so);
  if (so.dry_run) {
    std::printf("job script: %s\nsubmit it with: sbatch %s\n",
                scenarios::slurm_script_path(so).c_str(),
                scenarios::shell_quote(scenarios::slurm_script_path(so)).c_str());
    return 0;
  }
  if (interrupt.signal() != 0) return interrupt.exit_code();
  std::size_t total = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (results[i].ok()) total += predictor::read_shard_info(plan[i].path.string()).count;
  }
  std::printf("lgt collect: %zu samples written below %s by %zu Slurm tasks, %zu failed\n", total,
              a.out.c_str(), plan.size(), failed);
  return failed > 0 ? 1 : 0;
}

int run(const CollectArgs& a, const CLI::App& cmd) {
  if (a.scenarios.empty()) throw InputError("collect: no scenarios given");
  if (!(a.period_s > 0)) throw InputError("collect: --period must be > 0");
  const auto slurm = slurm_options(cmd, a.slurm);
  std::vector<ShardPlan> plan;
  for (auto& p : plan_shards(a)) {
    if (a.skip_existing && fs::exists(p.path)) {
      std::fprintf(stderr, "collect: %s exists, skipped\n", p.path.string().c_str());
      continue;
    }
    std::error_code ec;
    fs::create_directories(p.path.parent_path(), ec);
    if (ec) {
      throw InputError("collect: cannot create " + p.path.parent_path().string() + ": " +
                       ec.message());
    }
    plan.push_back(std::move(p));
  }
  if (slurm && !plan.empty()) return collect_on_slurm(a, plan, *slurm);

  std::size_t total = 0, total_dropped = 0;
  const auto t_start = std::chrono::steady_clock::now();
  for (const auto& p : plan) {
    const predictor::CollectRunResult r = collect_shard(a, p);
    total += r.samples.size();
    total_dropped += r.dropped;
    std::fprintf(
        stderr,
        "collect: %s: %zu samples (%zu dropped: vehicle left / teleported before 6 s), %.0f s "
        "elapsed\n",
        p.path.string().c_str(), r.samples.size(), r.dropped,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
  }
  std::printf("lgt collect: %zu samples written below %s (%zu dropped)\n", total, a.out.c_str(),
              total_dropped);
  return 0;
}

void add(CLI::App& app) {
  auto a = std::make_shared<CollectArgs>();
  auto* cmd = app.add_subcommand(
      "collect",
      "Run SUMO scenarios and write LGT training samples: every vehicle once per --period\n"
      "whose full 6 s future then happens in the simulation (vehicles that leave or teleport\n"
      "earlier are dropped and counted), with its 5 s history (shorter ones padded and\n"
      "flagged), its neighbours and nearby lane segments in its own frame. One shard per\n"
      "(scenario, seed, scale) in <out>/<split>/; splits are by scenario and seed, never by\n"
      "sample: --test scenarios go to test/ whole, --val-seeds to val/, the rest to train/.\n"
      "--backend slurm: one Slurm array task per shard (docs/cluster.md).");
  cmd->add_option("scenarios", a->scenarios,
                  "scenario names (scenarios/<name>/<name>.sumocfg) or .sumocfg paths")
      ->required();
  cmd->add_option("--seeds", a->seeds, "SUMO seeds, one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--scale", a->scales, "demand scales (SUMO --scale), one run each")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("-o,--out", a->out, "dataset folder")->capture_default_str();
  cmd->add_option("--test", a->test_scenarios, "scenarios held out whole for test/")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--val-seeds", a->val_seeds, "seeds whose runs go to val/ (non-test scenarios)")
      ->delimiter(',');
  cmd->add_option("--end", a->end_s,
                  "stop each run after this many simulated seconds (default: the scenario's end)");
  cmd->add_option("--period", a->period_s, "seconds between two samples of one vehicle")
      ->capture_default_str();
  cmd->add_option("--min-history", a->min_history_s,
                  "skip vehicles observed for less than this (s)")
      ->capture_default_str();
  cmd->add_option("--max-agents", a->features.max_agents, "agents per sample (target included)")
      ->capture_default_str();
  cmd->add_option("--max-lanes", a->features.max_lanes, "lane segments per sample")
      ->capture_default_str();
  cmd->add_flag("--skip-existing", a->skip_existing,
                "keep shards that already exist (resume a collection)");
  cmd->add_flag("-q,--quiet", a->quiet, "no progress line");
  cmd->add_option("-j,--jobs", a->slurm_jobs,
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
