// Synthetic, full-structure samples for the predictor tests (no lane graph needed): a
// corridor of `rows` parallel lanes x `cols` pieces of 10 m, agents driving along it.
#pragma once

#include <cmath>
#include <random>

#include "lgt/predictor/dataset.h"

namespace lgt::predictor::test {

// target drives along +x at `speed`; its future continues straight, or curves left on a
// 50 m radius when `turn` is set (so that a model has something to tell apart; at the
// speeds used, <= 16.5 m/s, a drivable curve: lateral acceleration <= 5.5 m/s^2).
inline Sample synthetic_sample(unsigned seed, int agents = 12, int cols = 8, int rows = 3,
                               float speed = 10.f, bool turn = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Sample s;
  s.meta.scenario = "synthetic";
  s.meta.vehicle_id = "v" + std::to_string(seed);
  SceneFeatures& f = s.features;
  f.history_steps = 50;
  f.lane_points = 10;
  f.num_agents = agents;
  f.num_lanes = cols * rows;
  f.agents.assign(std::size_t(agents) * 50 * kAgentFeatures, 0.f);
  for (int a = 0; a < agents; ++a) {
    const float y0 = a == 0 ? 0.f : 3.5f * std::floor((u(rng) + 1.f) * 1.5f) - 3.5f;
    const float x0 = a == 0 ? 0.f : 40.f * u(rng);
    const float v = a == 0 ? speed : 10.f + 3.f * u(rng);
    const int first = a % 5 == 3 ? 30 : 0;  // some short histories
    for (int t = first; t < 50; ++t) {
      float* p = f.agents.data() + (std::size_t(a) * 50 + t) * kAgentFeatures;
      p[0] = x0 - v * 0.1f * (49 - t);
      p[1] = y0;
      p[2] = 1.f;
      p[3] = first == 0 ? 3.f : 2.f;
      p[6] = v;
    }
  }
  const int L = f.num_lanes;
  f.lanes.assign(std::size_t(L) * 10 * kLaneFeatures, 0.f);
  f.relations.assign(std::size_t(kRelationKinds) * L * L, 0.f);
  f.lateral.assign(std::size_t(L) * L, -1);
  const auto id = [&](int r, int c) { return r * cols + c; };
  const auto set = [&](int k, int i, int j, float v) {
    f.relations[(std::size_t(k) * L + i) * L + j] = v;
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const int l = id(r, c);
      f.lane_ids.push_back(l);
      for (int p = 0; p < 10; ++p) {
        float* q = f.lanes.data() + (std::size_t(l) * 10 + p) * kLaneFeatures;
        q[0] = -30.f + 10.f * c + p * 10.f / 9.f;
        q[1] = -3.5f + 3.5f * r;
        q[2] = 1.f;
        q[4] = r == 0 && c % 3 == 0 ? 1.f : 0.f;
        q[5] = c == 4 ? 1.f : 0.f;
        q[6] = 13.9f;
        q[7] = 1.f;
      }
      if (c + 1 < cols) {
        set(1, l, id(r, c + 1), 0.1f);
        set(0, id(r, c + 1), l, 0.1f);
      }
      for (int c2 = c + 1; c2 < cols; ++c2) {
        set(5, l, id(r, c2), 1.f / (c2 - c));
        set(4, id(r, c2), l, 1.f / (c2 - c));
      }
      if (r + 1 < rows) {
        set(2, l, id(r + 1, c), 1.f / 3.5f);
        f.lateral[std::size_t(l) * L + id(r + 1, c)] = r == 0 ? 1 : 4;
      }
      if (r > 0) {
        set(3, l, id(r - 1, c), 1.f / 3.5f);
        f.lateral[std::size_t(l) * L + id(r - 1, c)] = r == 1 ? 1 : 4;
      }
    }
  }
  constexpr float kRadius = 50.f;
  // Candidate paths (the lane decoder's): straight on in the own lane, a fork curving left
  // on the future's radius, and the two neighbour lanes (lane changes).
  f.path_points = 150;
  f.path_spacing_m = 2.0;
  const auto add_path = [&](PathKind kind, float offset, float prior, bool curve, float y) {
    for (int n = 0; n < f.path_points; ++n) {
      const float d = 2.f * n;
      f.paths.push_back(curve ? kRadius * std::sin(d / kRadius) : d);
      f.paths.push_back(curve ? kRadius * (1.f - std::cos(d / kRadius)) : y);
      f.paths.push_back(13.9f);
      f.paths.push_back(0.f);  // no light
    }
    // No light, no leader (both distances are the path's length), no turn signal, room for
    // a lane on either side, no traffic ahead, lanes that go on, a 4.5 m car.
    f.path_info.insert(f.path_info.end(), {float(static_cast<int>(kind)), offset, prior, 300.f, 0.f,
                                           300.f, 0.f, 0.f, 0.f, 4.5f, 4.5f});
    for (int k = 0; k < kAheadBins; ++k) {
      f.path_info.insert(f.path_info.end(), {0.f, kNoTrafficSpeedMps});
    }
    f.path_info.push_back(kNoEndM);
    f.path_info.push_back(4.5f);   // the target's length
    f.path_info.push_back(300.f);  // no junction to give way at
    ++f.num_paths;
  };
  add_path(PathKind::kOwnLane, 0.f, 0.5f, false, 0.f);
  add_path(PathKind::kOwnLane, 0.f, 0.5f, true, 0.f);
  if (rows > 1) add_path(PathKind::kLeftLane, -3.5f, 1.f, false, 3.5f);
  if (rows > 2) add_path(PathKind::kRightLane, 3.5f, 1.f, false, -3.5f);
  for (int t = 1; t <= 60; ++t) {
    const float d = speed * 0.1f * t;  // distance driven
    s.future.push_back(turn ? kRadius * std::sin(d / kRadius) : d);
    s.future.push_back(turn ? kRadius * (1.f - std::cos(d / kRadius)) : 0.f);
  }
  return s;
}

}  // namespace lgt::predictor::test
