// Where lgt's resources are at run time: the bundled scenarios (scenarios/<name>/), the
// suite manifests (scenarios/suites/) and the shipped weights (predictor/models/), laid
// out below one folder as in the source tree.
#pragma once

#include <filesystem>
#include <string>

namespace lgt::core {

// The first of:
//   1. $LGT_RESOURCE_DIR, when set (an error if it is not a folder);
//   2. <prefix>/share/lgt, where <prefix>/bin holds the running executable (an installed
//      lgt, wherever the prefix was moved);
//   3. the source tree, for executables inside the build tree, or code loaded from a
//      shared object there (the Python package in build/python; development).
// Throws lgt::InputError naming the places it looked when none applies. Found once per
// process.
const std::filesystem::path& resource_dir();

// resource_dir() / relative, as a string.
std::string resource_path(const std::filesystem::path& relative);

}  // namespace lgt::core
