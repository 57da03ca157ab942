// lgt report RUN_DIR: (re)writes a run folder's report.html from its files.
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "lgt/scenarios/report.h"

namespace lgt::cli {
namespace {

void add(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "report",
      "Write report.html into a run folder of lgt run (which writes it too): the metric\n"
      "tables, charts of the error over simulated time, by manoeuvre and the calibration\n"
      "(PNG in report/), the plausibility shares and the snapshot gallery with a filter.\n"
      "Self-contained: no network, no script library.");
  cmd->add_option("run", *dir, "run folder (holds metrics.json)")->required();
  cmd->callback([dir] {
    scenarios::write_run_report(*dir);
    std::cout << "report: " << (std::filesystem::path(*dir) / "report.html").string() << "\n";
  });
}

}  // namespace

LGT_REGISTER_COMMAND(45, add);

}  // namespace lgt::cli
