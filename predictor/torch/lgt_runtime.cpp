// liblgt_torch.so (torch_backend.h): LibTorch inference (the LGT predictor, TorchScript
// modules) and training, behind the TorchBackend the torch-free part of lgt loads.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <sstream>
#include <thread>

#include "lgt/maps/error.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/torch_backend.h"
#include "lgt/predictor/train.h"
#include "lgt/sim/metrics.h"
#include "lgt/sim/plausibility.h"
#include "lgt_model_impl.h"

// c10d's Gloo process group (Debian's libtorch is built with it; its headers need gloo's,
// from libgloo-dev). USE_C10D_GLOO is set for this file only (predictor/CMakeLists.txt).
#include <torch/script.h>

#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

namespace lgt::predictor {

// ---- allocator -------------------------------------------------------------------------
//
// A forecast tick allocates and frees tensors of hundreds of KB to a few MB. glibc serves
// blocks above its mmap threshold with fresh mmap()s and returns freed heap tops to the
// kernel, so every tick paid page faults and zero-filling again: a third of the tick was
// kernel time (perf), and keeping such blocks in the heap made the 200-vehicle tick
// 2.9-3.6x faster (results/bench_predictor.md). Done once, before the first forecast or
// training step, unless the user tunes malloc himself (GLIBC_TUNABLES / MALLOC_*_).
namespace {
void keep_tensor_blocks_in_heap() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if ((tunables != nullptr && std::strstr(tunables, "malloc") != nullptr) ||
        std::getenv("MALLOC_MMAP_THRESHOLD_") != nullptr ||
        std::getenv("MALLOC_TRIM_THRESHOLD_") != nullptr) {
      return;
    }
    mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum on 64-bit
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  });
}
}  // namespace

// ---- inference -----------------------------------------------------------------------

// LgtForecaster's LibTorch side.
class TorchLgtForecaster final : public ForecasterBackend {
 public:
  TorchLgtForecaster(const std::string& path, const LgtPredictorOptions& options);
  const LgtModelOptions& model_options() const override { return model_options_; }
  const FeatureOptions& feature_options() const override { return features_; }
  std::vector<Forecast> forecast(
      const std::vector<const SceneFeatures*>& scenes,
      const std::vector<const sim::PlausibilityChecker*>& roads) override;

 private:
  detail::LgtModel model_{nullptr};
  LgtModelOptions model_options_;
  FeatureOptions features_;
  LgtPredictorOptions options_;
  std::size_t workers_ = 1;  // threads forecasting parts of a batch, one LibTorch thread each
};

// A batch is split between workers only if each gets at least this many scenes.
constexpr std::size_t kScenesPerWorker = 8;

TorchLgtForecaster::TorchLgtForecaster(const std::string& path,
                                       const LgtPredictorOptions& options) {
  keep_tensor_blocks_in_heap();
  // More than one thread: as many workers, each forecasting its part of a batch on one
  // LibTorch thread (forecast()).
  if (options.threads > 0) torch::set_num_threads(1);
  if (options.threads > 1) workers_ = static_cast<std::size_t>(options.threads);
  auto ck = detail::load_checkpoint(path);
  model_ = ck.model;
  model_->eval();
  model_options_ = ck.meta.model;
  if (options.mode_nms_m >= 0.0) {
    model_options_.mode_nms_m = options.mode_nms_m;
    model_options_.validate();  // the checkpoint's own checks (finite, >= 0)
  }
  if (options.mode_path_min_p >= 0.0) {
    model_options_.mode_path_min_p = options.mode_path_min_p;
    model_options_.validate();
  }
  if (!options.mode_select.empty()) {
    model_options_.mode_select = options.mode_select;
    model_options_.validate();
  }
  if (options.mode_miss_cost_m >= 0.0) {
    model_options_.mode_miss_cost_m = options.mode_miss_cost_m;
    model_options_.validate();
  }
  if (options.mode_min_gap_m >= 0.0) {
    model_options_.mode_min_gap_m = options.mode_min_gap_m;
    model_options_.validate();
  }
  if (options.mode_swaps >= 0) {
    model_options_.mode_swaps = options.mode_swaps;
    model_options_.validate();
  }
  if (options.mode_refine_m >= 0.0) {
    model_options_.mode_refine_m = options.mode_refine_m;
    model_options_.validate();
  }
  if (options.mode_temperature > 0.0) {
    model_options_.mode_temperature = options.mode_temperature;
    model_options_.validate();
  }
  if (!options.rule_leader_trend.empty()) {
    if (options.rule_leader_trend == "on" && model_options_.rule_profiles == 0) {
      throw InputError(path +
                       ": the rule's leader trend asked for, but the checkpoint has no "
                       "rule profiles");
    }
    model_options_.rule_leader_trend = options.rule_leader_trend == "on";
    model_->options.rule_leader_trend = model_options_.rule_leader_trend;
  }
  features_ = options.override_feature_options ? ck.meta.model.feature_options(options.features)
                                               : ck.meta.model.feature_options(ck.meta.features);
  options_ = options;
  if (options_.max_batch <= 0) options_.max_batch = 512;
}

namespace {

// Tensor outputs of one batch -> world-frame forecasts (modes sorted by probability).
void to_forecasts(const detail::LgtOutput& out, const std::vector<const SceneFeatures*>& scenes,
                  std::vector<Forecast>& dst) {
  const auto traj = out.trajectories.contiguous();
  const auto prob = torch::softmax(out.confidences, -1).contiguous();
  const int64_t K = traj.size(1), H = traj.size(2);
  const float* tp = traj.data_ptr<float>();
  const float* pp = prob.data_ptr<float>();
  const auto valid = out.mode_valid.defined() ? out.mode_valid.contiguous()
                                              : torch::ones({traj.size(0), K}, torch::kBool);
  const bool* vp = valid.data_ptr<bool>();
  for (std::size_t b = 0; b < scenes.size(); ++b) {
    std::vector<int> order(K);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int x, int y) { return pp[b * K + x] > pp[b * K + y]; });
    Forecast f;
    for (int k : order) {
      if (!vp[b * K + k]) continue;
      std::vector<Eigen::Vector2d> mode;
      mode.reserve(H);
      const float* m = tp + (b * K + k) * H * 2;
      for (int64_t t = 0; t < H; ++t) {
        mode.push_back(to_world_frame(*scenes[b], Eigen::Vector2d(m[2 * t], m[2 * t + 1])));
      }
      f.modes.push_back(std::move(mode));
      f.probabilities.push_back(pp[b * K + k]);
    }
    dst.push_back(std::move(f));
  }
}

}  // namespace

