// Internal: the LGT network in LibTorch (section III of the paper), its loss, batching of
// SceneFeatures into tensors, and the checkpoint container. Include only from the few
// translation units that may see <torch/torch.h> (lgt_model.cpp, lgt_runtime.cpp, tests).
#pragma once

#include <torch/torch.h>

#include <functional>
#include <string>
#include <vector>

#include "lgt/predictor/features.h"
#include "lgt/predictor/lgt_options.h"

namespace lgt::predictor::detail {

// ---- batching ------------------------------------------------------------------------

// B scenes padded to the largest agent / lane count of the batch (at least 1 lane slot).
struct LgtBatch {
  torch::Tensor agents;      // [B, A, T, kAgentFeatures] float, raw units
  torch::Tensor agent_mask;  // [B, A] bool, true = real agent
  torch::Tensor lanes;       // [B, L, P, kLaneFeatures] float
  torch::Tensor lane_mask;   // [B, L] bool
  torch::Tensor relations;   // [B, 6, L, L] float (M_p, M_s, M_l, M_r, M_pre_spd, M_suc_spd)
  torch::Tensor lateral;     // [B, L, L] int64: LaneMark + 1, 0 = no lateral neighbour
  // Candidate paths (decoder "lane" only; undefined otherwise).
  torch::Tensor paths;      // [B, M, N, kPathFeatures] float, raw units
  torch::Tensor path_info;  // [B, M, kPathInfo] float
  torch::Tensor path_mask;  // [B, M] bool
  int64_t size() const { return agents.size(0); }
};
// Throws lgt::InputError when a scene's T or P differs from the model's, or when the lane
// decoder gets a scene without candidate paths or with another path layout.
LgtBatch collate(const std::vector<const SceneFeatures*>& scenes, const LgtModelOptions& o);

// ---- building blocks -----------------------------------------------------------------

// Linear -> LayerNorm -> ReLU -> Linear.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int64_t in, int64_t hidden, int64_t out);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Linear fc1{nullptr}, fc2{nullptr};
  torch::nn::LayerNorm norm{nullptr};
};
TORCH_MODULE(Mlp);

// The structural terms of LGTAttn for one scene batch, shared by every LGT layer.
struct LgtBias {
  torch::Tensor b;        // [B, H, L, L] multiplies the scaled scores; undefined = off
  torch::Tensor d_inter;  // [B, H, L, L] added to the scores; undefined = off
  torch::Tensor d_outer;  // [B, H, L, L] multiplies the softmax; undefined = off
};

// Multi-head attention with masking and the optional LGT terms:
//   out = [D_outer (.) softmax(QK^T / sqrt(d) (.) B + D_inter)] V
// Masked keys get -1e9 before the softmax and weight 0 after it (so a row with no valid
// key yields 0, not NaN).
struct AttentionImpl : torch::nn::Module {
  AttentionImpl(int64_t d_model, int64_t heads);
  // q_in [N, Q, D], kv_in [N, K, D], key_mask [N, K] or [N, Q, K] bool.
  torch::Tensor forward(const torch::Tensor& q_in, const torch::Tensor& kv_in,
                        const torch::Tensor& key_mask, const LgtBias* bias = nullptr);
  int64_t heads, d_head;
  torch::nn::Linear q{nullptr}, k{nullptr}, v{nullptr}, o{nullptr};
};
TORCH_MODULE(Attention);

// Pre-LayerNorm transformer layer: x += Attn(LN(x), LN(ctx)); x += FFN(LN(x)).
struct TransformerLayerImpl : torch::nn::Module {
  TransformerLayerImpl(int64_t d_model, int64_t heads, int64_t ffn_hidden);
  // ctx undefined = self-attention over x.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& ctx,
                        const torch::Tensor& key_mask, const LgtBias* bias = nullptr);
  torch::nn::LayerNorm norm_q{nullptr}, norm_kv{nullptr}, norm_ff{nullptr};
  Attention attn{nullptr};
  torch::nn::Linear ff1{nullptr}, ff2{nullptr};
};
TORCH_MODULE(TransformerLayer);

