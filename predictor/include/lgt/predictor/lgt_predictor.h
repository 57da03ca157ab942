// The LGT predictor: a trained checkpoint behind the Predictor interface.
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

struct LgtPredictorOptions {
  int threads = 1;      // LibTorch intra-op threads (torch::set_num_threads); 1: see README
  int max_batch = 512;  // targets per forward pass; larger ticks are split
  // Scene construction at inference; history_steps / lane_points always come from the
  // checkpoint, the rest (radii, counts) from the checkpoint unless overridden here.
  bool override_feature_options = false;
  FeatureOptions features;
  // The lane decoder's merge radius of mode endings (LgtModelOptions::mode_nms_m); < 0:
  // the checkpoint's. An inference choice: `lgt eval --mode-nms` tunes it on validation.
  double mode_nms_m = -1.0;
  // The lane decoder's paths-first threshold (LgtModelOptions::mode_path_min_p); < 0: the
  // checkpoint's (`lgt eval --mode-paths` tunes it on validation).
  double mode_path_min_p = -1.0;
  // How the lane decoder chooses its modes (LgtModelOptions::mode_select, "medoids" or
  // "paths"); empty: the checkpoint's. The medoids' miss cost (mode_miss_cost_m); < 0: the
  // checkpoint's.
  std::string mode_select;
  double mode_miss_cost_m = -1.0;
  double mode_min_gap_m = -1.0;  // the medoids' least gap (mode_min_gap_m); < 0: the checkpoint's
  int mode_swaps = -1;           // the medoids' swaps after the greedy steps; < 0: the checkpoint's
  double mode_refine_m = -1.0;   // the medoids' mean-shift width; < 0: the checkpoint's
  double mode_temperature = -1.0;  // the modes' probability temperature; <= 0: the checkpoint's
  // Whether a lane decoder's candidate that leaves the road may be a mode: false (the
  // default), candidates the road check of LgtForecaster::forecast finds off the road are
  // dropped in favour of the others; true keeps them (`lgt eval --keep-off-road-modes`).
  bool keep_off_road_modes = false;
  // Whether the rule profiles' leader keeps its trend (LgtModelOptions::rule_leader_trend):
  // "on" / "off", "" the checkpoint's (`lgt eval --rule-leader-trend` compares the two).
  std::string rule_leader_trend;
};

// Batched forward passes on prebuilt features (used by the predictor and by `lgt eval`).
class LgtForecaster {
 public:
  // Throws lgt::InputError for a missing / truncated / corrupted / mismatched checkpoint.
  explicit LgtForecaster(const std::string& checkpoint_path,
                         const LgtPredictorOptions& options = {});
  ~LgtForecaster();
  LgtForecaster(const LgtForecaster&) = delete;
  LgtForecaster& operator=(const LgtForecaster&) = delete;

  const LgtModelOptions& model_options() const;
  const FeatureOptions& feature_options() const;  // what build_features() should use
  // One forward pass (under c10::InferenceMode) per max_batch scenes. Forecasts are in
  // the world frame (each scene's origin/heading), probabilities = softmax(confidences),
  // modes sorted by probability, vehicle_id / time_s left empty for the caller.
  // roads: empty, or one road check per scene (null: none for that scene). With one, a
  // lane decoder's mode that the check finds off the road (sim::PlausibilityChecker's
  // off-road rule, the scene's origin, heading and target length as its p0 and body) is
  // replaced: that candidate and the sample's other off-road ones are dropped and the
  // modes chosen again from the rest, their probabilities renormalised. When every
  // candidate is off the road (a vehicle on no lane), nothing is dropped. Throws lgt::Error
  // when roads has another size than scenes.
  std::vector<Forecast> forecast(const std::vector<const SceneFeatures*>& scenes,
                                 const std::vector<const sim::PlausibilityChecker*>& roads = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A copy of the LGT checkpoint `in` written to `out` (atomically; `out` may be `in`) whose
// lane decoder reports its modes' probabilities at `temperature` (mode_temperature, `lgt
// calibrate`); weights and optimizer state are copied byte for byte. Throws lgt::InputError
// for a bad checkpoint (as LgtForecaster) or a temperature that is not finite and > 0.
void write_checkpoint_with_temperature(const std::string& in, const std::string& out,
                                       double temperature);

// The Predictor: builds features for every target (build_features) and runs one batched
// forward pass per predict() call. Throws lgt::InputError like LgtForecaster.
std::unique_ptr<Predictor> make_lgt_predictor(const std::string& checkpoint_path,
                                              const LgtPredictorOptions& options = {});

// A TorchScript module exported from Python (torch.jit.script / trace) as a predictor,
// called once per tick (in chunks of 512 targets) with the batch LGT itself gets: a
// Dict[str, Tensor] of the same features (agents, agent_mask, lanes, lane_mask, relations,
// lateral, paths, path_info, path_mask, origin, heading), returning (trajectories
// [B, K, 60, 2] in each target's frame, scores [B, K] as logits). Contract:
// docs/plugins.md. Throws lgt::InputError when the file is not a TorchScript module, and
// from predict() when its output breaks the contract (which tensor, which shape).
std::unique_ptr<Predictor> make_torchscript_predictor(const std::string& module_path,
                                                      int threads = 1);

// The module's forward passes on prebuilt features (the predictor above, `lgt eval`):
// world-frame forecasts, the six most probable modes sorted by softmax(scores).
class TorchScriptForecaster {
 public:
  TorchScriptForecaster(const std::string& module_path, int threads = 1);
  ~TorchScriptForecaster();
  TorchScriptForecaster(const TorchScriptForecaster&) = delete;
  TorchScriptForecaster& operator=(const TorchScriptForecaster&) = delete;
  const FeatureOptions& feature_options() const;  // what build_features() should use
  std::vector<Forecast> forecast(const std::vector<const SceneFeatures*>& scenes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lgt::predictor