std::vector<Forecast> TorchLgtForecaster::forecast(
    const std::vector<const SceneFeatures*>& scenes,
    const std::vector<const sim::PlausibilityChecker*>& roads) {
  std::vector<Forecast> out;
  out.reserve(scenes.size());
  const bool check_roads = !options_.keep_off_road_modes && !roads.empty();
  // Scenes [begin, end) collated, forecast and their modes chosen, into dst.
  const auto run_part = [&](std::size_t begin, std::size_t end, std::vector<Forecast>& dst) {
    c10::InferenceMode guard;
    const std::vector<const SceneFeatures*> part(scenes.begin() + begin, scenes.begin() + end);
    // A candidate stays on the road by the off-road check's own rule, from the target's
    // box centre at t = 0 and with its body when the length is known.
    const detail::CandidateFilter on_road = [&](int64_t b, const float* xy, int64_t steps) {
      const sim::PlausibilityChecker* road = roads[begin + static_cast<std::size_t>(b)];
      if (road == nullptr || !road->has_graph()) return true;
      const SceneFeatures& f = *part[static_cast<std::size_t>(b)];
      std::vector<Eigen::Vector2d> world;
      world.reserve(static_cast<std::size_t>(steps));
      for (int64_t t = 0; t < steps; ++t) {
        world.push_back(to_world_frame(f, Eigen::Vector2d(xy[2 * t], xy[2 * t + 1])));
      }
      const double length = f.num_paths > 0 ? f.path_info[PathInfo::kLengthM] : 0.0;
      std::optional<sim::VehicleBody> body;
      if (length > 0.0) body = sim::VehicleBody{length, f.heading_rad};
      return !road->leaves_road(f.origin_m, world, body);
    };
    const auto batch = detail::collate(part, model_options_);
    to_forecasts(detail::select_modes(model_->forward(batch), model_options_.modes, model_options_,
                                      check_roads ? &on_road : nullptr),
                 part, dst);
  };
  // The calling thread may not be the one that made the forecaster (`lgt run` forecasts on
  // a pipeline thread): its OpenMP and BLAS threads are set here, one when it is a worker.
  if (options_.threads > 0) torch::set_num_threads(workers_ > 1 ? 1 : options_.threads);
  const std::size_t chunk = static_cast<std::size_t>(options_.max_batch);
  for (std::size_t start = 0; start < scenes.size(); start += chunk) {
    const std::size_t end = std::min(scenes.size(), start + chunk);
    const std::size_t n = end - start;
    const std::size_t parts = std::min<std::size_t>(workers_, n / kScenesPerWorker);
    if (parts <= 1) {
      run_part(start, end, out);
      continue;
    }
    // One part per worker, each on one LibTorch thread: the network's operations are small,
    // and a part of the batch per thread keeps both cores busy where the operations' own
    // parallel regions mostly wait for each other (results/bench_predictor.md).
    std::vector<std::vector<Forecast>> done(parts);
    std::vector<std::exception_ptr> failed(parts);
    const auto bound = [&](std::size_t w) { return start + n * w / parts; };
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < parts; ++w) {
      pool.emplace_back([&, w] {
        try {
          torch::set_num_threads(1);  // this thread's OpenMP and BLAS: one thread
          run_part(bound(w), bound(w + 1), done[w]);
        } catch (...) {
          failed[w] = std::current_exception();
        }
      });
    }
    try {
      run_part(bound(0), bound(1), done[0]);
    } catch (...) {
      failed[0] = std::current_exception();
    }
    for (auto& t : pool) t.join();
    for (const auto& e : failed) {
      if (e) std::rethrow_exception(e);
    }
    for (auto& d : done) {
      for (auto& f : d) out.push_back(std::move(f));
    }
  }
  return out;
}

namespace {

// A Predictor over a batched forecaster of prebuilt features (the LGT network, a TorchScript
// module): each target's agent-centric scene, then one forward pass for all of them.
template <typename Forecaster>
class FeaturePredictor final : public Predictor {
 public:
  template <typename... Args>
  explicit FeaturePredictor(std::string name, Args&&... args)
      : name_(std::move(name)), forecaster_(std::forward<Args>(args)...) {}
  std::string name() const override { return name_; }
  std::vector<Forecast> predict(const PredictionRequest& r) override {
    if (r.snapshot == nullptr || r.history == nullptr || r.graph == nullptr) {
      throw Error(name_ + " predictor: request without snapshot, history or graph");
    }
    std::vector<SceneFeatures> feats;
    feats.reserve(r.targets.size());
    const LaneSignals signals = lane_signals(*r.snapshot, *r.graph);
    for (const auto& id : r.targets) {
      feats.push_back(build_features(*r.snapshot, *r.history, *r.graph, id,
                                     forecaster_.feature_options(), &signals));
    }
    std::vector<const SceneFeatures*> ptrs;
    for (const auto& f : feats) ptrs.push_back(&f);
    const sim::PlausibilityChecker road({}, r.graph);
    auto out = forecaster_.forecast(
        ptrs, std::vector<const sim::PlausibilityChecker*>(ptrs.size(), &road));
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].vehicle_id = r.targets[i];
      out[i].time_s = r.snapshot->time_s;
    }
    return out;
  }

 private:
  std::string name_;
  Forecaster forecaster_;
};

}  // namespace

// ---- TorchScript predictors ------------------------------------------------------------