// HTE / Nodes Encoder: per-step MLP (steps grouped into patches), learned position
// embedding, stacked transformer over the tokens, MLP aggregator over the flattened
// tokens -> one vector per sequence.
struct SequenceEncoderImpl : torch::nn::Module {
  SequenceEncoderImpl(int64_t steps, int64_t features, int64_t patch, int64_t d_model,
                      int64_t heads, int64_t ffn_hidden, int64_t layers);
  // x [N, steps, features] (already scaled), valid [N, steps] bool -> [N, D]
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& valid);
  int64_t steps, features, patch, tokens, d_model;
  Mlp input{nullptr};
  torch::Tensor position;  // [tokens, D]
  torch::nn::ModuleList layers{nullptr};
  Mlp aggregator{nullptr};
};
TORCH_MODULE(SequenceEncoder);

// B, D_inter, D_outer from the relation matrices (per-head learned scalars; M_c one-hot
// through a small MLP). Neutral values when switched off or when a pair has no relation:
// B = 1, D_inter = 0, D_outer = 1 (see predictor/README.md for why the "1 +").
struct RelationBiasImpl : torch::nn::Module {
  RelationBiasImpl(int64_t heads, int64_t ct_hidden, bool use_rpe_bias, bool use_spd);
  LgtBias forward(const torch::Tensor& relations, const torch::Tensor& lateral);
  bool use_rpe_bias, use_spd;
  torch::Tensor w_p, w_s, w_l, w_r;              // [H]
  torch::Tensor w_pre1, w_suc1, w_pre2, w_suc2;  // [H]
  Mlp ct_mlp{nullptr};                           // kNumLaneMarks -> ct_hidden -> H
};
TORCH_MODULE(RelationBias);

// ---- decoders (the header's output -> trajectories) ------------------------------------

// Values per mode the header emits for its decoder (the confidence not included).
int64_t decoder_outputs(const LgtModelOptions& o);
// raw [B, K, decoder_outputs] header values, velocity [B, 2] the target's velocity at
// t = 0 (target frame, m/s) -> [B, K, T', 2] positions (target frame, m) at 0.1 s .. T'.
// "kinematic" and "bezier" are smooth by construction whatever the raw values are;
// "kinematic" also keeps the speed >= 0 and within the options' acceleration and
// curvature limits (see predictor/README.md, "Decoders").
torch::Tensor decode_trajectories(const torch::Tensor& raw, const torch::Tensor& velocity,
                                  const LgtModelOptions& o);
// Lane decoder: raw [B, M, J, decoder_outputs] (decoder_knots acceleration knots, then
// the lateral offset's B-spline control points) per path and profile, paths / path_info as
// in LgtBatch, speed [B] at t = 0 -> [B, M * J, T', 2] positions (target frame). Progress
// along the path is integrated from the current speed with the kinematic decoder's
// acceleration limits (never reversing); the offset from the path starts at the target's
// own (path_info offset) and fades out, plus a learned smooth offset bounded by the room
// beside the path (path_info room_left_m / room_right_m) and max_lateral_offset_m; both
// are functions of the distance driven, so a stopped vehicle does not move sideways (see
// lgt_model.cpp). `trail` [B, Q, 2] (front_trail) is the way the front came, where a long
// vehicle's back still is; undefined = straight back along the heading. `free_speeds`
// [B, M, J, T'], when given, replaces the speeds from the knots (the rule profiles).
torch::Tensor decode_lane(const torch::Tensor& raw, const torch::Tensor& paths,
                          const torch::Tensor& path_info, const torch::Tensor& speed,
                          const LgtModelOptions& o, const torch::Tensor& trail = {},
                          const torch::Tensor& free_speeds = {});

