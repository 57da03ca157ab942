// lgt suite: scenarios x seeds x scales x predictors from a manifest, every run its own
// `lgt run` process (libsumo holds one simulation per process), at most -j at once; then
// summary.json (deterministic), summary.md, timing.json and, for density sweeps, density.png.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "commands.h"
#include "interrupt.h"
#include "lgt/core/resources.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt/scenarios/manifest.h"
#include "lgt/scenarios/process_pool.h"
#include "lgt/scenarios/suite.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;
namespace sc = lgt::scenarios;
using nlohmann::json;

struct SuiteArgs {
  std::string manifest;
  int jobs = 0;  // 0 = hardware threads
  std::string scales;
  std::string out;
  std::string results_dir = "lgt-results";
  double end_s = -1.0;
  bool resume = false;
};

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

// "  plausibility lane: acc@0.1s 25.6% (truth 18.1%), ..." from a summary group's entries.
std::string plausibility_line(const std::string& predictor, const json& p) {
  const json modes = p.value(sc::kPlausibilityModes, json::object());
  const json truth = p.value(sc::kPlausibilityTruth, json::object());
  std::string line = "  plausibility " + predictor + ":";
  for (const auto& m : sc::plausibility_metrics()) {
    const bool share = std::string(m.key) != "wiggle_mean_rad";
    const auto v = [&](const json& e) {
      const json x = e.value(m.key, json(nullptr));
      if (!x.is_number()) return std::string("-");
      char buf[32];
      std::snprintf(buf, sizeof(buf), share ? "%.1f%%" : "%.3f rad",
                    (share ? 100.0 : 1.0) * x.get<double>());
      return std::string(buf);
    };
    line += std::string(line.back() == ':' ? " " : ", ") + m.label + " " + v(modes) + " (truth " +
            v(truth) + ")";
  }
  return line + "\n";
}

