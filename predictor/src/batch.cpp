#include "lgt/predictor/batch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "lgt/maps/error.h"

namespace lgt::predictor {
namespace {

void flatten_paths(const std::vector<const SceneFeatures*>& scenes, const BatchLayout& o,
                   FlatBatch& b) {
  const int64_t N = o.path_points;
  int64_t M = 1;
  for (const auto* s : scenes) {
    if (s->num_paths < 1) {
      throw InputError(
          "LGT input: the lane decoder needs candidate paths, the scene has none (dataset "
          "shards written before format version 2: collect them again)");
    }
    if (s->path_points != N || std::abs(s->path_spacing_m - o.path_spacing_m) > 1e-6) {
      throw InputError("LGT input: scene paths have " + std::to_string(s->path_points) +
                       " points " + std::to_string(s->path_spacing_m) +
                       " m apart, the model expects " + std::to_string(N) + " points " +
                       std::to_string(o.path_spacing_m) + " m apart");
    }
    M = std::max<int64_t>(M, std::min<int64_t>(s->num_paths, o.max_paths));
  }
  const int64_t B = b.B;
  b.M = M;
  b.N = N;
  b.paths.assign(static_cast<std::size_t>(B * M * N * kPathFeatures), 0.0f);
  b.path_info.assign(static_cast<std::size_t>(B * M * kPathInfo), 0.0f);
  b.path_mask.assign(static_cast<std::size_t>(B * M), 0);
  for (int64_t i = 0; i < B; ++i) {
    const SceneFeatures& s = *scenes[i];
    const int64_t m = std::min<int64_t>(s.num_paths, M);
    std::memcpy(b.paths.data() + i * M * N * kPathFeatures, s.paths.data(),
                m * N * kPathFeatures * sizeof(float));
    std::memcpy(b.path_info.data() + i * M * kPathInfo, s.path_info.data(),
                m * kPathInfo * sizeof(float));
    for (int64_t k = 0; k < m; ++k) b.path_mask[i * M + k] = 1;
  }
}

}  // namespace

FlatBatch flatten_batch(const std::vector<const SceneFeatures*>& scenes, const BatchLayout& o) {
  FlatBatch b;
  b.B = static_cast<int64_t>(scenes.size());
  if (b.B == 0) throw Error("collate: empty batch");
  int64_t A = 1, L = 1;
  const int64_t T = o.history_steps, P = o.lane_points;
  for (const auto* s : scenes) {
    s->validate();
    if (s->history_steps != T) {
      throw InputError("LGT input: scene has " + std::to_string(s->history_steps) +
                       " history steps, the model expects " + std::to_string(T));
    }
    if (s->num_lanes > 0 && s->lane_points != P) {
      throw InputError("LGT input: scene has " + std::to_string(s->lane_points) +
                       " points per lane, the model expects " + std::to_string(P));
    }
    A = std::max<int64_t>(A, s->num_agents);
    L = std::max<int64_t>(L, s->num_lanes);
  }
  const int64_t B = b.B;
  b.A = A;
  b.T = T;
  b.L = L;
  b.P = P;
  b.agents.assign(static_cast<std::size_t>(B * A * T * kAgentFeatures), 0.0f);
  b.agent_mask.assign(static_cast<std::size_t>(B * A), 0);
  b.lanes.assign(static_cast<std::size_t>(B * L * P * kLaneFeatures), 0.0f);
  b.lane_mask.assign(static_cast<std::size_t>(B * L), 0);
  b.relations.assign(static_cast<std::size_t>(B * kRelationKinds * L * L), 0.0f);
  b.lateral.assign(static_cast<std::size_t>(B * L * L), 0);
  b.origin.resize(static_cast<std::size_t>(2 * B));
  b.heading.resize(static_cast<std::size_t>(B));
  for (int64_t i = 0; i < B; ++i) {
    const SceneFeatures& s = *scenes[i];
    b.origin[2 * i] = s.origin_m.x();
    b.origin[2 * i + 1] = s.origin_m.y();
    b.heading[i] = s.heading_rad;
    std::memcpy(b.agents.data() + i * A * T * kAgentFeatures, s.agents.data(),
                s.agents.size() * sizeof(float));
    for (int a = 0; a < s.num_agents; ++a) b.agent_mask[i * A + a] = 1;
    const int64_t nl = s.num_lanes;
    if (nl == 0) continue;
    std::memcpy(b.lanes.data() + i * L * P * kLaneFeatures, s.lanes.data(),
                s.lanes.size() * sizeof(float));
    for (int64_t l = 0; l < nl; ++l) b.lane_mask[i * L + l] = 1;
    for (int k = 0; k < kRelationKinds; ++k) {
      for (int64_t r = 0; r < nl; ++r) {
        std::memcpy(b.relations.data() + ((i * kRelationKinds + k) * L + r) * L,
                    s.relations.data() + (k * nl + r) * nl, nl * sizeof(float));
      }
    }
    for (int64_t r = 0; r < nl; ++r) {
      for (int64_t c = 0; c < nl; ++c) b.lateral[(i * L + r) * L + c] = s.lateral[r * nl + c] + 1;
    }
  }
  if (o.max_paths > 0) flatten_paths(scenes, o, b);
  return b;
}

}  // namespace lgt::predictor