namespace {

std::string shape_of(const torch::Tensor& t) {
  std::string s = "[";
  for (int64_t i = 0; i < t.dim(); ++i) s += (i ? ", " : "") + std::to_string(t.size(i));
  return s + "] " + std::string(c10::toString(t.scalar_type()));
}

std::string first_line(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

}  // namespace

// TorchScriptForecaster's LibTorch side.
class TorchScriptModuleForecaster final : public ForecasterBackend {
 public:
  TorchScriptModuleForecaster(const std::string& path, int threads);
  const LgtModelOptions& model_options() const override { return model; }
  const FeatureOptions& feature_options() const override { return features; }
  // The module chooses its own modes: no road check.
  std::vector<Forecast> forecast(
      const std::vector<const SceneFeatures*>& scenes,
      const std::vector<const sim::PlausibilityChecker*>& roads) override;

 private:
  std::string path;
  torch::jit::script::Module module;
  FeatureOptions features;
  LgtModelOptions model;  // for collate(): the inputs LGT gets, with its candidate paths

  [[noreturn]] void contract(const std::string& what) const {
    throw InputError(path + ": forward(): " + what + " (docs/plugins.md)");
  }
  void forward(const std::vector<const SceneFeatures*>& part, std::vector<Forecast>& out);
};

TorchScriptModuleForecaster::TorchScriptModuleForecaster(const std::string& module_path,
                                                         int threads) {
  keep_tensor_blocks_in_heap();
  if (threads > 0) torch::set_num_threads(threads);
  path = module_path;
  try {
    module = torch::jit::load(path);
  } catch (const std::exception& e) {
    throw InputError(path + ": not a TorchScript module (torch.jit.save): " + first_line(e.what()));
  }
  module.eval();
  if (!module.find_method("forward")) throw InputError(path + ": the module has no forward()");
  model.decoder = "lane";
  model.history_steps = features.history_steps;
  model.lane_points = features.lane_points;
  model.max_paths = features.max_paths;
  model.path_points = features.path_points;
  model.path_spacing_m = features.path_spacing_m;
}

std::vector<Forecast> TorchScriptModuleForecaster::forecast(
    const std::vector<const SceneFeatures*>& scenes,
    const std::vector<const sim::PlausibilityChecker*>& /*roads*/) {
  constexpr std::size_t kChunk = 512;
  std::vector<Forecast> out;
  out.reserve(scenes.size());
  c10::InferenceMode guard;
  for (std::size_t start = 0; start < scenes.size(); start += kChunk) {
    const std::vector<const SceneFeatures*> part(
        scenes.begin() + start, scenes.begin() + std::min(scenes.size(), start + kChunk));
    forward(part, out);
  }
  return out;
}

void TorchScriptModuleForecaster::forward(const std::vector<const SceneFeatures*>& part,
                                          std::vector<Forecast>& out) {
  const auto b = detail::collate(part, model);
  const int64_t B = b.size();
  auto origin = torch::empty({B, 2}, torch::kFloat64);
  auto heading = torch::empty({B}, torch::kFloat64);
  for (int64_t i = 0; i < B; ++i) {
    origin[i][0] = part[i]->origin_m.x();
    origin[i][1] = part[i]->origin_m.y();
    heading[i] = part[i]->heading_rad;
  }
  c10::Dict<std::string, torch::Tensor> batch;
  batch.insert("agents", b.agents);
  batch.insert("agent_mask", b.agent_mask);
  batch.insert("lanes", b.lanes);
  batch.insert("lane_mask", b.lane_mask);
  batch.insert("relations", b.relations);
  batch.insert("lateral", b.lateral);
  batch.insert("paths", b.paths);
  batch.insert("path_info", b.path_info);
  batch.insert("path_mask", b.path_mask);
  batch.insert("origin", origin);
  batch.insert("heading", heading);
  c10::IValue result;
  try {
    result = module.forward({batch});
  } catch (const std::exception& e) {
    contract("raised " + first_line(e.what()));
  }
  if (!result.isTuple() || result.toTupleRef().elements().size() != 2 ||
      !result.toTupleRef().elements()[0].isTensor() ||
      !result.toTupleRef().elements()[1].isTensor()) {
    contract("expected a tuple (trajectories, scores) of two tensors, got " + result.tagKind());
  }
  const auto& el = result.toTupleRef().elements();
  auto traj = el[0].toTensor();
  auto scores = el[1].toTensor();
  const std::string want =
      "expected [B, K, 60, 2] floating point with B = " + std::to_string(B) + " and 1 <= K";
  if (traj.dim() != 4 || traj.size(0) != B || traj.size(1) < 1 ||
      traj.size(2) != sim::kHorizonSteps || traj.size(3) != 2 || !traj.is_floating_point()) {
    contract("trajectories have shape " + shape_of(traj) + ", " + want);
  }
  const int64_t K = traj.size(1);
  if (scores.dim() != 2 || scores.size(0) != B || scores.size(1) != K ||
      !scores.is_floating_point()) {
    contract("scores have shape " + shape_of(scores) + ", expected [B, K] = [" + std::to_string(B) +
             ", " + std::to_string(K) + "] floating point");
  }
  traj = traj.to(torch::kFloat32).contiguous();
  const auto prob = torch::softmax(scores.to(torch::kFloat64), -1).contiguous();
  if (!torch::isfinite(traj).all().item<bool>() || !torch::isfinite(prob).all().item<bool>()) {
    contract("trajectories or scores are not all finite");
  }
  const float* tp = traj.data_ptr<float>();
  const double* pp = prob.data_ptr<double>();
  for (int64_t i = 0; i < B; ++i) {
    std::vector<int64_t> order(K);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int64_t x, int64_t y) { return pp[i * K + x] > pp[i * K + y]; });
    if (order.size() > 6) order.resize(6);  // AV2 grades K <= 6: the most probable ones
    Forecast f;
    for (const int64_t k : order) {
      std::vector<Eigen::Vector2d> mode;
      mode.reserve(sim::kHorizonSteps);
      const float* m = tp + (i * K + k) * sim::kHorizonSteps * 2;
      for (int t = 0; t < sim::kHorizonSteps; ++t) {
        const std::ptrdiff_t at = std::ptrdiff_t{2} * t;
        mode.push_back(to_world_frame(*part[i], Eigen::Vector2d(m[at], m[at + 1])));
      }
      f.modes.push_back(std::move(mode));
      f.probabilities.push_back(pp[i * K + k]);
    }
    out.push_back(std::move(f));
  }
}

