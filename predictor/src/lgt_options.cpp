#include "lgt/predictor/lgt_options.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "lgt/maps/error.h"

namespace lgt::predictor {
namespace {

using nlohmann::json;

// One X per line; clang-format reflows X-macro lists differently on every pass.
// clang-format off
#define LGT_MODEL_FIELDS(X) \
  X(d_model)                \
  X(heads)                  \
  X(ffn_mult)               \
  X(history_steps)          \
  X(hte_patch_steps)        \
  X(hte_layers)             \
  X(ain_layers)             \
  X(lane_points)            \
  X(ne_patch_steps)         \
  X(ne_layers)              \
  X(lgt_layers)             \
  X(a2l_layers)             \
  X(l2l_layers)             \
  X(l2a_layers)             \
  X(a2a_layers)             \
  X(a2a_neighbors)          \
  X(a2l_neighbors)          \
  X(l2a_neighbors)          \
  X(ct_hidden)              \
  X(modes)                  \
  X(horizon_steps)          \
  X(pos_scale_m)            \
  X(vel_scale_mps)          \
  X(use_rpe_bias)           \
  X(use_spd)                \
  X(use_local_attention)

// Added with the smooth decoders; a checkpoint without them is a "direct" model.
#define LGT_DECODER_FIELDS(X) \
  X(decoder)                  \
  X(decoder_knots)            \
  X(max_accel_mps2)           \
  X(max_decel_mps2)           \
  X(max_lat_accel_mps2)       \
  X(max_curvature_per_m)

// Added with the lane decoder; a checkpoint without them has no lane decoder.
#define LGT_LANE_FIELDS(X) \
  X(max_paths)             \
  X(path_points)           \
  X(path_spacing_m)        \
  X(path_profiles)         \
  X(max_lateral_offset_m)  \
  X(mode_nms_m)

#define LGT_FEATURE_FIELDS(X) \
  X(history_steps)            \
  X(step_s)                   \
  X(max_agents)               \
  X(agent_radius_m)           \
  X(max_lanes)                \
  X(lane_radius_m)            \
  X(lane_lookahead_s)         \
  X(lane_lookahead_max_m)     \
  X(lane_points)

// Added with the lane decoder's candidate paths; absent = no paths.
#define LGT_FEATURE_PATH_FIELDS(X) \
  X(max_paths)                     \
  X(path_points)                   \
  X(path_spacing_m)
// clang-format on

template <typename T>
void read_field(const json& j, const char* name, T& out, const char* what) {
  if (!j.contains(name)) {
    throw InputError(std::string(what) + ": missing field '" + name + "'");
  }
  try {
    out = j.at(name).get<T>();
  } catch (const json::exception& e) {
    throw InputError(std::string(what) + ": field '" + name + "': " + e.what());
  }
}

json parse(const std::string& s, const char* what) {
  try {
    return json::parse(s);
  } catch (const json::exception& e) {
    throw InputError(std::string(what) + ": malformed JSON: " + e.what());
  }
}

}  // namespace

void LgtModelOptions::validate() const {
  const auto positive = [](int v, const char* name) {
    if (v <= 0) {
      throw InputError(std::string("LGT options: ") + name + " must be > 0, got " +
                       std::to_string(v));
    }
  };
  positive(d_model, "d_model");
  positive(heads, "heads");
  positive(ffn_mult, "ffn_mult");
  positive(history_steps, "history_steps");
  positive(hte_patch_steps, "hte_patch_steps");
  positive(lane_points, "lane_points");
  positive(ne_patch_steps, "ne_patch_steps");
  positive(modes, "modes");
  positive(horizon_steps, "horizon_steps");
  positive(a2a_neighbors, "a2a_neighbors");
  positive(a2l_neighbors, "a2l_neighbors");
  positive(l2a_neighbors, "l2a_neighbors");
  positive(ct_hidden, "ct_hidden");
  if (d_model % heads != 0) {
    throw InputError("LGT options: d_model (" + std::to_string(d_model) +
                     ") must be divisible by heads (" + std::to_string(heads) + ")");
  }
  if (history_steps % hte_patch_steps != 0) {
    throw InputError("LGT options: history_steps must be a multiple of hte_patch_steps");
  }
  if (lane_points % ne_patch_steps != 0) {
    throw InputError("LGT options: lane_points must be a multiple of ne_patch_steps");
  }
  for (int v : {hte_layers, ain_layers, ne_layers, lgt_layers, a2l_layers, l2l_layers, l2a_layers,
                a2a_layers}) {
    if (v < 0) throw InputError("LGT options: layer counts must be >= 0");
  }
  if (!(pos_scale_m > 0) || !(vel_scale_mps > 0)) {
    throw InputError("LGT options: pos_scale_m and vel_scale_mps must be > 0");
  }
  if (decoder != "kinematic" && decoder != "bezier" && decoder != "lane" && decoder != "direct") {
    throw InputError("LGT options: decoder must be kinematic, bezier, lane or direct, got '" +
                     decoder + "'");
  }
  if (max_paths < 1 || max_paths > 64 || path_points < 2 || path_points > 4096 ||
      path_profiles < 1 || path_profiles > 64) {
    throw InputError(
        "LGT options: max_paths must be in [1, 64], path_points in [2, 4096], path_profiles in "
        "[1, 64]");
  }
  if (rule_profiles < 0 || rule_profiles > 4 || (rule_profiles > 0 && decoder != "lane")) {
    throw InputError(
        "LGT options: rule_profiles must be in [0, 4], and 0 without the lane decoder");
  }
  for (double v : {path_spacing_m, max_lateral_offset_m}) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw InputError("LGT options: path_spacing_m and max_lateral_offset_m must be finite, > 0");
    }
  }
  if (!(mode_nms_m >= 0) || !std::isfinite(mode_nms_m)) {
    throw InputError("LGT options: mode_nms_m must be finite and >= 0");
  }
  if (!(mode_path_min_p >= 0) || !std::isfinite(mode_path_min_p)) {
    throw InputError("LGT options: mode_path_min_p must be finite and >= 0");
  }
  if (mode_select != "medoids" && mode_select != "paths") {
    throw InputError("LGT options: mode_select must be 'medoids' or 'paths', got '" + mode_select +
                     "'");
  }
  if (!(mode_miss_cost_m >= 0) || !std::isfinite(mode_miss_cost_m)) {
    throw InputError("LGT options: mode_miss_cost_m must be finite and >= 0");
  }
  if (!(mode_min_gap_m >= 0) || !std::isfinite(mode_min_gap_m)) {
    throw InputError("LGT options: mode_min_gap_m must be finite and >= 0");
  }
  if (mode_swaps < 0 || mode_swaps > 1000) {
    throw InputError("LGT options: mode_swaps must be in [0, 1000], got " +
                     std::to_string(mode_swaps));
  }
  if (!(mode_refine_m >= 0 && mode_refine_m <= 50)) {
    throw InputError("LGT options: mode_refine_m must be in [0, 50]");
  }
  if (!(mode_temperature > 0) || !std::isfinite(mode_temperature)) {
    throw InputError("LGT options: mode_temperature must be finite and > 0");
  }
  if (path_sampling != "uniform" && path_sampling != "near") {
    throw InputError("LGT options: path_sampling must be 'uniform' or 'near', got '" +
                     path_sampling + "'");
  }
  if (decoder_knots < 2 || decoder_knots > horizon_steps) {
    throw InputError("LGT options: decoder_knots must be in [2, horizon_steps], got " +
                     std::to_string(decoder_knots));
  }
  for (double v : {max_accel_mps2, max_decel_mps2, max_lat_accel_mps2, max_curvature_per_m}) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw InputError("LGT options: the kinematic limits must be finite and > 0");
    }
  }
}

