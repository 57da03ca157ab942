// The features of B scenes as padded, row-major arrays: the batch layout the LGT model
// collates into tensors and external predictors (TorchScript modules, Python callables;
// docs/plugins.md) receive. No LibTorch here.
#pragma once

#include <cstdint>
#include <vector>

#include "lgt/predictor/features.h"

namespace lgt::predictor {

struct FlatBatch {
  // B scenes, A agents (>= 1) of T steps, L lane slots (>= 1) of P points, M path slots
  // (>= 1, 0 without paths) of N points: the largest counts of the batch.
  int64_t B = 0, A = 0, T = 0, L = 0, P = 0, M = 0, N = 0;
  std::vector<float> agents;             // [B, A, T, kAgentFeatures]
  std::vector<std::uint8_t> agent_mask;  // [B, A] 1 = real agent
  std::vector<float> lanes;              // [B, L, P, kLaneFeatures]
  std::vector<std::uint8_t> lane_mask;   // [B, L]
  std::vector<float> relations;          // [B, kRelationKinds, L, L]
  std::vector<std::int64_t> lateral;     // [B, L, L]: maps::LaneMark + 1, 0 = no neighbour
  std::vector<float> paths;              // [B, M, N, kPathFeatures]
  std::vector<float> path_info;          // [B, M, kPathInfo]
  std::vector<std::uint8_t> path_mask;   // [B, M]
  std::vector<double> origin;            // [B, 2] each scene's frame origin (world)
  std::vector<double> heading;           // [B] its x axis (world, rad)
};

// What the receiver expects; scenes that disagree are lgt::InputError.
struct BatchLayout {
  int history_steps = 50;  // T
  int lane_points = 10;    // P
  // Candidate paths: max_paths > 0 includes them (at most this many per scene, N points
  // `path_spacing_m` apart; every scene must have one at least); 0 leaves them out.
  int max_paths = 0;
  int path_points = 0;
  double path_spacing_m = 0.0;
};

// Throws lgt::Error for an empty batch, lgt::InputError when a scene's history steps, lane
// points or path layout differ from `layout` or it lacks candidate paths.
FlatBatch flatten_batch(const std::vector<const SceneFeatures*>& scenes, const BatchLayout& layout);

}  // namespace lgt::predictor
