// Hyperparameters of the LGT model (no LibTorch here). Saved in every checkpoint; a loaded
// model is rebuilt from the checkpoint's copy, never from the caller's defaults.
#pragma once

#include <string>
#include <vector>

#include "lgt/predictor/features.h"

namespace lgt::predictor {

struct LgtModelOptions {
  // Sizes. D_agent = D_map = D (the paper).
  int d_model = 64;
  int heads = 4;
  int ffn_mult = 2;  // FFN hidden = ffn_mult * D
  // History Trajectory Encoder: T steps grouped into tokens of hte_patch_steps steps
  // (patch embedding by the input MLP), then hte_layers transformer layers over tokens,
  // then the MLP aggregator over the flattened tokens.
  int history_steps = 50;
  int hte_patch_steps = 10;  // 5 tokens of 1 s (CPU latency budget; see README)
  int hte_layers = 1;
  int ain_layers = 1;  // Agents Interaction Net
  // Nodes Encoder: same structure as HTE over the centerline points of one lane segment.
  int lane_points = 10;
  int ne_patch_steps = 5;  // 2 tokens of 5 points
  int ne_layers = 1;
  int lgt_layers = 2;  // MapNet LGT layers
  // FusionNet, in this order.
  int a2l_layers = 1;
  int l2l_layers = 1;  // LGT layers, sharing MapNet's B / D_inter / D_outer
  int l2a_layers = 1;
  int a2a_layers = 1;
  int a2a_neighbors = 16;  // e of the local attention (the paper's grid search)
  int a2l_neighbors = 32;
  int l2a_neighbors = 8;
  int ct_hidden = 16;  // the small MLP that aggregates the one-hot lateral type M_c
  // Header.
  int modes = 6;
  int horizon_steps = 60;
  // What the header emits per mode (see predictor/README.md, "Decoders"):
  //   "kinematic": longitudinal acceleration and curvature at `decoder_knots` knots,
  //                interpolated and integrated from the current speed and heading
  //                (unicycle); bounded by the limits below, so every mode is drivable;
  //   "bezier":    the free control points of a degree-5 Bezier curve whose first two
  //                points are fixed by the current position and velocity;
  //   "lane":      lane-anchored: per candidate path of the lane graph (features.h) and
  //                per speed profile, acceleration knots (progress along the path,
  //                integrated from the current speed) and lateral-offset knots; the
  //                `modes` most probable candidates, after suppressing near duplicates,
  //                are the forecast;
  //   "direct":    the paper's 60 x 2 coordinates (kept for Table II).
  // Zero header output means constant velocity for "kinematic" and "bezier".
  std::string decoder = "lane";
  int decoder_knots = 12;                 // "kinematic": control knots over the horizon
  double max_accel_mps2 = 4.0;            // "kinematic": longitudinal limits ...
  double max_decel_mps2 = 8.0;            // ... (SUMO: accel 2.6, decel 4.5, emergency 9)
  double max_lat_accel_mps2 = 7.0;        // "kinematic": |v^2 kappa| limit
  double max_curvature_per_m = 0.25;      // "kinematic": |kappa| limit (4 m turning radius)
  int max_paths = 10;                     // "lane": candidate paths per target (features.h)
  int path_points = 150;                  // "lane": points per candidate path ...
  double path_spacing_m = 2.0;            // ... this far apart
  int path_profiles = 6;                  // "lane": speed/offset profiles per path
  double max_lateral_offset_m = 2.0;      // "lane": learned offset from the path, |d| limit
  std::string mode_select = "medoids";    // "lane": how the forecast's modes are chosen from
                                          // the candidates: "medoids" (the expected cost of
                                          // the nearest mode, below, made least) or "paths"
                                          // (paths first, then a greedy merge; before
                                          // 2026-12-24); predictor/README.md
  double mode_miss_cost_m = 8.0;          // "medoids": cost of a candidate = the distance
                                          // between endings, + this when over mode_nms_m
  double mode_min_gap_m = 1.0;            // "medoids": no mode ends closer than this to a
                                          // chosen one while a candidate farther from all
                                          // is left (a tight cluster keeps its probability
                                          // on one mode); 0 = none, as before 2026-12-24
  int mode_swaps = 6;                     // "medoids": after the greedy steps, at most this
                                          // many single swaps that lower the expected cost
                                          // (each the best one); 0 = greedy only, as before
                                          // 2026-12-25
  double mode_refine_m = 2.0;             // "medoids": each mode becomes the mean of the
                                          // candidates it owns, weighted by probability x
                                          // a Gaussian around its ending as wide as its
                                          // distance from the start, at most this (m),
                                          // moved there by three mean-shift steps; 0 = the
                                          // medoids themselves, as before
                                          // 2026-12-25
  double mode_temperature = 1.0;          // "lane": the six modes' probabilities p are
                                          // reported as p^(1/T), normalised (T < 1
                                          // sharpens; the order and the modes stay); 1 =
                                          // as chosen, as before 2026-12-24
  double mode_nms_m = 2.0;                // "lane": candidates ending closer than this to a
                                          // more probable one are merged into it ("paths");
                                          // the miss radius of "medoids"
  double mode_path_min_p = 0.02;          // "lane": a path with at least this probability gets
                                          // its best candidate among the modes before any
                                          // second candidate of a path; > 1: by probability only
  std::string path_sampling = "uniform";  // "lane": which points of a path its encoder
                                          // sees: "uniform" (evenly spread) or "near" (dense
                                          // near the vehicle, each point the slowest limit /
                                          // strongest stop around it; README: measured worse)
  bool turn_signals = true;               // "lane": the path encoder sees the target's turn signals
                                          // (path info); checkpoints before the option did not
  bool traffic_ahead = false;             // "lane": the path encoder sees the traffic ahead on
                                          // each path (path info 11-18); off by default: a
                                          // fine-tune with it did better on validation and
                                          // worse on the held-out networks (predictor/README.md)
  bool junction_priority = false;         // "lane": the path encoder sees the distance to the
                                          // first junction lane ahead that must give way (path
                                          // info 21); checkpoints before the option did not
  int rule_profiles = 0;                  // "lane": per path, this many candidates (0..4)
                                          // driven by SUMO's car-following rule (the
                                          // vehicle's speed factor, the limits, lights and
                                          // leader on the path; rule_speeds in
                                          // lgt_model_impl.h), each with a learned
                                          // confidence; checkpoints before it had none
  bool rule_leader_trend = true;          // with rule_profiles: the rule's leader keeps the
                                          // speed change of its last second (braking to a
                                          // stop, speeding up to the limit) instead of its
                                          // speed. The rule is not learned: checkpoints
                                          // written before the option get it too
                                          // (predictor/README.md, "The leader's trend")
  // Fixed input scaling (inputs are raw metres / m/s).
  double pos_scale_m = 50.0;
  double vel_scale_mps = 20.0;
  // Ablation switches (the paper's Table II).
  bool use_rpe_bias = true;         // B; off = plain QK^T
  bool use_spd = true;              // D_inter / D_outer; off = 0 / 1
  bool use_local_attention = true;  // off = global (masked) attention in A2L, L2A, A2A