// The way the target's front came, from its history (agents [B, A, T, 8], the target
// first) and length [B]: points every o.path_spacing_m behind the front at t = 0 along the
// front's past positions (centre + half the length along the heading), trail_points(o) of
// them [B, trail_points(o), 2]. Where the history ends, or breaks (an unobserved step, or a
// sideways step of over kTrailJumpM in 0.1 s: SUMO's lane change moves the whole vehicle
// at once), it goes on straight along the heading there. A vehicle shorter than
// kTrailMinLengthM gets the straight line back along its heading at t = 0.
// As many as reach the longest chord (30 m; 16 points at the default 2 m).
int64_t trail_points(const LgtModelOptions& o);
inline constexpr double kTrailJumpM = 1.0;
inline constexpr int kTrailSmoothing = 4;        // binomial passes, as the candidate paths get
inline constexpr double kTrailMinLengthM = 8.0;  // shorter: the straight line back
torch::Tensor front_trail(const torch::Tensor& agents, const torch::Tensor& length,
                          const LgtModelOptions& o);

struct LgtOutput {
  torch::Tensor trajectories;  // [B, K, T', 2] metres, target frame
  torch::Tensor confidences;   // [B, K] (softmax gives probabilities)
  torch::Tensor mode_valid;    // [B, K] bool; undefined = all valid
};

// The forecast's `k` modes from the model output. For the lane decoder, chosen among the
// valid candidates by o.mode_select: "medoids", the k that make the expected cost of the
// nearest mode least, each candidate's probability added to its nearest mode's; "paths",
// each likely path's best candidate first, then the most probable, a candidate ending
// within o.mode_nms_m of a chosen one merged into it (its probability added). Other
// decoders' output unchanged. The result's confidences are log-probabilities (softmax
// gives the merged, renormalised ones).
//
// `keep` (may be null): keep(b, xy, steps) says whether sample b's candidate with the
// target-frame points xy[steps][2] may be a mode (LgtForecaster: it stays on the road).
// When a chosen mode may not, it and every other candidate of that sample that may not are
// dropped and the choice is made again among the rest, whose probabilities are renormalised
// (the forecast given that the vehicle stays on the road); when none may, the sample's
// choice is the one without `keep`.
using CandidateFilter = std::function<bool(int64_t, const float*, int64_t)>;
LgtOutput select_modes(const LgtOutput& out, int64_t k, const LgtModelOptions& o,
                       const CandidateFilter* keep = nullptr);

// The points of each candidate path the path encoder sees (o.path_sampling), [B, M, 15, 4].
torch::Tensor sampled_path_points(const LgtBatch& b, const LgtModelOptions& o);

struct LgtModelImpl : torch::nn::Module {
  explicit LgtModelImpl(const LgtModelOptions& options);
  LgtOutput forward(const LgtBatch& batch);
  LgtModelOptions options;
  SequenceEncoder hte{nullptr};        // AgentNet / History Trajectory Encoder
  torch::nn::ModuleList ain{nullptr};  // AgentNet / Agents Interaction Net
  SequenceEncoder ne{nullptr};         // MapNet / Nodes Encoder
  RelationBias relation_bias{nullptr};
  torch::nn::ModuleList lgt{nullptr};  // MapNet / LGT layers
  torch::nn::ModuleList a2l{nullptr}, l2l{nullptr}, l2a{nullptr}, a2a{nullptr};  // FusionNet
  torch::nn::ModuleList header{nullptr};  // one Mlp per mode: decoder_outputs + 1
  // Lane decoder: path encoder, one attention layer of the paths over the fused agents and
  // lanes, one header shared by the paths (path_profiles x (1 + 2 knots)).
  Mlp path_encoder{nullptr};
  TransformerLayer path_context{nullptr};
  Mlp path_header{nullptr};
  // With rule_profiles R > 0: per path, R confidences of the rule's candidates, relative
  // to the path's own (the log-sum-exp of its profiles' confidences).
  torch::nn::Linear rule_header{nullptr};
};
TORCH_MODULE(LgtModel);

// A copy of a lane-decoder model without the traffic-ahead input that reads it: the same
// weights, the path encoder's first layer widened by zero columns for the new inputs, so
// it forecasts exactly as the model it came from until training moves them.
LgtModel with_traffic_ahead(LgtModel& model);
// The same for the junction priority (o.junction_priority, path info 21).
LgtModel with_junction_priority(LgtModel& model);