FeatureOptions LgtModelOptions::feature_options(FeatureOptions base) const {
  base.history_steps = history_steps;
  base.lane_points = lane_points;
  base.max_paths = decoder == "lane" ? max_paths : 0;
  base.path_points = path_points;
  base.path_spacing_m = path_spacing_m;
  return base;
}

std::string to_json_string(const LgtModelOptions& o) {
  json j;
#define X(f) j[#f] = o.f;
  LGT_MODEL_FIELDS(X)
  LGT_DECODER_FIELDS(X)
  LGT_LANE_FIELDS(X)
  X(mode_path_min_p)
  X(mode_select)
  X(mode_miss_cost_m)
  X(mode_min_gap_m)
  X(mode_swaps)
  X(mode_refine_m)
  X(mode_temperature)
  X(path_sampling)
  X(turn_signals)
  X(traffic_ahead)
  X(junction_priority)
  X(rule_profiles)
  X(rule_leader_trend)
#undef X
  return j.dump();
}

LgtModelOptions model_options_from_json(const std::string& s) {
  const json j = parse(s, "LGT model options");
  LgtModelOptions o;
#define X(f) read_field(j, #f, o.f, "LGT model options");
  LGT_MODEL_FIELDS(X)
#undef X
  if (!j.contains("decoder")) {
    o.decoder = "direct";  // written before the smooth decoders existed
  } else {
#define X(f) read_field(j, #f, o.f, "LGT model options");
    LGT_DECODER_FIELDS(X)
#undef X
  }
  if (j.contains("max_paths")) {
#define X(f) read_field(j, #f, o.f, "LGT model options");
    LGT_LANE_FIELDS(X)
#undef X
    // An inference choice added after the first lane-decoder checkpoints; theirs = the
    // default.
    if (j.contains("mode_path_min_p")) {
      read_field(j, "mode_path_min_p", o.mode_path_min_p, "LGT model options");
    }
    // So is the selection itself: a checkpoint without it gets today's default.
    if (j.contains("mode_select")) {
      read_field(j, "mode_select", o.mode_select, "LGT model options");
    }
    if (j.contains("mode_miss_cost_m")) {
      read_field(j, "mode_miss_cost_m", o.mode_miss_cost_m, "LGT model options");
    }
    if (j.contains("mode_min_gap_m")) {
      read_field(j, "mode_min_gap_m", o.mode_min_gap_m, "LGT model options");
    }
    if (j.contains("mode_swaps")) {
      read_field(j, "mode_swaps", o.mode_swaps, "LGT model options");
    }
    if (j.contains("mode_refine_m")) {
      read_field(j, "mode_refine_m", o.mode_refine_m, "LGT model options");
    }
    if (j.contains("mode_temperature")) {
      read_field(j, "mode_temperature", o.mode_temperature, "LGT model options");
    }
    // Checkpoints before the option saw evenly spread path points.
    if (j.contains("path_sampling")) {
      read_field(j, "path_sampling", o.path_sampling, "LGT model options");
    }
    // Nor did they see turn signals.
    o.turn_signals = false;
    if (j.contains("turn_signals")) {
      read_field(j, "turn_signals", o.turn_signals, "LGT model options");
    }
    o.traffic_ahead = false;
    if (j.contains("traffic_ahead")) {
      read_field(j, "traffic_ahead", o.traffic_ahead, "LGT model options");
    }
    o.junction_priority = false;
    if (j.contains("junction_priority")) {
      read_field(j, "junction_priority", o.junction_priority, "LGT model options");
    }
    o.rule_profiles = 0;
    if (j.contains("rule_profiles")) {
      read_field(j, "rule_profiles", o.rule_profiles, "LGT model options");
    }
    // The rule's physics, not a learned input: a checkpoint before it gets today's default.
    if (j.contains("rule_leader_trend")) {
      read_field(j, "rule_leader_trend", o.rule_leader_trend, "LGT model options");
    }
  }
  o.validate();
  return o;
}

