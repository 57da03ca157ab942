#include "lgt/predictor/factory.h"

#include <filesystem>

#include "lgt/core/resources.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/lgt_predictor.h"

namespace lgt::predictor {

std::string default_model_path() { return core::resource_path("predictor/models/lgt_default.pt"); }

const std::vector<std::string>& predictor_names() {
  static const std::vector<std::string> names = {"lgt", "lane", "cv"};
  return names;
}

std::unique_ptr<Predictor> make_predictor(const std::string& name, const std::string& model_path,
                                          int threads) {
  // A checkpoint given to a physics baseline would be ignored: say so instead.
  if (!model_path.empty() && (name == "cv" || name == "lane")) {
    throw InputError("-m " + model_path + ": predictor '" + name +
                     "' uses no checkpoint (-m is for -p lgt)");
  }
  const std::string ts = "torchscript:";
  if (name.rfind(ts, 0) == 0) {
    const std::string path = name.substr(ts.size());
    if (!model_path.empty()) {
      throw InputError("-m " + model_path + ": -p " + name + " names its module itself");
    }
    if (path.empty()) throw InputError("-p torchscript:FILE: no file given");
    if (std::filesystem::is_directory(path)) {
      throw InputError(path + ": is a folder, not a TorchScript module file");
    }
    if (!std::filesystem::exists(path)) throw InputError(path + ": TorchScript module not found");
    return make_torchscript_predictor(path, threads);
  }
  if (name == "cv") return make_constant_velocity();
  if (name == "lane") return make_lane_following();
  if (name == "lgt" || name == "default") {
    const std::string path = model_path.empty() ? default_model_path() : model_path;
    if (std::filesystem::is_directory(path)) {
      throw InputError(path + ": is a folder, not an LGT checkpoint file");
    }
    if (name == "default" && model_path.empty() && !std::filesystem::exists(path)) {
      return make_lane_following();
    }
    if (!std::filesystem::exists(path)) throw InputError(path + ": LGT checkpoint not found");
    LgtPredictorOptions options;
    options.threads = threads;
    return make_lgt_predictor(path, options);
  }
  throw InputError("unknown predictor '" + name +
                   "' (choose lgt, lane, cv or torchscript:FILE.pt)");
}

}  // namespace lgt::predictor
