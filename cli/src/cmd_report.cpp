// lgt report DIR: (re)writes the report.html of a run folder (metrics.json) or of a suite
// folder (summary.json) from its files.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "lgt/core/error.h"
#include "lgt/scenarios/report.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir;
  std::string baseline;
};

void add(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report",
      "Write report.html into a run folder of lgt run or a suite folder of lgt suite (both\n"
      "write it too). A run's: the metric tables, charts of the error against the horizon,\n"
      "over simulated time, by manoeuvre and the calibration (PNG in report/), the\n"
      "plausibility shares and the snapshot gallery with a filter. A suite's: the overall\n"
      "and per-scenario tables, minFDE6 by scenario, the density plot, every run linked to\n"
      "its own page, and with --baseline lgt compare's table against another suite.\n"
      "Self-contained: no network, no script library.");
  cmd->add_option("dir", a->dir, "run folder (holds metrics.json) or suite folder (summary.json)")
      ->required();
  cmd->add_option("--baseline", a->baseline,
                  "suite folder (or summary.json) to compare a suite against");
  cmd->callback([a] {
    const fs::path dir(a->dir);
    if (fs::exists(dir / "summary.json")) {
      scenarios::write_suite_report(dir, a->baseline);
    } else {
      if (!a->baseline.empty()) {
        throw InputError("--baseline: " + a->dir + " is not a suite folder (no summary.json)");
      }
      scenarios::write_run_report(dir);
    }
    std::cout << "report: " << (dir / "report.html").string() << "\n";
  });
}

}  // namespace

LGT_REGISTER_COMMAND(45, add);

}  // namespace lgt::cli
