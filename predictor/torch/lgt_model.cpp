// The LGT network (paper section III), its loss and its checkpoint container.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "binary_io.h"
#include "lgt/maps/atomic_file.h"
#include "lgt/maps/error.h"
#include "lgt/maps/lane_graph.h"
#include "lgt/predictor/batch.h"
#include "lgt_model_impl.h"

namespace lgt::predictor::detail {

using torch::indexing::Slice;

// ---- batching ------------------------------------------------------------------------

namespace {

// A flat array as a tensor that owns a copy.
template <typename T>
torch::Tensor tensor_of(std::vector<T>& v, std::vector<int64_t> shape, torch::ScalarType type) {
  return torch::from_blob(v.data(), shape, type).clone();
}

}  // namespace

LgtBatch collate(const std::vector<const SceneFeatures*>& scenes, const LgtModelOptions& o) {
  BatchLayout layout;
  layout.history_steps = o.history_steps;
  layout.lane_points = o.lane_points;
  if (o.decoder == "lane") {
    layout.max_paths = o.max_paths;
    layout.path_points = o.path_points;
    layout.path_spacing_m = o.path_spacing_m;
  }
  FlatBatch f = flatten_batch(scenes, layout);
  LgtBatch b;
  b.agents = tensor_of(f.agents, {f.B, f.A, f.T, kAgentFeatures}, torch::kFloat32);
  b.agent_mask = tensor_of(f.agent_mask, {f.B, f.A}, torch::kUInt8).to(torch::kBool);
  b.lanes = tensor_of(f.lanes, {f.B, f.L, f.P, kLaneFeatures}, torch::kFloat32);
  b.lane_mask = tensor_of(f.lane_mask, {f.B, f.L}, torch::kUInt8).to(torch::kBool);
  b.relations = tensor_of(f.relations, {f.B, kRelationKinds, f.L, f.L}, torch::kFloat32);
  b.lateral = tensor_of(f.lateral, {f.B, f.L, f.L}, torch::kInt64);
  if (layout.max_paths > 0) {
    b.paths = tensor_of(f.paths, {f.B, f.M, f.N, kPathFeatures}, torch::kFloat32);
    b.path_info = tensor_of(f.path_info, {f.B, f.M, kPathInfo}, torch::kFloat32);
    b.path_mask = tensor_of(f.path_mask, {f.B, f.M}, torch::kUInt8).to(torch::kBool);
  }
  return b;
}

// ---- building blocks -----------------------------------------------------------------

MlpImpl::MlpImpl(int64_t in, int64_t hidden, int64_t out) {
  fc1 = register_module("fc1", torch::nn::Linear(in, hidden));
  norm = register_module("norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({hidden})));
  fc2 = register_module("fc2", torch::nn::Linear(hidden, out));
}

torch::Tensor MlpImpl::forward(const torch::Tensor& x) { return fc2(torch::relu(norm(fc1(x)))); }

AttentionImpl::AttentionImpl(int64_t d_model, int64_t h) : heads(h), d_head(d_model / h) {
  TORCH_CHECK(d_model % h == 0, "d_model must be divisible by heads");
  q = register_module("q", torch::nn::Linear(d_model, d_model));
  k = register_module("k", torch::nn::Linear(d_model, d_model));
  v = register_module("v", torch::nn::Linear(d_model, d_model));
  o = register_module("o", torch::nn::Linear(d_model, d_model));
}

torch::Tensor AttentionImpl::forward(const torch::Tensor& q_in, const torch::Tensor& kv_in,
                                     const torch::Tensor& key_mask, const LgtBias* bias) {
  const int64_t N = q_in.size(0), Q = q_in.size(1), K = kv_in.size(1), D = q_in.size(2);
  TORCH_CHECK(kv_in.size(0) == N && kv_in.size(2) == D, "attention: q/kv shapes disagree");
  const auto qh = q(q_in).view({N, Q, heads, d_head}).transpose(1, 2);   // [N,H,Q,dh]
  const auto kh = k(kv_in).view({N, K, heads, d_head}).transpose(1, 2);  // [N,H,K,dh]
  const auto vh = v(kv_in).view({N, K, heads, d_head}).transpose(1, 2);
  auto scores = torch::matmul(qh, kh.transpose(-2, -1)) / std::sqrt(static_cast<double>(d_head));
  if (bias != nullptr && bias->b.defined()) scores = scores * bias->b;
  if (bias != nullptr && bias->d_inter.defined()) scores = scores + bias->d_inter;
  const auto m = key_mask.dim() == 2 ? key_mask.view({N, 1, 1, K}) : key_mask.view({N, 1, Q, K});
  scores = scores.masked_fill(m.logical_not(), -1e9);
  auto w = torch::softmax(scores, -1) * m.to(scores.scalar_type());
  if (bias != nullptr && bias->d_outer.defined()) w = w * bias->d_outer;
  const auto out = torch::matmul(w, vh).transpose(1, 2).reshape({N, Q, D});
  return o(out);
}

TransformerLayerImpl::TransformerLayerImpl(int64_t d_model, int64_t heads, int64_t ffn_hidden) {
  norm_q = register_module("norm_q", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model})));
  norm_kv =
      register_module("norm_kv", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model})));
  attn = register_module("attn", Attention(d_model, heads));
  norm_ff =
      register_module("norm_ff", torch::nn::LayerNorm(torch::nn::LayerNormOptions({d_model})));
  ff1 = register_module("ff1", torch::nn::Linear(d_model, ffn_hidden));
  ff2 = register_module("ff2", torch::nn::Linear(ffn_hidden, d_model));
}

torch::Tensor TransformerLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& ctx,
                                            const torch::Tensor& key_mask, const LgtBias* bias) {
  // Self-attention normalises keys with norm_kv too, so every layer owns the same
  // parameter set whether it is used for self- or cross-attention.
  const auto hq = norm_q(x);
  const auto kv = norm_kv(ctx.defined() ? ctx : x);
  auto y = x + attn(hq, kv, key_mask, bias);
  return y + ff2(torch::relu(ff1(norm_ff(y))));
}

SequenceEncoderImpl::SequenceEncoderImpl(int64_t steps_, int64_t features_, int64_t patch_,
                                         int64_t d_model_, int64_t heads, int64_t ffn_hidden,
                                         int64_t n_layers)
    : steps(steps_),
      features(features_),
      patch(patch_),
      tokens(steps_ / patch_),
      d_model(d_model_) {
  TORCH_CHECK(steps % patch == 0, "sequence length must be a multiple of the patch size");
  input = register_module("input", Mlp(patch * features, d_model, d_model));
  position = register_parameter("position", torch::randn({tokens, d_model}) * 0.02);
  layers = register_module("layers", torch::nn::ModuleList());
  for (int64_t i = 0; i < n_layers; ++i) {
    layers->push_back(TransformerLayer(d_model, heads, ffn_hidden));
  }
  aggregator = register_module("aggregator", Mlp(tokens * d_model, d_model, d_model));
}

torch::Tensor SequenceEncoderImpl::forward(const torch::Tensor& x, const torch::Tensor& valid) {
  const int64_t N = x.size(0);
  TORCH_CHECK(x.size(1) == steps && x.size(2) == features, "sequence encoder: bad input shape");
  const auto tok_valid = valid.view({N, tokens, patch}).any(-1);  // [N, tokens]
  auto h = input(x.reshape({N, tokens, patch * features})) + position;
  for (const auto& layer : *layers) h = layer->as<TransformerLayer>()->forward(h, {}, tok_valid);
  h = h * tok_valid.unsqueeze(-1).to(h.scalar_type());
  return aggregator(h.reshape({N, tokens * d_model}));
}

RelationBiasImpl::RelationBiasImpl(int64_t heads, int64_t ct_hidden, bool rpe, bool spd)
    : use_rpe_bias(rpe), use_spd(spd) {
  const auto init = [&](const char* name) {
    return register_parameter(name, torch::full({heads}, 0.1));
  };
  if (use_rpe_bias) {
    w_p = init("w_p");
    w_s = init("w_s");
    w_l = init("w_l");
    w_r = init("w_r");
    ct_mlp = register_module("ct_mlp", Mlp(maps::kNumLaneMarks, ct_hidden, heads));
  }
  if (use_spd) {
    w_pre1 = init("w_pre1");
    w_suc1 = init("w_suc1");
    w_pre2 = init("w_pre2");
    w_suc2 = init("w_suc2");
  }
}

LgtBias RelationBiasImpl::forward(const torch::Tensor& rel, const torch::Tensor& lateral) {
  LgtBias out;
  const auto per_head = [](const torch::Tensor& w, const torch::Tensor& m) {
    return w.view({1, -1, 1, 1}) * m.unsqueeze(1);  // [B,H,L,L]
  };
  const auto M = [&](int k) { return rel.select(1, k); };
  if (use_rpe_bias) {
    // W_c M_c: the one-hot lateral type of a pair through a small MLP. A pair's one-hot
    // takes one of kNumLaneMarks + 1 values (no lateral neighbour = all zeros), so the MLP
    // runs on those rows once and is looked up per pair (identical result, far cheaper).
    const int64_t H = w_p.size(0);
    auto codes = torch::zeros({maps::kNumLaneMarks + 1, maps::kNumLaneMarks});
    codes.index_put_({Slice(1, torch::indexing::None)}, torch::eye(maps::kNumLaneMarks));
    const auto table = ct_mlp(codes);  // [kNumLaneMarks + 1, H]
    const auto sz = lateral.sizes();
    const auto wc = table.index_select(0, lateral.reshape(-1))
                        .view({sz[0], sz[1], sz[2], H})
                        .permute({0, 3, 1, 2});  // [B,H,L,L]
    out.b = 1.0 + per_head(w_p, M(0)) + per_head(w_s, M(1)) +
            wc * (per_head(w_l, M(2)) + per_head(w_r, M(3)));
  }
  if (use_spd) {
    out.d_inter = per_head(w_pre1, M(4)) + per_head(w_suc1, M(5));
    out.d_outer = 1.0 + per_head(w_pre2, M(4)) + per_head(w_suc2, M(5));
  }
  return out;
}

// ---- decoders ------------------------------------------------------------------------

