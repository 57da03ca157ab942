#include "run_common.h"

#include <ctime>
#include <fstream>
#include <system_error>
#include <thread>

#include "lgt/core/resources.h"
#include "lgt/core/run_files.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt_git_revision.h"

namespace lgt::cli {
namespace fs = std::filesystem;

const char* git_revision() { return LGT_GIT_REVISION; }

std::string default_scenario() { return core::resource_path("scenarios/default/default.sumocfg"); }

std::string utc_stamp(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof(buf), format, &tm);
  return buf;
}

fs::path make_run_dir(const std::string& results_dir, const std::string& scenario,
                      const std::string& predictor, int seed) {
  return core::unused_folder(results_dir, scenario + "-" + predictor + "-s" + std::to_string(seed) +
                                              "-" + utc_stamp("%Y%m%d-%H%M%S"));
}

void prepare_output_file(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  if (fs::is_directory(path)) {
    throw InputError(option + " " + path + ": is a folder; give a file name");
  }
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) {
    throw InputError(option + " " + path + ": cannot create folder " + parent.string() + ": " +
                     ec.message());
  }
}

const std::vector<std::string>& run_folder_entries() {
  static const std::vector<std::string> entries = {"metrics.json", "graded.csv", "forecasts.csv",
                                                   "truth.csv",    "tracks.csv", "snapshots",
                                                   "report.html",  "report",     "events"};
  return entries;
}

OutputDir::OutputDir(const fs::path& dir, bool overwrite, const std::string& option) : dir_(dir) {
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw InputError(option + " " + dir.string() + ": exists and is not a folder");
  }
  // What a run killed before it could commit (SIGKILL, a second signal) left behind.
  if (fs::is_directory(status)) remove_stale_temporaries(dir.string(), run_folder_entries());
  if (fs::is_directory(status) && !fs::is_empty(dir, ec)) {
    if (!overwrite) {
      const bool run = fs::exists(dir / "metrics.json");
      throw InputError(option + " " + dir.string() + ": " +
                       (run ? "holds an earlier run (metrics.json)" : "is not empty") +
                       "; pass --overwrite to replace its run files, or choose another folder");
    }
    for (const auto& name : run_folder_entries()) {
      fs::remove_all(dir / name, ec);
      if (ec) {
        throw InputError(option + " " + dir.string() + ": cannot remove " + name + " (" +
                         ec.message() + ")");
      }
    }
  }
  if (!fs::exists(status)) {
    created_ = fs::create_directories(dir, ec);
    if (ec) {
      throw InputError(option + " " + dir.string() + ": cannot create the folder (" + ec.message() +
                       ")");
    }
  }
  // Writable now, not after the whole run has been computed.
  const fs::path probe = dir / ".lgt-write-test";
  if (!std::ofstream(probe)) {
    if (created_) fs::remove(dir, ec);
    throw InputError(option + " " + dir.string() + ": the folder is not writable");
  }
  fs::remove(probe, ec);
}

OutputDir::~OutputDir() {
  if (committed_ || !created_) return;
  std::error_code ec;
  if (fs::is_empty(dir_, ec) && !ec) fs::remove(dir_, ec);
}

nlohmann::json base_manifest(const std::string& command) {
  return {{"lgt_version", LGT_VERSION},
          {"git_revision", git_revision()},
          {"command", command},
          {"started_utc", utc_stamp("%Y-%m-%dT%H:%M:%SZ")},
          {"hardware_threads", std::thread::hardware_concurrency()}};
}

}  // namespace lgt::cli
