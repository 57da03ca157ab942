// The LibTorch half of the predictor (the LGT network, TorchScript modules, training) lives
// in a shared library of its own, liblgt_torch.so, loaded on first use: commands that need
// no network (map, run -p cv|lane, suite, compare, score, render, report) start without
// LibTorch's ~0.4 s of dynamic linking and initialisation. The functions of
// lgt_predictor.h and train.h go through torch_backend(); nothing else needs this header.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lgt/predictor/features.h"
#include "lgt/predictor/lgt_options.h"
#include "lgt/predictor/predictor.h"

namespace lgt::sim {
class PlausibilityChecker;
}  // namespace lgt::sim

namespace lgt::predictor {

struct LgtPredictorOptions;
struct TrainOptions;
struct TrainResult;
struct Sample;

// A network's batched forward passes on prebuilt features (LgtForecaster,
// TorchScriptForecaster hold one).
class ForecasterBackend {
 public:
  virtual ~ForecasterBackend() = default;
  virtual const LgtModelOptions& model_options() const = 0;
  virtual const FeatureOptions& feature_options() const = 0;
  // roads: empty, or one road check per scene (LgtForecaster::forecast).
  virtual std::vector<Forecast> forecast(
      const std::vector<const SceneFeatures*>& scenes,
      const std::vector<const sim::PlausibilityChecker*>& roads) = 0;
};

class TorchBackend {
 public:
  virtual ~TorchBackend() = default;
  virtual std::unique_ptr<Predictor> lgt_predictor(const std::string& checkpoint,
                                                   const LgtPredictorOptions& options) = 0;
  virtual std::unique_ptr<Predictor> torchscript_predictor(const std::string& module,
                                                           int threads) = 0;
  virtual std::unique_ptr<ForecasterBackend> lgt_forecaster(const std::string& checkpoint,
                                                            const LgtPredictorOptions& o) = 0;
  virtual std::unique_ptr<ForecasterBackend> torchscript_forecaster(const std::string& module,
                                                                    int threads) = 0;
  virtual TrainResult train(const TrainOptions& options, const std::vector<Sample>& train,
                            const std::vector<Sample>& val) = 0;
  virtual void write_checkpoint_with_temperature(const std::string& in, const std::string& out,
                                                 double temperature) = 0;
};

// liblgt_torch.so's backend, loaded once: $LGT_TORCH_LIBRARY if set, else beside the
// executable, else <executable's folder>/../lib/lgt/, else the loader's own search (the
// build tree's run path). Throws lgt::InputError (an installation or environment
// problem, as for resource_dir()) naming the places tried and dlerror()'s
// message when none loads.
TorchBackend& torch_backend();

// Whether liblgt_torch.so has been loaded by this process (for tests and `lgt bench`).
bool torch_backend_loaded();

}  // namespace lgt::predictor

// The one symbol liblgt_torch.so exports for the loader.
extern "C" lgt::predictor::TorchBackend* lgt_torch_backend();