namespace {

constexpr double kStepS = 0.1;    // the forecast's point spacing
constexpr int kBezierDegree = 5;  // 6 control points, the first two fixed by the state

// [knots, H]: linear interpolation of knot values placed at steps 0, H/knots, 2H/knots ...
// (the last knot holds to the end), so a step's control is continuous in time.
torch::Tensor knot_interpolation(int64_t knots, int64_t H) {
  auto w = torch::zeros({knots, H});
  auto wa = w.accessor<float, 2>();  // element writes without a tensor view each
  const double spacing = static_cast<double>(H) / knots;
  for (int64_t t = 0; t < H; ++t) {
    const double u = std::min(t / spacing, static_cast<double>(knots - 1));
    const auto j = static_cast<int64_t>(std::floor(u));
    const double f = u - j;
    wa[j][t] = static_cast<float>(1.0 - f);
    if (f > 0) wa[j + 1][t] = static_cast<float>(f);
  }
  return w;
}

// Speed after each step from v0 under bounded acceleration knots (tanh-squashed), never
// below 0; returns the mean speed over each step [.., H].
torch::Tensor step_speeds(const torch::Tensor& accel_raw, const torch::Tensor& v0,
                          const LgtModelOptions& o) {
  const int64_t H = o.horizon_steps;
  const auto w = knot_interpolation(accel_raw.size(-1), H).to(accel_raw.options());
  const auto ta = torch::tanh(accel_raw);
  const auto accel =
      torch::matmul(torch::where(ta < 0, ta * o.max_decel_mps2, ta * o.max_accel_mps2), w);
  const auto v_end = (v0 + torch::cumsum(accel * kStepS, -1)).clamp_min(0.0);
  const auto v_start =
      torch::cat({v0.expand_as(v_end).slice(-1, 0, 1), v_end.slice(-1, 0, H - 1)}, -1);
  return 0.5 * (v_start + v_end);
}

// [H, degree + 1]: Bernstein polynomials at s = (t + 1) / H.
torch::Tensor bernstein(int64_t H) {
  auto b = torch::zeros({H, kBezierDegree + 1});
  auto ba = b.accessor<float, 2>();
  for (int64_t t = 0; t < H; ++t) {
    const double s = static_cast<double>(t + 1) / H;
    double binom = 1.0;
    for (int i = 0; i <= kBezierDegree; ++i) {
      ba[t][i] = static_cast<float>(binom * std::pow(s, i) * std::pow(1.0 - s, kBezierDegree - i));
      binom = binom * (kBezierDegree - i) / (i + 1);
    }
  }
  return b;
}

// Unicycle: acceleration and curvature knots (squashed into their limits) -> positions.
torch::Tensor decode_kinematic(const torch::Tensor& raw, const torch::Tensor& velocity,
                               const LgtModelOptions& o) {
  const int64_t B = raw.size(0), K = raw.size(1), H = o.horizon_steps, n = o.decoder_knots;
  const auto w = knot_interpolation(n, H).to(raw.options());
  const auto knots = raw.view({B, K, 2, n});
  // Interpolating bounded knot values keeps every step within the same bounds.
  const auto v = step_speeds(knots.select(2, 0), velocity.norm(2, -1).view({B, 1, 1}), o);
  const auto steer = torch::matmul(torch::tanh(knots.select(2, 1)), w);  // [B, K, H] in [-1, 1]
  // |kappa| <= max curvature and |v^2 kappa| <= max lateral acceleration.
  const auto kappa_cap = torch::minimum(torch::full_like(v, o.max_curvature_per_m),
                                        o.max_lat_accel_mps2 / (v * v).clamp_min(1e-6));
  const auto dtheta = steer * kappa_cap * v * kStepS;
  const auto theta_mid = torch::cumsum(dtheta, -1) - 0.5 * dtheta;
  const auto ds = v * kStepS;
  const auto dx = ds * torch::cos(theta_mid), dy = ds * torch::sin(theta_mid);
  return torch::stack({torch::cumsum(dx, -1), torch::cumsum(dy, -1)}, -1);
}

// Degree-5 Bezier over the horizon: c0 = 0, c1 = v0 * T / 5 (so the curve starts at the
// current position with the current velocity), c2..c5 = constant-velocity points + raw.
torch::Tensor decode_bezier(const torch::Tensor& raw, const torch::Tensor& velocity,
                            const LgtModelOptions& o) {
  const int64_t B = raw.size(0), K = raw.size(1), H = o.horizon_steps;
  const double horizon_s = H * kStepS;
  const auto frac = torch::arange(kBezierDegree + 1, raw.options()) / double(kBezierDegree);
  const auto cv = (velocity * horizon_s).view({B, 1, 1, 2}) * frac.view({1, 1, -1, 1});
  const auto free = raw.view({B, K, kBezierDegree - 1, 2}) * o.pos_scale_m;
  const auto offsets = torch::cat({torch::zeros({B, K, 2, 2}, raw.options()), free}, 2);
  const auto control = cv + offsets;                              // [B, K, 6, 2]
  return torch::matmul(bernstein(H).to(raw.options()), control);  // [B, K, H, 2]
}

// The lane decoder's lateral offset is a function of a progress clock u that advances
// with the distance driven at low speed and with time at speed: du/dt = min(v / 8 m,
// 1 / 1.5 s). A stopped vehicle does not slide sideways, a fast one changes lanes over
// seconds, not metres. The target's own offset fades out over u in [0, 2] (a cosine); the
// learned offset is a uniform cubic B-spline in u with one control point per unit whose
// first three (at u = -1, 0, 1) are zero, so offset and heading relative to the path start
// at 0. Each control point is bounded by the room beside the path on its side (PathInfo
// kRoomLeft / kRoomRight, at most max_lateral_offset_m), so the offset keeps to the lanes
// there. Bounded control points bound the offset (a convex combination), its slope and
// curvature in u, and with du/dt <= 1 / 1.5 s and d2u/dt2 <= a / 8 m the lateral
// acceleration it adds (see the decoder test).
constexpr double kLateralUnitM = 8.0;
constexpr double kMaxChordM = 30.0;  // longer "vehicles" (a train of trailers) count as this
constexpr double kLateralUnitS = 1.5;
constexpr double kFadeUnits = 2.0;
constexpr int64_t kLateralControls = 5;  // u <= 6 s / 1.5 s = 4, the last control at 6

// Uniform cubic B-spline basis at x (in control spacings from its centre).
torch::Tensor cubic_bspline(const torch::Tensor& x) {
  const auto a = x.abs();
  const auto inner = 2.0 / 3.0 - a * a + 0.5 * a * a * a;
  const auto outer = (2.0 - a).clamp_min(0.0).pow(3) / 6.0;
  return torch::where(a < 1.0, inner, outer);
}

// Values of `table` [B, M, N, 2] at fractional indices idx [B, M, J, H] (linear, clamped to
// the table, or with `extend` the first and last piece extended straight) -> [B, M, J, H, 2].
torch::Tensor lookup(const torch::Tensor& table, const torch::Tensor& idx, bool extend = false) {
  const int64_t N = table.size(2), J = idx.size(2), H = idx.size(3);
  const auto i0 = idx.floor().clamp(0, N - 2);
  const auto f = (extend ? idx - i0 : (idx - i0).clamp(0.0, 1.0)).unsqueeze(-1);
  const auto src = table.unsqueeze(2).expand({table.size(0), table.size(1), J, N, 2});
  const auto at = [&](const torch::Tensor& i) {
    return src.gather(3, i.to(torch::kLong).unsqueeze(-1).expand({i.size(0), i.size(1), J, H, 2}));
  };
  return at(i0) * (1.0 - f) + at(i0 + 1) * f;
}

// decode_lane's positions from the progress index on, one path at a time, for inference
// (no gradients, float on the CPU): the same arithmetic as its tensor operations, which
// make about 40 passes over [B, M, J, H, 2] and [B, M, J, H, 5] tensors (in a 200-vehicle
// tick 70 ms of 240 at 2026-12-25's speed), in one. paths [B, M, N, F], half [B, M] (L/2
// in path steps), idx / u / fade [B, M, J, H], control [B, M, J, C], trail [B, Q, 2] or
// undefined -> [B, M * J, H, 2]. Equal to the tensor form within float rounding (tested).
torch::Tensor lane_positions(const torch::Tensor& paths, const torch::Tensor& half,
                             const torch::Tensor& idx, const torch::Tensor& u,
                             const torch::Tensor& fade, const torch::Tensor& control,
                             const torch::Tensor& trail, double spacing) {
  const int64_t B = idx.size(0), M = idx.size(1), J = idx.size(2), H = idx.size(3);
  const int64_t N = paths.size(2), F = paths.size(3), C = control.size(3);
  TORCH_CHECK(N >= 2, "lane decoder: a path needs 2 points or more");
  const auto p_c = paths.contiguous(), half_c = half.contiguous(), idx_c = idx.contiguous();
  const auto u_c = u.contiguous(), fade_c = fade.contiguous(), control_c = control.contiguous();
  const torch::Tensor trail_c = trail.defined() ? trail.contiguous() : torch::Tensor();
  const int64_t Q = trail.defined() ? trail.size(1) : 0;
  TORCH_CHECK(!trail.defined() || Q >= 2, "lane decoder: a trail needs 2 points or more");
  auto out = torch::empty({B, M * J, H, 2}, idx.options());
  const float* pp = p_c.data_ptr<float>();
  const float* ph = half_c.data_ptr<float>();
  const float* pi = idx_c.data_ptr<float>();
  const float* pu = u_c.data_ptr<float>();
  const float* pf = fade_c.data_ptr<float>();
  const float* pc = control_c.data_ptr<float>();
  const float* pt = trail.defined() ? trail_c.data_ptr<float>() : nullptr;
  float* po = out.data_ptr<float>();
  const auto sp = static_cast<float>(spacing);
  using V = Eigen::Vector2f;
  // lookup() of a table of `rows` points: linear, clamped to it or with `extend` the first
  // and last piece extended. A NaN index (from NaN weights) reads the first piece and
  // gives NaN, as the tensor form does, never memory outside the table.
  const auto at = [](const V* table, int64_t rows, float x, bool extend) -> V {
    float i0 = std::floor(x);
    i0 = i0 >= 0.0f ? std::min(i0, static_cast<float>(rows - 2)) : 0.0f;
    float f = x - i0;
    if (!extend) f = std::clamp(f, 0.0f, 1.0f);
    const auto k = static_cast<int64_t>(i0);
    return table[k] * (1.0f - f) + table[k + 1] * f;
  };
  const auto bspline = [](float x) {  // cubic_bspline()
    const float a = std::abs(x);
    if (a < 1.0f) return 2.0f / 3.0f - a * a + 0.5f * a * a * a;
    const float r = std::max(2.0f - a, 0.0f);
    return r * r * r / 6.0f;
  };
  const auto unit = [](const V& d) -> V { return d / std::max(d.norm(), 1e-6f); };
  at::parallel_for(0, B * M, 8, [&](int64_t begin, int64_t end) {
    std::vector<V> pos(static_cast<std::size_t>(N)), tangent(pos.size());
    std::vector<V> tr(static_cast<std::size_t>(Q));
    for (int64_t bm = begin; bm < end; ++bm) {
      const int64_t b = bm / M;
      for (int64_t k = 0; k < N; ++k) {
        const float* q = pp + (bm * N + k) * F;
        pos[k] = V(q[PathFeature::kX], q[PathFeature::kY]);
      }
      const float hf = ph[bm];
      // The tangents give the heading only where the chord does not (no length).
      if (!(hf > 0.0f)) {
        for (int64_t k = 0; k < N; ++k) {
          const V ahead = k + 1 < N ? pos[k + 1] : V(pos[N - 1] * 2.0f - pos[N - 2]);
          const V behind = k > 0 ? pos[k - 1] : V(pos[0] * 2.0f - pos[1]);
          tangent[k] = unit(ahead - behind);
        }
      }
      if (bm == begin || bm % M == 0) {  // the trail is the target's, shared by its paths
        for (int64_t k = 0; k < Q; ++k) tr[k] = V(pt[(b * Q + k) * 2], pt[(b * Q + k) * 2 + 1]);
      }
      const V trail_half = pt != nullptr ? at(tr.data(), Q, hf, true) : V::Zero();
      // The back behind the path's start at `behind` (<= 0) path steps, progress index x.
      const auto back_behind = [&](float behind, float x) -> V {
        if (pt == nullptr) return pos[0] + V(behind * sp, 0.0f);
        return pos[0] + at(tr.data(), Q, 2.0f * hf - x, true) - trail_half;
      };
      const V start = 0.5f * (at(pos.data(), N, hf, true) + back_behind(-hf, 0.0f));
      for (int64_t j = 0; j < J; ++j) {
        const int64_t row = bm * J + j;
        const float* ctl = pc + row * C;
        for (int64_t h = 0; h < H; ++h) {
          const int64_t e = row * H + h;
          const float x = pi[e];
          const V front = at(pos.data(), N, x + hf, true);
          const float bx = x - hf;
          const V back = bx < 0.0f ? back_behind(bx, x) : at(pos.data(), N, bx, false);
          const V dir = unit(hf > 0.0f ? V(front - back) : at(tangent.data(), N, x, false));
          float learned = 0.0f;
          for (int64_t c = 0; c < C; ++c) {
            learned += bspline(pu[e] - static_cast<float>(c + 2)) * ctl[c];
          }
          const V p = 0.5f * (front + back) + learned * V(-dir.y(), dir.x()) - pf[e] * start;
          po[2 * e] = p.x();
          po[2 * e + 1] = p.y();
        }
      }
    }
  });
  return out;
}

}  // namespace

int64_t trail_points(const LgtModelOptions& o) {
  return static_cast<int64_t>(std::ceil(kMaxChordM / o.path_spacing_m)) + 1;
}

