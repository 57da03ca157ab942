// Predictors by name, as the CLI offers them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lgt/predictor/predictor.h"

namespace lgt::predictor {

// The shipped LGT weights (predictor/models/lgt_default.pt in the source tree).
std::string default_model_path();

// The predictors by name: "lgt", "lane", "cv" (the order tables list them in).
const std::vector<std::string>& predictor_names();

// name: one of predictor_names(), "default" (lgt when the shipped weights exist, else lane
// — a checkout without trained weights still runs end to end), or "torchscript:FILE" (a
// module exported from Python, docs/plugins.md).
// model_path: LGT checkpoint ("" = the shipped one). threads: LibTorch CPU threads.
// Throws lgt::InputError on an unknown name, an unreadable checkpoint (or a folder), or a
// model_path given to cv or lane (which use none).
std::unique_ptr<Predictor> make_predictor(const std::string& name, const std::string& model_path,
                                          int threads);

}  // namespace lgt::predictor
