#include "run_common.h"

#include <ctime>
#include <thread>

#include "lgt_git_revision.h"

namespace lgt::cli {
namespace fs = std::filesystem;

const char* git_revision() { return LGT_GIT_REVISION; }

std::string default_scenario() {
  return (fs::path(LGT_SOURCE_DIR) / "scenarios" / "default" / "default.sumocfg").string();
}

std::string scenario_name(const std::string& sumocfg) {
  std::string name = fs::path(sumocfg).filename().string();
  const std::string ext = ".sumocfg";
  if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0) {
    name.resize(name.size() - ext.size());
  }
  return name;
}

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
  const std::string base =
      scenario + "-" + predictor + "-s" + std::to_string(seed) + "-" + utc_stamp("%Y%m%d-%H%M%S");
  fs::path dir = fs::path(results_dir) / base;
  for (int i = 2; fs::exists(dir); ++i)
    dir = fs::path(results_dir) / (base + "-" + std::to_string(i));
  return dir;
}

nlohmann::json base_manifest(const std::string& command) {
  return {{"lgt_version", LGT_VERSION},
          {"git_revision", git_revision()},
          {"command", command},
          {"started_utc", utc_stamp("%Y-%m-%dT%H:%M:%SZ")},
          {"hardware_threads", std::thread::hardware_concurrency()}};
}

}  // namespace lgt::cli
