// Running a suite: every run of a manifest as its own `lgt run` process (libsumo holds one
// simulation per process), at most `jobs` at once, here or as one Slurm array job, then the suite
// folder's summary.json (deterministic), summary.md, timing.json and, for density sweeps,
// density.png.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lgt/scenarios/manifest.h"
#include "lgt/scenarios/process_pool.h"
#include "lgt/scenarios/slurm.h"
#include "lgt/scenarios/suite.h"

namespace lgt::scenarios {

struct SuiteRunOptions {
  SuiteManifest manifest;
  std::string manifest_path;  // recorded in timing.json
  std::filesystem::path dir;  // the suite folder; runs go to dir/runs/<run id>
  // Keep the finished runs already in dir (is_finished_run) and run only the others;
  // dir must then hold a suite (a runs/ folder).
  bool resume = false;
  int jobs = 1;                          // runs at once
  int threads_per_run = 1;               // LibTorch threads of each run
  std::string executable;                // the lgt binary each run is
  std::vector<std::string> environment;  // NAME=value added to each run's environment
  // Once non-zero: no new run starts, the running ones get that signal (process_pool.h).
  const std::atomic<int>* stop = nullptr;
  std::string git_revision, lgt_version;  // of this binary, for resume checks and timing
  std::string started_utc;                // recorded in timing.json
  // Run on Slurm instead of locally (slurm.h): one array job, `jobs` its concurrency limit
  // (<= 0: none); work_dir defaults to <dir>/slurm, job_name to lgt-suite-<name>. With
  // dry_run, only the job script is written (SuiteReport::slurm_script).
  std::optional<SlurmOptions> slurm;
};

// One run that ended (or could not start).
struct SuiteRunEnd {
  const RunSpec* spec = nullptr;
  JobResult result;
  bool stopped = false;  // ended by the stop signal passed on to it: not a failure
  // A failed run: why ("exit code 2", "killed by signal 9", ...), where its stderr went
  // and that file's last lines, each indented by "  | ".
  std::string why, stderr_path, stderr_tail;
  std::size_t done = 0, total = 0, failed = 0;  // runs done (with resumed ones), of all
  double elapsed_s = 0.0;
};

// What run_suite tells its caller while it goes; every method has an empty default and is
// called on run_suite's thread.
class SuiteListener {
 public:
  virtual ~SuiteListener() = default;
  // Before the first run: the plan and how many of its runs a resume keeps.
  virtual void on_plan(const std::vector<RunSpec>& /*plan*/, std::size_t /*kept*/) {}
  virtual void on_run_end(const SuiteRunEnd& /*end*/) {}
  // A run that exited 0 but left no readable metrics.json (counted as failed).
  virtual void on_unreadable(const RunSpec& /*spec*/, const std::filesystem::path& /*file*/) {}
};

struct SuiteReport {
  std::vector<RunSpec> plan;
  std::size_t kept = 0;      // runs a resume kept
  std::size_t finished = 0;  // runs that ran to their end (with the kept ones)
  std::size_t failed = 0;
  // Stopped before every run finished: no summary was written (summary is null).
  bool interrupted = false;
  double wall_s = 0.0;
  nlohmann::json summary;  // summary.json's content
  // Why report.html could not be written ("" when it was): the summary stands either way.
  std::string report_error;
  std::string slurm_script;  // the Slurm backend's job script ("" locally)
  bool dry_run = false;      // the Slurm job was only written, nothing ran
};

// Sets options.jobs and options.threads_per_run from the requested runs at once (`jobs`,
// <= 0: none asked for). Locally: `jobs`, or one run per CPU thread, and the CPU threads
// shared out among them (at least one each). On Slurm: `jobs` is the array's concurrency
// limit (<= 0: none) and each run gets its task's CPUs.
void share_cpus(SuiteRunOptions& options, int jobs, unsigned cpu_threads);

// <results_dir>/suite-<name>-<stamp>, with "-2", "-3" ... appended while that exists.
std::filesystem::path new_suite_dir(const std::filesystem::path& results_dir,
                                    const std::string& name, const std::string& stamp);

// Runs the suite into options.dir. Throws lgt::InputError for a resume without a suite
// folder, lgt::Error when the suite folder cannot be written.
SuiteReport run_suite(const SuiteRunOptions& options, SuiteListener* listener = nullptr);

}  // namespace lgt::scenarios
