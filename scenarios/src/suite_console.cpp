#include "lgt/scenarios/suite_console.h"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lgt/core/metric_keys.h"
#include "lgt/scenarios/slurm.h"

namespace lgt::scenarios {
namespace {

using nlohmann::json;

// "  plausibility lane: acc@0.1s 25.6% (truth 18.1%), ..." from a summary group's entries.
std::string plausibility_line(const std::string& predictor, const json& p) {
  const json modes = p.value(kPlausibilityModes, json::object());
  const json truth = p.value(kPlausibilityTruth, json::object());
  std::string line = "  plausibility " + predictor + ":";
  for (const auto& m : plausibility_metrics()) {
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

}  // namespace

std::string run_count(std::size_t k) { return std::to_string(k) + (k == 1 ? " run" : " runs"); }

SuiteConsole::SuiteConsole(const SuiteRunOptions& options, std::string manifest_path,
                           std::FILE* err)
    : options_(options),
      manifest_path_(std::move(manifest_path)),
      err_(err),
      tty_(::isatty(::fileno(err)) != 0) {}

void SuiteConsole::on_plan(const std::vector<RunSpec>& plan, std::size_t kept) {
  const auto n = [](std::size_t k, const char* what) {
    return std::to_string(k) + " " + what + (k == 1 ? "" : "s");
  };
  const auto& m = options_.manifest;
  const bool slurm = options_.slurm.has_value();
  std::string how = slurm ? "as one Slurm array job" : "";
  if (!slurm || options_.jobs > 0) {
    how += std::string(slurm ? ", " : "") + std::to_string(options_.jobs) + " at a time";
  }
  std::fprintf(err_, "lgt suite: %s (%s): %s x %s x %s x %s = %s, %s -> %s\n", m.name.c_str(),
               manifest_path_.c_str(), n(m.scenarios.size(), "scenario").c_str(),
               n(m.seeds.size(), "seed").c_str(), n(m.scales.size(), "scale").c_str(),
               n(m.predictors.size(), "predictor").c_str(), run_count(plan.size()).c_str(),
               how.c_str(), options_.dir.string().c_str());
  if (options_.resume) {
    std::fprintf(err_, "lgt suite: --resume: %zu of %s already finished, %zu to run\n", kept,
                 run_count(plan.size()).c_str(), plan.size() - kept);
  }
  std::fflush(err_);
}

void SuiteConsole::on_run_end(const SuiteRunEnd& e) {
  const char* id = e.spec->id.c_str();
  if (!e.why.empty()) {
    if (tty_) std::fprintf(err_, "\r\033[K");
    std::fprintf(err_, "FAILED %s (%s); last lines of %s:\n%s", id, e.why.c_str(),
                 e.stderr_path.c_str(), e.stderr_tail.c_str());
  }
  char line[256];
  std::snprintf(line, sizeof(line), "[%zu/%zu runs done, %zu failed, %.0f s] %s %s (%.1f s)",
                e.done, e.total, e.failed, e.elapsed_s,
                e.result.ok() ? "ok" : (e.stopped ? "interrupted" : "FAILED"), id, e.result.wall_s);
  if (tty_) {
    std::fprintf(err_, "\r%s\033[K%s", line, e.done == e.total ? "\n" : "");
  } else {
    std::fprintf(err_, "%s\n", line);
  }
  std::fflush(err_);
}

void SuiteConsole::on_unreadable(const RunSpec& spec, const std::filesystem::path& file) {
  std::fprintf(err_, "FAILED %s: exit 0 but no readable %s\n", spec.id.c_str(),
               file.string().c_str());
  std::fflush(err_);
}

void print_suite_report(std::ostream& out, std::ostream& err, const SuiteRunOptions& options,
                        const SuiteReport& report) {
  char buf[256];
  namespace k = core::metric;
  for (const auto& p : options.manifest.predictors) {
    const json& g = report.summary["overall"][p];
    const auto v = [&](const char* key) { return g[key].is_number() ? g[key].get<double>() : NAN; };
    std::snprintf(buf, sizeof(buf),
                  "overall %-6s n %6lld  minADE6 %.3f  minFDE6 %.3f  MR6 %.3f  "
                  "b-minFDE6 %.3f  minFDE1 %.3f\n",
                  p.c_str(), g["count"].get<long long>(), v(k::kMinAde6.key), v(k::kMinFde6.key),
                  v(k::kMr6.key), v(k::kBMinFde6.key), v(k::kMinFde1.key));
    out << buf << plausibility_line(p, g.value("plausibility", json::object()));
  }
  const std::string at_once =
      options.jobs > 0 ? std::to_string(options.jobs) + " at a time" : "Slurm array, no limit";
  std::snprintf(buf, sizeof(buf), "%zu runs in %.1f s wall (%s), %zu failed\n", report.plan.size(),
                report.wall_s, at_once.c_str(), report.failed);
  out << buf;
  if (report.report_error.empty()) {
    out << "report: " << (options.dir / "report.html").string() << "\n";
  } else {
    err << "lgt suite: note: no report.html: " << report.report_error << "\n";
  }
  out << "results: " << options.dir.string() << "/summary.md\n";
}

void print_suite_dry_run(std::ostream& out, const SuiteRunOptions& options,
                         const SuiteReport& report) {
  out << "job script: " << report.slurm_script << "\nsubmit it with: sbatch "
      << shell_quote(report.slurm_script) << "\nwhen it has ended: lgt suite "
      << shell_quote(options.manifest_path) << " --resume -o " << shell_quote(options.dir.string())
      << " (keeps the finished runs, writes the summary)\n";
}

void print_suite_interrupted(std::ostream& err, const SuiteRunOptions& options,
                             const SuiteReport& report, const std::string& signal) {
  err << "lgt suite: interrupted by " << signal << ": " << report.finished << " of "
      << run_count(report.plan.size()) << " finished, no summary written; 'lgt suite "
      << options.manifest_path << " --resume -o " << options.dir.string() << "' runs the rest\n";
}

}  // namespace lgt::scenarios