// ---- training ------------------------------------------------------------------------

namespace {

using Clock = std::chrono::steady_clock;

torch::Tensor futures(const std::vector<const Sample*>& batch, int horizon) {
  auto gt = torch::empty({static_cast<int64_t>(batch.size()), horizon, 2});
  float* p = gt.data_ptr<float>();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (batch[i]->horizon_steps() != horizon) {
      throw InputError("training: sample of " + batch[i]->meta.vehicle_id +
                       " at t=" + std::to_string(batch[i]->meta.time_s) + " has " +
                       std::to_string(batch[i]->horizon_steps()) + " future steps, the model " +
                       std::to_string(horizon));
    }
    std::copy(batch[i]->future.begin(), batch[i]->future.end(), p + i * horizon * 2);
  }
  return gt;
}

std::vector<const SceneFeatures*> scenes_of(const std::vector<const Sample*>& batch) {
  std::vector<const SceneFeatures*> out;
  out.reserve(batch.size());
  for (const auto* s : batch) out.push_back(&s->features);
  return out;
}

// AV2 metrics of the model on a sample subset (target frame: the metrics are rigid-motion
// invariant, so no world transform is needed).
sim::MetricSummary validate(detail::LgtModel& model, const std::vector<const Sample*>& val) {
  sim::MetricAccumulator acc;
  c10::InferenceMode guard;
  model->eval();
  const auto& o = model->options;
  for (std::size_t start = 0; start < val.size(); start += 256) {
    const std::vector<const Sample*> part(val.begin() + start,
                                          val.begin() + std::min(val.size(), start + 256));
    const auto out =
        detail::select_modes(model->forward(detail::collate(scenes_of(part), o)), o.modes, o);
    const auto traj = out.trajectories.contiguous();
    const auto prob = torch::softmax(out.confidences, -1).contiguous();
    const int64_t K = traj.size(1), H = traj.size(2);
    const auto valid = out.mode_valid.defined() ? out.mode_valid.contiguous()
                                                : torch::ones({traj.size(0), K}, torch::kBool);
    for (std::size_t b = 0; b < part.size(); ++b) {
      std::vector<std::vector<Eigen::Vector2d>> modes;
      std::vector<double> p;
      for (int64_t k = 0; k < K; ++k) {
        if (!valid.data_ptr<bool>()[b * K + k]) continue;
        const float* m = traj.data_ptr<float>() + (b * K + k) * H * 2;
        modes.emplace_back();
        for (int64_t t = 0; t < H; ++t) modes.back().emplace_back(m[2 * t], m[2 * t + 1]);
        p.push_back(prob.data_ptr<float>()[b * K + k]);
      }
      std::vector<Eigen::Vector2d> truth;
      for (int64_t t = 0; t < H; ++t) {
        truth.emplace_back(part[b]->future[2 * t], part[b]->future[2 * t + 1]);
      }
      acc.add(sim::score_forecast(modes, p, truth));
    }
  }
  model->train();
  return acc.summary();
}

nlohmann::json stats_json(const EpochStats& e) {
  return {{"epoch", e.epoch},
          {"lr", e.lr},
          {"train_loss", e.train_loss},
          {"train_reg", e.train_reg},
          {"train_cls", e.train_cls},
          {"train_goal", e.train_goal},
          {"val_count", e.val_count},
          {"val_b_min_fde6", e.val_b_min_fde6},
          {"val_min_ade6", e.val_min_ade6},
          {"val_min_fde6", e.val_min_fde6},
          {"val_mr6", e.val_mr6},
          {"val_min_ade1", e.val_min_ade1},
          {"val_min_fde1", e.val_min_fde1},
          {"val_mr1", e.val_mr1},
          {"samples_per_s", e.samples_per_s},
          {"elapsed_s", e.elapsed_s}};
}

EpochStats stats_from_json(const nlohmann::json& j) {
  EpochStats e;
  e.epoch = j.value("epoch", 0);
  e.lr = j.value("lr", 0.0);
  e.train_loss = j.value("train_loss", 0.0);
  e.train_reg = j.value("train_reg", 0.0);
  e.train_cls = j.value("train_cls", 0.0);
  e.train_goal = j.value("train_goal", 0.0);
  e.val_count = j.value("val_count", std::size_t(0));
  e.val_b_min_fde6 = j.value("val_b_min_fde6", 0.0);
  e.val_min_ade6 = j.value("val_min_ade6", 0.0);
  e.val_min_fde6 = j.value("val_min_fde6", 0.0);
  e.val_mr6 = j.value("val_mr6", 0.0);
  e.val_min_ade1 = j.value("val_min_ade1", 0.0);
  e.val_min_fde1 = j.value("val_min_fde1", 0.0);
  e.val_mr1 = j.value("val_mr1", 0.0);
  e.samples_per_s = j.value("samples_per_s", 0.0);
  e.elapsed_s = j.value("elapsed_s", 0.0);
  return e;
}

std::string best_path(const std::string& path) {
  const auto dot = path.rfind(".pt");
  return dot != std::string::npos && dot + 3 == path.size() ? path.substr(0, dot) + ".best.pt"
                                                            : path + ".best";
}