torch::Tensor front_trail(const torch::Tensor& agents, const torch::Tensor& length,
                          const LgtModelOptions& o) {
  const int64_t B = agents.size(0), T = agents.size(2), Q = trail_points(o);
  const auto own = agents.select(1, 0).flip({1});  // [B, T, 8], newest first
  const auto h = own.select(-1, AgentFeature::kHeading);
  const auto unit = torch::stack({torch::cos(h), torch::sin(h)}, -1);  // [B, T, 2]
  const auto half = (0.5 * length.clamp(0.0, kMaxChordM)).view({B, 1, 1});
  auto front = own.slice(-1, AgentFeature::kX, AgentFeature::kY + 1) + half * unit;
  // A step counts while both ends are observed and it moved less than kTrailJumpM sideways;
  // the trail is the newest run of such steps.
  const auto obs = own.select(-1, AgentFeature::kObserved) > 0.5;
  const auto step = front.slice(1, 0, T - 1) - front.slice(1, 1);  // newer - older
  const auto u_new = unit.slice(1, 0, T - 1);
  const auto side =
      (step.select(-1, 0) * u_new.select(-1, 1) - step.select(-1, 1) * u_new.select(-1, 0)).abs();
  const auto good = obs.slice(1, 0, T - 1) & obs.slice(1, 1) & (side < kTrailJumpM);
  const auto kept = torch::cumprod(good.to(torch::kFloat), 1);  // [B, T - 1]
  const auto last = kept.sum(1).to(torch::kLong);               // index of the oldest point
  // Beyond it the trail goes on straight back along the heading there, in steps of 1000 m
  // (one more point than the history, so there always is a step beyond).
  const auto at_last = [&](const torch::Tensor& x) {
    return x.gather(1, last.view({B, 1, 1}).expand({B, 1, 2}));
  };
  const auto k = torch::arange(T + 1, agents.options()).view({1, T + 1, 1});
  const auto beyond = (k - last.to(torch::kFloat).view({B, 1, 1})).clamp_min(0.0);
  front = torch::where(beyond > 0.0, at_last(front) - 1000.0 * beyond * at_last(unit),
                       torch::cat({front, front.slice(1, T - 1)}, 1));      // [B, T + 1, 2]
  const auto seg = (front.slice(1, 1) - front.slice(1, 0, T)).norm(2, -1);  // [B, T]
  const auto sigma = torch::cat({torch::zeros({B, 1}, agents.options()), torch::cumsum(seg, 1)}, 1);
  // Resampled every path_spacing_m: linear between the two points around each distance.
  const auto q = (torch::arange(Q, agents.options()) * o.path_spacing_m)
                     .view({1, Q})
                     .expand({B, Q})
                     .contiguous();
  const auto hi = torch::searchsorted(sigma.contiguous(), q, false, true).clamp(1, T);
  const auto lo = hi - 1;
  const auto s_lo = sigma.gather(1, lo), s_hi = sigma.gather(1, hi);
  const auto f = ((q - s_lo) / (s_hi - s_lo).clamp_min(1e-6)).clamp(0.0, 1.0).unsqueeze(-1);
  const auto pick = [&](const torch::Tensor& i) {
    return front.gather(1, i.unsqueeze(-1).expand({B, Q, 2}));
  };
  auto trail = pick(lo) * (1.0 - f) + pick(hi) * f;
  // Smoothed as the paths are (binomial passes, the ends kept): the lanes' polylines have
  // corners a back that follows them would turn at within a step.
  for (int pass = 0; pass < kTrailSmoothing; ++pass) {
    const auto inner =
        0.25 * trail.slice(1, 0, Q - 2) + 0.5 * trail.slice(1, 1, Q - 1) + 0.25 * trail.slice(1, 2);
    trail = torch::cat({trail.slice(1, 0, 1), inner, trail.slice(1, Q - 1)}, 1);
  }
  // Shorter vehicles keep the straight line back along the heading (README: measured).
  const auto straight =
      torch::stack({half.view({B, 1}) - q, torch::zeros_like(q)}, -1);  // [B, Q, 2]
  const auto longer = (length >= kTrailMinLengthM).view({B, 1, 1});
  return torch::where(longer, trail, straight);
}

torch::Tensor decode_lane(const torch::Tensor& raw, const torch::Tensor& paths,
                          const torch::Tensor& path_info, const torch::Tensor& speed,
                          const LgtModelOptions& o, const torch::Tensor& trail,
                          const torch::Tensor& free_speeds) {
  const int64_t B = raw.size(0), M = raw.size(1), J = raw.size(2), n = o.decoder_knots;
  const int64_t H = o.horizon_steps;
  const int64_t n_lat = kLateralControls;
  TORCH_CHECK(raw.dim() == 4 && raw.size(3) == n + n_lat, "lane decoder: raw must be [B, M, J, ",
              n + n_lat, "]");
  TORCH_CHECK(paths.dim() == 4 && paths.size(0) == B && paths.size(1) == M &&
                  paths.size(3) == kPathFeatures,
              "lane decoder: paths must be [B, M, N, ", kPathFeatures, "]");
  TORCH_CHECK(path_info.dim() == 3 && path_info.size(2) == kPathInfo,
              "lane decoder: path_info must be [B, M, ", kPathInfo, "]");
  const auto free_v = free_speeds.defined()
                          ? free_speeds
                          : step_speeds(raw.slice(-1, 0, n), speed.view({B, 1, 1, 1}), o);
  // Progress stops where the path's lanes end at the edge of the network
  // (PathInfo::kEndM): a vehicle there leaves, it does not drive on straight off the road.
  // The speed that drives the progress clock below is the one that stops there.
  const auto end_m = path_info.select(-1, PathInfo::kEndM).clamp_min(0.0).view({B, M, 1, 1});
  const auto s = torch::minimum(torch::cumsum(free_v * kStepS, -1), end_m);
  const auto v =
      (s - torch::cat({torch::zeros_like(s.slice(-1, 0, 1)), s.slice(-1, 0, -1)}, -1)) / kStepS;
  const auto idx = s / o.path_spacing_m;
  // SUMO puts a vehicle's centre on the chord between its front and its back, both on its
  // lanes: in a turn inside the lane's curve (a 12 m truck on a 9 m radius 2.3 m inside,
  // its centre moving on along the chord while the lane has turned). The mode's centre is
  // the midpoint of the path at s + L/2 and s - L/2 and it heads along that chord; with
  // L = 0 it is on the path.
  const auto half =
      (path_info.select(-1, PathInfo::kLengthM).clamp(0.0, kMaxChordM) * (0.5 / o.path_spacing_m))
          .view({B, M, 1, 1});
  // Offset: the target's own, faded out along a cosine, plus the learned one, both over
  // the progress clock u.
  const auto u =
      torch::cumsum(torch::clamp_max(v / kLateralUnitM, 1.0 / kLateralUnitS) * kStepS, -1);
  const auto fade = torch::where(u < kFadeUnits, 0.5 * (1.0 + torch::cos(M_PI * u / kFadeUnits)),
                                 torch::zeros_like(u));
  // Bounded by the room beside the path on each side (PathInfo::kRoomLeft / kRoomRight).
  const auto room = [&](int field) {
    return path_info.select(-1, field).clamp(0.0, o.max_lateral_offset_m).view({B, M, 1, 1});
  };
  const auto t_lat = torch::tanh(raw.slice(-1, n, n + n_lat));
  const auto control = torch::where(t_lat > 0, t_lat * room(PathInfo::kRoomLeft),
                                    t_lat * room(PathInfo::kRoomRight));
  if (!torch::GradMode::is_enabled() && raw.scalar_type() == torch::kFloat &&
      raw.device().is_cpu()) {
    return lane_positions(paths, half.view({B, M}), idx, u, fade, control, trail, o.path_spacing_m);
  }
  const auto pos = paths.slice(-1, PathFeature::kX, PathFeature::kY + 1);  // [B,M,N,2]
  // Unit tangents per point (central differences), for the normal of the offset.
  const auto ahead = torch::cat({pos.slice(2, 1), pos.slice(2, -1) * 2 - pos.slice(2, -2, -1)}, 2);
  const auto behind =
      torch::cat({pos.slice(2, 0, 1) * 2 - pos.slice(2, 1, 2), pos.slice(2, 0, -1)}, 2);
  const auto tangent_raw = ahead - behind;
  const auto tangent = tangent_raw / tangent_raw.norm(2, -1, true).clamp_min(1e-6);
  // Behind the path's first point the back is on the lanes the vehicle came from, which the
  // path does not hold. With a trail (the way the front came) the back is the path's first
  // point plus the trail's shape there: the step from the trail at L/2 behind the front
  // (about where the path begins) to the trail at L - s, so it bends where the front bent
  // (a 16 m vehicle leaving a turn still has its back on the turn's curve) and joins the
  // path where it begins. Without one: on the line along the vehicle's heading (the frame's
  // x axis), where SUMO puts it at t = 0 (the heading is the chord).
  const auto behind_idx = idx - half;
  const auto first = pos.select(2, 0).reshape({B, M, 1, 1, 2});
  const auto heading = torch::tensor({1.0f, 0.0f}, raw.options()).view({1, 1, 1, 1, 2});
  const auto front = lookup(pos, idx + half, true);
  // The back behind the path's start at `behind` (<= 0) path steps, progress index `at`.
  const auto back_behind = [&](const torch::Tensor& behind, const torch::Tensor& at) {
    if (!trail.defined()) return first + (behind * o.path_spacing_m).unsqueeze(-1) * heading;
    const int64_t Q = trail.size(1);
    const auto table = trail.view({B, 1, Q, 2}).expand({B, M, Q, 2});
    // The trail at L/2 is one point per path: looked up once, not per profile and step.
    return first + lookup(table, 2.0 * half.expand_as(at) - at, true) - lookup(table, half, true);
  };
  const auto back = torch::where(behind_idx.unsqueeze(-1) < 0.0, back_behind(behind_idx, idx),
                                 lookup(pos, behind_idx));
  const auto centre = 0.5 * (front + back);  // [B,M,J,H,2]
  auto dir = torch::where(half.unsqueeze(-1) > 0.0, front - back, lookup(tangent, idx));
  dir = dir / dir.norm(2, -1, true).clamp_min(1e-6);
  const auto normal = torch::stack({-dir.select(-1, 1), dir.select(-1, 0)}, -1);
  const auto centres = torch::arange(n_lat, raw.options()) + 2.0;  // control points at 2L ...
  const auto basis = cubic_bspline(u.unsqueeze(-1) - centres);     // [B,M,J,H,n_lat]
  const auto learned = (basis * control.unsqueeze(3)).sum(-1);     // [B,M,J,H]
  // The target's own offset is the step from its chord's midpoint at s = 0 (the back on the
  // heading line, the front on the path at L/2) to where it is (the frame origin), kept as
  // that vector while it fades. Carried along the path's normal instead, it swung with the
  // path: a truck 2-3 m off a corner's centerline swung off the road within 0.3 s while
  // its offset had barely faded.
  const auto half0 = half.expand({B, M, 1, 1});
  const auto start =
      0.5 * (lookup(pos, half0, true) + back_behind(-half0, torch::zeros_like(half0)));
  return (centre + learned.unsqueeze(-1) * normal - fade.unsqueeze(-1) * start)
      .reshape({B, M * J, H, 2});
}