int suite(const SuiteArgs& a) {
  // SIGINT/SIGTERM: no new run starts, the running ones get the signal and are waited for.
  const InterruptGuard interrupt("lgt suite");
  const std::string manifest_path =
      a.manifest.empty() ? core::resource_path("scenarios/suites/default.json") : a.manifest;
  sc::ManifestOptions mo;
  mo.bundled_dir = core::resource_path("scenarios");
  mo.known_predictors = {"lgt", "lane", "cv"};
  sc::SuiteManifest m = sc::load_manifest(manifest_path, mo);
  if (!a.scales.empty()) m.scales = sc::parse_scale_list(a.scales);
  if (a.end_s > 0.0) m.end_s = a.end_s;

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = a.jobs > 0 ? a.jobs : static_cast<int>(hw);
  const int threads = std::max(1, static_cast<int>(hw) / jobs);
  fs::path dir = a.out;
  if (a.resume && dir.empty()) throw InputError("--resume needs -o SUITE_DIR, the suite to resume");
  if (a.resume && !fs::is_directory(dir / "runs")) {
    throw InputError("--resume -o " + dir.string() + ": no suite folder there (no runs/)");
  }
  if (dir.empty()) {
    dir = fs::path(a.results_dir) / ("suite-" + m.name + "-" + utc_stamp("%Y%m%d-%H%M%S"));
    for (int i = 2; fs::exists(dir); ++i) {
      dir = fs::path(a.results_dir) /
            ("suite-" + m.name + "-" + utc_stamp("%Y%m%d-%H%M%S") + "-" + std::to_string(i));
    }
  }
  const fs::path runs_dir = dir / "runs";
  fs::create_directories(runs_dir);
  // The summary files of an earlier suite here go first: they are only ever there for a
  // suite that ran to its end (with what a second signal or SIGKILL left of their writing).
  const std::vector<std::string> summary_files = {"summary.json", "summary.md", "timing.json",
                                                  "density.png"};
  remove_stale_temporaries(dir.string(), summary_files);
  for (const auto& f : summary_files) fs::remove(dir / f);

  const std::vector<sc::RunSpec> plan = sc::plan_runs(m);
  std::vector<sc::Job> job_list;
  std::vector<std::size_t> to_run;  // plan indices; with --resume the unfinished ones only
  std::vector<json> kept(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const auto& r = plan[i];
    const fs::path rd = runs_dir / r.id;
    if (a.resume) {
      json metrics = read_metrics(rd);
      if (sc::is_finished_run(metrics, m, r, git_revision())) {
        kept[i] = std::move(metrics);
        continue;
      }
    }
    fs::remove_all(rd);  // never read a stale metrics.json from an earlier suite
    fs::create_directories(rd);
    to_run.push_back(i);
    job_list.push_back({sc::run_arguments(m, r, rd.string(), threads), (rd / "stdout.log").string(),
                        (rd / "stderr.log").string()});
  }
  const auto n = [](std::size_t k, const char* what) {
    return std::to_string(k) + " " + what + (k == 1 ? "" : "s");
  };
  std::cerr << "lgt suite: " << m.name << " (" << manifest_path
            << "): " << n(m.scenarios.size(), "scenario") << " x " << n(m.seeds.size(), "seed")
            << " x " << n(m.scales.size(), "scale") << " x " << n(m.predictors.size(), "predictor")
            << " = " << n(plan.size(), "run") << ", " << jobs << " at a time -> " << dir.string()
            << "\n";
  if (a.resume) {
    std::cerr << "lgt suite: --resume: " << plan.size() - to_run.size() << " of "
              << n(plan.size(), "run") << " already finished, " << to_run.size() << " to run\n";
  }

  const bool tty = ::isatty(STDERR_FILENO) != 0;
  std::size_t done = plan.size() - to_run.size(), failed = 0;
  const std::string started_utc = utc_stamp("%Y-%m-%dT%H:%M:%SZ");
  const auto t0 = std::chrono::steady_clock::now();
  const auto on_done = [&](std::size_t job, const sc::JobResult& r) {
    const std::size_t i = to_run[job];
    ++done;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Stopped by the signal passed on to it: not a failure of the run itself.
    const bool stopped = interrupt.signal() != 0 && !r.ok();
    if (!r.ok() && !stopped) {
      ++failed;
      std::string why = r.error.empty() ? (r.signal ? "killed by signal " + std::to_string(r.signal)
                                                    : "exit code " + std::to_string(r.exit_code))
                                        : r.error;
      if (tty) std::fprintf(stderr, "\r\033[K");
      std::fprintf(stderr, "FAILED %s (%s); last lines of %s:\n%s", plan[i].id.c_str(), why.c_str(),
                   job_list[job].stderr_path.c_str(),
                   indent(sc::tail_of_file(job_list[job].stderr_path, 12), "  | ").c_str());
    }
    char line[256];
    std::snprintf(line, sizeof(line), "[%zu/%zu runs done, %zu failed, %.0f s] %s %s (%.1f s)",
                  done, plan.size(), failed, elapsed,
                  r.ok() ? "ok" : (stopped ? "interrupted" : "FAILED"), plan[i].id.c_str(),
                  r.wall_s);
    if (tty) {
      std::fprintf(stderr, "\r%s\033[K%s", line, done == plan.size() ? "\n" : "");
    } else {
      std::fprintf(stderr, "%s\n", line);
    }
    std::fflush(stderr);
  };
  const std::vector<sc::JobResult> job_results =
      sc::run_jobs(sc::self_executable(), job_list, jobs, on_done, &interrupt.flag(),
                   {std::string(kSuitePidVariable) + "=" + std::to_string(::getpid())});
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t finished = plan.size() - to_run.size();
  for (const auto& r : job_results) finished += r.ok() ? 1 : 0;
  // A signal after the last run ended stopped nothing: the summary is written as usual.
  if (interrupt.signal() != 0 && finished < plan.size()) {
    // No summary of a part of the suite: the finished runs stay, --resume runs the rest.
    if (tty) std::cerr << "\n";
    std::cerr << "lgt suite: interrupted by " << signal_name(interrupt.signal()) << ": " << finished
              << " of " << n(plan.size(), "run") << " finished, no summary written; 'lgt suite "
              << manifest_path << " --resume -o " << dir.string() << "' runs the rest\n";
    return interrupt.exit_code();
  }
  // Every plan entry's result: the runs kept by --resume count as done with exit 0.
  std::vector<sc::JobResult> results(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (kept[i].is_null()) continue;
    results[i].exit_code = 0;
    results[i].started = true;
    results[i].wall_s = kept[i]["manifest"].value("wall_s", 0.0);
  }
  for (std::size_t job = 0; job < to_run.size(); ++job) results[to_run[job]] = job_results[job];

  std::vector<sc::RunOutcome> outcomes;
  json timing_runs = json::object();
  double sum_wall = 0.0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    sc::RunOutcome o;
    o.spec = plan[i];
    o.exit_code = results[i].exit_code;
    if (results[i].ok()) {
      const fs::path mj = runs_dir / plan[i].id / "metrics.json";
      o.metrics = kept[i].is_null() ? read_metrics(runs_dir / plan[i].id) : kept[i];
      o.ok = o.metrics.is_object() && o.metrics.contains("overall");
      if (!o.ok) {
        ++failed;
        std::fprintf(stderr, "FAILED %s: exit 0 but no readable %s\n", plan[i].id.c_str(),
                     mj.string().c_str());
      }
    }
    outcomes.push_back(o);
    timing_runs[plan[i].id] = {{"wall_s", results[i].wall_s},
                               {"exit_code", results[i].exit_code},
                               {"resumed", !kept[i].is_null()}};
    sum_wall += results[i].wall_s;
  }

  const json summary = sc::make_summary(m, outcomes);
  write_file_atomic((dir / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomic((dir / "summary.md").string(), sc::summary_markdown(summary));
  if (m.scales.size() > 1) sc::write_density_plot(summary, (dir / "density.png").string());
  const json timing = {{"started_utc", started_utc},
                       {"manifest", fs::absolute(manifest_path).lexically_normal().string()},
                       {"lgt_version", LGT_VERSION},
                       {"git_revision", git_revision()},
                       {"jobs", jobs},
                       {"threads_per_run", threads},
                       {"hardware_threads", hw},
                       {"runs_total", plan.size()},
                       {"runs_failed", failed},
                       {"wall_s", wall_s},
                       {"sum_run_wall_s", sum_wall},
                       {"runs", timing_runs}};
  write_file_atomic((dir / "timing.json").string(), timing.dump(2) + "\n");

  char buf[256];
  for (const auto& p : m.predictors) {
    const json& g = summary["overall"][p];
    const auto v = [&](const char* k) { return g[k].is_number() ? g[k].get<double>() : NAN; };
    std::snprintf(buf, sizeof(buf),
                  "overall %-6s n %6lld  minADE6 %.3f  minFDE6 %.3f  MR6 %.3f  "
                  "b-minFDE6 %.3f  minFDE1 %.3f\n",
                  p.c_str(), g["count"].get<long long>(), v("min_ade6"), v("min_fde6"), v("mr6"),
                  v("b_min_fde6"), v("min_fde1"));
    std::cout << buf << plausibility_line(p, g.value("plausibility", json::object()));
  }
  std::snprintf(buf, sizeof(buf), "%zu runs in %.1f s wall (%d at a time), %zu failed\n",
                plan.size(), wall_s, jobs, failed);
  std::cout << buf << "results: " << dir.string() << "/summary.md\n";
  return failed > 0 ? 1 : 0;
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
      "then runs only what did not finish.");
  cmd->add_option("manifest", opts->manifest,
                  "suite manifest JSON (default: the bundled scenarios/suites/default.json)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-j,--jobs", opts->jobs, "runs at once (default: the number of CPU threads)")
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
  cmd->callback([opts] { exit_code() = suite(*opts); });
}

LGT_REGISTER_COMMAND(30, add);

}  // namespace
}  // namespace lgt::cli
