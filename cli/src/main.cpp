// lgt: SUMO traffic simulation coupled with the Lane Graph Transformer predictor.
// Exit codes: 0 ok, 2 bad input (file, option, id), 1 internal error; 130/143 a run or
// suite stopped by SIGINT/SIGTERM (interrupt.h).
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "commands.h"
#include "lgt/core/omp_policy.h"
#include "lgt/maps/error.h"
#include "run_common.h"

LGT_PASSIVE_OMP_WAIT_POLICY()

namespace lgt::cli {
int& exit_code() {
  static int code = 0;
  return code;
}
std::vector<CommandSpec>& registry() {
  static std::vector<CommandSpec> specs;
  return specs;
}
}  // namespace lgt::cli

int main(int argc, char** argv) {
  // Large tensors churn mmap: raising the thresholds keeps forward passes steady.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  if (std::getenv("SUMO_HOME") == nullptr) setenv("SUMO_HOME", "/usr/share/sumo", 0);

  const std::string version = std::string("lgt " LGT_VERSION " (") + lgt::cli::git_revision() + ")";
  CLI::App app{
      version +
          "\n"
          "SUMO traffic simulation coupled with the Lane Graph Transformer trajectory predictor:\n"
          "forecast six futures for every vehicle, grade them online against what SUMO then does\n"
          "(Argoverse 2 minADE/minFDE/MR/brier-minFDE), and render forecast pictures headlessly.",
      "lgt"};
  app.set_version_flag("--version", version);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 ok, 2 bad input, 1 internal error, 3 regression (compare), 130/143\n"
      "interrupted by SIGINT/SIGTERM (run, suite, train).\nRun 'lgt <command> --help' for a "
      "command's options.");

  auto& specs = lgt::cli::registry();
  std::sort(specs.begin(), specs.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
  for (const auto& spec : specs) spec.add(app);
  // No floating-point option takes NaN or inf (CLI11's ranges let both through).
  for (auto* sub : app.get_subcommands({})) {
    for (auto* opt : sub->get_options()) {
      if (opt->get_type_name() == "FLOAT") opt->check(lgt::cli::finite_number());
    }
  }

  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const auto* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "lgt: error: unknown command '" << argv[1] << "' (commands: " << names << ")\n";
      return lgt::to_int(lgt::ExitCode::kBadInput);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --version and the like
    std::cerr << "lgt: error: " << e.what() << " (see 'lgt --help')\n";
    return lgt::to_int(lgt::ExitCode::kBadInput);
  } catch (const lgt::InputError& e) {
    std::cerr << "lgt: error: " << e.what() << "\n";
    return lgt::to_int(lgt::ExitCode::kBadInput);
  } catch (const std::filesystem::filesystem_error& e) {
    // A path the file system refuses (too long, not a folder, no permission) is the
    // user's input; the message names it.
    std::cerr << "lgt: error: " << e.what() << "\n";
    return lgt::to_int(lgt::ExitCode::kBadInput);
  } catch (const std::exception& e) {
    std::cerr << "lgt: internal error: " << e.what() << "\n";
    return lgt::to_int(lgt::ExitCode::kInternal);
  }
  return lgt::cli::exit_code();
}
