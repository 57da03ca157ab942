// The torch-free side of the LibTorch backend (torch_backend.h): finding and loading
// liblgt_torch.so, and the public entry points that forward to it.
#include "lgt/predictor/torch_backend.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>

#include "lgt/maps/error.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/train.h"

namespace lgt::predictor {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLibrary = "liblgt_torch.so";
std::atomic<bool> g_loaded{false};

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

TorchBackend* load() {
  std::vector<std::string> tried;
  const auto try_open = [&](const std::string& path) -> TorchBackend* {
    void* h = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (h == nullptr) {
      const char* e = ::dlerror();
      tried.push_back(path + " (" + (e ? e : "?") + ")");
      return nullptr;
    }
    auto* entry = reinterpret_cast<TorchBackend* (*)()>(::dlsym(h, "lgt_torch_backend"));
    if (entry == nullptr) {
      tried.push_back(path + " (no lgt_torch_backend)");
      return nullptr;
    }
    return entry();
  };
  if (const char* env = std::getenv("LGT_TORCH_LIBRARY"); env != nullptr && *env != '\0') {
    if (auto* b = try_open(env)) return b;
    throw InputError("LGT_TORCH_LIBRARY=" + std::string(env) + ": cannot load: " + tried.back());
  }
  const fs::path dir = executable_dir();
  if (!dir.empty()) {
    for (const fs::path& p : {dir / kLibrary, dir / ".." / "lib" / "lgt" / kLibrary}) {
      if (!fs::exists(p)) continue;
      if (auto* b = try_open(p.lexically_normal().string())) return b;
    }
  }
  if (auto* b = try_open(kLibrary)) return b;  // the run path / LD_LIBRARY_PATH
  std::string all;
  for (const auto& t : tried) all += (all.empty() ? "" : "; ") + t;
  throw InputError("cannot load lgt's LibTorch part (" + std::string(kLibrary) +
                   ", needed for the LGT network, TorchScript modules and training): " + all);
}

}  // namespace

TorchBackend& torch_backend() {
  static std::once_flag once;
  static TorchBackend* backend = nullptr;
  std::call_once(once, [] {
    backend = load();
    g_loaded = true;
  });
  return *backend;
}

bool torch_backend_loaded() { return g_loaded.load(); }

// ---- the public entry points (lgt_predictor.h, train.h) -----------------------------------

struct LgtForecaster::Impl {
  std::unique_ptr<ForecasterBackend> backend;
};

LgtForecaster::LgtForecaster(const std::string& path, const LgtPredictorOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->backend = torch_backend().lgt_forecaster(path, options);
}
LgtForecaster::~LgtForecaster() = default;
const LgtModelOptions& LgtForecaster::model_options() const {
  return impl_->backend->model_options();
}
const FeatureOptions& LgtForecaster::feature_options() const {
  return impl_->backend->feature_options();
}
std::vector<Forecast> LgtForecaster::forecast(
    const std::vector<const SceneFeatures*>& scenes,
    const std::vector<const sim::PlausibilityChecker*>& roads) {
  if (!roads.empty() && roads.size() != scenes.size()) {
    throw Error("LgtForecaster: " + std::to_string(roads.size()) + " road checks for " +
                std::to_string(scenes.size()) + " scenes");
  }
  return impl_->backend->forecast(scenes, roads);
}

struct TorchScriptForecaster::Impl {
  std::unique_ptr<ForecasterBackend> backend;
};

TorchScriptForecaster::TorchScriptForecaster(const std::string& path, int threads)
    : impl_(std::make_unique<Impl>()) {
  impl_->backend = torch_backend().torchscript_forecaster(path, threads);
}
TorchScriptForecaster::~TorchScriptForecaster() = default;
const FeatureOptions& TorchScriptForecaster::feature_options() const {
  return impl_->backend->feature_options();
}
std::vector<Forecast> TorchScriptForecaster::forecast(
    const std::vector<const SceneFeatures*>& scenes) {
  return impl_->backend->forecast(scenes, {});
}

std::unique_ptr<Predictor> make_lgt_predictor(const std::string& checkpoint_path,
                                              const LgtPredictorOptions& options) {
  return torch_backend().lgt_predictor(checkpoint_path, options);
}

std::unique_ptr<Predictor> make_torchscript_predictor(const std::string& module_path, int threads) {
  return torch_backend().torchscript_predictor(module_path, threads);
}

TrainResult train_lgt(const TrainOptions& options, const std::vector<Sample>& train,
                      const std::vector<Sample>& val) {
  return torch_backend().train(options, train, val);
}

void write_checkpoint_with_temperature(const std::string& in, const std::string& out,
                                       double temperature) {
  torch_backend().write_checkpoint_with_temperature(in, out, temperature);
}

}  // namespace lgt::predictor
