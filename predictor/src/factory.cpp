#include "lgt/predictor/factory.h"

#include <filesystem>

#include "lgt/maps/error.h"

namespace lgt::predictor {

std::string default_model_path() {
  return (std::filesystem::path(LGT_SOURCE_DIR) / "predictor" / "models" / "lgt_default.pt")
      .string();
}

std::unique_ptr<Predictor> make_predictor(const std::string& name, const std::string& model_path,
                                          int threads) {
  (void)threads;
  (void)model_path;
  if (name == "cv") return make_constant_velocity();
  if (name == "lane" || name == "default") return make_lane_following();
  throw InputError("unknown predictor '" + name + "' (choose lgt, lane or cv)");
}

}  // namespace lgt::predictor
