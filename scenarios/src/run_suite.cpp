#include "lgt/scenarios/run_suite.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "lgt/core/run_files.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt/scenarios/report.h"

namespace lgt::scenarios {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A run folder's metrics.json, or null when it is missing or unreadable.
json read_metrics(const fs::path& run_dir) {
  std::ifstream in(run_dir / "metrics.json");
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

std::string indent(const std::string& text, const std::string& prefix) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t j = std::min(text.find('\n', i), text.size());
    out += prefix + text.substr(i, j - i) + "\n";
    i = j + 1;
  }
  return out;
}

}  // namespace

SuiteReport run_suite(const SuiteRunOptions& o, SuiteListener* listener) {
  SuiteListener quiet;
  SuiteListener& tell = listener != nullptr ? *listener : quiet;
  const SuiteManifest& m = o.manifest;
  const fs::path& dir = o.dir;
  if (o.resume && !fs::is_directory(dir / "runs")) {
    throw InputError("--resume -o " + dir.string() + ": no suite folder there (no runs/)");
  }
  // Slurm tasks may start in another folder (or on another node): absolute paths there.
  const fs::path runs_dir = (o.slurm ? fs::absolute(dir).lexically_normal() : dir) / "runs";
  fs::create_directories(runs_dir);
  // The summary files of an earlier suite here go first: they are only ever there for a
  // suite that ran to its end (with what a second signal or SIGKILL left of their writing).
  const std::vector<std::string> summary_files = {"summary.json", "summary.md", "timing.json",
                                                  "density.png", "report.html"};
  remove_stale_temporaries(dir.string(), summary_files);
  for (const auto& f : summary_files) fs::remove(dir / f);

  SuiteReport report;
  report.plan = plan_runs(m);
  const auto& plan = report.plan;
  std::vector<Job> jobs;
  std::vector<std::size_t> to_run;  // plan indices; with resume the unfinished ones only
  std::vector<json> kept(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const fs::path rd = runs_dir / plan[i].id;
    if (o.resume) {
      json metrics = read_metrics(rd);
      if (is_finished_run(metrics, m, plan[i], o.git_revision)) {
        kept[i] = std::move(metrics);
        continue;
      }
    }
    fs::remove_all(rd);  // never read a stale metrics.json from an earlier suite
    fs::create_directories(rd);
    to_run.push_back(i);
    jobs.push_back({run_arguments(m, plan[i], rd.string(), o.threads_per_run),
                    (rd / "stdout.log").string(), (rd / "stderr.log").string()});
  }
  report.kept = plan.size() - to_run.size();
  tell.on_plan(plan, report.kept);

  const auto t0 = std::chrono::steady_clock::now();
  const auto stopping = [&] { return o.stop != nullptr && o.stop->load() != 0; };
  std::size_t done = report.kept;
  const auto on_done = [&](std::size_t job, const JobResult& r) {
    SuiteRunEnd e;
    e.spec = &plan[to_run[job]];
    e.result = r;
    e.stopped = stopping() && !r.ok();
    if (!r.ok() && !e.stopped) {
      ++report.failed;
      e.why = !r.error.empty() ? r.error
              : r.signal != 0  ? "killed by signal " + std::to_string(r.signal)
                               : "exit code " + std::to_string(r.exit_code);
      e.stderr_path = jobs[job].stderr_path;
      e.stderr_tail = indent(tail_of_file(jobs[job].stderr_path, 12), "  | ");
    }
    e.done = ++done;
    e.total = plan.size();
    e.failed = report.failed;
    e.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    tell.on_run_end(e);
  };
  std::vector<JobResult> job_results;
  if (o.slurm) {
    SlurmOptions so = *o.slurm;
    if (so.work_dir.empty()) so.work_dir = (dir / "slurm").string();
    if (so.job_name.empty() || so.job_name == SlurmOptions{}.job_name) {
      so.job_name = "lgt-suite-" + m.name;
    }
    report.slurm_script = slurm_script_path(so);
    job_results = run_jobs_slurm(o.executable, jobs, o.jobs, on_done, o.stop, o.environment, so);
    if (so.dry_run && !jobs.empty()) {
      report.dry_run = true;
      return report;
    }
  } else {
    job_results = run_jobs(o.executable, jobs, o.jobs, on_done, o.stop, o.environment);
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  report.finished = report.kept;
  for (const auto& r : job_results) report.finished += r.ok() ? 1 : 0;
  // A stop after the last run ended stopped nothing: the summary is written as usual. A
  // part of a suite gets no summary: the finished runs stay, a resume runs the rest.
  if (stopping() && report.finished < plan.size()) {
    report.interrupted = true;
    return report;
  }

  // Every plan entry's result: the runs kept by a resume count as done with exit 0.
  std::vector<JobResult> results(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (kept[i].is_null()) continue;
    results[i].exit_code = 0;
    results[i].started = true;
    results[i].wall_s = kept[i]["manifest"].value("wall_s", 0.0);
  }
  for (std::size_t job = 0; job < to_run.size(); ++job) results[to_run[job]] = job_results[job];

  std::vector<RunOutcome> outcomes;
  json timing_runs = json::object();
  double sum_wall = 0.0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    RunOutcome out;
    out.spec = plan[i];
    out.exit_code = results[i].exit_code;
    if (results[i].ok()) {
      out.metrics = kept[i].is_null() ? read_metrics(runs_dir / plan[i].id) : kept[i];
      out.ok = out.metrics.is_object() && out.metrics.contains("overall");
      if (!out.ok) {
        ++report.failed;
        tell.on_unreadable(plan[i], runs_dir / plan[i].id / "metrics.json");
      }
    }
    outcomes.push_back(std::move(out));
    timing_runs[plan[i].id] = {{"wall_s", results[i].wall_s},
                               {"exit_code", results[i].exit_code},
                               {"resumed", !kept[i].is_null()}};
    sum_wall += results[i].wall_s;
  }

  report.summary = make_summary(m, outcomes);
  write_file_atomic((dir / "summary.json").string(), report.summary.dump(2) + "\n");
  write_file_atomic((dir / "summary.md").string(), summary_markdown(report.summary));
  if (m.scales.size() > 1) write_density_plot(report.summary, (dir / "density.png").string());
  const json timing = {{"started_utc", o.started_utc},
                       {"manifest", fs::absolute(o.manifest_path).lexically_normal().string()},
                       {"lgt_version", o.lgt_version},
                       {"git_revision", o.git_revision},
                       {"jobs", o.jobs},
                       {"threads_per_run", o.threads_per_run},
                       {"hardware_threads", std::max(1u, std::thread::hardware_concurrency())},
                       {"runs_total", plan.size()},
                       {"runs_failed", report.failed},
                       {"wall_s", report.wall_s},
                       {"sum_run_wall_s", sum_wall},
                       {"runs", timing_runs}};
  write_file_atomic((dir / "timing.json").string(), timing.dump(2) + "\n");
  try {  // a view of the files above: if it fails, the suite's results still stand
    write_suite_report(dir);
  } catch (const std::exception& e) {
    report.report_error = e.what();
  }
  return report;
}

void share_cpus(SuiteRunOptions& options, int jobs, unsigned cpu_threads) {
  const int cpus = static_cast<int>(std::max(1u, cpu_threads));
  if (options.slurm) {
    options.jobs = jobs;
    options.threads_per_run = options.slurm->cpus_per_task;
    return;
  }
  options.jobs = jobs > 0 ? jobs : cpus;
  options.threads_per_run = std::max(1, cpus / options.jobs);
}

std::filesystem::path new_suite_dir(const std::filesystem::path& results_dir,
                                    const std::string& name, const std::string& stamp) {
  return core::unused_folder(results_dir, "suite-" + name + "-" + stamp);
}

}  // namespace lgt::scenarios
