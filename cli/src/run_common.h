// What the run-like subcommands share: the bundled default, run-folder naming, manifest.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lgt::cli {

// The bundled default scenario (scenarios/default/default.sumocfg in the source tree).
std::string default_scenario();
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

// Makes `path` (an output file given by `option`; "" = none) writable before any work:
// lgt::InputError "<option> <path>: ..." when it is a folder or its folder cannot be
// created; creates that folder.
void prepare_output_file(const std::string& option, const std::string& path);

// The files and folders a run writes into its folder (what --overwrite clears).
const std::vector<std::string>& run_folder_entries();

// A run's output folder, made ready before anything is computed. Throws lgt::InputError
// when `dir` is a file, cannot be created or written, or is a non-empty folder and
// `overwrite` is false (the temporary files of a run killed before it committed do not
// count: they are removed first); with `overwrite` the entries of run_folder_entries() are removed
// first, so no file of an earlier run sits beside the new metrics.json. Unless commit()
// is called, the destructor removes the folder again when this created it and it is
// still empty (a failed run leaves no empty folder behind).
class OutputDir {
 public:
  OutputDir(const std::filesystem::path& dir, bool overwrite, const std::string& option = "-o");
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  const std::filesystem::path& path() const { return dir_; }
  void commit() { committed_ = true; }

 private:
  std::filesystem::path dir_;
  bool created_ = false, committed_ = false;
};

}  // namespace lgt::cli