namespace {

// The leader's trend: its speed change over this many history steps (1 s), for the agent
// within this distance of the leader's path point (kOnPathLateralM of features.cpp).
constexpr int64_t kRuleTrendSteps = 10;
constexpr double kRuleOnPathM = 1.6;

// What the rule's steps read, per path and variant [B, M, R] (the budget [B, M, R, N + 1],
// the limits [B, M, N]): everything of rule_speeds but its 60 steps.
struct RuleSetup {
  int64_t B, M, N, H, R;
  double spacing;
  torch::Tensor half3, factor, gain, a3, b3, top3, stop_m, red, leader_m, leader_v, has_leader,
      v0_3, limit, budget, leader_a, leader_top;
};

// The leader waits at a red light ahead of it: its front 1 m before the light, so its centre
// (the leader's arc) is before the light by 1 m + half its assumed 5 m; the target's front
// then stops the minimum gap (2.5 m) behind the leader's back, 1 + 5 + 2.5 m before the light,
// i.e. the target's stop point (1 m before which its front stops) moves back by 5 + 2.5 m.
constexpr double kRuleQueueLeaderBeforeM = 1.0 + 2.5;
constexpr double kRuleQueueBackM = 5.0 + 2.5;

RuleSetup rule_setup(const LgtBatch& batch, const LgtModelOptions& o) {
  const int64_t B = batch.size(), M = batch.paths.size(1), N = batch.paths.size(2);
  const int64_t H = o.horizon_steps, T = batch.agents.size(2), R = o.rule_profiles;
  const auto opts = batch.paths.options();
  const auto last = batch.agents.select(1, 0).select(1, T - 1);  // [B, 8]
  const auto speed_of = [](const torch::Tensor& a) {
    return a.slice(-1, AgentFeature::kVx, AgentFeature::kVy + 1).norm(2, -1);
  };
  const auto v0 = speed_of(last);  // [B]
  // SUMO's default acceleration / deceleration / top speed by class (car, bus, truck,
  // motorcycle, bicycle, other = car).
  const auto cls = last.select(-1, AgentFeature::kType).round().clamp(0, 5).to(torch::kLong);
  const auto accel = torch::tensor({2.6f, 1.2f, 1.3f, 6.0f, 1.2f, 2.6f}, opts).index_select(0, cls);
  const auto decel =
      torch::tensor({4.5f, 4.0f, 4.0f, 10.0f, 3.0f, 4.5f}, opts).index_select(0, cls);
  const auto top = torch::tensor({1e3f, 1e3f, 1e3f, 1e3f, 5.56f, 1e3f}, opts).index_select(0, cls);
  // Kept its speed over the last second.
  const auto before = batch.agents.select(1, 0).select(1, std::max<int64_t>(0, T - 11));
  const auto steady = (before.select(-1, AgentFeature::kObserved) > 0.5)
                          .logical_and((speed_of(before) - v0).abs() < 0.3);       // [B]
  const auto info = [&](int field) { return batch.path_info.select(-1, field); };  // [B, M]
  const auto half = 0.5 * info(PathInfo::kLengthM).clamp(0.0, kMaxChordM);
  // Limits per path point; 0 (beyond the known lanes) is no limit.
  auto limit = batch.paths.select(-1, PathFeature::kSpeedLimit);  // [B, M, N]
  limit = torch::where(limit > 0.0, limit, torch::full_like(limit, 1e3));
  const double spacing = o.path_spacing_m;
  const auto limit_at = [&](const torch::Tensor& arc) {  // arc [B, M, R] -> [B, M, R]
    const auto k = (arc / spacing).floor().clamp(0, N - 1).to(torch::kLong);
    return limit.gather(2, k.view({B, M, -1})).view(arc.sizes());
  };
  const auto bm = [&](const torch::Tensor& x) { return x.view({B, 1, 1}).expand({B, M, R}); };
  const auto half3 = half.unsqueeze(-1).expand({B, M, R});
  const auto lim0 = limit_at(half3);
  const auto leader_m = info(PathInfo::kLeaderM).unsqueeze(-1).expand({B, M, R});
  const auto leader_v = info(PathInfo::kLeaderSpeed).unsqueeze(-1).expand({B, M, R});
  const double path_len = spacing * static_cast<double>(N - 1);
  const auto has_leader = (leader_m > 0.0).logical_and(leader_m < path_len - 1.0);
  const auto v0_3 = bm(v0);
  const auto free_road =
      has_leader.logical_not().logical_or(leader_m > 80.0).logical_or(leader_v > v0_3 + 1.0);
  const auto own_ok =
      bm(steady).logical_and(free_road).logical_and(lim0 < 999.0).logical_and(v0_3 > 0.6 * lim0);
  const auto own = torch::where(own_ok, (v0_3 / lim0).clamp(0.7, 1.4), torch::ones_like(v0_3));
  // Variants along the last dimension: 0 own factor, 1 factor 1, 2 own factor, no gain,
  // 3 own factor, giving way (below).
  const auto variant = torch::arange(R, opts).view({1, 1, R}).expand({B, M, R});
  const auto factor = torch::where(variant == 1.0, torch::ones_like(own), own);
  const auto gain =
      torch::where(variant == 2.0, torch::zeros_like(own), torch::full_like(own, kRuleDawdleGain));
  const auto a3 = bm(accel), b3 = bm(decel), top3 = bm(top);
  const auto light_m = info(PathInfo::kStopM).unsqueeze(-1).expand({B, M, R});
  const auto light = info(PathInfo::kStop).unsqueeze(-1).expand({B, M, R});
  const auto can_stop = [&](const torch::Tensor& at) {
    return v0_3 * v0_3 / (2.0 * b3) < at - half3;
  };
  const auto red_light = (light > 0.99).logical_or((light > 0.4).logical_and(can_stop(light_m)));
  // Variant 3 stops where the path enters a junction lane that must give way (yield_m), if
  // it can: SUMO's vehicle on a minor road waits there while another has the right of way.
  const auto yield_m = info(PathInfo::kYieldM).unsqueeze(-1).expand({B, M, R});
  const auto gives_way =
      (variant == 3.0).logical_and(yield_m < path_len - 1.0).logical_and(can_stop(yield_m));
  const auto red = red_light.logical_or(gives_way);
  // A leader between the target and a red light (or the end of a lane it must leave) waits
  // there too: the target stops behind it, kRuleQueueBackM short of the light, not at it.
  const auto queued = (light > 0.99)
                          .logical_and(has_leader)
                          .logical_and(leader_m < light_m - kRuleQueueLeaderBeforeM);
  const auto light_stop = torch::where(queued, light_m - kRuleQueueBackM, light_m);
  const auto stop_m = torch::where(
      gives_way, torch::where(red_light, torch::minimum(light_stop, yield_m), yield_m), light_stop);
  // Braking for each slower limit ahead: v^2 <= lim_k^2 + 2 b (s_k - x) for every path
  // point k ahead of the front x, i.e. v^2 <= min over k > x / spacing of (lim_k^2 +
  // 2 b s_k), a suffix minimum, less 2 b x.
  const auto arc = (torch::arange(N, opts) * spacing).view({1, 1, 1, N});
  const auto lim4 = factor.unsqueeze(-1) * limit.unsqueeze(2);  // [B, M, R, N]
  auto budget = lim4 * lim4 + 2.0 * b3.unsqueeze(-1) * arc;
  budget = std::get<0>(torch::cummin(budget.flip(-1), -1)).flip(-1);
  budget = torch::cat({budget, torch::full_like(budget.slice(-1, 0, 1), 1e12)}, -1);
  // The leader's trend (rule_leader_trend): the agent at the leader's point of the path
  // (within kOnPathLateralM of it, as features.cpp finds the leader) and the change of its
  // speed over the last second, kept until it stops or reaches the factor x the limit under
  // it. 0 (the speed kept) without the option, or when no agent was seen there a second ago.
  auto leader_a = torch::zeros({B, M, R}, opts);
  auto leader_top = torch::full({B, M, R}, 1e3, opts);
  if (o.rule_leader_trend) {
    constexpr int64_t kSteps = kRuleTrendSteps;
    const auto k = (info(PathInfo::kLeaderM) / spacing).round().clamp(0, N - 1).to(torch::kLong);
    const auto xy = batch.paths.slice(-1, PathFeature::kX, PathFeature::kY + 1);  // [B,M,N,2]
    const auto at = xy.gather(2, k.view({B, M, 1, 1}).expand({B, M, 1, 2})).squeeze(2);
    const auto now = batch.agents.select(2, T - 1);  // [B, A, 8]
    const auto then = batch.agents.select(2, std::max<int64_t>(0, T - 1 - kSteps));
    const auto seen = (now.select(-1, AgentFeature::kObserved) > 0.5)
                          .logical_and(then.select(-1, AgentFeature::kObserved) > 0.5)
                          .logical_and(torch::arange(now.size(1), batch.agents.device()) > 0);
    auto d2 = (at.unsqueeze(2) - now.slice(-1, AgentFeature::kX, AgentFeature::kY + 1).unsqueeze(1))
                  .pow(2)
                  .sum(-1);  // [B, M, A]
    d2 = torch::where(seen.unsqueeze(1).expand_as(d2), d2, torch::full_like(d2, 1e9));
    const auto [nearest_d2, who] = d2.min(-1);  // [B, M]
    const auto change = (speed_of(now) - speed_of(then)) / (kStepS * static_cast<double>(kSteps));
    auto trend = change.gather(1, who).view({B, M});
    trend = torch::where(nearest_d2 < kRuleOnPathM * kRuleOnPathM, trend, torch::zeros_like(trend));
    leader_a = trend.unsqueeze(-1).expand({B, M, R}).contiguous();
    leader_top = torch::maximum(leader_v, factor * limit_at(leader_m)).contiguous();
  }
  return {B,          M,    N,     H,      R,        spacing,   half3,    factor,
          gain,       a3,   b3,    top3,   stop_m,   red,       leader_m, leader_v,
          has_leader, v0_3, limit, budget, leader_a, leader_top};
}

constexpr double kRuleTauS = 1.0;            // Krauss's tau
constexpr double kRuleGapLessM = 2.5 + 2.5;  // the minimum gap + the leader's half (5 m long)

}  // namespace

torch::Tensor rule_speeds_reference(const LgtBatch& batch, const LgtModelOptions& o) {
  const RuleSetup u = rule_setup(batch, o);
  const int64_t B = u.B, M = u.M, N = u.N, H = u.H, R = u.R;
  const double spacing = u.spacing;
  const auto& half3 = u.half3;
  const auto& factor = u.factor;
  const auto& gain = u.gain;
  const auto& a3 = u.a3;
  const auto& b3 = u.b3;
  const auto& top3 = u.top3;
  const auto& stop_m = u.stop_m;
  const auto& red = u.red;
  const auto& leader_m = u.leader_m;
  const auto& leader_v = u.leader_v;
  const auto& has_leader = u.has_leader;
  const auto& v0_3 = u.v0_3;
  const auto& limit = u.limit;
  const auto& budget = u.budget;
  const auto opts = u.half3.options();
  const auto limit_at = [&](const torch::Tensor& arc) {  // arc [B, M, R] -> [B, M, R]
    const auto k = (arc / spacing).floor().clamp(0, N - 1).to(torch::kLong);
    return limit.gather(2, k.view({B, M, -1})).view(arc.sizes());
  };
  const double tb_tau = kRuleTauS, gap_less = kRuleGapLessM;
  auto s = torch::zeros({B, M, R}, opts), v = v0_3.clone();
  auto l_pos = leader_m.clone(), l_v = leader_v.clone();  // the leader with its trend
  const auto l_a = u.leader_a * kStepS, l_top = u.leader_top.clamp_min(0.0);
  std::vector<torch::Tensor> out;
  out.reserve(static_cast<std::size_t>(H));
  for (int64_t t = 0; t < H; ++t) {
    const auto front = s + half3;
    auto next = torch::minimum(v + gain * a3 * kStepS, torch::maximum(v, factor * limit_at(front)));
    next = torch::minimum(next, top3);
    const auto ahead = ((front / spacing).floor() + 1.0).clamp(0, N).to(torch::kLong);
    const auto left = budget.gather(-1, ahead.unsqueeze(-1)).squeeze(-1) - 2.0 * b3 * front;
    next = torch::minimum(next, left.clamp_min(0.0).sqrt());
    const auto stop_v = torch::sqrt(2.0 * b3 * (stop_m - front - 1.0).clamp_min(0.0));
    next = torch::where(red, torch::minimum(next, stop_v), next);
    const auto gap =
        o.rule_leader_trend
            ? (l_pos - s - half3 - gap_less).clamp_min(0.0)
            : (leader_m + leader_v * (static_cast<double>(t) * kStepS) - s - half3 - gap_less)
                  .clamp_min(0.0);
    const auto& v_l = o.rule_leader_trend ? l_v : leader_v;
    const auto tb = tb_tau * b3;
    const auto safe = -tb + torch::sqrt(tb * tb + v_l * v_l + 2.0 * b3 * gap);
    next = torch::where(has_leader, torch::minimum(next, safe), next);
    next = torch::maximum(next, (v - 9.0 * kStepS).clamp_min(0.0));
    out.push_back(next);
    s = s + next * kStepS;
    v = next;
    if (o.rule_leader_trend) {
      l_pos = l_pos + l_v * kStepS;
      l_v = torch::minimum((l_v + l_a).clamp_min(0.0), l_top);
    }
  }
  const auto valid = batch.path_mask.view({B, M, 1, 1});
  const auto speeds = torch::stack(out, -1);  // [B, M, R, H]
  return torch::where(valid, speeds, torch::zeros_like(speeds));
}