std::string to_json_string(const FeatureOptions& o) {
  json j;
#define X(f) j[#f] = o.f;
  LGT_FEATURE_FIELDS(X)
  LGT_FEATURE_PATH_FIELDS(X)
#undef X
  return j.dump();
}

FeatureOptions feature_options_from_json(const std::string& s) {
  const json j = parse(s, "feature options");
  FeatureOptions o;
#define X(f) read_field(j, #f, o.f, "feature options");
  LGT_FEATURE_FIELDS(X)
#undef X
  if (j.contains("max_paths")) {
#define X(f) read_field(j, #f, o.f, "feature options");
    LGT_FEATURE_PATH_FIELDS(X)
#undef X
  } else {
    o.max_paths = 0;
  }
  if (o.max_paths < 0 || o.max_paths > 64 ||
      (o.max_paths > 0 && (o.path_points < 2 || o.path_points > 4096 || !(o.path_spacing_m > 0) ||
                           !std::isfinite(o.path_spacing_m)))) {
    throw InputError(
        "feature options: max_paths must be in [0, 64], path_points in [2, 4096], "
        "path_spacing_m finite and > 0");
  }
  return o;
}

void temper_probabilities(std::vector<double>& mass, double total, double t) {
  double sum = 0.0;
  for (double& m : mass) {
    m = std::pow(std::max(1e-12, m / std::max(1e-12, total)), 1.0 / t);
    sum += m;
  }
  for (double& m : mass) m /= sum;
}

}  // namespace lgt::predictor
