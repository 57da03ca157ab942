// What the run-like subcommands share: the bundled default, run-folder naming, manifest.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace lgt::cli {

// The bundled default scenario (scenarios/default/default.sumocfg in the source tree).
std::string default_scenario();
// "default" for ".../default/default.sumocfg": the file name without .sumocfg.
std::string scenario_name(const std::string& sumocfg);
// <results_dir>/<scenario>-<predictor>-s<seed>-<UTC timestamp>, made unique.
std::filesystem::path make_run_dir(const std::string& results_dir, const std::string& scenario,
                                   const std::string& predictor, int seed);
// The current UTC time formatted with strftime's format.
std::string utc_stamp(const char* format);
// The git revision of the build ("<12 hex>", "-dirty" with uncommitted changes, or
// "unknown"), refreshed at every build; only run_common.cpp sees the generated header.
const char* git_revision();
// lgt version, git revision, command, UTC start time, host cores.
nlohmann::json base_manifest(const std::string& command);

}  // namespace lgt::cli