// The ranks of a data-parallel training (DistributedOptions); inactive for world size 1.
class DataParallel {
 public:
  explicit DataParallel(const DistributedOptions& d) : world_(d.world_size), rank_(d.rank) {
    if (d.world_size < 1 || d.rank < 0 || d.rank >= d.world_size) {
      throw InputError("training: rank " + std::to_string(d.rank) + " is not in world size " +
                       std::to_string(d.world_size));
    }
    if (world_ == 1) return;
    const auto colon = d.master.rfind(':');
    const std::string host = colon == std::string::npos ? d.master : d.master.substr(0, colon);
    const int port = colon == std::string::npos ? 0 : std::atoi(d.master.c_str() + colon + 1);
    if (host.empty() || port <= 0 || port > 65535) {
      throw InputError("training: --master must be HOST:PORT, got '" + d.master + "'");
    }
    const auto timeout =
        std::chrono::milliseconds(static_cast<int64_t>(std::max(1.0, d.timeout_s) * 1000.0));
    try {
      c10d::TCPStoreOptions so;
      so.port = static_cast<std::uint16_t>(port);
      so.isServer = rank_ == 0;
      so.numWorkers = static_cast<std::size_t>(world_);
      so.timeout = timeout;
      auto store = c10::make_intrusive<c10d::TCPStore>(host, so);
      auto po = c10d::ProcessGroupGloo::Options::create(timeout);
      // Loopback stays loopback; otherwise the interface GLOO_SOCKET_IFNAME names, else the
      // one this host's name resolves to.
      const char* ifname = std::getenv("GLOO_SOCKET_IFNAME");
      if (ifname != nullptr && *ifname != '\0') {
        po->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(ifname));
      } else if (host == "127.0.0.1" || host == "localhost") {
        po->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
      } else {
        po->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
      }
      po->threads = 1;
      group_ = c10::make_intrusive<c10d::ProcessGroupGloo>(store, rank_, world_, po);
    } catch (const std::exception& e) {
      throw InputError("training: rank " + std::to_string(rank_) + " of " + std::to_string(world_) +
                       " could not join " + d.master + ": " + first_line(e.what()));
    }
  }
  bool active() const { return world_ > 1; }
  int rank() const { return rank_; }

  // Every rank gets rank 0's parameters and buffers.
  void broadcast(detail::LgtModel& model) {
    if (!active()) return;
    c10::NoGradGuard no_grad;
    std::vector<torch::Tensor> all;
    for (auto& p : model->parameters()) all.push_back(p);
    for (auto& b : model->buffers()) all.push_back(b);
    for (auto& t : all) {
      std::vector<torch::Tensor> one{t};
      group_->broadcast(one)->wait();
    }
  }

  // The smallest value over the ranks.
  int64_t min(int64_t v) {
    if (!active()) return v;
    std::vector<torch::Tensor> t{torch::tensor({v}, torch::kInt64)};
    c10d::AllreduceOptions o;
    o.reduceOp = c10d::ReduceOp::MIN;
    group_->allreduce(t, o)->wait();
    return t[0].item<int64_t>();
  }

  // Averages the gradients over the ranks and sums `extra` (one all-reduce of one buffer).
  void average_gradients(detail::LgtModel& model, std::vector<double>& extra, TrainResult& result) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<torch::Tensor> grads;
    for (auto& p : model->parameters()) {
      if (!p.grad().defined()) p.mutable_grad() = torch::zeros_like(p);
      grads.push_back(p.grad().reshape({-1}));
    }
    grads.push_back(torch::tensor(std::vector<float>(extra.begin(), extra.end())));
    std::vector<torch::Tensor> flat{torch::cat(grads)};
    group_->allreduce(flat)->wait();
    const auto f = flat[0];
    int64_t at = 0;
    for (auto& p : model->parameters()) {
      const int64_t n = p.numel();
      p.mutable_grad().copy_(f.slice(0, at, at + n).view_as(p) / static_cast<float>(world_));
      at += n;
    }
    for (std::size_t i = 0; i < extra.size(); ++i) extra[i] = f[at + int64_t(i)].item<double>();
    result.allreduce_calls += 1;
    result.allreduce_bytes += static_cast<std::size_t>(f.numel()) * sizeof(float);
    result.allreduce_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

 private:
  static std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }
  int world_ = 1, rank_ = 0;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group_;
};

// FNV-1a over every parameter's bytes, in order.
std::uint64_t parameter_hash(detail::LgtModel& model) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& p : model->parameters()) {
    const auto c = p.detach().contiguous();
    const auto* bytes = static_cast<const unsigned char*>(c.data_ptr());
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.nbytes()); ++i) {
      h = (h ^ bytes[i]) * 1099511628211ull;
    }
  }
  return h;
}

}  // namespace