// A copy of a lane-decoder model with `profiles` (more than its own J) profiles per path:
// new profile j is a twin of profile j % J, its acceleration knots' biases moved by
// kTwinKnotShift (raw units; the sign alternates with j, the shift grows with j / J), so
// twins start apart and winner-takes-all training can pull them apart further. Every
// other weight is copied.
inline constexpr double kTwinKnotShift = 0.03;
LgtModel with_more_profiles(LgtModel& model, int profiles);

// A copy of a lane-decoder model with fewer rule profiles than `profiles`: every weight
// copied (its own rule profiles' rows of the rule header too); the new rows' weights zero
// and their bias log(kRuleInitShare / profiles): without rule profiles before, each path's
// rule candidates start with that share of the path's probability (relative to its
// learned ones) until training moves them.
inline constexpr double kRuleInitShare = 0.1;
LgtModel with_rule_profiles(LgtModel& model, int profiles);

// SUMO's car-following rule (Krauss, its default) driven along each candidate path:
// speeds [B, M, R, T'] (the speed after each 0.1 s step, which SUMO's Euler update moves
// the vehicle by) for R = o.rule_profiles variants. From the target's speed, with its
// class's default acceleration and deceleration: accelerate (x kRuleDawdleGain, SUMO's
// mean dawdling) up to the speed factor x the limit under the front, never above what
// lets it reach each slower limit ahead at that point braking at the deceleration, stop
// 1 m before a red light (or an amber one it can stop for; behind the path's leader when
// that is before a red light, where it waits too), keep Krauss's safe speed behind the
// path's leader (assumed 5 m long, at its speed), brake at most 9 m/s^2.
// Variant 0: the vehicle's own speed factor (its speed / the limit, when it has kept its
// speed for 1 s with nobody close ahead; else 1); 1: the factor 1; 2: variant 0 without
// accelerating; 3: variant 0 stopping 1 m before the first junction lane ahead that the
// path enters by a link that must give way (PathInfo::kYieldM), if it can stop there.
// Paths that are not valid get speed 0.
inline constexpr double kRuleDawdleGain = 0.75;
torch::Tensor rule_speeds(const LgtBatch& batch, const LgtModelOptions& o);
// The same as tensor operations over every path at once, as the TorchScript mirror runs
// it (scripts/export_lgt.py): rule_speeds gives the same bits (tested), faster.
torch::Tensor rule_speeds_reference(const LgtBatch& batch, const LgtModelOptions& o);

// ---- loss ----------------------------------------------------------------------------

struct LossParts {
  torch::Tensor total, reg, cls, goal;
};
// gt [B, T', 2] target frame. Best mode = smallest final displacement.
LossParts lgt_loss(const LgtOutput& out, const torch::Tensor& gt, const LgtLossOptions& o);

// ---- checkpoint ----------------------------------------------------------------------

// Container: "LGTCKPT\0", u32 version, then three u64-length-prefixed blocks (JSON
// header, model archive, optimizer archive; the last may be empty), then a u64 FNV-1a
// checksum of everything before it. See predictor/README.md.
inline constexpr std::uint32_t kCheckpointVersion = 1;

struct CheckpointMeta {
  LgtModelOptions model;
  FeatureOptions features;
  std::string train_state_json = "{}";  // epoch, step, elapsed, metrics history...
};

// Atomic (tmp + rename). optimizer may be null.
void save_checkpoint(const std::string& path, LgtModel& model, torch::optim::Optimizer* optimizer,
                     const CheckpointMeta& meta);

struct LoadedCheckpoint {
  CheckpointMeta meta;
  LgtModel model{nullptr};
  std::string optimizer_blob;  // feed to load_optimizer_state
};
// Throws lgt::InputError (file name + what is wrong) for a missing, truncated, corrupted
// or mismatched file.
LoadedCheckpoint load_checkpoint(const std::string& path);
// A copy of the checkpoint at `in` written to `out` (atomically) with its model options'
// mode_temperature set to t; the weights and optimizer state are copied byte for byte.
// Throws lgt::InputError as load_checkpoint does, or for a t that is not finite and > 0.
void write_checkpoint_with_temperature(const std::string& in, const std::string& out, double t);
void load_optimizer_state(const std::string& path, const std::string& blob,
                          torch::optim::Optimizer& optimizer);

}  // namespace lgt::predictor::detail
