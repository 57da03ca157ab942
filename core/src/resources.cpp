#include "lgt/core/resources.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

#include "lgt/core/error.h"

namespace lgt::core {
namespace fs = std::filesystem;
namespace {

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// True when `p` lies inside `dir` (both made absolute and normal).
bool inside(const fs::path& p, const fs::path& dir) {
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(p, ec), b = fs::weakly_canonical(dir, ec);
  const auto mismatch = std::mismatch(b.begin(), b.end(), a.begin(), a.end());
  return mismatch.first == b.end();
}

// The file this code was loaded from: the executable, or the shared object lgt::core is
// linked into (the Python package's module).
fs::path this_image() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<const void*>(&this_image), &info) == 0 ||
      info.dli_fname == nullptr || *info.dli_fname == '\0') {
    return {};
  }
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : p;
}

fs::path find() {
  if (const char* env = std::getenv("LGT_RESOURCE_DIR"); env != nullptr && *env != '\0') {
    if (!is_dir(env)) throw InputError(std::string("LGT_RESOURCE_DIR=") + env + ": not a folder");
    return fs::path(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path installed = ec ? fs::path() : exe.parent_path().parent_path() / "share" / "lgt";
  if (!installed.empty() && is_dir(installed / "scenarios")) return installed;
  const fs::path image = this_image();
  const bool in_build_tree =
      (!ec && inside(exe, LGT_BINARY_DIR)) || (!image.empty() && inside(image, LGT_BINARY_DIR));
  if (in_build_tree && is_dir(LGT_SOURCE_DIR)) return fs::path(LGT_SOURCE_DIR);
  throw InputError("lgt's bundled scenarios and weights are not found: looked in " +
                   (installed.empty() ? std::string("<unknown prefix>") : installed.string()) +
                   " (install with cmake --install, or set LGT_RESOURCE_DIR)");
}

}  // namespace

const fs::path& resource_dir() {
  static const fs::path dir = find();
  return dir;
}

std::string resource_path(const fs::path& relative) { return (resource_dir() / relative).string(); }

}  // namespace lgt::core