namespace {

TrainResult train_with_torch(const TrainOptions& opt, const std::vector<Sample>& train,
                             const std::vector<Sample>& val) {
  keep_tensor_blocks_in_heap();
  DataParallel dp(opt.distributed);
  // Rank 0 speaks for a data-parallel run; the others only when asked (resume, init).
  const auto log_any =
      opt.log ? opt.log : [](const std::string& s) { std::cerr << s << std::endl; };
  const auto log = [&](const std::string& s) {
    if (dp.rank() == 0) log_any(s);
  };
  if (train.empty()) throw InputError("training: no training samples");
  if (opt.checkpoint.empty()) throw InputError("training: no checkpoint path given");
  if (opt.batch_size <= 0 || opt.epochs < 0 || (opt.epochs == 0 && opt.init.empty())) {
    throw InputError(
        "training: batch size and epochs must be > 0 (epochs 0 only with --init: the "
        "initialised checkpoint is written, untrained)");
  }
  if (opt.loss.cls_loss != "ce" && opt.loss.cls_loss != "margin") {
    throw InputError("training: cls_loss must be ce or margin, got '" + opt.loss.cls_loss + "'");
  }
  if (opt.threads > 0) torch::set_num_threads(opt.threads);
  torch::manual_seed(static_cast<uint64_t>(opt.seed));

  detail::LgtModel model{nullptr};
  detail::CheckpointMeta meta;
  TrainResult result;
  double best_fde = 1e30;
  std::string optimizer_blob;
  if (opt.resume && !opt.init.empty()) {
    throw InputError("training: --resume continues --out; it cannot start from --init too");
  }
  if (!(opt.loss.turn_weight > 0) || !std::isfinite(opt.loss.turn_weight)) {
    throw InputError("training: turn_weight must be finite and > 0");
  }
  if (opt.resume) {
    auto ck = detail::load_checkpoint(opt.checkpoint);
    model = ck.model;
    meta = ck.meta;
    optimizer_blob = ck.optimizer_blob;
    try {
      const auto st = nlohmann::json::parse(meta.train_state_json);
      result.epochs_done = st.value("epochs_done", 0);
      result.elapsed_s = st.value("elapsed_s", 0.0);
      result.samples_seen = st.value("samples_seen", std::size_t(0));
      best_fde = st.value("best_val_b_min_fde6", 1e30);
      for (const auto& e : st.value("history", nlohmann::json::array())) {
        result.history.push_back(stats_from_json(e));
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError("checkpoint " + opt.checkpoint + ": bad training state: " + e.what());
    }
    if (to_json_string(meta.model) != to_json_string(opt.model)) {
      log("resume: using the model options stored in " + opt.checkpoint);
    }
    log("resume: " + opt.checkpoint + " after epoch " + std::to_string(result.epochs_done) + ", " +
        std::to_string(result.elapsed_s / 60.0) + " min trained");
  } else if (!opt.init.empty()) {
    auto ck = detail::load_checkpoint(opt.init);
    model = ck.model;
    meta.model = ck.meta.model;
    meta.features = ck.meta.model.feature_options(opt.features);
    if (to_json_string(meta.model) != to_json_string(opt.model)) {
      log("init: using the model options stored in " + opt.init);
    }
    if (!opt.init_path_sampling.empty() && opt.init_path_sampling != meta.model.path_sampling) {
      meta.model.path_sampling = opt.init_path_sampling;
      meta.model.validate();
      model->options.path_sampling = opt.init_path_sampling;
      log("init: path points sampled '" + opt.init_path_sampling + "' instead of the checkpoint's");
    }
    // A lane-decoder input the checkpoint lacks: "on" widens its path encoder by zero
    // weights (the forecasts stay what they were), "off" refuses a checkpoint that has it.
    const auto add_input = [&](const std::string& choice, bool has, const std::string& what,
                               detail::LgtModel (*widen)(detail::LgtModel&)) {
      if (choice == "off" && has) {
        throw InputError("training: --init " + opt.init + " reads the " + what +
                         "; a fine-tune cannot take an input away");
      }
      if (choice != "on" || has) return;
      if (meta.model.decoder != "lane") {
        throw InputError("training: --init " + opt.init + ": the " + what +
                         " is an input of the lane decoder, this checkpoint's is '" +
                         meta.model.decoder + "'");
      }
      model = widen(model);
      meta.model = model->options;
      log("init: the path encoder reads the " + what + " too (new inputs, zero weights)");
    };
    if (opt.init_traffic_ahead == "on" && !meta.model.traffic_ahead &&
        meta.model.junction_priority) {
      throw InputError("training: --init " + opt.init +
                       " reads the junction priority; the traffic ahead cannot be added after "
                       "it (train a model with both from scratch)");
    }
    add_input(opt.init_traffic_ahead, meta.model.traffic_ahead, "traffic ahead",
              &detail::with_traffic_ahead);
    add_input(opt.init_junction_priority, meta.model.junction_priority, "junction priority",
              &detail::with_junction_priority);
    // More profiles per path than the checkpoint's (`wanted` < 0: keep its own).
    const auto add_profiles = [&](int wanted, int LgtModelOptions::*count, const char* flag,
                                  detail::LgtModel (*widen)(detail::LgtModel&, int),
                                  const char* what) {
      const int have = meta.model.*count;
      if (wanted < 0 || wanted == have) return;
      if (meta.model.decoder != "lane" || wanted < have) {
        throw InputError("training: --init " + opt.init + ": " + flag + " " +
                         std::to_string(wanted) + " must be more than the checkpoint's " +
                         std::to_string(have) + " (lane decoder only)");
      }
      model = widen(model, wanted);
      meta.model = model->options;
      log("init: " + std::to_string(wanted) + what);
    };
    add_profiles(opt.init_path_profiles > 0 ? opt.init_path_profiles : -1,
                 &LgtModelOptions::path_profiles, "--path-profiles", &detail::with_more_profiles,
                 " profiles per path, the new ones twins of the checkpoint's");
    add_profiles(opt.init_rule_profiles, &LgtModelOptions::rule_profiles, "--rule-profiles",
                 &detail::with_rule_profiles,
                 " rule profiles per path, the new ones from zero weights");
    if (!opt.init_rule_leader_trend.empty()) {
      const bool on = opt.init_rule_leader_trend == "on";
      if (on && meta.model.rule_profiles == 0) {
        throw InputError("training: --init " + opt.init +
                         ": --rule-leader-trend on needs rule profiles (--rule-profiles)");
      }
      if (on != meta.model.rule_leader_trend) {
        meta.model.rule_leader_trend = model->options.rule_leader_trend = on;
        log(std::string("init: the rule's leader ") + (on ? "keeps its trend" : "keeps its speed"));
      }
    }
    // A temperature fitted to the weights before (lgt calibrate) does not fit the new ones.
    if (meta.model.mode_temperature != 1.0) {
      char t[32];
      std::snprintf(t, sizeof(t), "%.2f", meta.model.mode_temperature);
      log("init: the modes' temperature " + std::string(t) + " of " + opt.init +
          " reset to 1 (calibrate the new weights: lgt calibrate)");
      meta.model.mode_temperature = model->options.mode_temperature = 1.0;
    }
    log("init: starting from the weights of " + opt.init);
    if (opt.epochs == 0) {  // the checkpoint as --init made it (widened, reset), untrained
      // Its training is the init's: that state is kept, with where it came from.
      nlohmann::json state = nlohmann::json::object();
      try {
        state = nlohmann::json::parse(ck.meta.train_state_json);
      } catch (const nlohmann::json::exception&) {
      }
      if (!state.is_object()) state = nlohmann::json::object();
      state["untrained_init_from"] = opt.init;
      meta.train_state_json = state.dump();
      if (dp.rank() == 0) detail::save_checkpoint(opt.checkpoint, model, nullptr, meta);
      log("init: 0 epochs: wrote the initialised, untrained model to " + opt.checkpoint);
      result.parameter_hash = parameter_hash(model);
      return result;
    }
  } else {
    opt.model.validate();
    model = detail::LgtModel(opt.model);
    meta.model = opt.model;
    meta.features = opt.model.feature_options(opt.features);
  }
  model->train();
  dp.broadcast(model);  // a no-op for one rank; every rank starts from rank 0's weights
  torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(opt.lr));
  if (!optimizer_blob.empty()) detail::load_optimizer_state(opt.checkpoint, optimizer_blob, adam);

  std::vector<const Sample*> val_set;
  {
    std::vector<std::size_t> idx(val.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::mt19937 rng(static_cast<unsigned>(opt.seed) * 7919u + 17u);
    std::shuffle(idx.begin(), idx.end(), rng);
    if (idx.size() > opt.max_val_samples) idx.resize(opt.max_val_samples);
    std::sort(idx.begin(), idx.end());
    for (auto i : idx) val_set.push_back(&val[i]);
  }

  if (dp.rank() != 0) val_set.clear();  // rank 0 validates
  const std::size_t n = train.size();
  // Data-parallel: every rank takes the same number of steps, the smallest share's.
  const std::size_t nb = static_cast<std::size_t>(
      dp.min(static_cast<int64_t>((n + opt.batch_size - 1) / opt.batch_size)));
  const double budget_s = opt.max_minutes > 0 ? opt.max_minutes * 60.0 : 0.0;
  const int horizon = model->options.horizon_steps;
  bool out_of_time = budget_s > 0 && result.elapsed_s >= budget_s;

  const auto stop_asked = [&] { return opt.stop != nullptr && opt.stop->load() != 0; };
  while (!out_of_time && !result.interrupted && result.epochs_done < opt.epochs) {
    const int epoch = result.epochs_done + 1;
    std::vector<std::size_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::mt19937 rng(static_cast<unsigned>(opt.seed) * 1000003u + static_cast<unsigned>(epoch));
    std::shuffle(perm.begin(), perm.end(), rng);
    double sum_loss = 0, sum_reg = 0, sum_cls = 0, sum_goal = 0;
    std::size_t seen = 0;
    double epoch_train_s = 0.0, lr = opt.lr;
    // Data-parallel: rank 0's own clock of this epoch (every step in full, all-reduce
    // included); every rank's epoch_train_s is its value as of the last all-reduce.
    double rank0_clock_s = 0.0;
    auto last_log = Clock::now();
    std::size_t seen_since_log = 0;
    for (std::size_t b = 0; b < nb; ++b) {
      if (!dp.active() && stop_asked()) {  // ranks stop together, after an agreed step
        result.interrupted = true;
        break;
      }
      const double progress =
          std::max((epoch - 1 + double(b) / nb) / opt.epochs,
                   budget_s > 0 ? (result.elapsed_s + epoch_train_s) / budget_s : 0.0);
      lr = progress < opt.lr_decay_at ? opt.lr : opt.lr_final;
      for (auto& group : adam.param_groups()) {
        static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
      }
      const auto t0 = Clock::now();
      std::vector<const Sample*> batch;
      for (std::size_t i = b * opt.batch_size; i < std::min(n, (b + 1) * opt.batch_size); ++i) {
        batch.push_back(&train[perm[i]]);
      }
      const auto inputs = detail::collate(scenes_of(batch), model->options);
      const auto gt = futures(batch, horizon);
      const auto out = model->forward(inputs);
      const auto loss = detail::lgt_loss(out, gt, opt.loss);
      adam.zero_grad();
      loss.total.backward();
      double l = loss.total.item<double>();
      const double bs = static_cast<double>(batch.size());
      double step_reg = loss.reg.item<double>() * bs, step_cls = loss.cls.item<double>() * bs,
             step_goal = loss.goal.item<double>() * bs, step_n = bs;
      bool stop_after = false;
      if (dp.active()) {
        // One buffer: the gradients, then what the ranks must agree on. Rank 0's clock
        // decides the time budget and the learning rate of every rank.
        const double step_s =
            rank0_clock_s + std::chrono::duration<double>(Clock::now() - t0).count();
        std::vector<double> extra = {
            stop_asked() ? 1.0 : 0.0,
            dp.rank() == 0 && budget_s > 0 && result.elapsed_s + step_s >= budget_s ? 1.0 : 0.0,
            dp.rank() == 0 ? step_s : 0.0,
            l * bs,
            step_reg,
            step_cls,
            step_goal,
            bs};
        dp.average_gradients(model, extra, result);
        stop_after = extra[0] > 0 || extra[1] > 0;
        if (extra[1] > 0) out_of_time = true;
        if (extra[0] > 0) result.interrupted = true;
        l = extra[3] / extra[7];
        step_reg = extra[4];
        step_cls = extra[5];
        step_goal = extra[6];
        step_n = extra[7];
        epoch_train_s = extra[2];
      }
      torch::nn::utils::clip_grad_norm_(model->parameters(), 5.0);
      adam.step();
      if (!std::isfinite(l)) {
        throw Error("training: loss became " + std::to_string(l) + " at epoch " +
                    std::to_string(epoch));
      }
      sum_loss += l * step_n;
      sum_reg += step_reg;
      sum_cls += step_cls;
      sum_goal += step_goal;
      seen += static_cast<std::size_t>(step_n);
      seen_since_log += static_cast<std::size_t>(step_n);
      const double full_step_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (!dp.active()) epoch_train_s += full_step_s;
      rank0_clock_s += full_step_s;
      if (stop_after) break;
      if (opt.log_every > 0 && ((b + 1) % opt.log_every == 0 || b + 1 == nb)) {
        const double dt = std::chrono::duration<double>(Clock::now() - last_log).count();
        char line[320];
        std::snprintf(line, sizeof(line),
                      "epoch %d batch %zu/%zu loss %.4f (reg %.4f cls %.4f goal %.4f) "
                      "%.0f samples/s lr %.1e trained %.1f min",
                      epoch, b + 1, nb, sum_loss / seen, sum_reg / seen, sum_cls / seen,
                      sum_goal / seen, seen_since_log / std::max(dt, 1e-9), lr,
                      (result.elapsed_s + epoch_train_s) / 60.0);
        log(line);
        last_log = Clock::now();
        seen_since_log = 0;
      }
      if (budget_s > 0 && result.elapsed_s + epoch_train_s >= budget_s) {
        out_of_time = true;
        break;
      }
    }
    if (result.interrupted && seen == 0) break;  // nothing new to save
    result.elapsed_s += epoch_train_s;
    result.samples_seen += seen;
    EpochStats st;
    st.epoch = epoch;
    st.lr = lr;
    st.train_loss = sum_loss / std::max<std::size_t>(seen, 1);
    st.train_reg = sum_reg / std::max<std::size_t>(seen, 1);
    st.train_cls = sum_cls / std::max<std::size_t>(seen, 1);
    st.train_goal = sum_goal / std::max<std::size_t>(seen, 1);
    st.samples_per_s = seen / std::max(epoch_train_s, 1e-9);
    st.elapsed_s = result.elapsed_s;
    if (!val_set.empty() && !result.interrupted) {  // interrupted: save first, at once
      const auto m = validate(model, val_set);
      st.val_count = m.count;
      st.val_b_min_fde6 = m.b_min_fde6;
      st.val_min_ade6 = m.min_ade6;
      st.val_min_fde6 = m.min_fde6;
      st.val_mr6 = m.mr6;
      st.val_min_ade1 = m.min_ade1;
      st.val_min_fde1 = m.min_fde1;
      st.val_mr1 = m.mr1;
    }
    result.epochs_done = epoch;
    result.history.push_back(st);
    result.stopped_by_time = out_of_time;
    result.samples_per_s = result.samples_seen / std::max(result.elapsed_s, 1e-9);
    // The best checkpoint is chosen by brier-minFDE6 (AV2's ranking metric): it asks for
    // good modes and a confident, right probability on the best one.
    const bool improved = !val_set.empty() && !result.interrupted && st.val_b_min_fde6 < best_fde;
    if (improved) best_fde = st.val_b_min_fde6;

    nlohmann::json state;
    state["epochs_done"] = result.epochs_done;
    state["elapsed_s"] = result.elapsed_s;
    state["samples_seen"] = result.samples_seen;
    state["samples_per_s"] = result.samples_per_s;
    state["best_val_b_min_fde6"] = best_fde;
    state["stopped_by_time"] = out_of_time;
    state["interrupted"] = result.interrupted;
    state["train_samples"] = n;
    state["val_samples"] = val_set.size();
    state["batch_size"] = opt.batch_size;
    state["lr"] = opt.lr;
    state["lr_final"] = opt.lr_final;
    state["lr_decay_at"] = opt.lr_decay_at;
    state["epochs_planned"] = opt.epochs;
    state["max_minutes"] = opt.max_minutes;
    state["seed"] = opt.seed;
    state["loss"] = {{"cls_loss", opt.loss.cls_loss}, {"cls_margin", opt.loss.cls_margin}};
    nlohmann::json hist = nlohmann::json::array();
    for (const auto& e : result.history) hist.push_back(stats_json(e));
    state["history"] = hist;
    state["world_size"] = opt.distributed.world_size;
    meta.train_state_json = state.dump();
    if (dp.rank() == 0) {
      detail::save_checkpoint(opt.checkpoint, model, &adam, meta);
      if (improved) detail::save_checkpoint(best_path(opt.checkpoint), model, nullptr, meta);
    }
    char line[320];
    std::snprintf(line, sizeof(line),
                  "epoch %d done: loss %.4f val(n=%zu) b-minFDE6 %.3f minADE6 %.3f minFDE6 %.3f "
                  "MR6 %.3f minFDE1 %.3f | %.0f samples/s, trained %.1f min%s -> %s",
                  epoch, st.train_loss, st.val_count, st.val_b_min_fde6, st.val_min_ade6,
                  st.val_min_fde6, st.val_mr6, st.val_min_fde1, st.samples_per_s,
                  result.elapsed_s / 60.0,
                  out_of_time          ? " (time budget reached)"
                  : result.interrupted ? " (interrupted: no validation; --resume continues)"
                                       : "",
                  opt.checkpoint.c_str());
    log(line);
  }
  result.stopped_by_time = out_of_time;
  result.parameter_hash = parameter_hash(model);
  return result;
}

// ---- the backend ----------------------------------------------------------------------

class Backend final : public TorchBackend {
 public:
  std::unique_ptr<Predictor> lgt_predictor(const std::string& checkpoint,
                                           const LgtPredictorOptions& options) override {
    return std::make_unique<FeaturePredictor<TorchLgtForecaster>>("lgt", checkpoint, options);
  }
  std::unique_ptr<Predictor> torchscript_predictor(const std::string& module,
                                                   int threads) override {
    return std::make_unique<FeaturePredictor<TorchScriptModuleForecaster>>("torchscript", module,
                                                                           threads);
  }
  std::unique_ptr<ForecasterBackend> lgt_forecaster(const std::string& checkpoint,
                                                    const LgtPredictorOptions& o) override {
    return std::make_unique<TorchLgtForecaster>(checkpoint, o);
  }
  std::unique_ptr<ForecasterBackend> torchscript_forecaster(const std::string& module,
                                                            int threads) override {
    return std::make_unique<TorchScriptModuleForecaster>(module, threads);
  }
  TrainResult train(const TrainOptions& options, const std::vector<Sample>& train,
                    const std::vector<Sample>& val) override {
    return train_with_torch(options, train, val);
  }
  void write_checkpoint_with_temperature(const std::string& in, const std::string& out,
                                         double temperature) override {
    detail::write_checkpoint_with_temperature(in, out, temperature);
  }
};

}  // namespace

}  // namespace lgt::predictor

extern "C" __attribute__((visibility("default"))) lgt::predictor::TorchBackend*
lgt_torch_backend() {
  static lgt::predictor::Backend backend;
  return &backend;
}
