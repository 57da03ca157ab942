// lgt run: a scenario end to end — SUMO steps, the predictor forecasts every vehicle on
// each tick, the scorer grades online, the results land in a run folder. The options are
// in run_options.cpp; the run itself is scenarios::ScenarioRun (run_scenario.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "interrupt.h"
#include "lgt/scenarios/run_scenario.h"
#include "run_common.h"
#include "run_options.h"

namespace lgt::cli {
namespace {

namespace fs = std::filesystem;

int run(const RunArgs& a) {
  // SIGINT/SIGTERM from here on stop the loop; the run folder is still written in full.
  const InterruptGuard interrupt("lgt run");
  stop_with_suite();
  scenarios::ScenarioRun run(request_of(a, interrupt.flag()));
  OutputDir out_dir(a.out.empty()
                        ? make_run_dir(a.results_dir, run.scenario(), run.predictor(), a.seed)
                        : fs::path(a.out),
                    a.overwrite, a.out.empty() ? "-r" : "-o");
  const scenarios::RunOutcome outcome = run.run(out_dir.path());
  out_dir.commit();
  scenarios::print_run_summary(std::cout, std::cerr, outcome, a.quiet);
  return outcome.stop_signal ? interrupted_exit_code(outcome.stop_signal) : 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run a SUMO scenario in closed loop: forecast every vehicle each prediction tick, grade\n"
      "each forecast when its 6 s horizon has elapsed (AV2 metrics), write a run folder.\n"
      "SIGINT/SIGTERM stop the run: the folder is still written with what was graded so far,\n"
      "marked \"interrupted\": true, and lgt exits 130/143 (a second signal exits at once).");
  add_run_options(cmd, *opts);
  cmd->callback([opts] { exit_code() = run(*opts); });
}

LGT_REGISTER_COMMAND(10, add);

}  // namespace
}  // namespace lgt::cli
