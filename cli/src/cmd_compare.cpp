// lgt compare BASE NEW: two runs or two suites, metric by metric; exit 3 when NEW is worse
// than BASE beyond the tolerance on any metric (2 = inputs that cannot be compared).
#include <iostream>
#include <memory>

#include "commands.h"
#include "lgt/core/error.h"
#include "lgt/scenarios/compare.h"

namespace lgt::cli {
namespace {

namespace sc = lgt::scenarios;

struct CompareArgs {
  std::string base, now;
  sc::CompareOptions options;
};

int compare(const CompareArgs& a) {
  const sc::LoadedResult base = sc::load_result(a.base);
  const sc::LoadedResult now = sc::load_result(a.now);
  const sc::CompareReport report = sc::compare_results(base, now, a.options);
  std::cout << sc::format_report(report, a.options, base.file, now.file);
  return to_int(report.regression() ? ExitCode::kRegression : ExitCode::kOk);
}

void add(CLI::App& app) {
  auto opts = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare two run folders (metrics.json) or two suite folders (summary.json) metric by\n"
      "metric (lower is better for all), the plausibility shares of the modes included (the\n"
      "truth's are notes). A change counts when it exceeds both tolerances.\n"
      "Exit 0 = no regression, 3 = NEW worse than BASE on some metric (named in the last\n"
      "line), 2 = the inputs cannot be compared.");
  cmd->add_option("base", opts->base,
                  "BASE: run or suite folder (or its metrics.json / summary.json)")
      ->required();
  cmd->add_option("new", opts->now, "NEW: run or suite folder of the same kind")->required();
  cmd->add_option("--tolerance", opts->options.tolerance, "relative tolerance, of |BASE|")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e6));
  cmd->add_option("--abs-tolerance", opts->options.abs_tolerance,
                  "absolute tolerance, in the metric's unit (m; MR and shares as fractions; rad)")
      ->capture_default_str()
      ->check(finite_in(0.0, 1e6));
  cmd->callback([opts] { exit_code() = compare(*opts); });
}

LGT_REGISTER_COMMAND(35, add);

}  // namespace
}  // namespace lgt::cli