torch::Tensor rule_speeds(const LgtBatch& batch, const LgtModelOptions& o) {
  const RuleSetup u = rule_setup(batch, o);
  const int64_t B = u.B, M = u.M, N = u.N, H = u.H, R = u.R;
  const double spacing = u.spacing, tb_tau = kRuleTauS, gap_less = kRuleGapLessM;
  const auto opts = u.half3.options();
  // The steps, one valid path and variant at a time: the same float operations in the
  // same order as the tensor form (rule_speeds_reference, which the TorchScript mirror
  // runs), so the same bits, for a tenth of the time (no operation overhead, no work on
  // invalid paths).
  const auto F = [](const torch::Tensor& x) { return x.contiguous(); };
  const auto c_half = F(u.half3), c_factor = F(u.factor), c_gain = F(u.gain), c_a = F(u.a3);
  const auto c_b = F(u.b3);
  const auto c_top = F(u.top3), c_stop = F(u.stop_m), c_red = F(u.red), c_lm = F(u.leader_m);
  const auto c_lv = F(u.leader_v), c_lead = F(u.has_leader), c_v0 = F(u.v0_3);
  const auto c_limit = F(u.limit);
  const bool trend = o.rule_leader_trend;
  const auto c_la = F(u.leader_a), c_ltop = F(u.leader_top);
  const float* p_la = c_la.data_ptr<float>();
  const float* p_ltop = c_ltop.data_ptr<float>();
  const auto c_budget = F(u.budget), c_mask = F(batch.path_mask);
  const float* p_half = c_half.data_ptr<float>();
  const float* p_factor = c_factor.data_ptr<float>();
  const float* p_gain = c_gain.data_ptr<float>();
  const float* p_a = c_a.data_ptr<float>();
  const float* p_b = c_b.data_ptr<float>();
  const float* p_top = c_top.data_ptr<float>();
  const float* p_stop = c_stop.data_ptr<float>();
  const bool* p_red = c_red.data_ptr<bool>();
  const float* p_lm = c_lm.data_ptr<float>();
  const float* p_lv = c_lv.data_ptr<float>();
  const bool* p_lead = c_lead.data_ptr<bool>();
  const float* p_v0 = c_v0.data_ptr<float>();
  const float* p_limit = c_limit.data_ptr<float>();
  const float* p_budget = c_budget.data_ptr<float>();
  const bool* p_mask = c_mask.data_ptr<bool>();
  auto speeds = torch::zeros({B, M, R, H}, opts);
  float* out = speeds.data_ptr<float>();
  // The scalars as the tensor operations see them: converted to float first.
  const auto fstep = static_cast<float>(kStepS), fspacing = static_cast<float>(spacing);
  const auto fgap = static_cast<float>(gap_less), fbrake = static_cast<float>(9.0 * kStepS);
  const auto ftau = static_cast<float>(tb_tau);
  const auto last_point = static_cast<float>(N - 1), points = static_cast<float>(N);
  for (int64_t path = 0; path < B * M; ++path) {
    if (!p_mask[path]) continue;
    const float* lim = p_limit + path * N;
    for (int64_t r = 0; r < R; ++r) {
      const int64_t i = path * R + r;
      const float* bud = p_budget + i * (N + 1);
      const float half = p_half[i], factor_i = p_factor[i], top_i = p_top[i];
      const float acc = p_gain[i] * p_a[i] * fstep;
      const float two_b = 2.0f * p_b[i], tb = ftau * p_b[i];
      const float lm = p_lm[i], lv = p_lv[i], stop = p_stop[i];
      float s_i = 0.0f, v = p_v0[i];
      float l_pos = lm, l_v = lv;  // the leader with its trend
      const float l_a = p_la[i] * fstep, l_top = std::max(p_ltop[i], 0.0f);
      float* o_i = out + i * H;
      for (int64_t t = 0; t < H; ++t) {
        const float front = s_i + half;
        const float k = std::floor(front / fspacing);
        const float under = lim[static_cast<int64_t>(std::clamp(k, 0.0f, last_point))];
        float next = std::min(v + acc, std::max(v, factor_i * under));
        next = std::min(next, top_i);
        const float left =
            bud[static_cast<int64_t>(std::clamp(k + 1.0f, 0.0f, points))] - two_b * front;
        next = std::min(next, std::sqrt(std::max(left, 0.0f)));
        if (p_red[i]) {
          next = std::min(next, std::sqrt(two_b * std::max(stop - front - 1.0f, 0.0f)));
        }
        if (p_lead[i]) {
          float gap, v_l;
          if (trend) {
            gap = std::max(l_pos - s_i - half - fgap, 0.0f);
            v_l = l_v;
          } else {
            const float ahead_t = static_cast<float>(static_cast<double>(t) * kStepS);
            gap = std::max(lm + lv * ahead_t - s_i - half - fgap, 0.0f);
            v_l = lv;
          }
          const float safe = -tb + std::sqrt(tb * tb + v_l * v_l + two_b * gap);
          next = std::min(next, safe);
        }
        if (trend) {
          l_pos = l_pos + l_v * fstep;
          l_v = std::min(std::max(l_v + l_a, 0.0f), l_top);
        }
        next = std::max(next, std::max(v - fbrake, 0.0f));
        o_i[t] = next;
        s_i = s_i + next * fstep;
        v = next;
      }
    }
  }
  return speeds;
}

int64_t decoder_outputs(const LgtModelOptions& o) {
  if (o.decoder == "kinematic") return 2 * int64_t(o.decoder_knots);
  if (o.decoder == "lane") return int64_t(o.decoder_knots) + kLateralControls;
  if (o.decoder == "bezier") return int64_t{2} * (kBezierDegree - 1);
  return 2 * int64_t(o.horizon_steps);
}

torch::Tensor decode_trajectories(const torch::Tensor& raw, const torch::Tensor& velocity,
                                  const LgtModelOptions& o) {
  TORCH_CHECK(raw.dim() == 3 && raw.size(2) == decoder_outputs(o),
              "decoder: raw values must be [B, K, ", decoder_outputs(o), "]");
  TORCH_CHECK(velocity.dim() == 2 && velocity.size(0) == raw.size(0) && velocity.size(1) == 2,
              "decoder: velocity must be [B, 2]");
  TORCH_CHECK(o.decoder != "lane", "decoder: the lane decoder needs paths (decode_lane)");
  if (o.decoder == "kinematic") return decode_kinematic(raw, velocity, o);
  if (o.decoder == "bezier") return decode_bezier(raw, velocity, o);
  return raw.view({raw.size(0), raw.size(1), o.horizon_steps, 2}) * o.pos_scale_m;
}

// ---- the model -----------------------------------------------------------------------

constexpr int64_t kPathSamples = 15;

// Which points the path encoder sees. "uniform": evenly spread over the path. "near": at
// (k / (S - 1))^2 of its length (150 points of 2 m: 0, 2, 6, 14, 24, 38 ... 298 m), where
// the next seconds are decided, and each point carries the lowest speed limit and the
// strongest stop of the points around it: a right turn's junction lane (8-10 m at 5-6 m/s)
// falls between evenly spread points 21 m apart, so the slowdown it asks for was unseen.
torch::Tensor sampled_path_points(const LgtBatch& b, const LgtModelOptions& o) {
  const int64_t N = b.paths.size(2), S = kPathSamples;
  const bool near = o.path_sampling == "near";
  std::vector<int64_t> pick(S);
  for (int64_t i = 0; i < S; ++i) {
    const double u = double(i) / double(S - 1);
    pick[i] = near ? std::llround(double(N - 1) * u * u) : i * (N - 1) / (S - 1);
  }
  auto sel = b.paths.index_select(2, torch::tensor(pick, torch::kLong));  // [B,M,S,4]
  if (!near) return sel;
  std::vector<torch::Tensor> limit(S), stop(S);
  for (int64_t i = 0; i < S; ++i) {
    const int64_t lo = i == 0 ? 0 : (pick[i - 1] + pick[i]) / 2 + 1;
    const int64_t hi = i == S - 1 ? N - 1 : std::max(lo, (pick[i] + pick[i + 1]) / 2);
    const auto window = b.paths.slice(2, std::min(lo, pick[i]), hi + 1);  // [B,M,w,4]
    limit[i] = window.select(-1, PathFeature::kSpeedLimit).amin(-1);
    stop[i] = window.select(-1, PathFeature::kStop).amax(-1);
  }
  return torch::stack({sel.select(-1, PathFeature::kX), sel.select(-1, PathFeature::kY),
                       torch::stack(limit, -1), torch::stack(stop, -1)},
                      -1);
}

namespace {

torch::nn::ModuleList make_layers(torch::nn::Module& parent, const char* name, int n,
                                  const LgtModelOptions& o) {
  auto list = parent.register_module(name, torch::nn::ModuleList());
  for (int i = 0; i < n; ++i) {
    list->push_back(TransformerLayer(o.d_model, o.heads, int64_t(o.ffn_mult) * o.d_model));
  }
  return list;
}

// The path encoder's input: kPathSamples points of each path (x, y, speed limit, stop;
// sampled_path_points), the one-hot kind, the target's offset and the fork prior.
constexpr int64_t kPathKinds = 4;
// The rest of path_info (offset, prior, stop distance and light, leader distance and
// speed) plus the two distances once more as exp(-d / 15 m), sharp where braking matters,
// the target's two turn signals when the model reads them (o.turn_signals), and the
// traffic ahead (o.traffic_ahead: per bin the count / 4 and the slowest speed / 15 m/s),
// and the distance to the first junction lane that gives way (o.junction_priority: / 50 m
// and as exp(-d / 15 m)).
int64_t path_encoder_inputs(const LgtModelOptions& o) {
  return kPathSamples * kPathFeatures + kPathKinds + 6 + 2 + (o.turn_signals ? 2 : 0) +
         (o.traffic_ahead ? 2 * kAheadBins : 0) + (o.junction_priority ? 2 : 0);
}

torch::Tensor path_encoder_input(const LgtBatch& b, const LgtModelOptions& o) {
  const auto sel = sampled_path_points(b, o);  // [B,M,S,4]
  const auto scale =
      torch::tensor({1.0 / o.pos_scale_m, 1.0 / o.pos_scale_m, 1.0 / 30.0, 1.0}, torch::kFloat);
  const auto pts = (sel * scale).flatten(2);  // [B,M,S*4]
  const auto kind =
      torch::one_hot(
          b.path_info.select(-1, PathInfo::kKind).round().clamp(0, kPathKinds - 1).to(torch::kLong),
          kPathKinds)
          .to(torch::kFloat);
  const auto rest =
      b.path_info.slice(-1, PathInfo::kOffset, PathInfo::kLeaderSpeed + 1) *
      torch::tensor({1.0 / 3.5, 1.0, 1.0 / 50.0, 1.0, 1.0 / 50.0, 1.0 / 15.0}, torch::kFloat);
  const auto near = torch::exp(-torch::stack({b.path_info.select(-1, PathInfo::kStopM),
                                              b.path_info.select(-1, PathInfo::kLeaderM)},
                                             -1)
                                    .clamp_min(0) /
                               15.0);
  std::vector<torch::Tensor> parts = {pts, kind, rest, near};
  if (o.turn_signals) {
    parts.push_back(b.path_info.slice(-1, PathInfo::kBlinkLeft, PathInfo::kBlinkRight + 1));
  }
  if (o.traffic_ahead) {
    const auto scale = torch::tensor({0.25, 1.0 / 15.0}, torch::kFloat).repeat({kAheadBins});
    parts.push_back(b.path_info.slice(-1, PathInfo::kAheadFirst, PathInfo::kEndM) * scale);
  }
  if (o.junction_priority) {
    const auto d = b.path_info.select(-1, PathInfo::kYieldM).clamp_min(0);
    parts.push_back(torch::stack({d / 50.0, torch::exp(-d / 15.0)}, -1));
  }
  return torch::cat(parts, -1);
}

TransformerLayer layer_at(const torch::nn::ModuleList& list, size_t i) {
  return TransformerLayer(list->ptr<TransformerLayerImpl>(i));
}

// Cross attention of q over kv: local over the e nearest keys (Euclidean distance of
// positions) or global when switched off or when e covers all keys (then identical).
torch::Tensor fuse(TransformerLayer layer, const torch::Tensor& q, const torch::Tensor& kv,
                   const torch::Tensor& q_pos, const torch::Tensor& k_pos,
                   const torch::Tensor& k_mask, int64_t e, bool local) {
  const int64_t B = q.size(0), Q = q.size(1), K = kv.size(1), D = q.size(2);
  if (!local || e >= K) return layer->forward(q, kv, k_mask);
  auto dist = torch::cdist(q_pos, k_pos);  // [B,Q,K]
  dist = dist.masked_fill(k_mask.unsqueeze(1).logical_not(), 1e9);
  const auto idx = std::get<1>(dist.topk(e, -1, /*largest=*/false, /*sorted=*/false));
  const auto gidx = (idx + torch::arange(B).view({B, 1, 1}) * K).reshape(-1);
  const auto sel = kv.reshape({B * K, D}).index_select(0, gidx).view({B * Q, e, D});
  const auto msel = k_mask.reshape(-1).index_select(0, gidx).view({B * Q, e});
  return layer->forward(q.reshape({B * Q, 1, D}), sel, msel).view({B, Q, D});
}

torch::Tensor encode_valid(SequenceEncoder& enc, const torch::Tensor& x,
                           const torch::Tensor& step_valid, const torch::Tensor& mask, int64_t d) {
  // Runs the encoder on real rows only (padding is most of a batch) and scatters back.
  const int64_t B = x.size(0), N = x.size(1);
  const auto flat_x = x.reshape({B * N, x.size(2), x.size(3)});
  const auto flat_v = step_valid.reshape({B * N, step_valid.size(2)});
  const auto idx = mask.reshape(-1).nonzero().squeeze(1);
  auto out = torch::zeros({B * N, d}, x.options());
  if (idx.numel() > 0) {
    out = out.index_copy(0, idx,
                         enc->forward(flat_x.index_select(0, idx), flat_v.index_select(0, idx)));
  }
  return out.view({B, N, d});
}

}  // namespace

