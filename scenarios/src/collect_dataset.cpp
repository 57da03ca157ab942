#include "lgt/scenarios/collect_dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "lgt/core/error.h"
#include "lgt/core/resources.h"
#include "lgt/core/run_files.h"
#include "lgt/predictor/dataset.h"
#include "lgt/scenarios/process_pool.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;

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

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

template <typename... Args>
void log_line(std::FILE* log, const char* fmt, Args... args) {
  if (log == nullptr) return;
  std::fprintf(log, fmt, args...);
  std::fflush(log);
}

// Runs one shard in this process and writes it.
predictor::CollectRunResult collect_shard(const CollectRequest& r, const ShardPlan& p) {
  predictor::CollectRunOptions co;
  co.sumocfg = p.cfg;
  co.scenario = p.name;
  co.seed = p.seed;
  co.scale = p.scale;
  co.end_s = r.end_s;
  co.collector.features = r.features;
  co.collector.sample_period_s = r.period_s;
  co.collector.min_history_steps =
      std::max(1, static_cast<int>(std::lround(r.min_history_s / 0.1)));
  co.collector.history_capacity = static_cast<std::size_t>(r.features.history_steps);
  co.label = p.split;
  co.progress = r.progress;
  predictor::CollectRunResult run = predictor::collect_run(co);
  predictor::write_shard(p.path.string(), run.samples, r.features, p.split);
  return run;
}

CollectReport collect_on_slurm(const CollectRequest& r, const std::vector<ShardPlan>& plan,
                               SlurmOptions so) {
  if (so.work_dir.empty()) so.work_dir = (fs::absolute(r.out) / "slurm-collect").string();
  if (so.job_name == SlurmOptions{}.job_name) so.job_name = "lgt-collect";
  std::vector<Job> jobs;
  for (const auto& p : plan) {
    const std::string base = (fs::path(so.work_dir) / p.path.stem()).string();
    jobs.push_back({shard_arguments(r, p), base + ".out", base + ".err"});
  }
  log_line(r.log, "lgt collect: %zu shards as one Slurm array job -> %s\n", plan.size(),
           r.out.string().c_str());
  CollectReport report;
  report.shards = plan.size();
  std::size_t done = 0;
  const auto on_done = [&](std::size_t i, const JobResult& jr) {
    ++done;
    if (!jr.ok()) {
      ++report.failed;
      const std::string why =
          jr.error.empty() ? "exit code " + std::to_string(jr.exit_code) : jr.error;
      log_line(r.log, "FAILED %s (%s); last lines of %s:\n%s", plan[i].path.string().c_str(),
               why.c_str(), jobs[i].stderr_path.c_str(),
               tail_of_file(jobs[i].stderr_path, 8).c_str());
    }
    log_line(r.log, "[%zu/%zu shards done, %zu failed] %s %s (%.1f s)\n", done, plan.size(),
             report.failed, jr.ok() ? "ok" : "FAILED", plan[i].path.filename().string().c_str(),
             jr.wall_s);
  };
  const auto results =
      run_jobs_slurm(self_executable(), jobs, r.slurm_jobs, on_done, r.stop, {}, so);
  if (so.dry_run) {
    report.dry_run = true;
    report.slurm_script = slurm_script_path(so);
    return report;
  }
  if (r.stop != nullptr && r.stop->load() != 0) {
    report.interrupted = true;
    return report;
  }
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (results[i].ok()) report.samples += predictor::read_shard_info(plan[i].path.string()).count;
  }
  return report;
}

}  // namespace

std::vector<ShardPlan> plan_shards(const CollectRequest& r) {
  const std::set<std::string> test(r.test_scenarios.begin(), r.test_scenarios.end());
  const std::set<int> val(r.val_seeds.begin(), r.val_seeds.end());
  std::vector<ShardPlan> plan;
  for (const auto& scenario : r.scenarios) {
    const std::string cfg = resolve_scenario(scenario);
    const std::string name = core::scenario_name(cfg);
    for (int seed : r.seeds) {
      for (double scale : r.scales) {
        ShardPlan p{cfg,  name,  test.count(name) ? "test" : val.count(seed) ? "val" : "train",
                    seed, scale, {}};
        p.path = r.out / p.split /
                 (name + "-s" + std::to_string(seed) + "-x" + scale_tag(scale) +
                  predictor::kShardExtension);
        plan.push_back(std::move(p));
      }
    }
  }
  return plan;
}

std::vector<std::string> shard_arguments(const CollectRequest& r, const ShardPlan& p) {
  std::vector<std::string> args = {"collect",
                                   p.cfg,
                                   "--seeds",
                                   std::to_string(p.seed),
                                   "--scale",
                                   scale_tag(p.scale),
                                   "-o",
                                   fs::absolute(r.out).lexically_normal().string(),
                                   "--period",
                                   exact(r.period_s),
                                   "--min-history",
                                   exact(r.min_history_s),
                                   "--max-agents",
                                   std::to_string(r.features.max_agents),
                                   "--max-lanes",
                                   std::to_string(r.features.max_lanes),
                                   "-q"};
  // The split is the planner's: the task's own scenario is test, or its seed val, or neither.
  if (p.split == "test") args.insert(args.end(), {"--test", p.name});
  if (p.split != "test") args.insert(args.end(), {"--test", ""});
  if (p.split == "val") args.insert(args.end(), {"--val-seeds", std::to_string(p.seed)});
  if (r.end_s > 0.0) args.insert(args.end(), {"--end", exact(r.end_s)});
  return args;
}

CollectReport collect_dataset(const CollectRequest& r) {
  if (r.scenarios.empty()) throw InputError("collect: no scenarios given");
  if (!(r.period_s > 0)) throw InputError("collect: --period must be > 0");
  std::vector<ShardPlan> plan;
  std::size_t skipped = 0;
  for (auto& p : plan_shards(r)) {
    if (r.skip_existing && fs::exists(p.path)) {
      log_line(r.log, "collect: %s exists, skipped\n", p.path.string().c_str());
      ++skipped;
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
  CollectReport report;
  if (r.slurm && !plan.empty()) {
    report = collect_on_slurm(r, plan, *r.slurm);
    report.skipped = skipped;
    return report;
  }
  report.skipped = skipped;
  report.shards = plan.size();
  const auto t_start = std::chrono::steady_clock::now();
  for (const auto& p : plan) {
    const predictor::CollectRunResult run = collect_shard(r, p);
    report.samples += run.samples.size();
    report.dropped += run.dropped;
    log_line(r.log,
             "collect: %s: %zu samples (%zu dropped: vehicle left / teleported before 6 s), %.0f s "
             "elapsed\n",
             p.path.string().c_str(), run.samples.size(), run.dropped,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count());
  }
  return report;
}

}  // namespace lgt::scenarios
