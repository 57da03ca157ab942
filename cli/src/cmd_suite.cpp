// lgt suite: scenarios x seeds x scales x predictors from a manifest, every run its own
// `lgt run` process, at most -j at once (scenarios::run_suite), then the overall table.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "commands.h"
#include "interrupt.h"
#include "lgt/core/resources.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/factory.h"
#include "lgt/scenarios/manifest.h"
#include "lgt/scenarios/run_suite.h"
#include "lgt/scenarios/suite_console.h"
#include "run_common.h"
#include "slurm_args.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;
namespace sc = lgt::scenarios;

struct SuiteArgs {
  std::string manifest;
  int jobs = 0;  // 0 = hardware threads
  std::string scales;
  std::string out;
  std::string results_dir = "lgt-results";
  double end_s = -1.0;
  bool resume = false;
  SlurmArgs slurm;
};

int suite(const SuiteArgs& a, const CLI::App& cmd) {
  // SIGINT/SIGTERM: no new run starts, the running ones get the signal and are waited for.
  const InterruptGuard interrupt("lgt suite");
  if (a.resume && a.out.empty()) {
    throw InputError("--resume needs -o SUITE_DIR, the suite to resume");
  }
  const std::string manifest_path =
      a.manifest.empty() ? core::resource_path("scenarios/suites/default.json") : a.manifest;
  sc::ManifestOptions mo;
  mo.bundled_dir = core::resource_path("scenarios");
  mo.known_predictors = predictor::predictor_names();
  sc::SuiteManifest m = sc::load_manifest(manifest_path, mo);
  if (!a.scales.empty()) m.scales = sc::parse_scale_list(a.scales);
  if (a.end_s > 0.0) m.end_s = a.end_s;

  sc::SuiteRunOptions so;
  so.manifest = std::move(m);
  so.manifest_path = manifest_path;
  so.resume = a.resume;
  so.slurm = slurm_options(cmd, a.slurm);
  so.executable = sc::self_executable();
  sc::share_cpus(so, a.jobs, std::thread::hardware_concurrency());
  if (so.slurm) {
    print_queue_changes(*so.slurm, "lgt suite");
  } else {
    // Each run stops when this process dies (stop_with_suite); not for Slurm tasks, whose
    // parent is the job's shell.
    so.environment = {std::string(kSuitePidVariable) + "=" + std::to_string(::getpid())};
  }
  so.stop = &interrupt.flag();
  so.git_revision = git_revision();
  so.lgt_version = LGT_VERSION;
  so.started_utc = utc_stamp("%Y-%m-%dT%H:%M:%SZ");
  so.dir = a.out.empty()
               ? sc::new_suite_dir(a.results_dir, so.manifest.name, utc_stamp("%Y%m%d-%H%M%S"))
               : fs::path(a.out);
  sc::SuiteConsole printer(so, manifest_path);
  const sc::SuiteReport report = sc::run_suite(so, &printer);
  if (report.dry_run) {
    sc::print_suite_dry_run(std::cout, so, report);
    return 0;
  }
  if (report.interrupted) {
    if (printer.tty()) std::cerr << "\n";
    sc::print_suite_interrupted(std::cerr, so, report, signal_name(interrupt.signal()));
    return interrupt.exit_code();
  }
  sc::print_suite_report(std::cout, std::cerr, so, report);
  return report.failed > 0 ? 1 : 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<SuiteArgs>();
  auto* cmd = app.add_subcommand(
      "suite",
      "Run a suite: every scenario x seed x scale x predictor of a manifest, each run in its\n"
      "own process, at most -j at once; writes summary.json (deterministic), summary.md,\n"
      "timing.json and, with several scales, density.png. Exit 1 when any run failed.\n"
      "SIGINT/SIGTERM: no new run starts, the running ones are stopped (each writes what it\n"
      "graded, marked interrupted) and waited for; no summary; exit 130/143. --resume -o DIR\n"
      "then runs only what did not finish. --backend slurm: the runs as one sbatch array job\n"
      "on a Slurm cluster, merged the same way (docs/cluster.md).");
  cmd->add_option("manifest", opts->manifest,
                  "suite manifest JSON (default: the bundled scenarios/suites/default.json)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-j,--jobs", opts->jobs,
                  "runs at once (default: the number of CPU threads; with --backend slurm: "
                  "the array's limit, default none)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--scale", opts->scales,
                  "comma-separated demand scales, e.g. 0.5,1,2 (overrides the manifest's): a "
                  "density sweep with metric-versus-density tables and density.png");
  cmd->add_option("--end", opts->end_s,
                  "stop each run after this many simulated seconds "
                  "(overrides the manifest's end_s)")
      ->check(finite_in(0.0, 1e7, true));
  cmd->add_option("-o,--out", opts->out,
                  "the suite folder (default: <results-dir>/suite-<name>-<UTC time>)");
  cmd->add_option("-r,--results-dir", opts->results_dir, "where the default suite folder goes")
      ->capture_default_str();
  cmd->add_flag("--resume", opts->resume,
                "continue the suite in -o DIR: keep its finished runs (complete, not "
                "interrupted, same settings and git revision), run the others again");
  add_slurm_options(*cmd, opts->slurm);
  cmd->callback([opts, cmd] { exit_code() = suite(*opts, *cmd); });
}

LGT_REGISTER_COMMAND(30, add);

}  // namespace
}  // namespace lgt::cli