  // Throws lgt::InputError naming the bad field.
  void validate() const;
  // The feature layout the model expects (history_steps, lane_points from here).
  FeatureOptions feature_options(FeatureOptions base = {}) const;
};

// The loss weights and margin.
struct LgtLossOptions {
  // "ce": cross-entropy of the confidences against the best mode (probabilities that
  // estimate how often a mode is the best one); "margin": the paper's max-margin term.
  std::string cls_loss = "ce";
  double cls_margin = 0.2;  // epsilon of the max-margin term
  double reg_weight = 1.0, cls_weight = 1.0, goal_weight = 1.0;
  // A sample whose true future turns by more than 45 degrees (its direction over the last
  // second against +x of the target frame) counts this many times in the regression, goal
  // and "ce" terms.
  double turn_weight = 1.0;
};

std::string to_json_string(const LgtModelOptions& o);
// Throws lgt::InputError on malformed / missing fields.
LgtModelOptions model_options_from_json(const std::string& json);
std::string to_json_string(const FeatureOptions& f);
FeatureOptions feature_options_from_json(const std::string& json);

// mode_temperature applied: each mass p (of `total`, their sum) becomes (p / total)^(1/t),
// then all are renormalised to sum 1 (masses under 1e-12 of the total count as 1e-12). The
// one form the lane decoder's modes and `lgt calibrate`'s fit both use.
void temper_probabilities(std::vector<double>& mass, double total, double t);

}  // namespace lgt::predictor