LgtModelImpl::LgtModelImpl(const LgtModelOptions& o) : options(o) {
  options.validate();
  const int64_t D = o.d_model, ffn = int64_t(o.ffn_mult) * o.d_model;
  hte = register_module("hte", SequenceEncoder(o.history_steps, kAgentFeatures, o.hte_patch_steps,
                                               D, o.heads, ffn, o.hte_layers));
  ain = make_layers(*this, "ain", o.ain_layers, o);
  ne = register_module("ne", SequenceEncoder(o.lane_points, kLaneFeatures, o.ne_patch_steps, D,
                                             o.heads, ffn, o.ne_layers));
  relation_bias = register_module("relation_bias",
                                  RelationBias(o.heads, o.ct_hidden, o.use_rpe_bias, o.use_spd));
  lgt = make_layers(*this, "lgt", o.lgt_layers, o);
  a2l = make_layers(*this, "a2l", o.a2l_layers, o);
  l2l = make_layers(*this, "l2l", o.l2l_layers, o);
  l2a = make_layers(*this, "l2a", o.l2a_layers, o);
  a2a = make_layers(*this, "a2a", o.a2a_layers, o);
  header = register_module("header", torch::nn::ModuleList());
  if (o.decoder == "lane") {
    path_encoder = register_module("path_encoder", Mlp(path_encoder_inputs(o), D, D));
    path_context = register_module("path_context", TransformerLayer(D, o.heads, ffn));
    path_header = register_module("path_header",
                                  Mlp(2 * D, 2 * D, o.path_profiles * (decoder_outputs(o) + 1)));
    if (o.rule_profiles > 0) {
      rule_header = register_module("rule_header", torch::nn::Linear(2 * D, o.rule_profiles));
    }
  } else {
    for (int k = 0; k < o.modes; ++k) header->push_back(Mlp(D, 2 * D, decoder_outputs(o) + 1));
  }
}

namespace {

// The model with the path encoder's first layer widened by zero weights for inputs that
// come last (what `flag` switches on), so it forecasts exactly as before.
// A model of options `o` (validated) with `model`'s weights: `copy(name, src, dst)` puts
// each of its parameters into the new model's (a wider one where the options add to it;
// the new model's own initial values stand wherever it writes nothing), then its buffers.
using CopyParameter =
    std::function<void(const std::string&, const torch::Tensor&, const torch::Tensor&)>;
LgtModel rebuilt_with(LgtModel& model, const LgtModelOptions& o, const CopyParameter& copy) {
  o.validate();
  LgtModel wider(o);
  torch::NoGradGuard no_grad;
  const auto from = model->named_parameters(), to = wider->named_parameters();
  for (const auto& item : from) copy(item.key(), item.value(), to[item.key()]);
  const auto from_buffers = model->named_buffers(), to_buffers = wider->named_buffers();
  for (const auto& item : from_buffers) to_buffers[item.key()].copy_(item.value());
  return wider;
}

LgtModel with_new_path_inputs(LgtModel& model, bool LgtModelOptions::*flag, const char* what) {
  LgtModelOptions o = model->options;
  TORCH_CHECK(o.decoder == "lane" && !(o.*flag), what,
              ": needs a lane-decoder model without the input");
  o.*flag = true;
  return rebuilt_with(
      model, o, [](const std::string& key, const torch::Tensor& src, const torch::Tensor& dst) {
        if (key == "path_encoder.fc1.weight") {
          dst.zero_();
          dst.slice(1, 0, src.size(1)).copy_(src);  // the new inputs come last
        } else {
          dst.copy_(src);
        }
      });
}

}  // namespace

LgtModel with_traffic_ahead(LgtModel& model) {
  // Its inputs come before the junction priority's: only for a model without that.
  TORCH_CHECK(!model->options.junction_priority,
              "with_traffic_ahead: the model reads the junction priority already");
  return with_new_path_inputs(model, &LgtModelOptions::traffic_ahead, "with_traffic_ahead");
}

LgtModel with_junction_priority(LgtModel& model) {
  return with_new_path_inputs(model, &LgtModelOptions::junction_priority, "with_junction_priority");
}

LgtModel with_rule_profiles(LgtModel& model, int profiles) {
  LgtModelOptions o = model->options;
  const int before = o.rule_profiles;
  TORCH_CHECK(o.decoder == "lane" && profiles > before,
              "with_rule_profiles: needs a lane-decoder model with fewer rule profiles");
  o.rule_profiles = profiles;
  LgtModel wider = rebuilt_with(
      model, o, [&](const std::string& key, const torch::Tensor& src, const torch::Tensor& dst) {
        // Its own rows of the rule header; the new ones are set below.
        (key.rfind("rule_header.", 0) == 0 ? dst.slice(0, 0, before) : dst).copy_(src);
      });
  torch::NoGradGuard no_grad;  // the new rows
  wider->rule_header->weight.slice(0, before).zero_();
  wider->rule_header->bias.slice(0, before).fill_(std::log(kRuleInitShare / profiles));
  return wider;
}

LgtModel with_more_profiles(LgtModel& model, int profiles) {
  LgtModelOptions o = model->options;
  const int J = o.path_profiles;
  TORCH_CHECK(o.decoder == "lane" && profiles > J,
              "with_more_profiles: needs a lane-decoder model with fewer profiles");
  o.path_profiles = profiles;
  const int64_t n1 = decoder_outputs(o) + 1;  // per profile: the knots, the offsets, confidence
  return rebuilt_with(
      model, o, [&](const std::string& key, const torch::Tensor& src, const torch::Tensor& dst) {
        if (key == "path_header.fc2.weight" || key == "path_header.fc2.bias") {
          for (int j = 0; j < profiles; ++j) {
            auto rows = dst.slice(0, j * n1, (j + 1) * n1);
            rows.copy_(src.slice(0, (j % J) * n1, (j % J + 1) * n1));
            if (j >= J && key == "path_header.fc2.bias") {
              const double sign = j % 2 == 0 ? 1.0 : -1.0;
              const int generation = j / J;  // 1 for the first twins, 2 for the next ...
              rows.slice(0, 0, o.decoder_knots).add_(sign * kTwinKnotShift * generation);
            }
          }
        } else {
          dst.copy_(src);
        }
      });
}

LgtOutput LgtModelImpl::forward(const LgtBatch& batch) {
  const auto& o = options;
  const int64_t D = o.d_model, T = o.history_steps, P = o.lane_points;
  TORCH_CHECK(batch.agents.dim() == 4 && batch.agents.size(2) == T &&
                  batch.agents.size(3) == kAgentFeatures,
              "LGT: agents must be [B, A, ", T, ", ", kAgentFeatures, "]");
  TORCH_CHECK(
      batch.lanes.dim() == 4 && batch.lanes.size(2) == P && batch.lanes.size(3) == kLaneFeatures,
      "LGT: lanes must be [B, L, ", P, ", ", kLaneFeatures, "]");
  const int64_t B = batch.size(), L = batch.lanes.size(1);
  TORCH_CHECK(batch.relations.sizes() == torch::IntArrayRef({B, kRelationKinds, L, L}),
              "LGT: relations must be [B, 6, L, L]");
  const double ps = 1.0 / o.pos_scale_m, vs = 1.0 / o.vel_scale_mps;
  const auto a_scale =
      torch::tensor({ps, ps, 1.0, 1.0 / 3.0, 1.0 / 5.0, 1.0 / M_PI, vs, vs}, torch::kFloat);
  const auto l_scale =
      torch::tensor({ps, ps, 1.0, 1.0, 0.5, 1.0, 1.0 / 30.0, 1.0, 1.0, 1.0, 1.0}, torch::kFloat);
  static_assert(kLaneFeatures == 11, "l_scale holds one factor per lane feature");

  // AgentNet: HTE per agent, then AIN across the agents of a scene.
  const auto a_steps = batch.agents.select(-1, AgentFeature::kObserved) > 0.5;
  auto a = encode_valid(hte, batch.agents * a_scale, a_steps, batch.agent_mask, D);
  for (size_t i = 0; i < ain->size(); ++i) a = layer_at(ain, i)->forward(a, {}, batch.agent_mask);

  // MapNet: Nodes Encoder per lane segment, then LGT layers with the shared B / D terms.
  const auto l_steps = batch.lanes.select(-1, LaneFeature::kValid) > 0.5;
  auto l = encode_valid(ne, batch.lanes * l_scale, l_steps, batch.lane_mask, D);
  const LgtBias bias = relation_bias->forward(batch.relations, batch.lateral);
  for (size_t i = 0; i < lgt->size(); ++i) {
    l = layer_at(lgt, i)->forward(l, {}, batch.lane_mask, &bias);
  }

  // FusionNet: A2L, L2L (LGT), L2A, A2A.
  const auto a_pos =
      batch.agents.select(2, T - 1).slice(-1, AgentFeature::kX, AgentFeature::kY + 1);  // t = 0
  const auto lv = l_steps.to(torch::kFloat).unsqueeze(-1);
  const auto l_pos = (batch.lanes.slice(-1, LaneFeature::kX, LaneFeature::kY + 1) * lv).sum(2) /
                     lv.sum(2).clamp_min(1.0);
  const bool local = o.use_local_attention;
  for (size_t i = 0; i < a2l->size(); ++i) {
    l = fuse(layer_at(a2l, i), l, a, l_pos, a_pos, batch.agent_mask, o.a2l_neighbors, local);
  }
  for (size_t i = 0; i < l2l->size(); ++i) {
    l = layer_at(l2l, i)->forward(l, {}, batch.lane_mask, &bias);
  }
  for (size_t i = 0; i < l2a->size(); ++i) {
    a = fuse(layer_at(l2a, i), a, l, a_pos, l_pos, batch.lane_mask, o.l2a_neighbors, local);
  }
  for (size_t i = 0; i < a2a->size(); ++i) {
    a = fuse(layer_at(a2a, i), a, a, a_pos, a_pos, batch.agent_mask, o.a2a_neighbors, local);
  }

  const auto target = a.select(1, 0);  // [B, D]
  if (o.decoder == "lane") {
    // Lane decoder: each candidate path, encoded and attending to the fused agents and
    // lanes, with the target's feature -> per profile a confidence and the knots.
    TORCH_CHECK(batch.paths.defined(), "LGT: the lane decoder needs candidate paths");
    const int64_t M = batch.paths.size(1), J = o.path_profiles, n = decoder_outputs(o);
    auto p = path_encoder(path_encoder_input(batch, o));  // [B,M,D]
    const auto ctx = torch::cat({a, l}, 1);
    const auto ctx_mask = torch::cat({batch.agent_mask, batch.lane_mask}, 1);
    p = path_context->forward(p, ctx, ctx_mask);
    const auto y = path_header(torch::cat({p, target.unsqueeze(1).expand({B, M, D})}, -1))
                       .view({B, M, J, n + 1});
    const auto speed = batch.agents.select(1, 0)
                           .select(1, T - 1)
                           .slice(-1, AgentFeature::kVx, AgentFeature::kVy + 1)
                           .norm(2, -1);
    LgtOutput out;
    // The target's length is in every path's info (the same for all; 0 = none).
    const auto length = batch.path_info.select(1, 0).select(-1, PathInfo::kLengthM);
    const auto trail = front_trail(batch.agents, length, o);
    out.trajectories =
        decode_lane(y.slice(-1, 0, n), batch.paths, batch.path_info, speed, o, trail);

    auto conf = y.select(-1, n);  // [B, M, J]
    if (o.rule_profiles > 0) {
      // The rule's candidates follow each path's own, so candidate c is still profile
      // c % (J + R) of path c / (J + R).
      const int64_t R = o.rule_profiles, H = o.horizon_steps;
      const auto rule = decode_lane(torch::zeros({B, M, R, n}, y.options()), batch.paths,
                                    batch.path_info, speed, o, trail, rule_speeds(batch, o));
      out.trajectories =
          torch::cat({out.trajectories.view({B, M, J, H, 2}), rule.view({B, M, R, H, 2})}, 2)
              .view({B, M * (J + R), H, 2});
      const auto own = torch::logsumexp(conf, -1, true);  // [B, M, 1]
      const auto rule_conf =
          own + rule_header(torch::cat({p, target.unsqueeze(1).expand({B, M, D})}, -1));
      conf = torch::cat({conf, rule_conf}, -1);
    }
    const int64_t per_path = conf.size(-1);
    out.mode_valid =
        batch.path_mask.unsqueeze(2).expand({B, M, per_path}).reshape({B, M * per_path});
    out.confidences =
        conf.reshape({B, M * per_path}).masked_fill(out.mode_valid.logical_not(), -1e9);
    return out;
  }
  // Header: one MLP per mode on the target agent's feature, then the decoder.
  std::vector<torch::Tensor> ys;
  for (size_t k = 0; k < header->size(); ++k) {
    ys.push_back(header->ptr<MlpImpl>(k)->forward(target));
  }
  const auto y = torch::stack(ys, 1);  // [B, K, n + 1]
  const int64_t n = decoder_outputs(o);
  const auto velocity = batch.agents.select(1, 0).select(1, T - 1).slice(
      -1, AgentFeature::kVx, AgentFeature::kVy + 1);  // [B, 2]
  return {decode_trajectories(y.slice(-1, 0, n), velocity, o), y.select(-1, n), {}};
}

// ---- mode selection --------------------------------------------------------------------

namespace {

// Candidate c's ending (its last point), for one sample's candidates.
using Ends = std::vector<Eigen::Vector2d>;

// mode_select "paths": the most probable candidate of every path that carries at least
// mode_path_min_p of the probability goes ahead of every other candidate, so a likely turn
// is not crowded out by speed variants of the most likely path (candidate c is profile
// c % J of path c / J); then greedily, a candidate ending within mode_nms_m of a chosen one
// is merged into it (its owner). `order` is by probability, descending.
void choose_paths_first(const float* pb, const bool* vb, const Ends& end,
                        std::vector<int64_t> order, int64_t K, const LgtModelOptions& o,
                        std::vector<int64_t>& chosen, std::vector<int64_t>& owner) {
  const auto C = static_cast<int64_t>(order.size());
  const int64_t J = std::max<int64_t>(1, o.path_profiles + o.rule_profiles);
  if (o.mode_path_min_p <= 1.0) {
    std::vector<double> path_mass(static_cast<std::size_t>((C + J - 1) / J), 0.0);
    std::vector<char> path_seen(path_mass.size(), 0);
    for (int64_t c = 0; c < C; ++c) {
      if (vb[c]) path_mass[static_cast<std::size_t>(c / J)] += pb[c];
    }
    auto split = order.begin();
    for (auto it = order.begin(); it != order.end(); ++it) {
      const auto m = static_cast<std::size_t>(*it / J);
      if (!path_seen[m] && vb[*it] && path_mass[m] >= o.mode_path_min_p) {
        path_seen[m] = 1;
        std::rotate(split, it, it + 1);  // keeps both groups in probability order
        ++split;
      }
    }
  }
  const double r2 = o.mode_nms_m * o.mode_nms_m;
  for (const int64_t c : order) {
    if (!vb[c]) continue;
    for (const int64_t q : chosen) {
      if ((end[c] - end[q]).squaredNorm() < r2) {
        owner[c] = q;
        break;
      }
    }
    if (owner[c] < 0 && static_cast<int64_t>(chosen.size()) < K) {
      owner[c] = c;
      chosen.push_back(c);
    }
  }
  // Fewer distinct endings than K: the most probable merged ones fill the rest.
  for (const int64_t c : order) {
    if (static_cast<int64_t>(chosen.size()) >= K) break;
    if (vb[c] && owner[c] >= 0 && owner[c] != c) {
      owner[c] = c;
      chosen.push_back(c);
    }
  }
}

// After the greedy medoids, up to mode_swaps single swaps (a mode for a candidate that is no
// mode), each the one that lowers the expected cost most, while one lowers it by more than
// 1e-6 (m x probability): the greedy steps never revisit a choice, and the first one (the
// best single mode, often between two likely clusters) can be one that no good set of six
// holds. A candidate comes in only at least mode_min_gap_m from every other mode. Sums
// are rounded to 1e-9 as in the greedy steps; ties go to the earlier mode, then to the more
// probable candidate. Each swap costs n x n: the cost of every candidate without mode k
// comes from its least and second least cost over the modes.
void swap_medoids(const float* pb, const std::vector<int64_t>& cand,
                  const std::vector<double>& dist, const std::vector<double>& cost,
                  const LgtModelOptions& o, std::vector<std::size_t>& picked,
                  std::vector<char>& taken) {
  const std::size_t n = cand.size(), K = picked.size();
  if (o.mode_swaps <= 0 || n <= K) return;
  std::vector<double> first(n), second(n);
  std::vector<std::size_t> first_of(n);
  std::vector<double> with_k(K);
  const auto rounded = [](double v) { return std::nearbyint(v * 1e9) * 1e-9; };
  for (int swap = 0; swap < o.mode_swaps; ++swap) {
    double now = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      first[i] = second[i] = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < K; ++k) {
        const double c = cost[i * n + picked[k]];
        if (c < first[i]) {
          second[i] = first[i];
          first[i] = c;
          first_of[i] = k;
        } else if (c < second[i]) {
          second[i] = c;
        }
      }
      now += pb[cand[i]] * first[i];
    }
    double bar = rounded(now) - 1e-6;
    std::size_t out = K, in = n;
    for (std::size_t m = 0; m < n; ++m) {
      if (taken[m]) continue;
      // The expected cost with m in and mode k out, for every k in one pass: each candidate
      // costs min(its cost to m, its least cost) unless k is its nearest mode, then
      // min(its cost to m, its second least cost).
      double common = 0.0;
      std::fill(with_k.begin(), with_k.end(), 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        const double p = pb[cand[i]], c = cost[i * n + m];
        const double kept = std::min(c, first[i]);
        common += p * kept;
        with_k[first_of[i]] += p * (std::min(c, second[i]) - kept);
      }
      for (std::size_t k = 0; k < K; ++k) {
        bool apart = true;
        for (std::size_t q = 0; q < K && apart; ++q) {
          apart = q == k || dist[m * n + picked[q]] >= o.mode_min_gap_m;
        }
        if (!apart) continue;
        const double sum = rounded(common + with_k[k]);
        // The earlier mode, then the more probable candidate, on ties.
        if (sum < bar || (out != K && sum == bar && k < out)) {
          bar = sum;
          out = k;
          in = m;
        }
      }
    }
    if (out == K) return;
    taken[picked[out]] = 0;
    taken[in] = 1;
    picked[out] = in;
  }
}

// mode_select "medoids": the K candidates that make the expected cost of the nearest mode
// least, the candidates' probabilities taken as where the future ends. The cost of
// candidate c for mode m is the distance between their endings, + mode_miss_cost_m when it
// is over mode_nms_m (the miss radius), so a likely cluster gets one mode at its centre
// and the probability left far from every mode gets one of its own. Greedy: each step
// adds the candidate that lowers the sum most (ties: the more probable) among those
// ending at least mode_min_gap_m from every chosen mode (all left when none does): six
// medoids of one tight cluster (a waiting car) would split its probability six ways, where
// one mode holds it and the others go to what else may happen. Every valid candidate is
// then owned by its nearest mode (ties: the one chosen first).
void choose_medoids(const float* pb, const bool* vb, const Ends& end,
                    const std::vector<int64_t>& order, int64_t K, const LgtModelOptions& o,
                    std::vector<int64_t>& chosen, std::vector<int64_t>& owner) {
  std::vector<int64_t> cand;  // the valid candidates, most probable first
  for (const int64_t c : order) {
    if (vb[c]) cand.push_back(c);
  }
  const std::size_t n = cand.size();
  if (n == 0) return;
  std::vector<double> dist(n * n), cost(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double d = (end[cand[i]] - end[cand[j]]).norm();
      dist[i * n + j] = d;
      cost[i * n + j] = d > o.mode_nms_m ? d + o.mode_miss_cost_m : d;
    }
  }
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::vector<char> taken(n, 0);
  std::vector<std::size_t> picked;
  std::vector<char> near_picked(n, 0);  // ends within mode_min_gap_m of a chosen mode
  while (static_cast<int64_t>(picked.size()) < K && picked.size() < n) {
    std::size_t best = n;
    double best_sum = std::numeric_limits<double>::infinity();
    bool any_far = false;
    for (std::size_t m = 0; m < n; ++m) any_far = any_far || (!taken[m] && !near_picked[m]);
    for (std::size_t m = 0; m < n; ++m) {
      if (taken[m] || (any_far && near_picked[m])) continue;
      double sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        sum += pb[cand[i]] * std::min(nearest[i], cost[i * n + m]);
      }
      // Rounded to 1e-9 (m x probability), so that sums added in another order (the
      // TorchScript mirror's tensor sums) make the same choice: near-equal sums are ties,
      // which go to the more probable candidate.
      sum = std::nearbyint(sum * 1e9) * 1e-9;
      if (best == n || sum < best_sum) {
        best = m;
        best_sum = sum;
      }
    }
    taken[best] = 1;
    picked.push_back(best);
    for (std::size_t i = 0; i < n; ++i) {
      if (dist[i * n + best] < o.mode_min_gap_m) near_picked[i] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], cost[i * n + best]);
  }
  if (picked.empty()) return;  // k = 0
  swap_medoids(pb, cand, dist, cost, o, picked, taken);
  for (const std::size_t m : picked) chosen.push_back(cand[m]);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t own = picked.front();
    for (const std::size_t m : picked) {
      if (dist[i * n + m] < dist[i * n + own]) own = m;
    }
    owner[cand[i]] = cand[own];
  }
}

// mode_refine_m: the chosen medoid q's trajectory becomes the mean of the trajectories of
// the candidates it owns, each weighted by its probability x exp(-d^2 / 2 w^2), d its
// ending's distance from the mode's and w = min(mode_refine_m, the medoid's distance from
// the start); three mean-shift steps move the mode's ending to where those weights centre
// (each step's ending the mean of the endings under the weights at the one before), the
// trajectory is the mean under the last step's weights. Why: the truth of a fast vehicle
// often ends between two candidates of one path a few metres apart (on a motorway 2 m are
// 1 % of 6 s), and the medoid can only be one of them. The width shrinks with the distance
// because a waiting car's candidates lie centimetres apart, where a 2 m mean would pull its
// mode off the spot it waits on. A mean of trajectories bounds its accelerations by theirs
// (each step's change is the same mean of theirs). Writes H x 2 floats to `out`; false
// (nothing written: the medoid stays) when the width or the weights vanish or only the
// medoid carries weight.
constexpr int kModeRefineSteps = 3;

bool refine_mode(const float* tb, const float* pb, const bool* vb, const Ends& end,
                 const std::vector<int64_t>& owner, int64_t q, int64_t H, double most,
                 std::vector<double>& weight, std::vector<double>& acc, float* out) {
  const auto C = static_cast<int64_t>(end.size());
  const double width = std::min(most, end[q].norm());  // the frame's origin is the start
  if (!(width > 1e-6)) return false;
  const double inv2w2 = 0.5 / (width * width);
  Eigen::Vector2d at = end[q];
  double total = 0.0;
  for (int step = 0; step < kModeRefineSteps; ++step) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    total = 0.0;
    for (int64_t c = 0; c < C; ++c) {
      double w = 0.0;
      if (vb[c] && owner[c] == q) w = pb[c] * std::exp(-(end[c] - at).squaredNorm() * inv2w2);
      weight[c] = w;
      sum += w * end[c];
      total += w;
    }
    if (!(total > 0.0)) return false;
    at = sum / total;
  }
  // Weights below 1e-12 of the sum move no point by a float's last bit: left out, and a
  // mode that only its medoid weighs is its medoid (false: nothing to check or write).
  const double least = 1e-12 * total;
  int64_t used = 0;
  for (int64_t c = 0; c < C; ++c) used += weight[c] >= least ? 1 : 0;
  if (used <= 1) return false;
  std::fill(acc.begin(), acc.end(), 0.0);
  double kept = 0.0;
  for (int64_t c = 0; c < C; ++c) {
    if (weight[c] < least) continue;
    kept += weight[c];
    const float* t = tb + c * H * 2;
    for (int64_t i = 0; i < H * 2; ++i) acc[i] += weight[c] * t[i];
  }
  for (int64_t i = 0; i < H * 2; ++i) out[i] = static_cast<float>(acc[i] / kept);
  return true;
}

}  // namespace

LgtOutput select_modes(const LgtOutput& out, int64_t k, const LgtModelOptions& o,
                       const CandidateFilter* keep) {
  if (o.decoder != "lane") return out;
  const auto traj = out.trajectories.detach().contiguous();
  const auto prob = torch::softmax(out.confidences.detach(), -1).contiguous();
  const auto valid = out.mode_valid.contiguous();
  const int64_t B = traj.size(0), C = traj.size(1), H = traj.size(2);
  const int64_t K = std::min(k, C);
  LgtOutput sel;
  sel.trajectories = torch::zeros({B, K, H, 2});
  sel.confidences = torch::full({B, K}, -1e9);
  sel.mode_valid = torch::zeros({B, K}, torch::kBool);
  const float* tp = traj.data_ptr<float>();
  const float* pp = prob.data_ptr<float>();
  const bool* vp = valid.data_ptr<bool>();
  float* st = sel.trajectories.data_ptr<float>();
  float* sc = sel.confidences.data_ptr<float>();
  bool* sv = sel.mode_valid.data_ptr<bool>();
  std::vector<int64_t> order(C), chosen, owner(C);
  std::vector<double> mass(C), weight(C), acc(static_cast<std::size_t>(H * 2));
  const auto usable = std::make_unique<bool[]>(static_cast<std::size_t>(C));
  Ends end(C);
  for (int64_t b = 0; b < B; ++b) {
    const float* pb = pp + b * C;
    const bool* vb = usable.get();
    std::copy(vp + b * C, vp + (b + 1) * C, usable.get());
    for (int64_t c = 0; c < C; ++c) {
      const float* e = tp + ((b * C + c) * H + H - 1) * 2;
      end[c] = Eigen::Vector2d(e[0], e[1]);
    }
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int64_t x, int64_t y) { return pb[x] > pb[y]; });
    const auto choose = [&] {
      chosen.clear();
      std::fill(owner.begin(), owner.end(), -1);
      if (o.mode_select == "paths") {
        choose_paths_first(pb, vb, end, order, K, o, chosen, owner);
      } else {
        choose_medoids(pb, vb, end, order, K, o, chosen, owner);
      }
    };
    choose();
    if (keep != nullptr && *keep) {
      const auto kept = [&](int64_t c) { return (*keep)(b, tp + (b * C + c) * H * 2, H); };
      bool dropped = false;
      for (const int64_t q : chosen) {
        if (!kept(q)) {
          usable[static_cast<std::size_t>(q)] = false;
          dropped = true;
        }
      }
      if (dropped) {
        bool any = false;
        for (int64_t c = 0; c < C; ++c) {
          auto& u = usable[static_cast<std::size_t>(c)];
          if (u && std::find(chosen.begin(), chosen.end(), c) == chosen.end()) u = kept(c);
          any = any || u;
        }
        if (!any) std::copy(vp + b * C, vp + (b + 1) * C, usable.get());
        choose();
      }
    }
    for (const int64_t q : chosen) mass[q] = 0.0;
    double total = 0.0;
    for (int64_t c = 0; c < C; ++c) {
      if (owner[c] >= 0 && vb[c]) {
        mass[owner[c]] += pb[c];
        total += pb[c];
      }
    }
    if (o.mode_temperature != 1.0) {
      std::vector<double> chosen_mass;
      for (const int64_t q : chosen) chosen_mass.push_back(mass[q]);
      temper_probabilities(chosen_mass, total, o.mode_temperature);
      for (std::size_t i = 0; i < chosen.size(); ++i) mass[chosen[i]] = chosen_mass[i];
      total = 1.0;
    }
    const bool refine = o.mode_select == "medoids" && o.mode_refine_m > 0.0;
    for (std::size_t i = 0; i < chosen.size(); ++i) {
      const int64_t q = chosen[i];
      float* dst = st + (b * K + static_cast<int64_t>(i)) * H * 2;
      // The refined mode, unless the road check finds it off the road (then the medoid).
      const bool refined = refine &&
                           refine_mode(tp + b * C * H * 2, pb, vb, end, owner, q, H,
                                       o.mode_refine_m, weight, acc, dst) &&
                           (keep == nullptr || !*keep || (*keep)(b, dst, H));
      if (!refined) std::memcpy(dst, tp + (b * C + q) * H * 2, H * 2 * sizeof(float));
      sc[b * K + static_cast<int64_t>(i)] =
          static_cast<float>(std::log(std::max(1e-12, mass[q] / std::max(1e-12, total))));
      sv[b * K + static_cast<int64_t>(i)] = true;
    }
  }
  return sel;
}

// ---- loss ----------------------------------------------------------------------------

LossParts lgt_loss(const LgtOutput& out, const torch::Tensor& gt, const LgtLossOptions& lo) {
  const auto& traj = out.trajectories;  // [B,K,T',2]
  const int64_t B = traj.size(0), K = traj.size(1);
  TORCH_CHECK(gt.dim() == 3 && gt.size(0) == B && gt.size(1) == traj.size(2) && gt.size(2) == 2,
              "loss: ground truth must be [B, T', 2]");
  auto fde = (traj.select(2, -1) - gt.select(1, -1).unsqueeze(1)).norm(2, -1).detach();  // [B,K]
  if (out.mode_valid.defined()) fde = fde.masked_fill(out.mode_valid.logical_not(), 1e18);
  const auto best = std::get<1>(fde.min(1));  // [B]
  const auto rows = torch::arange(B);
  const auto tb = traj.index({rows, best});  // [B,T',2]
  // Per-sample weights (turn_weight for a future that turns), normalised to mean 1.
  auto w = torch::ones({B});
  if (lo.turn_weight != 1.0) {
    const int64_t H = gt.size(1);
    const auto end = gt.select(1, -1);
    auto d = end - gt.select(1, std::max<int64_t>(0, H - 11));  // the last second
    const auto slow = (d.norm(2, -1) < 0.5).unsqueeze(-1);
    d = torch::where(slow, end, d);  // slow at the end: the whole future's direction
    const auto turn = torch::atan2(d.select(-1, 1), d.select(-1, 0)).abs() > 0.25 * M_PI;
    const auto moved = end.norm(2, -1) > 1.0;
    w = torch::where(turn.logical_and(moved), torch::full({B}, lo.turn_weight), w);
    w = w / w.mean();
  }
  const auto wmean = [&](const torch::Tensor& per_sample) { return (per_sample * w).mean(); };
  LossParts p;
  p.reg = wmean(torch::smooth_l1_loss(tb, gt, torch::Reduction::None).sum(-1).mean(-1));
  p.goal = wmean(
      torch::smooth_l1_loss(tb.select(1, -1), gt.select(1, -1), torch::Reduction::None).sum(-1));
  const auto& c = out.confidences;
  if (lo.cls_loss == "ce") {
    namespace F = torch::nn::functional;
    p.cls = wmean(F::cross_entropy(c, best, F::CrossEntropyFuncOptions().reduction(torch::kNone)));
  } else {
    const auto cb = c.gather(1, best.unsqueeze(1));  // [B,1]
    auto others = torch::ones({B, K}).scatter(1, best.unsqueeze(1), 0.0);
    if (out.mode_valid.defined()) others = others * out.mode_valid.to(torch::kFloat);
    const auto margin = torch::relu(c + lo.cls_margin - cb) * others;
    p.cls = K > 1 ? margin.sum() / double(B * (K - 1)) : margin.sum() * 0.0;
  }
  p.total = lo.reg_weight * p.reg + lo.cls_weight * p.cls + lo.goal_weight * p.goal;
  return p;
}

// ---- checkpoint ----------------------------------------------------------------------

namespace {

constexpr char kMagic[8] = {'L', 'G', 'T', 'C', 'K', 'P', 'T', '\0'};

using internal::fnv1a;
using internal::put;

void put_block(std::string& s, const std::string& block) {
  put<std::uint64_t>(s, block.size());
  s += block;
}

// The three blocks of a checkpoint file, its magic, version and checksum checked.
struct Container {
  std::string header, model, optimizer;
};

Container read_container(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint " + path + ": cannot open");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& what) {
    return InputError("checkpoint " + path + ": " + what);
  };
  std::size_t pos = 0;
  const auto take = [&](std::size_t n, const char* what) {
    if (data.size() - pos < n) {
      throw bad(std::string("truncated (") + what + " at byte " + std::to_string(pos) +
                ", file has " + std::to_string(data.size()) + " bytes)");
    }
    const std::size_t at = pos;
    pos += n;
    return at;
  };
  if (data.size() < sizeof(kMagic) || std::memcmp(data.data(), kMagic, sizeof(kMagic)) != 0) {
    throw bad("not an lgt checkpoint (bad magic)");
  }
  pos = sizeof(kMagic);
  std::uint32_t version = 0;
  std::memcpy(&version, data.data() + take(4, "version"), 4);
  if (version != kCheckpointVersion) {
    throw bad("format version " + std::to_string(version) + ", this build reads version " +
              std::to_string(kCheckpointVersion));
  }
  const auto block = [&](const char* what) {
    std::uint64_t n = 0;
    std::memcpy(&n, data.data() + take(8, what), 8);
    if (n > data.size()) throw bad(std::string("truncated or corrupted (") + what + " length)");
    const std::size_t at = take(static_cast<std::size_t>(n), what);
    return std::string(data.data() + at, static_cast<std::size_t>(n));
  };
  Container c;
  c.header = block("header");
  c.model = block("model weights");
  c.optimizer = block("optimizer state");
  const std::size_t body = pos;
  std::uint64_t sum = 0;
  std::memcpy(&sum, data.data() + take(8, "checksum"), 8);
  if (pos != data.size()) throw bad("trailing bytes after the checksum");
  if (sum != fnv1a(data.data(), body)) throw bad("checksum mismatch (file corrupted)");
  return c;
}

void write_container(const std::string& path, const Container& c) {
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, kCheckpointVersion);
  put_block(out, c.header);
  put_block(out, c.model);
  put_block(out, c.optimizer);
  put<std::uint64_t>(out, fnv1a(out.data(), out.size()));
  write_file_atomic(path, out);
}

}  // namespace

void save_checkpoint(const std::string& path, LgtModel& model, torch::optim::Optimizer* optimizer,
                     const CheckpointMeta& meta) {
  nlohmann::json header;
  header["format"] = "lgt-checkpoint";
  header["version"] = kCheckpointVersion;
  header["model_options"] = nlohmann::json::parse(to_json_string(meta.model));
  header["feature_options"] = nlohmann::json::parse(to_json_string(meta.features));
  header["train_state"] = nlohmann::json::parse(meta.train_state_json);

  std::ostringstream ms;
  {
    torch::serialize::OutputArchive ar;
    for (const auto& p : model->named_parameters(true)) ar.write(p.key(), p.value().detach());
    for (const auto& b : model->named_buffers(true)) ar.write(b.key(), b.value(), true);
    ar.save_to(ms);
  }
  std::string optim;
  if (optimizer != nullptr) {
    std::ostringstream os;
    torch::serialize::OutputArchive ar;
    optimizer->save(ar);
    ar.save_to(os);
    optim = os.str();
  }
  write_container(path, Container{header.dump(), ms.str(), optim});
}

LoadedCheckpoint load_checkpoint(const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return InputError("checkpoint " + path + ": " + what);
  };
  Container c = read_container(path);
  const std::string& header_s = c.header;
  const std::string& model_s = c.model;
  LoadedCheckpoint out;
  out.optimizer_blob = std::move(c.optimizer);

  nlohmann::json header;
  try {
    header = nlohmann::json::parse(header_s);
    out.meta.model = model_options_from_json(header.at("model_options").dump());
    out.meta.features = feature_options_from_json(header.at("feature_options").dump());
    out.meta.train_state_json = header.value("train_state", nlohmann::json::object()).dump();
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("bad header: ") + e.what());
  } catch (const InputError& e) {
    throw bad(e.what());
  }
  try {
    out.model = LgtModel(out.meta.model);
    torch::serialize::InputArchive ar;
    ar.load_from(model_s.data(), model_s.size());
    torch::NoGradGuard no_grad;
    for (auto& p : out.model->named_parameters(true)) {
      torch::Tensor t;
      if (!ar.try_read(p.key(), t)) throw bad("parameter '" + p.key() + "' missing");
      if (t.sizes() != p.value().sizes()) {
        throw bad("parameter '" + p.key() + "' has shape " + c10::str(t.sizes()) +
                  ", the model options give " + c10::str(p.value().sizes()));
      }
      p.value().copy_(t);
    }
    for (auto& b : out.model->named_buffers(true)) {
      torch::Tensor t;
      if (!ar.try_read(b.key(), t, true)) throw bad("buffer '" + b.key() + "' missing");
      b.value().copy_(t);
    }
  } catch (const c10::Error& e) {
    throw bad(std::string("cannot read the weights: ") + e.what_without_backtrace());
  }
  return out;
}

void write_checkpoint_with_temperature(const std::string& in, const std::string& out, double t) {
  if (!(t > 0) || !std::isfinite(t)) {
    throw InputError("checkpoint " + out + ": the temperature must be finite and > 0");
  }
  LoadedCheckpoint ck = load_checkpoint(in);  // every check of a load, the weights included
  ck.meta.model.mode_temperature = t;
  ck.meta.model.validate();
  Container c = read_container(in);
  nlohmann::json header = nlohmann::json::parse(c.header);
  header["model_options"] = nlohmann::json::parse(to_json_string(ck.meta.model));
  c.header = header.dump();
  write_container(out, c);
}

void load_optimizer_state(const std::string& path, const std::string& blob,
                          torch::optim::Optimizer& optimizer) {
  if (blob.empty()) throw InputError("checkpoint " + path + ": holds no optimizer state to resume");
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(blob.data(), blob.size());
    optimizer.load(ar);
  } catch (const c10::Error& e) {
    throw InputError("checkpoint " + path +
                     ": cannot read the optimizer state: " + e.what_without_backtrace());
  }
}

}  // namespace lgt::predictor::detail
