// The LGT network itself: shapes, ablation switches, gradients, loss, checkpoints.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <tuple>
#include <vector>

#include "lgt/maps/error.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/sim/plausibility.h"
#include "lgt_model_impl.h"
#include "synthetic.h"

namespace lgt::predictor {
namespace {

using detail::LgtModel;
namespace fs = std::filesystem;

LgtModelOptions small_options() {
  LgtModelOptions o;
  o.d_model = 32;
  o.heads = 4;
  return o;
}

// 3 scenes of different sizes: padding of agents and lanes is exercised; 24 agents and
// 24 lanes make the local attention (e = 16 / 8) really local.
std::vector<Sample> scenes() {
  return {test::synthetic_sample(1, 24, 8, 3), test::synthetic_sample(2, 5, 4, 2),
          test::synthetic_sample(3, 12, 6, 3, 5.f, true)};
}

detail::LgtBatch batch_of(const std::vector<Sample>& s, const LgtModelOptions& o) {
  std::vector<const SceneFeatures*> p;
  for (const auto& x : s) p.push_back(&x.features);
  return detail::collate(p, o);
}

torch::Tensor gt_of(const std::vector<Sample>& s) {
  auto gt = torch::empty({static_cast<int64_t>(s.size()), 60, 2});
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int t = 0; t < 120; ++t) gt.data_ptr<float>()[i * 120 + t] = s[i].future[t];
  }
  return gt;
}

// Copies every parameter that exists (same name and shape) in both models.
void copy_shared(LgtModel& from, LgtModel& to) {
  torch::NoGradGuard g;
  auto src = from->named_parameters(true);
  for (auto& p : to->named_parameters(true)) {
    if (const auto* q = src.find(p.key())) {
      if (q->sizes() == p.value().sizes()) p.value().copy_(*q);
    }
  }
}

torch::Tensor run(LgtModel& m, const detail::LgtBatch& b) {
  torch::NoGradGuard g;
  m->eval();
  return m->forward(b).trajectories;
}

torch::Tensor confidences(LgtModel& m, const detail::LgtBatch& b) {
  torch::NoGradGuard g;
  m->eval();
  return m->forward(b).confidences;
}

// The scenes with `set` applied to every path's info (a pointer to its kPathInfo values).
template <typename F>
std::vector<Sample> with_path_info(std::vector<Sample> scenes, F set) {
  for (auto& x : scenes) {
    for (int m = 0; m < x.features.num_paths; ++m) set(x.features.path_info.data() + m * kPathInfo);
  }
  return scenes;
}

TEST(LgtModel, OutputShapes) {
  const auto o = small_options();
  LgtModel m(o);
  const auto s = scenes();
  const auto b = batch_of(s, o);
  EXPECT_EQ(b.agents.sizes(), torch::IntArrayRef({3, 24, 50, 8}));
  EXPECT_EQ(b.lanes.sizes(), torch::IntArrayRef({3, 24, 10, kLaneFeatures}));
  // The lane decoder: one candidate per path (4 at most here: two forks of the own lane,
  // two neighbours) and profile; the second scene has 3 paths, its last 6 slots are padding.
  EXPECT_EQ(b.paths.sizes(), torch::IntArrayRef({3, 4, 150, kPathFeatures}));
  const auto out = m->forward(b);
  EXPECT_EQ(out.trajectories.sizes(), torch::IntArrayRef({3, 4 * 6, 60, 2}));
  EXPECT_EQ(out.confidences.sizes(), torch::IntArrayRef({3, 4 * 6}));
  EXPECT_TRUE(torch::isfinite(out.trajectories).all().item<bool>());
  const auto valid = out.mode_valid.sum(1);
  EXPECT_EQ(valid[0].item<int64_t>(), 24);
  EXPECT_EQ(valid[1].item<int64_t>(), 18);
  EXPECT_EQ(valid[2].item<int64_t>(), 24);
  const auto sel = detail::select_modes(out, 6, o);
  EXPECT_EQ(sel.trajectories.sizes(), torch::IntArrayRef({3, 6, 60, 2}));
  EXPECT_TRUE(sel.mode_valid.all().item<bool>());
  // The other decoders: one header per mode.
  auto ok = o;
  ok.decoder = "kinematic";
  LgtModel mk(ok);
  const auto outk = mk->forward(batch_of(s, ok));
  EXPECT_EQ(outk.trajectories.sizes(), torch::IntArrayRef({3, 6, 60, 2}));
  EXPECT_EQ(outk.confidences.sizes(), torch::IntArrayRef({3, 6}));
}

TEST(LgtModel, PaddingDoesNotLeakIntoAScene) {
  // A scene's forecast must not depend on which other scenes share its batch.
  const auto o = small_options();
  LgtModel m(o);
  const auto s = scenes();
  const auto alone = run(m, batch_of({s[1]}, o));
  // (The lane decoder's candidates of a scene come first, the batch's padding after them.)
  const auto together = run(m, batch_of(s, o)).select(0, 1).unsqueeze(0).slice(1, 0, alone.size(1));
  EXPECT_TRUE(torch::allclose(alone, together, 1e-4, 1e-4));
}

TEST(LgtModel, EachAblationSwitchChangesTheComputation) {
  const auto o = small_options();
  torch::manual_seed(0);
  LgtModel full(o);
  const auto b = batch_of(scenes(), o);
  const auto ref = run(full, b);
  for (int which = 0; which < 3; ++which) {
    auto oa = o;
    if (which == 0) oa.use_rpe_bias = false;
    if (which == 1) oa.use_spd = false;
    if (which == 2) oa.use_local_attention = false;
    LgtModel ablated(oa);
    copy_shared(full, ablated);
    const auto out = run(ablated, b);
    EXPECT_GT((out - ref).abs().max().item<double>(), 1e-5) << "switch " << which;
  }
  // Sanity: the same options and weights give the same output.
  LgtModel same(o);
  copy_shared(full, same);
  EXPECT_TRUE(torch::allclose(run(same, b), ref));
}

TEST(LgtModel, WithoutBTheRelationWeightsAreAbsent) {
  auto o = small_options();
  o.use_rpe_bias = false;
  o.use_spd = false;
  LgtModel m(o);
  for (const auto& p : m->named_parameters(true)) {
    EXPECT_EQ(p.key().find("relation_bias"), std::string::npos) << p.key();
  }
}

TEST(LgtModel, GradientsReachEveryParameter) {
  // Every parameter is connected to the outputs (with the rule profiles' header too) ...
  for (const int rules : {0, 3}) {
    auto o = small_options();
    o.rule_profiles = rules;
    LgtModel m(o);
    const auto s = scenes();
    const auto out = m->forward(batch_of(s, o));
    (out.trajectories.sum() + out.confidences.sum()).backward();
    for (const auto& p : m->named_parameters(true)) {
      ASSERT_TRUE(p.value().grad().defined()) << p.key();
      EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
    }
  }
}

TEST(LgtModel, TheLossReachesEveryEncoderParameter) {
  // ... and the training loss reaches all of them but the header MLPs of modes that are
  // neither the best mode of a scene nor inside the confidence margin (winner-takes-all,
  // as in the paper).
  const auto o = small_options();
  LgtModel m(o);
  const auto s = scenes();
  const auto loss = detail::lgt_loss(m->forward(batch_of(s, o)), gt_of(s), {});
  loss.total.backward();
  for (const auto& p : m->named_parameters(true)) {
    if (p.key().rfind("header.", 0) == 0) continue;
    ASSERT_TRUE(p.value().grad().defined()) << p.key();
    EXPECT_GT(p.value().grad().abs().sum().item<double>(), 0.0) << p.key();
  }
}

TEST(LgtLoss, BestModeTermsAndMargin) {
  // Two modes, the second ends on the truth: reg and goal vanish, the margin term is
  // max(0, c_0 + eps - c_1) / (N (K - 1)).
  detail::LgtOutput out;
  auto gt = torch::zeros({1, 60, 2});
  out.trajectories = torch::zeros({1, 2, 60, 2});
  out.trajectories.index_put_({0, 0}, torch::ones({60, 2}) * 5.0);
  out.confidences = torch::tensor({{0.5f, 0.4f}});
  LgtLossOptions lo;
  lo.cls_loss = "margin";
  lo.cls_margin = 0.2;
  const auto l = detail::lgt_loss(out, gt, lo);
  EXPECT_NEAR(l.reg.item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(l.goal.item<double>(), 0.0, 1e-7);
  EXPECT_NEAR(l.cls.item<double>(), 0.5 + 0.2 - 0.4, 1e-6);
  // Smooth-L1 of the best mode: a 0.5 m offset in x at every step -> 0.5 * 0.5^2 = 0.125.
  out.trajectories.index_put_(
      {0, 1}, torch::full({60, 2}, 0.0).index_put_({torch::indexing::Slice(), 0}, 0.5));
  const auto l2 = detail::lgt_loss(out, gt, lo);
  EXPECT_NEAR(l2.reg.item<double>(), 0.125, 1e-6);
  EXPECT_NEAR(l2.goal.item<double>(), 0.125, 1e-6);
}

TEST(LgtLoss, CrossEntropyAgainstTheBestMode) {
  // Three modes, the third ends on the truth: cls = -log softmax(c)_2.
  detail::LgtOutput out;
  auto gt = torch::zeros({1, 60, 2});
  out.trajectories = torch::ones({1, 3, 60, 2});
  out.trajectories.index_put_({0, 2}, torch::zeros({60, 2}));
  out.confidences = torch::tensor({{1.0f, 0.5f, -0.5f}});
  const auto l = detail::lgt_loss(out, gt, {});
  const double z = std::exp(1.0) + std::exp(0.5) + std::exp(-0.5);
  EXPECT_NEAR(l.cls.item<double>(), -std::log(std::exp(-0.5) / z), 1e-5);
}

TEST(LgtLoss, ATurningSampleCountsTurnWeightTimes) {
  // Sample 0 drives straight on (+x), sample 1 turns left (+y at the end); one mode each,
  // 1 m off the truth in y, so every term is positive.
  const auto truth = [](bool turns) {
    auto g = torch::zeros({60, 2});
    for (int k = 0; k < 60; ++k) {
      const double t = 0.1 * (k + 1);
      g[k][0] = turns ? std::min(t, 3.0) * 5.0 : t * 5.0;
      g[k][1] = turns ? std::max(0.0, t - 3.0) * 5.0 : 0.0;
    }
    return g;
  };
  const auto gt = torch::stack({truth(false), truth(true)});
  detail::LgtOutput out;
  out.trajectories = (gt + torch::tensor({0.0f, 1.0f})).unsqueeze(1);
  out.trajectories.index_put_({1, 0, torch::indexing::Slice(), 1},
                              out.trajectories.index({1, 0, torch::indexing::Slice(), 1}) * 2.0);
  out.confidences = torch::zeros({2, 1});
  const auto alone = [&](int i) {
    detail::LgtOutput o1;
    o1.trajectories = out.trajectories.slice(0, i, i + 1);
    o1.confidences = out.confidences.slice(0, i, i + 1);
    return detail::lgt_loss(o1, gt.slice(0, i, i + 1), {}).total.item<double>();
  };
  LgtLossOptions lo;
  lo.turn_weight = 3.0;
  const double weighted = detail::lgt_loss(out, gt, lo).total.item<double>();
  EXPECT_NEAR(weighted, (alone(0) + 3.0 * alone(1)) / 4.0, 1e-5);
  EXPECT_GT(alone(1), alone(0));  // (so the weighting shows)
  EXPECT_NEAR(detail::lgt_loss(out, gt, {}).total.item<double>(), (alone(0) + alone(1)) / 2.0,
              1e-5);
}

// What "drivable" means for a decoded mode (positions [K, H, 2] from the origin, heading
// +x, speed v0 at t = 0), checked on the points alone: no step goes backwards, the mean
// speed of consecutive steps changes by at most the acceleration limits, and the heading
// turns by at most the curvature and lateral-acceleration limits allow.
// Returns the first violation, "" when every mode is drivable.
std::string drivable_violation(const torch::Tensor& traj, double v0, const LgtModelOptions& o) {
  constexpr double dt = 0.1, slack = 1.01, eps = 1e-3;
  // Largest heading rate the limits allow at speed v.
  const auto rate_cap = [&](double v) {
    return std::min(o.max_curvature_per_m * v, o.max_lat_accel_mps2 / std::max(v, 1e-9));
  };
  const auto t = traj.to(torch::kDouble).contiguous();
  const int64_t K = t.size(0), H = t.size(1);
  const double* p = t.data_ptr<double>();
  for (int64_t k = 0; k < K; ++k) {
    double px = 0, py = 0, prev_v = v0, prev_heading = 0, prev_cap = 0;
    for (int64_t i = 0; i < H; ++i) {
      const double x = p[(k * H + i) * 2], y = p[(k * H + i) * 2 + 1];
      const double v = std::hypot(x - px, y - py) / dt;  // mean speed over the step
      // Consecutive mean speeds differ by half of two steps' accelerations (the first one
      // by half of one).
      const double a_lim = (i == 0 ? 0.5 : 1.0) * std::max(o.max_accel_mps2, o.max_decel_mps2);
      const std::string at = "mode " + std::to_string(k) + " step " + std::to_string(i) + ": ";
      if (std::abs(v - prev_v) / dt > a_lim * slack + eps) {
        return at + "speed " + std::to_string(prev_v) + " -> " + std::to_string(v) + " m/s";
      }
      if (v * dt > 1e-3) {
        // The step's direction is the heading at its middle: it turns by half of this
        // step's and half of the previous step's heading change.
        const double heading = std::atan2(y - py, x - px);
        const double turn = std::remainder(heading - prev_heading, 2 * M_PI);
        const double bound = 0.5 * (rate_cap(v) + prev_cap) * dt;
        if (std::abs(turn) > bound * slack + eps) {
          return at + "turns " + std::to_string(turn) + " rad at " + std::to_string(v) + " m/s";
        }
        prev_heading = heading;
        prev_cap = rate_cap(v);
      }
      prev_v = v;
      px = x;
      py = y;
    }
  }
  return "";
}

TEST(LgtDecoder, ZeroOutputIsConstantVelocity) {
  for (const char* name : {"kinematic", "bezier"}) {
    LgtModelOptions o;
    o.decoder = name;
    const auto raw = torch::zeros({1, 2, detail::decoder_outputs(o)});
    const auto v = torch::tensor({{12.0f, 0.0f}});
    const auto traj = detail::decode_trajectories(raw, v, o);
    ASSERT_EQ(traj.sizes(), torch::IntArrayRef({1, 2, 60, 2}));
    for (int i = 0; i < 60; ++i) {
      EXPECT_NEAR(traj[0][1][i][0].item<double>(), 12.0 * 0.1 * (i + 1), 1e-3) << name << " " << i;
      EXPECT_NEAR(traj[0][1][i][1].item<double>(), 0.0, 1e-4) << name << " " << i;
    }
  }
}

TEST(LgtDecoder, KinematicModesAreDrivableWhateverTheRawValues) {
  // Raw values far outside anything trained (N(0, 10^2)) and speeds from standstill to
  // motorway: the unicycle keeps every mode within the limits.
  LgtModelOptions o;
  o.decoder = "kinematic";
  torch::manual_seed(3);
  for (double v0 : {0.0, 1.5, 8.0, 33.0}) {
    const auto raw = torch::randn({1, 64, detail::decoder_outputs(o)}) * 10.0;
    const auto v = torch::tensor({{static_cast<float>(v0), 0.0f}});
    EXPECT_EQ(drivable_violation(detail::decode_trajectories(raw, v, o).select(0, 0), v0, o), "")
        << "v0 = " << v0;
  }
  // The check itself catches what the paper's direct header emits for the same values.
  auto direct = o;
  direct.decoder = "direct";
  const auto raw = torch::randn({1, 8, detail::decoder_outputs(direct)});
  const auto v = torch::tensor({{8.0f, 0.0f}});
  EXPECT_NE(drivable_violation(detail::decode_trajectories(raw, v, direct).select(0, 0), 8.0, o),
            "");
}

TEST(LgtDecoder, TheModelsKinematicModesAreDrivableForRandomWeights) {
  // The whole network with random weights, scaled up so the header saturates.
  auto o = small_options();
  o.decoder = "kinematic";
  torch::manual_seed(5);
  LgtModel m(o);
  {
    torch::NoGradGuard g;
    for (auto& p : m->named_parameters(true)) {
      if (p.key().rfind("header.", 0) == 0) p.value().mul_(20.0);
    }
  }
  const auto s = scenes();
  const auto b = batch_of(s, o);
  const auto traj = run(m, b);
  for (int64_t i = 0; i < traj.size(0); ++i) {
    const auto vel = b.agents[i][0][49];
    const double v0 = std::hypot(vel[6].item<double>(), vel[7].item<double>());
    EXPECT_EQ(drivable_violation(traj.select(0, i), v0, o), "") << "scene " << i;
  }
}

TEST(LgtDecoder, BezierModesHaveBoundedJerk) {
  // A degree-5 curve: its third derivative is bounded by 60 max|third difference of the
  // control points| <= 60 * 8 max|c|, so the 0.1 s third differences of the points are
  // bounded by that over 60^3, whatever the raw values.
  LgtModelOptions o;
  o.decoder = "bezier";
  torch::manual_seed(4);
  const auto raw = torch::randn({2, 6, detail::decoder_outputs(o)}) * 3.0;
  const auto v = torch::tensor({{10.0f, 1.0f}, {0.0f, 0.0f}});
  const auto traj = detail::decode_trajectories(raw, v, o);
  const auto zero = torch::zeros({2, 6, 1, 2});
  const auto p = torch::cat({zero, traj}, 2);
  const auto d3 = p.diff(1, 2).diff(1, 2).diff(1, 2).norm(2, -1);
  const double cmax =
      (raw.abs().max().item<double>() * o.pos_scale_m + 10.1 * 6.0) * std::sqrt(2.0);
  EXPECT_LE(d3.max().item<double>(), 60.0 * 8.0 * cmax / std::pow(60.0, 3) + 1e-4);
  // It starts at the current position with the current velocity (first step within
  // O(dt^2) of v0 * dt).
  EXPECT_NEAR(traj[0][0][0][0].item<double>(), 1.0, 0.6);
}

// One path [1, 1, 150, 3] in the target frame: straight along +x, or a left arc of
// `radius` from the origin, moved `offset` m to the right (the target is `offset` m left
// of it).
torch::Tensor one_path(double radius, double offset) {
  auto p = torch::zeros({1, 1, 150, kPathFeatures});
  auto a = p.accessor<float, 4>();
  for (int n = 0; n < 150; ++n) {
    const double d = 2.0 * n;
    const double x = radius > 0 ? radius * std::sin(d / radius) : d;
    const double y = radius > 0 ? radius * (1.0 - std::cos(d / radius)) : 0.0;
    const double nx = radius > 0 ? -std::sin(d / radius) : 0.0;  // left normal
    const double ny = radius > 0 ? std::cos(d / radius) : 1.0;
    a[0][0][n][0] = static_cast<float>(x - offset * nx);
    a[0][0][n][1] = static_cast<float>(y - offset * ny);
    a[0][0][n][2] = 13.9f;
  }
  return p;
}

// One path's info [1, 1, kPathInfo]: its kind, the target's offset from it, no fork, the
// room on either side (no bound unless given), lanes that go on.
torch::Tensor lane_info(double kind, double offset, double room_left_m = kUnboundedRoomM,
                        double room_right_m = kUnboundedRoomM) {
  auto info = torch::zeros({1, 1, kPathInfo});
  auto a = info.accessor<float, 3>();
  a[0][0][PathInfo::kKind] = static_cast<float>(kind);
  a[0][0][PathInfo::kOffset] = static_cast<float>(offset);
  a[0][0][PathInfo::kPrior] = 1.0f;
  a[0][0][PathInfo::kStopM] = 300.0f;
  a[0][0][PathInfo::kLeaderM] = 300.0f;
  a[0][0][PathInfo::kRoomLeft] = static_cast<float>(room_left_m);
  a[0][0][PathInfo::kRoomRight] = static_cast<float>(room_right_m);
  a[0][0][PathInfo::kEndM] = kNoEndM;
  return info;
}

TEST(LgtDecoder, InferenceGivesTheTensorFormsPositionsOnRandomPaths) {
  // Without gradients decode_lane computes the positions one path at a time
  // (lane_positions); with them, as tensor operations (training, the TorchScript mirror).
  // Random curved paths, lengths (0 included: the centre on the path), progress past both
  // ends, rooms, raw values and a trail or none: equal within float rounding.
  LgtModelOptions o;
  torch::manual_seed(12);
  const int64_t B = 6, M = 5, J = 7, N = 150, Q = detail::trail_points(o);
  auto paths = torch::zeros({B, M, N, kPathFeatures});
  const auto heading = (torch::randn({B, M, N}) * 0.05).cumsum(-1);
  paths.select(-1, PathFeature::kX).copy_((2.0 * heading.cos()).cumsum(-1) - 4.0);
  paths.select(-1, PathFeature::kY).copy_((2.0 * heading.sin()).cumsum(-1));
  auto info = torch::zeros({B, M, kPathInfo});
  info.select(-1, PathInfo::kLengthM).copy_(torch::rand({B, 1}) * 20.0);
  info.select(-1, PathInfo::kLengthM).select(0, 0).fill_(0.0f);
  info.select(-1, PathInfo::kEndM).copy_(torch::rand({B, M}) * 400.0);
  info.select(-1, PathInfo::kRoomLeft).copy_(torch::rand({B, M}) * 3.0);
  info.select(-1, PathInfo::kRoomRight).copy_(torch::rand({B, M}) * 3.0);
  const auto raw = torch::randn({B, M, J, detail::decoder_outputs(o)}) * 3.0;
  const auto speed = torch::rand({B}) * 40.0;
  const auto trail = torch::randn({B, Q, 2}).cumsum(1);
  for (const bool with_trail : {false, true}) {
    const auto t = with_trail ? trail : torch::Tensor();
    ASSERT_TRUE(torch::GradMode::is_enabled());
    const auto ref = detail::decode_lane(raw, paths, info, speed, o, t);
    torch::Tensor fast;
    {
      torch::NoGradGuard g;
      fast = detail::decode_lane(raw, paths, info, speed, o, t);
    }
    ASSERT_EQ(fast.sizes(), ref.sizes());
    EXPECT_FALSE(torch::equal(ref, torch::zeros_like(ref)));
    EXPECT_LT((fast - ref).abs().max().item<double>(), 1e-3) << "trail " << with_trail;
    // Rounding only: a thousandth of a millimetre per metre from the origin.
    EXPECT_LT(((fast - ref).abs() / (ref.abs() + 1.0)).max().item<double>(), 1e-5);
  }
  // NaN raw values (NaN weights) give NaN positions there, as the tensor form does, and
  // read nothing outside the path.
  auto bad = raw.clone();
  bad[1][2][3][0] = std::numeric_limits<float>::quiet_NaN();
  torch::NoGradGuard g;
  const auto nan = detail::decode_lane(bad, paths, info, speed, o, trail).view({B, M, J, 60, 2});
  EXPECT_TRUE(nan[1][2][3].isnan().all().item<bool>());
  EXPECT_FALSE(nan[1][2][2].isnan().any().item<bool>());
}

TEST(LgtModel, ForwardWithoutGradientsGivesTheSameForecasts) {
  // Inference computes the lane positions its own way (lane_positions); training's forward
  // with gradients gives the same candidates, and the very same confidences.
  auto o = small_options();
  o.rule_profiles = 4;
  const auto s = scenes();
  torch::manual_seed(3);
  LgtModel model(o);
  model->eval();
  const auto batch = batch_of(s, o);
  const auto with_grad = model->forward(batch);
  ASSERT_TRUE(with_grad.trajectories.requires_grad());
  torch::NoGradGuard g;
  const auto without = model->forward(batch);
  EXPECT_LT((without.trajectories - with_grad.trajectories).abs().max().item<double>(), 1e-3);
  EXPECT_TRUE(torch::equal(without.confidences, with_grad.confidences.detach()));
}

TEST(LgtDecoder, LaneModesAreSmoothAndStayNearTheirPathWhateverTheRawValues) {
  // Raw values far outside anything trained, a straight path the target is 3.5 m off
  // (a lane change) and a 30 m radius bend: the progress never reverses, the offset from
  // the path stays within the target's own plus max_lateral_offset_m, the 0.1 s
  // accelerations stay within the longitudinal limit plus the bounded lateral terms, and a
  // stopped vehicle does not move at all (the offset follows the distance driven).
  LgtModelOptions o;
  torch::manual_seed(6);
  const int64_t J = 32;
  const double d0 = 3.5;
  for (double v0 : {0.0, 8.0, 25.0}) {
    const auto raw = torch::randn({1, 1, J, detail::decoder_outputs(o)}) * 10.0;
    const auto speed = torch::tensor({static_cast<float>(v0)});
    const auto info = lane_info(1.0, d0);
    const auto traj = detail::decode_lane(raw, one_path(0.0, d0), info, speed, o);
    ASSERT_EQ(traj.sizes(), torch::IntArrayRef({1, J, 60, 2}));
    const auto p = torch::cat({torch::zeros({1, J, 1, 2}), traj}, 2).to(torch::kDouble);
    const auto dx = p.select(-1, 0).diff(1, -1);
    EXPECT_GE(dx.min().item<double>(), -1e-6) << "v0 " << v0 << ": progress reversed";
    // The path runs along y = -d0; the offset from it is d0 fading out (cosine over 3 s)
    // plus the learned B-spline.
    EXPECT_LE((p.select(-1, 1) + d0).abs().max().item<double>(),
              d0 + o.max_lateral_offset_m + 1e-3);
    const auto acc = p.diff(1, 2).diff(1, 2).norm(2, -1) / 0.01;  // m/s^2 at 0.1 s
    // Lateral: offset_uu (du/dt)^2 + offset_u d2u/dt2, with du/dt <= 1 / 1.5 s,
    // d2u/dt2 <= a / 8 m, the offset's curvature in u bounded by 4 A + d0 pi^2 / 8 and its
    // slope by A + d0 pi / 4 (the fade runs over 2 units).
    const double A = o.max_lateral_offset_m;
    const double lat = (4.0 * A + d0 * M_PI * M_PI / 8.0) / (1.5 * 1.5) +
                       (A + d0 * M_PI / 4.0) / 8.0 * o.max_decel_mps2;
    // The first second difference also carries the step from v0 to the first mean speed.
    const double bound = std::hypot(o.max_decel_mps2, lat) * 1.05;
    EXPECT_LE(acc.slice(-1, 1).max().item<double>(), bound) << "v0 " << v0;
  }
  {
    const auto raw = torch::randn({1, 1, J, detail::decoder_outputs(o)}) * 10.0;
    auto stop = raw.clone();
    stop.slice(-1, 0, o.decoder_knots).fill_(-50.0);  // full braking from 0: stays at 0
    const auto info = lane_info(1.0, d0);
    const auto traj = detail::decode_lane(stop, one_path(0.0, d0), info, torch::tensor({0.0f}), o);
    EXPECT_LE(traj.abs().max().item<double>(), 1e-5);
  }
  // On a bend the modes follow it: every point within the offset bound of the arc.
  constexpr double R = 30.0;
  const auto raw = torch::randn({1, 1, J, detail::decoder_outputs(o)}) * 10.0;
  const auto info = lane_info(0.0, 0.0);
  const auto traj = detail::decode_lane(raw, one_path(R, 0.0), info, torch::tensor({12.0f}), o);
  const auto r = (traj - torch::tensor({0.0f, static_cast<float>(R)})).norm(2, -1);
  EXPECT_LE((r - R).abs().max().item<double>(), o.max_lateral_offset_m + 0.05);
}

TEST(LgtDecoder, LaneModesKeepToTheRoomBesideThePath) {
  // A straight path with 0.4 m of room on the left and 1.0 m on the right: whatever the
  // raw values, the learned offset stays within it (2 m without a bound).
  LgtModelOptions o;
  torch::manual_seed(11);
  const int64_t J = 64;
  const double left = 0.4, right = 1.0;
  for (double v0 : {5.0, 15.0, 25.0}) {
    const auto raw = torch::randn({1, 1, J, detail::decoder_outputs(o)}) * 10.0;
    const auto speed = torch::tensor({static_cast<float>(v0)});
    const auto y =
        detail::decode_lane(raw, one_path(0.0, 0.0), lane_info(0.0, 0.0, left, right), speed, o)
            .select(-1, 1);
    EXPECT_LE(y.max().item<double>(), left + 1e-5) << "v0 " << v0;
    EXPECT_GE(y.min().item<double>(), -right - 1e-5) << "v0 " << v0;
    const auto free =
        detail::decode_lane(raw, one_path(0.0, 0.0), lane_info(0.0, 0.0), speed, o).select(-1, 1);
    EXPECT_GT(free.abs().max().item<double>(), 1.5) << "v0 " << v0 << ": the test needs offsets";
  }
}

TEST(LgtDecoder, ZeroLaneOutputFollowsThePathAtTheCurrentSpeed) {
  LgtModelOptions o;
  const auto raw = torch::zeros({1, 1, 1, detail::decoder_outputs(o)});
  const auto info = lane_info(0.0, 0.0);
  const auto traj = detail::decode_lane(raw, one_path(0.0, 0.0), info, torch::tensor({10.0f}), o);
  for (int i = 0; i < 60; ++i) {
    EXPECT_NEAR(traj[0][0][i][0].item<double>(), 1.0 * (i + 1), 1e-3) << i;
    EXPECT_NEAR(traj[0][0][i][1].item<double>(), 0.0, 1e-5) << i;
  }
}

TEST(LgtDecoder, ModesStopWhereThePathsLanesEndAtTheEdgeOfTheNetwork) {
  // At 10 m/s along +x, 2 m left of a path whose lanes end 25.5 m on: the modes stop at
  // x = 25.5 (between two of the path's points), and the target's own offset, which fades
  // with the distance driven there, stops fading too. With kNoEndM nothing changes.
  LgtModelOptions o;
  torch::manual_seed(3);
  const auto raw = torch::randn({1, 1, 16, detail::decoder_outputs(o)});
  auto ends = lane_info(0.0, 2.0);
  ends[0][0][PathInfo::kEndM] = 25.5f;
  const auto speed = torch::tensor({10.0f});
  auto path = one_path(0.0, 2.0);
  const auto stopped = detail::decode_lane(raw, path, ends, speed, o);
  const auto free = detail::decode_lane(raw, path, lane_info(0.0, 2.0), speed, o);
  const auto x = stopped.select(-1, 0), y = stopped.select(-1, 1);
  EXPECT_LE(x.max().item<double>(), 25.5 + 1e-4);
  EXPECT_GE((x.diff(1, -1)).min().item<double>(), -1e-6);
  // Modes that reached the end by 5 s stand there: no sideways drift once they stop.
  const auto reached = (x.select(-1, 49) > 25.5 - 1e-3);
  ASSERT_GT(reached.sum().item<int64_t>(), 0) << "the test needs modes that reach the end";
  const auto last_second = y.slice(-1, 49).amax(-1) - y.slice(-1, 49).amin(-1);
  EXPECT_LE(last_second.masked_select(reached).max().item<double>(), 1e-5);
  // Where the free modes had not reached the end yet, the two are the same.
  const auto before = free.select(-1, 0) < 25.5 - 1e-3;
  EXPECT_LE((stopped - free).norm(2, -1).masked_select(before).max().item<double>(), 1e-4);
  EXPECT_GT(free.select(-1, 0).max().item<double>(), 40.0);  // without an end they go on
  // A vehicle at the end stands.
  ends[0][0][PathInfo::kEndM] = 0.0f;
  EXPECT_LE((detail::decode_lane(raw, path, ends, speed, o) - torch::tensor({0.0f, 0.0f}))
                .abs()
                .max()
                .item<double>(),
            1e-5);
}

TEST(LgtDecoder, ALongVehiclesCentreRunsOnTheChordOfItsPath) {
  // A left arc of radius 30 m from the target. A 12 m truck's centre, the midpoint of its
  // front and back on the path, runs on a circle of sqrt(30^2 - 6^2) = 29.39 m once its own
  // offset (the step from the chord at s = 0 to the target) has faded; without a length
  // the centre stays on the path. Both modes start at the target (the truck's turning in at
  // half the rate: its back is still on the straight behind the path's start).
  LgtModelOptions o;
  constexpr double R = 30.0;
  const auto raw = torch::zeros({1, 1, 1, detail::decoder_outputs(o)});
  const auto radius = [&](double length_m) {
    auto info = lane_info(0.0, 0.0);
    info[0][0][PathInfo::kLengthM] = static_cast<float>(length_m);
    const auto traj = detail::decode_lane(raw, one_path(R, 0.0), info, torch::tensor({10.0f}), o);
    EXPECT_LT((traj[0][0][0] - torch::tensor({1.0f, 0.0f})).norm().item<double>(), 0.15)
        << length_m;  // 0.1 s on
    return (traj[0][0] - torch::tensor({0.0f, static_cast<float>(R)})).norm(2, -1);
  };
  const auto truck = radius(12.0), car = radius(0.0);
  for (int k = 35; k < 60; ++k) {  // past the fade (3 s at 10 m/s)
    EXPECT_NEAR(truck[k].item<double>(), std::sqrt(R * R - 36.0), 0.03) << k;
    EXPECT_NEAR(car[k].item<double>(), R, 0.03) << k;
  }
}

// The target's history [1, 1, 50, 8] from front positions (x, y) and headings per step,
// oldest first, for a vehicle of length L: the centre is half a length behind the front.
torch::Tensor history_of(const std::vector<std::array<double, 3>>& fronts, double L) {
  auto a = torch::zeros({1, 1, 50, kAgentFeatures});
  auto acc = a.accessor<float, 4>();
  const int n = static_cast<int>(fronts.size());
  for (int i = 0; i < n; ++i) {
    const int t = 50 - n + i;
    const auto& [x, y, h] = fronts[i];
    acc[0][0][t][AgentFeature::kX] = static_cast<float>(x - 0.5 * L * std::cos(h));
    acc[0][0][t][AgentFeature::kY] = static_cast<float>(y - 0.5 * L * std::sin(h));
    acc[0][0][t][AgentFeature::kHeading] = static_cast<float>(h);
    acc[0][0][t][AgentFeature::kObserved] = 1.0f;
  }
  return a;
}

// A 16 m vehicle whose front came up the y axis and turned onto +x at (-2, 0), 0.5 m per
// step, and is now at (8, 0). The trail is the front's way back, every 2 m: 10 m along -x,
// then down the y axis as far as the history goes (24.5 m back) and on straight; a
// sideways jump (a lane change) ends it, and it goes on straight along the heading there.
TEST(LgtDecoder, TheFrontsTrailFollowsItsWayBackAndStopsAtALaneChange) {
  LgtModelOptions o;
  const double L = 16.0;
  std::vector<std::array<double, 3>> fronts;
  for (int i = 0; i <= 40; ++i) fronts.push_back({-2.0, -20.0 + 0.5 * i, M_PI / 2});
  for (int i = 1; i <= 20; ++i) fronts.push_back({-2.0 + 0.5 * i, 0.0, 0.0});
  fronts.erase(fronts.begin(), fronts.end() - 50);
  const auto trail = detail::front_trail(history_of(fronts, L), torch::tensor({float(L)}), o);
  ASSERT_EQ(trail.sizes(), torch::IntArrayRef({1, detail::trail_points(o), 2}));
  // 50 steps of 0.5 m reach 24.5 m back: 10 m along x, then 14.5 m down y, then straight
  // on down (the heading there).
  const auto at = [&](int q) {
    return std::pair{trail[0][q][0].item<double>(), trail[0][q][1].item<double>()};
  };
  const double x0 = -2.0 + 10.0;  // the front now
  std::vector<std::array<double, 2>> want;
  for (int q = 0; q < detail::trail_points(o); ++q) {
    const double d = 2.0 * q;
    want.push_back(d <= 10.0 ? std::array<double, 2>{x0 - d, 0.0}
                             : std::array<double, 2>{-2.0, -(d - 10.0)});
  }
  for (int pass = 0; pass < detail::kTrailSmoothing; ++pass) {  // the corner smoothed
    auto w = want;
    for (std::size_t q = 1; q + 1 < want.size(); ++q) {
      for (int c = 0; c < 2; ++c)
        w[q][c] = 0.25 * want[q - 1][c] + 0.5 * want[q][c] + 0.25 * want[q + 1][c];
    }
    want = w;
  }
  for (int q = 0; q < detail::trail_points(o); ++q) {
    const auto [x, y] = at(q);
    EXPECT_NEAR(x, want[q][0], 1e-4) << q;
    EXPECT_NEAR(y, want[q][1], 1e-4) << q;
  }
  // A lane change 4 m back (a sideways step of 3.2 m): the trail beyond it is the straight
  // line along the heading there.
  auto changed = fronts;
  for (std::size_t i = 0; i + 8 < changed.size(); ++i) changed[i][1] -= 3.2;
  const auto t2 = detail::front_trail(history_of(changed, L), torch::tensor({float(L)}), o);
  for (int q = 0; q < detail::trail_points(o); ++q) {
    EXPECT_NEAR(t2[0][q][0].item<double>(), x0 - 2.0 * q, 1e-4) << q;
    EXPECT_NEAR(t2[0][q][1].item<double>(), 0.0, 1e-4) << q;
  }
  // A car (shorter than kTrailMinLengthM) keeps the straight line back along the heading.
  const auto t4 = detail::front_trail(history_of(fronts, 5.0), torch::tensor({5.0f}), o);
  for (int q = 0; q < detail::trail_points(o); ++q) {
    EXPECT_NEAR(t4[0][q][0].item<double>(), 2.5 - 2.0 * q, 1e-5) << q;
    EXPECT_NEAR(t4[0][q][1].item<double>(), 0.0, 1e-6) << q;
  }
  // At a finer path spacing the trail still reaches the longest chord (30 m).
  LgtModelOptions fine;
  fine.path_spacing_m = 1.0;
  EXPECT_EQ(detail::trail_points(fine), 31);
  EXPECT_EQ(detail::front_trail(history_of(fronts, L), torch::tensor({float(L)}), fine).size(1),
            31);
  // No history but the present: straight back along the heading.
  std::vector<std::array<double, 3>> now{fronts.back()};
  const auto t3 = detail::front_trail(history_of(now, L), torch::tensor({float(L)}), o);
  EXPECT_NEAR(t3[0][5][0].item<double>(), x0 - 10.0, 1e-4);
  EXPECT_NEAR(t3[0][5][1].item<double>(), 0.0, 1e-4);
}

// Along a straight history the trail changes nothing; after a turn a long vehicle's back
// stays on the turn, so its first steps head along the chord to it, not along the road
// ahead; a vehicle without a length is not moved by it.
TEST(LgtDecoder, ALongVehiclesBackFollowsTheWayItsFrontCame) {
  LgtModelOptions o;
  torch::manual_seed(5);
  const int64_t J = 6;
  const double L = 16.0;
  const auto raw = torch::randn({1, 1, J, detail::decoder_outputs(o)});
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kLengthM] = static_cast<float>(L);
  const auto path = one_path(0.0, 0.0);
  const auto speed = torch::tensor({5.0f});
  const auto length = torch::tensor({float(L)});
  std::vector<std::array<double, 3>> straight, turned;
  for (int i = 0; i < 50; ++i) straight.push_back({8.0 - 0.5 * (49 - i), 0.0, 0.0});
  const auto plain = detail::decode_lane(raw, path, info, speed, o);
  const auto same = detail::decode_lane(raw, path, info, speed, o,
                                        detail::front_trail(history_of(straight, L), length, o));
  EXPECT_LT((plain - same).abs().max().item<double>(), 1e-4);
  // The front came up from -y and turned onto +x at x = 2 (6 m ago).
  for (int i = 0; i <= 37; ++i) turned.push_back({2.0, -18.5 + 0.5 * i, M_PI / 2});
  for (int i = 1; i <= 12; ++i) turned.push_back({2.0 + 0.5 * i, 0.0, 0.0});
  const auto bent = detail::decode_lane(raw, path, info, speed, o,
                                        detail::front_trail(history_of(turned, L), length, o));
  // Every mode starts at the target. The centre moves at the mean of its front's and its
  // back's velocities: the front along +x, the back still up the y axis, so at about 45
  // degrees (along +x only on the heading line): at 5 m/s after 0.5 s about 1.25 m up and
  // 1.25 m along instead of 2.5 m along.
  for (int64_t j = 0; j < J; ++j) {
    const double x0 = bent[0][j][0][0].item<double>(), y0 = bent[0][j][0][1].item<double>();
    EXPECT_LT(std::hypot(x0, y0), 0.6) << j;
    EXPECT_GT(bent[0][j][4][1].item<double>(), plain[0][j][4][1].item<double>() + 0.8) << j;
    EXPECT_LT(bent[0][j][4][0].item<double>(), plain[0][j][4][0].item<double>() - 0.5) << j;
  }
  // Without a length the centre is on the path: no back, no trail.
  info[0][0][PathInfo::kLengthM] = 0.0f;
  EXPECT_LT((detail::decode_lane(raw, path, info, speed, o) -
             detail::decode_lane(raw, path, info, speed, o,
                                 detail::front_trail(history_of(turned, 0.0), length * 0, o)))
                .abs()
                .max()
                .item<double>(),
            1e-5);
}

TEST(LgtDecoder, EveryModeStartsAtTheTargetWhereverItsPathStarts) {
  // A path along +x that starts 1 m behind and 2 m right of the target (its first point
  // is no perpendicular foot: a path begun upstream, or merged, then smoothed). The modes
  // leave from the target at its speed; with the offset carried along the path's normal
  // they began 1 m behind it (a standstill for the first step, then a jump).
  LgtModelOptions o;
  auto path = one_path(0.0, 2.0);
  path.select(-1, 0) -= 1.0;
  const auto raw = torch::zeros({1, 1, 1, detail::decoder_outputs(o)});
  const auto traj = detail::decode_lane(raw, path, lane_info(0.0, 2.0), torch::tensor({10.0f}), o);
  EXPECT_NEAR(traj[0][0][0][0].item<double>(), 1.0, 0.01);
  EXPECT_NEAR(traj[0][0][0][1].item<double>(), 0.0, 0.01);
  // 1 m a step along the path; the offset's 1 m along it fades out with the rest, over
  // 3 s along a cosine (at most pi / 2 x 1 m / 3 s = 0.052 m a step), not in one jump.
  for (int i = 1; i < 60; ++i) {
    EXPECT_NEAR((traj[0][0][i] - traj[0][0][i - 1])[0].item<double>(), 1.0, 0.053) << i;
  }
  EXPECT_NEAR(traj[0][0][59][0].item<double>(), 59.0, 1e-3);  // on the path by 6 s
  EXPECT_NEAR(traj[0][0][59][1].item<double>(), -2.0, 1e-5);
}

TEST(LgtDecoder, SelectionMergesCandidatesThatEndTogether) {
  // Five candidates (one padding): 0 and 2 end 1 m apart (merged into the more probable
  // 0), 1 and 3 elsewhere. Two modes asked: 0 (with 2's probability) and 1; 3 is dropped
  // and the kept probabilities renormalised.
  LgtModelOptions o;
  o.mode_select = "paths";
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 5, 60, 2});
  const float ends[5][2] = {{50, 0}, {30, 10}, {51, 0}, {0, 40}, {50, 0}};
  for (int c = 0; c < 5; ++c) {
    out.trajectories[0][c][59][0] = ends[c][0];
    out.trajectories[0][c][59][1] = ends[c][1];
  }
  out.confidences = torch::log(torch::tensor({{0.4f, 0.3f, 0.2f, 0.1f, 1.0f}}));
  out.mode_valid = torch::tensor({{true, true, true, true, false}});
  auto sel = detail::select_modes(out, 2, o);
  auto prob = torch::softmax(sel.confidences, -1);
  ASSERT_EQ(sel.trajectories.size(1), 2);
  EXPECT_FLOAT_EQ(sel.trajectories[0][0][59][0].item<float>(), 50.f);
  EXPECT_FLOAT_EQ(sel.trajectories[0][1][59][1].item<float>(), 10.f);
  EXPECT_NEAR(prob[0][0].item<double>(), 0.6 / 0.9, 1e-5);
  EXPECT_NEAR(prob[0][1].item<double>(), 0.3 / 0.9, 1e-5);
  // Four asked: fewer distinct endings than that, so the merged one comes back with its
  // own probability; the padding slot never is a mode.
  sel = detail::select_modes(out, 5, o);
  prob = torch::softmax(sel.confidences, -1);
  EXPECT_EQ(sel.mode_valid.sum().item<int64_t>(), 4);
  EXPECT_NEAR(prob.masked_select(sel.mode_valid).sum().item<double>(), 1.0, 1e-5);
  EXPECT_NEAR(prob[0][0].item<double>(), 0.4, 1e-5);
  EXPECT_FALSE(sel.mode_valid[0][4].item<bool>());
}

TEST(LgtDecoder, SelectionTakesEachLikelyPathBeforeASecondProfileOfAny) {
  // Three paths of two profiles each (candidate c = profile c % 2 of path c / 2), all
  // ending apart. Path probabilities 0.7, 0.25, 0.05.
  LgtModelOptions o;
  o.mode_select = "paths";
  o.path_profiles = 2;
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 6, 60, 2});
  for (int c = 0; c < 6; ++c) out.trajectories[0][c][59][0] = 20.0f * static_cast<float>(c);
  out.confidences = torch::log(torch::tensor({{0.4f, 0.3f, 0.2f, 0.05f, 0.04f, 0.01f}}));
  out.mode_valid = torch::ones({1, 6}, torch::kBool);
  const auto ends = [&](double min_p) {
    o.mode_path_min_p = min_p;
    const auto sel = detail::select_modes(out, 3, o);
    std::vector<int> e;
    for (int k = 0; k < 3; ++k) e.push_back(sel.trajectories[0][k][59][0].item<int>() / 20);
    return e;
  };
  EXPECT_EQ(ends(0.02), (std::vector<int>{0, 2, 4}));  // the best profile of every path
  EXPECT_EQ(ends(0.1), (std::vector<int>{0, 2, 1}));   // path 2 (0.05) below the threshold
  EXPECT_EQ(ends(1.5), (std::vector<int>{0, 1, 2}));   // by probability only
  // The probabilities of the chosen ones are still the model's, renormalised.
  o.mode_path_min_p = 0.02;
  const auto p = torch::softmax(detail::select_modes(out, 3, o).confidences, -1);
  EXPECT_NEAR(p[0][1].item<double>(), 0.2 / 0.64, 1e-5);
}

// Candidates ending on a line at x = 0, 3, 6, 9 (probabilities 0.3, 0.25, 0.2, 0.15) and
// one far away at x = 30 (0.1), and a padding slot; two modes asked. Expected cost of the
// nearest mode with a miss (over 2 m) costing 8 m more, for one mode at x:
//   0: 0.25 * 11 + 0.2 * 14 + 0.15 * 17 + 0.1 * 38 = 11.9;  3: 0.3 * 11 + 0.2 * 11 +
//   0.15 * 14 + 0.1 * 35 = 11.1;  6: 11.8;  9: 13.7;  30: 30.9  -> x = 3 first.
// Then, from the costs to x = 3 (11, 0, 11, 14, 35), adding 0 saves 0.3 * 11 = 3.3,
// 6 saves 2.2 + 0.45 + 0.3 = 2.95, 9 saves 2.1 + 0.6 = 2.7, 30 saves 0.1 * 35 = 3.5.
TEST(LgtDecoder, MedoidsPutOneModeInALikelyClusterAndOneOnTheProbabilityFarFromIt) {
  LgtModelOptions o;
  EXPECT_EQ(o.mode_select, "medoids");
  o.mode_miss_cost_m = 8.0;
  o.mode_nms_m = 2.0;
  o.mode_refine_m = 0.0;  // the medoids themselves (their refinement: a test below)
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 6, 60, 2});
  const float xs[6] = {0, 3, 6, 9, 30, 3};
  for (int c = 0; c < 6; ++c) out.trajectories[0][c][59][0] = xs[c];
  out.confidences = torch::log(torch::tensor({{0.3f, 0.25f, 0.2f, 0.15f, 0.1f, 5.0f}}));
  out.mode_valid = torch::tensor({{true, true, true, true, true, false}});
  const auto sel = detail::select_modes(out, 2, o);
  ASSERT_EQ(sel.trajectories.size(1), 2);
  EXPECT_FLOAT_EQ(sel.trajectories[0][0][59][0].item<float>(), 3.f);
  EXPECT_FLOAT_EQ(sel.trajectories[0][1][59][0].item<float>(), 30.f);
  // Every candidate's probability goes to its nearest mode: 0, 3, 6, 9 to x = 3.
  const auto p = torch::softmax(sel.confidences, -1);
  EXPECT_NEAR(p[0][0].item<double>(), 0.9, 1e-5);
  EXPECT_NEAR(p[0][1].item<double>(), 0.1, 1e-5);
  // The paths-first selection, for comparison: the two most probable, 3 m apart.
  o.mode_select = "paths";
  const auto old = detail::select_modes(out, 2, o);
  EXPECT_FLOAT_EQ(old.trajectories[0][0][59][0].item<float>(), 0.f);
  EXPECT_FLOAT_EQ(old.trajectories[0][1][59][0].item<float>(), 3.f);
}

// A tight cluster (a waiting car: endings at x = 0, 0.3, 0.6, a third of the probability
// each) and three unlikely candidates far from it (x = 10, 20, 30, 0.001 each); three
// modes. Without a least gap the greedy medoids split the cluster into three modes (adding
// x = 0 to the mode at 0.3 saves 0.333 x 0.3 = 0.1, x = 30 only 0.001 x 37.7): each holds a
// third, so brier-minFDE6 pays (1 - 1/3)^2 wherever the car ends. With the least gap of 1 m
// the other two modes go to the far candidates and the cluster's mode holds its mass.
TEST(LgtDecoder, MedoidsKeepATightClusterOnOneModeWithAMinimumGap) {
  LgtModelOptions o;
  EXPECT_DOUBLE_EQ(o.mode_min_gap_m, 1.0);
  o.mode_refine_m = 0.0;  // the medoids themselves
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 6, 60, 2});
  const float xs[6] = {0.0f, 0.3f, 0.6f, 10.0f, 20.0f, 30.0f};
  for (int c = 0; c < 6; ++c) out.trajectories[0][c][59][0] = xs[c];
  out.confidences = torch::log(torch::tensor({{0.333f, 0.334f, 0.333f, 0.001f, 0.001f, 0.001f}}));
  out.mode_valid = torch::ones({1, 6}, torch::kBool);
  const auto modes = [&](double gap) {
    o.mode_min_gap_m = gap;
    const auto sel = detail::select_modes(out, 3, o);
    std::vector<std::pair<float, double>> m;  // (ending, probability)
    const auto p = torch::softmax(sel.confidences, -1);
    for (int k = 0; k < 3; ++k) {
      m.emplace_back(sel.trajectories[0][k][59][0].item<float>(), p[0][k].item<double>());
    }
    std::sort(m.begin(), m.end());
    return m;
  };
  const auto split = modes(0.0);
  EXPECT_FLOAT_EQ(split[0].first, 0.0f);
  EXPECT_FLOAT_EQ(split[1].first, 0.3f);
  EXPECT_FLOAT_EQ(split[2].first, 0.6f);
  EXPECT_NEAR(split[1].second, 0.334 / 1.003, 1e-5);
  EXPECT_NEAR(split[2].second, (0.333 + 0.003) / 1.003, 1e-5);  // the far ones are nearest
  // With it: x = 0.3 first, then 20 (saves 0.001 x (27.7 + 19.7)), then 30 (0.001 x 19.7
  // against 10's 0.001 x 17.7); 10 is nearer to 0.3 than to 20.
  const auto gapped = modes(1.0);
  EXPECT_FLOAT_EQ(gapped[0].first, 0.3f);
  EXPECT_FLOAT_EQ(gapped[1].first, 20.0f);
  EXPECT_FLOAT_EQ(gapped[2].first, 30.0f);
  EXPECT_NEAR(gapped[0].second, 1.001 / 1.003, 1e-5);
  // Fewer far candidates than modes left: the rest come from the cluster, as without it.
  out.mode_valid[0][4] = false;
  out.mode_valid[0][5] = false;
  o.mode_min_gap_m = 1.0;
  EXPECT_EQ(detail::select_modes(out, 3, o).mode_valid.sum().item<int64_t>(), 3);
  // Saved, and a checkpoint without it gets today's default; a negative one is refused.
  auto j = nlohmann::json::parse(to_json_string(o));
  j["mode_min_gap_m"] = 2.5;
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_min_gap_m, 2.5);
  j.erase("mode_min_gap_m");
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_min_gap_m, 1.0);
  j["mode_min_gap_m"] = -1.0;
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
}

// Three likely clusters on a line, at x = 0, 10 and 20 (0.35, 0.3, 0.35), two modes; a miss
// (over 2 m) costs 8 m more. The best single mode is the middle one (0.35 x 18 x 2 = 12.6
// against 15.2 for either end), so the greedy steps take x = 10 first and then x = 0
// (6.3; the tie with x = 20 goes to the candidate first in probability order). The best
// pair is the two ends (0.3 x 18 = 5.4), which one swap finds: x = 10 out, x = 20 in. The
// middle candidate is 10 m from both and goes to the first mode, now x = 20.
TEST(LgtDecoder, MedoidSwapsReplaceAGreedyChoiceThatNoGoodSetHolds) {
  LgtModelOptions o;
  EXPECT_EQ(o.mode_swaps, 6);
  o.mode_refine_m = 0.0;  // the medoids themselves
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 3, 60, 2});
  const float xs[3] = {0.0f, 10.0f, 20.0f};
  for (int c = 0; c < 3; ++c) out.trajectories[0][c][59][0] = xs[c];
  out.confidences = torch::log(torch::tensor({{0.35f, 0.3f, 0.35f}}));
  out.mode_valid = torch::ones({1, 3}, torch::kBool);
  const auto modes = [&](int swaps) {
    o.mode_swaps = swaps;
    const auto sel = detail::select_modes(out, 2, o);
    const auto p = torch::softmax(sel.confidences, -1);
    std::vector<std::pair<float, double>> m;  // (ending, probability), in the modes' order
    for (int k = 0; k < 2; ++k) {
      m.emplace_back(sel.trajectories[0][k][59][0].item<float>(), p[0][k].item<double>());
    }
    return m;
  };
  const auto greedy = modes(0);
  EXPECT_FLOAT_EQ(greedy[0].first, 10.0f);
  EXPECT_FLOAT_EQ(greedy[1].first, 0.0f);
  const auto swapped = modes(6);
  EXPECT_FLOAT_EQ(swapped[0].first, 20.0f);
  EXPECT_FLOAT_EQ(swapped[1].first, 0.0f);
  EXPECT_NEAR(swapped[0].second, 0.65, 1e-5);
  EXPECT_NEAR(swapped[1].second, 0.35, 1e-5);
  EXPECT_EQ(modes(1)[0].first, 20.0f);  // one swap is all it takes
  // Saved, and a checkpoint without it gets today's default; out of range is refused.
  auto j = nlohmann::json::parse(to_json_string(o));
  j["mode_swaps"] = 2;
  EXPECT_EQ(model_options_from_json(j.dump()).mode_swaps, 2);
  j.erase("mode_swaps");
  EXPECT_EQ(model_options_from_json(j.dump()).mode_swaps, 6);
  for (const int bad : {-1, 1001}) {
    j["mode_swaps"] = bad;
    EXPECT_THROW(model_options_from_json(j.dump()), InputError) << bad;
  }
}

// Each medoid refined to the weighted mean of the candidates it owns. Two clusters on a
// line, straight ramps from the origin: x = 100 (0.45) and 101 (0.3), x = 400 (0.2) and 401
// (0.05); two modes, the medoids 100 and 400. With a wide Gaussian (50 m, the weights ~ the
// probabilities) the modes end at the probability means, 100.4 and 400.2, and the far
// cluster does not pull the near one (it owns neither). With 2 m, three mean-shift steps
// from 100: 100.370, 100.392, 100.394. The probabilities are the owned masses either way.
TEST(LgtDecoder, RefinedModesAreTheWeightedMeanOfTheCandidatesTheyOwn) {
  LgtModelOptions o;
  EXPECT_DOUBLE_EQ(o.mode_refine_m, 2.0);
  detail::LgtOutput out;
  const auto ramps = [&](std::array<float, 4> xs, std::array<float, 4> p) {
    out.trajectories = torch::zeros({1, 4, 60, 2});
    for (int c = 0; c < 4; ++c) {
      for (int t = 0; t < 60; ++t) out.trajectories[0][c][t][0] = xs[c] * (t + 1) / 60.0f;
    }
    out.confidences = torch::log(torch::tensor({{p[0], p[1], p[2], p[3]}}));
    out.mode_valid = torch::ones({1, 4}, torch::kBool);
  };
  ramps({100.0f, 101.0f, 400.0f, 401.0f}, {0.45f, 0.3f, 0.2f, 0.05f});
  const auto modes = [&](double width, const detail::CandidateFilter* keep = nullptr) {
    o.mode_refine_m = width;
    const auto sel = detail::select_modes(out, 2, o, keep);
    EXPECT_TRUE(sel.mode_valid.all().item<bool>());
    const auto p = torch::softmax(sel.confidences, -1);
    EXPECT_NEAR(p[0][0].item<double>(), 0.75, 1e-5);
    EXPECT_NEAR(p[0][1].item<double>(), 0.25, 1e-5);
    return sel.trajectories[0];  // [2, 60, 2]
  };
  const auto medoids = modes(0.0);
  EXPECT_FLOAT_EQ(medoids[0][59][0].item<float>(), 100.0f);
  EXPECT_FLOAT_EQ(medoids[1][59][0].item<float>(), 400.0f);
  const auto wide = modes(50.0);
  EXPECT_NEAR(wide[0][59][0].item<double>(), 100.4, 1e-3);
  EXPECT_NEAR(wide[1][59][0].item<double>(), 400.2, 1e-3);
  // The whole trajectory is the mean, not only its ending.
  EXPECT_NEAR(wide[0][29][0].item<double>(), 100.4 / 2, 1e-3);
  EXPECT_NEAR(wide[1][29][0].item<double>(), 400.2 / 2, 1e-3);
  EXPECT_FLOAT_EQ(wide[0][29][1].item<float>(), 0.0f);
  const auto narrow = modes(2.0);
  EXPECT_NEAR(narrow[0][59][0].item<double>(), 100.394, 1e-3);
  // A refined mode the road check rejects gives way to its medoid (here every trajectory
  // that does not end on a whole metre is "off the road").
  const detail::CandidateFilter whole = [](int64_t, const float* xy, int64_t steps) {
    return xy[2 * (steps - 1)] == std::round(xy[2 * (steps - 1)]);
  };
  const auto checked = modes(2.0, &whole);
  EXPECT_FLOAT_EQ(checked[0][59][0].item<float>(), 100.0f);
  EXPECT_FLOAT_EQ(checked[1][59][0].item<float>(), 400.0f);
  // A mode near the start keeps its spot: the width is at most its distance from the start,
  // 0.2 m for a car that waits there and may creep 1 m (a 2 m Gaussian would give 0.59).
  ramps({0.2f, 1.2f, 30.0f, 31.0f}, {0.45f, 0.3f, 0.2f, 0.05f});
  EXPECT_NEAR(modes(2.0)[0][59][0].item<double>(), 0.2, 1e-4);
  // Saved, and a checkpoint without it gets today's default; out of range is refused.
  auto j = nlohmann::json::parse(to_json_string(o));
  j["mode_refine_m"] = 1.5;
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_refine_m, 1.5);
  j.erase("mode_refine_m");
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_refine_m, 2.0);
  for (const double bad : {-1.0, 51.0}) {
    j["mode_refine_m"] = bad;
    EXPECT_THROW(model_options_from_json(j.dump()), InputError) << bad;
  }
}

// The modes' temperature: the owned masses p (0.5, 0.3, 0.2 of three far-apart candidates)
// are reported as p^(1/T) renormalised; the modes and their order stay.
TEST(LgtDecoder, TheModeTemperatureTempersOnlyTheProbabilities) {
  LgtModelOptions o;
  EXPECT_DOUBLE_EQ(o.mode_temperature, 1.0);
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 3, 60, 2});
  for (int c = 0; c < 3; ++c) out.trajectories[0][c][59][0] = 10.0f * c;
  out.confidences = torch::log(torch::tensor({{0.5f, 0.3f, 0.2f}}));
  out.mode_valid = torch::ones({1, 3}, torch::kBool);
  const auto plain = detail::select_modes(out, 3, o);
  o.mode_temperature = 0.5;
  const auto sharp = detail::select_modes(out, 3, o);
  EXPECT_TRUE(torch::equal(plain.trajectories, sharp.trajectories));
  const auto p = torch::softmax(sharp.confidences, -1);
  EXPECT_NEAR(p[0][0].item<double>(), 0.25 / 0.38, 1e-6);
  EXPECT_NEAR(p[0][1].item<double>(), 0.09 / 0.38, 1e-6);
  EXPECT_NEAR(p[0][2].item<double>(), 0.04 / 0.38, 1e-6);
  o.mode_temperature = 2.0;  // flatter: sqrt
  const auto q = torch::softmax(detail::select_modes(out, 3, o).confidences, -1);
  const double s = std::sqrt(0.5) + std::sqrt(0.3) + std::sqrt(0.2);
  EXPECT_NEAR(q[0][0].item<double>(), std::sqrt(0.5) / s, 1e-6);
  EXPECT_NEAR(q[0][2].item<double>(), std::sqrt(0.2) / s, 1e-6);
  // Saved; a checkpoint without it keeps the masses; zero, negative and inf are refused.
  auto j = nlohmann::json::parse(to_json_string(o));
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_temperature, 2.0);
  j.erase("mode_temperature");
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_temperature, 1.0);
  for (const double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    j["mode_temperature"] = bad;
    EXPECT_THROW(model_options_from_json(j.dump()), InputError) << bad;
  }
}

// Fewer valid candidates than modes asked: each is a mode, two that end together share
// the probability by the first chosen, and no padding slot is a mode.
TEST(LgtDecoder, MedoidsWithFewerCandidatesThanModesKeepEveryValidOne) {
  LgtModelOptions o;
  detail::LgtOutput out;
  out.trajectories = torch::zeros({1, 4, 60, 2});
  out.trajectories[0][0][59][0] = 20.f;
  out.trajectories[0][1][59][0] = 20.f;  // the same ending as candidate 0
  out.trajectories[0][2][59][1] = 15.f;
  out.confidences = torch::log(torch::tensor({{0.5f, 0.3f, 0.2f, 1.0f}}));
  out.mode_valid = torch::tensor({{true, true, true, false}});
  const auto sel = detail::select_modes(out, 4, o);
  EXPECT_EQ(sel.mode_valid.sum().item<int64_t>(), 3);
  EXPECT_FALSE(sel.mode_valid[0][3].item<bool>());
  const auto p = torch::softmax(sel.confidences, -1);
  EXPECT_NEAR(p.masked_select(sel.mode_valid).sum().item<double>(), 1.0, 1e-5);
  EXPECT_NEAR(p[0][0].item<double>(), 0.8, 1e-5);  // 0 and 1 in one place, 0 chosen first
  EXPECT_NEAR(p[0][1].item<double>(), 0.2, 1e-5);
  EXPECT_LT(p[0][2].item<double>(), 1e-6);
  // No mode asked: none given.
  EXPECT_EQ(detail::select_modes(out, 0, o).mode_valid.numel(), 0);
  // Nothing valid: nothing chosen.
  out.mode_valid = torch::zeros({1, 4}, torch::kBool);
  EXPECT_EQ(detail::select_modes(out, 4, o).mode_valid.sum().item<int64_t>(), 0);
}

// A candidate the filter rejects (off the road) gives way: when a chosen mode is rejected,
// every rejected candidate of the sample is dropped, the modes are chosen again from the
// rest and their probabilities renormalised; the filter sees each candidate once; a sample
// with nothing kept keeps its choice without the filter.
TEST(LgtDecoder, ModesTheFilterRejectsGiveWayToTheNextCandidates) {
  LgtModelOptions o;
  o.mode_refine_m = 0.0;  // the medoids themselves (with the refinement: a test below)
  detail::LgtOutput out;
  out.trajectories = torch::zeros({2, 4, 60, 2});
  const float xs[4] = {0, 10, 20, 30};
  for (int b = 0; b < 2; ++b) {
    for (int c = 0; c < 4; ++c) out.trajectories[b][c][59][0] = xs[c];
  }
  out.confidences = torch::log(torch::tensor({{0.4f, 0.3f, 0.2f, 0.1f}, {0.4f, 0.3f, 0.2f, 0.1f}}));
  out.mode_valid = torch::ones({2, 4}, torch::kBool);
  std::vector<int> calls(8, 0);
  // Sample 0: candidates ending at x = 10 and 30 are off the road. Sample 1: all are.
  const detail::CandidateFilter keep = [&](int64_t b, const float* xy, int64_t steps) {
    EXPECT_EQ(steps, 60);
    const float x = xy[2 * 59];
    ++calls[static_cast<std::size_t>(b * 4 + static_cast<int64_t>(x / 10))];
    return b == 0 && (x == 0.f || x == 20.f);
  };
  const auto sel = detail::select_modes(out, 2, o, &keep);
  EXPECT_FLOAT_EQ(sel.trajectories[0][0][59][0].item<float>(), 0.f);
  EXPECT_FLOAT_EQ(sel.trajectories[0][1][59][0].item<float>(), 20.f);
  const auto p = torch::softmax(sel.confidences, -1);
  EXPECT_NEAR(p[0][0].item<double>(), 0.4 / 0.6, 1e-5);
  EXPECT_NEAR(p[0][1].item<double>(), 0.2 / 0.6, 1e-5);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(calls[static_cast<std::size_t>(c)], 1) << c;
  // Sample 1: nothing stays, so the forecast is the one without the filter.
  const auto plain = detail::select_modes(out, 2, o);
  EXPECT_TRUE(torch::equal(sel.trajectories[1], plain.trajectories[1]));
  EXPECT_TRUE(torch::allclose(sel.confidences[1], plain.confidences[1]));
  // Nothing rejected among the chosen: the filter changes nothing and sees only them.
  std::fill(calls.begin(), calls.end(), 0);
  const detail::CandidateFilter all = [&](int64_t b, const float* xy, int64_t) {
    ++calls[static_cast<std::size_t>(b * 4 + static_cast<int64_t>(xy[2 * 59] / 10))];
    return true;
  };
  const auto same = detail::select_modes(out, 2, o, &all);
  EXPECT_TRUE(torch::equal(same.trajectories, plain.trajectories));
  EXPECT_EQ(std::accumulate(calls.begin(), calls.end(), 0), 4);
}

TEST(LgtDecoder, TheModeSelectionIsSavedAndOlderCheckpointsGetTheDefault) {
  LgtModelOptions o;
  o.mode_select = "paths";
  o.mode_miss_cost_m = 3.5;
  auto j = nlohmann::json::parse(to_json_string(o));
  EXPECT_EQ(model_options_from_json(j.dump()).mode_select, "paths");
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_miss_cost_m, 3.5);
  j.erase("mode_select");  // a checkpoint written before the option
  j.erase("mode_miss_cost_m");
  EXPECT_EQ(model_options_from_json(j.dump()).mode_select, "medoids");
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_miss_cost_m, 8.0);
  j["mode_select"] = "nearest";
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
  j["mode_select"] = "medoids";
  j["mode_miss_cost_m"] = -1.0;
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
}

TEST(LgtDecoder, ThePathsFirstThresholdIsSavedAndDefaultsForOlderCheckpoints) {
  LgtModelOptions o;
  o.mode_path_min_p = 0.3;
  auto j = nlohmann::json::parse(to_json_string(o));
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_path_min_p, 0.3);
  j.erase("mode_path_min_p");  // a checkpoint written before the option
  EXPECT_DOUBLE_EQ(model_options_from_json(j.dump()).mode_path_min_p,
                   LgtModelOptions{}.mode_path_min_p);
  j["mode_path_min_p"] = -1.0;
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
}

TEST(LgtDecoder, PathSamplingIsSavedAndOlderCheckpointsSampledUniformly) {
  LgtModelOptions o;
  EXPECT_EQ(o.path_sampling, "uniform");
  o.path_sampling = "near";
  auto j = nlohmann::json::parse(to_json_string(o));
  EXPECT_EQ(model_options_from_json(j.dump()).path_sampling, "near");
  j.erase("path_sampling");  // a checkpoint written before the option
  EXPECT_EQ(model_options_from_json(j.dump()).path_sampling, "uniform");
  j["path_sampling"] = "dense";
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
}

// Inputs added after the first lane-decoder checkpoints: saved, and off for a checkpoint
// written before the option. New models read the turn signals, the traffic ahead only
// when asked.
TEST(LgtDecoder, LaterInputsAreSavedAndOlderCheckpointsDidNotReadThem) {
  using Field = bool LgtModelOptions::*;
  for (const auto& [name, field, by_default] :
       {std::tuple<const char*, Field, bool>{"turn_signals", &LgtModelOptions::turn_signals, true},
        {"traffic_ahead", &LgtModelOptions::traffic_ahead, false},
        {"junction_priority", &LgtModelOptions::junction_priority, false}}) {
    LgtModelOptions o;
    EXPECT_EQ(o.*field, by_default) << name;
    o.*field = true;
    auto j = nlohmann::json::parse(to_json_string(o));
    EXPECT_TRUE(model_options_from_json(j.dump()).*field) << name;
    j.erase(name);
    EXPECT_FALSE(model_options_from_json(j.dump()).*field) << name;
  }
}

// The blinkers reach the confidences of a model that reads them and nothing of one that
// does not (its path encoder keeps the older checkpoints' input size).
TEST(LgtDecoder, OnlyAModelThatReadsTurnSignalsSeesThem) {
  auto o = small_options();
  const auto s = scenes();
  const auto blinking = with_path_info(s, [](float* info) { info[PathInfo::kBlinkRight] = 1.0f; });
  for (const bool reads : {true, false}) {
    o.turn_signals = reads;
    torch::manual_seed(0);
    LgtModel m(o);
    const auto diff =
        (confidences(m, batch_of(blinking, o)) - confidences(m, batch_of(s, o))).abs().max();
    if (reads) {
      EXPECT_GT(diff.item<double>(), 1e-5);
    } else {
      EXPECT_EQ(diff.item<double>(), 0.0);
    }
  }
}

// A queue on every path reaches the confidences of a model that reads the traffic ahead.
// A model without the input, widened for it, forecasts exactly as before (queue or not)
// until training moves its new weights, and then it sees the queue.
TEST(LgtDecoder, AModelWidenedForTheTrafficAheadStartsWhereItWas) {
  auto o = small_options();
  const auto s = scenes();
  const auto queued = with_path_info(s, [](float* info) {
    info[PathInfo::kAheadFirst + 4] = 6.0f;  // six vehicles 80-160 m ahead ...
    info[PathInfo::kAheadFirst + 5] = 0.5f;  // ... the slowest nearly stopped
  });
  o.traffic_ahead = false;
  torch::manual_seed(0);
  LgtModel before(o);
  auto with = o;
  with.traffic_ahead = true;
  EXPECT_EQ((confidences(before, batch_of(queued, o)) - confidences(before, batch_of(s, o)))
                .abs()
                .max()
                .item<double>(),
            0.0);
  LgtModel wider = detail::with_traffic_ahead(before);
  ASSERT_TRUE(wider->options.traffic_ahead);
  EXPECT_EQ((confidences(wider, batch_of(queued, with)) - confidences(before, batch_of(s, o)))
                .abs()
                .max()
                .item<double>(),
            0.0);
  EXPECT_EQ(
      (run(wider, batch_of(queued, with)) - run(before, batch_of(s, o))).abs().max().item<double>(),
      0.0);
  {
    torch::NoGradGuard g;
    wider->named_parameters()["path_encoder.fc1.weight"].normal_();  // "trained"
  }
  EXPECT_GT((confidences(wider, batch_of(queued, with)) - confidences(wider, batch_of(s, with)))
                .abs()
                .max()
                .item<double>(),
            1e-5);
  EXPECT_THROW(detail::with_traffic_ahead(wider), c10::Error);  // it reads it already
}

// The same for the junction priority: a give-way 20 m ahead on every path changes nothing
// until the new weights move, and then it reaches the confidences. Traffic ahead cannot be
// added after it (its inputs come first).
TEST(LgtDecoder, AModelWidenedForTheJunctionPriorityStartsWhereItWas) {
  auto o = small_options();
  const auto s = scenes();
  const auto yielding = with_path_info(s, [](float* info) { info[PathInfo::kYieldM] = 20.0f; });
  torch::manual_seed(0);
  LgtModel before(o);
  LgtModel wider = detail::with_junction_priority(before);
  ASSERT_TRUE(wider->options.junction_priority);
  const auto with = wider->options;
  EXPECT_EQ((run(wider, batch_of(yielding, with)) - run(before, batch_of(s, o)))
                .abs()
                .max()
                .item<double>(),
            0.0);
  EXPECT_EQ((confidences(wider, batch_of(yielding, with)) - confidences(before, batch_of(s, o)))
                .abs()
                .max()
                .item<double>(),
            0.0);
  {
    torch::NoGradGuard g;
    wider->named_parameters()["path_encoder.fc1.weight"].normal_();  // "trained"
  }
  EXPECT_GT((confidences(wider, batch_of(yielding, with)) - confidences(wider, batch_of(s, with)))
                .abs()
                .max()
                .item<double>(),
            1e-5);
  EXPECT_THROW(detail::with_junction_priority(wider), c10::Error);  // it reads it already
  EXPECT_THROW(detail::with_traffic_ahead(wider), c10::Error);
}

// A model given twice the profiles keeps its own candidates; each new one is a
// twin of one of them, on the same path, with the same confidence, and ends elsewhere along
// it (its acceleration knots nudged). More profiles than before only.
TEST(LgtDecoder, AModelGivenMoreProfilesKeepsItsOwnAndAddsTwinsApart) {
  const auto o = small_options();
  const auto s = scenes();
  torch::manual_seed(0);
  LgtModel before(o);
  const int J = o.path_profiles;
  LgtModel wider = detail::with_more_profiles(before, 2 * J);
  ASSERT_EQ(wider->options.path_profiles, 2 * J);
  torch::NoGradGuard g;
  before->eval();
  wider->eval();
  const auto a = before->forward(batch_of(s, o));
  const auto b = wider->forward(batch_of(s, wider->options));
  const int64_t B = a.trajectories.size(0), M = a.trajectories.size(1) / J;
  const auto ta = a.trajectories.view({B, M, J, 60, 2});
  const auto tb = b.trajectories.view({B, M, 2 * J, 60, 2});
  const auto ca = a.confidences.view({B, M, J}), cb = b.confidences.view({B, M, 2 * J});
  // (A wider output layer may round its sums differently: float32 noise only.)
  EXPECT_LT((tb.slice(2, 0, J) - ta).abs().max().item<double>(), 1e-4);
  EXPECT_LT((cb.slice(2, 0, J) - ca).abs().max().item<double>(), 1e-5);
  EXPECT_LT((cb.slice(2, J, 2 * J) - ca).abs().max().item<double>(), 1e-5);
  // The twins of valid candidates end apart from the candidate they copy, by less than a
  // few metres.
  const auto valid = a.mode_valid.view({B, M, J});
  const auto gap = (tb.slice(2, J, 2 * J).select(3, 59) - ta.select(3, 59)).norm(2, -1);
  const auto g_valid = gap.masked_select(valid);
  EXPECT_GT(g_valid.min().item<double>(), 1e-3);
  EXPECT_LT(g_valid.max().item<double>(), 10.0);
  EXPECT_THROW(detail::with_more_profiles(wider, J), c10::Error);
}

// One target driving along +x at `speed` for the whole history (so it kept its speed),
// of class `cls`, with one path: one_path(0, 0) at `limit` m/s and `info`.
detail::LgtBatch rule_batch(double speed, double limit, const torch::Tensor& info,
                            lgt::core::AgentClass cls = lgt::core::AgentClass::kCar) {
  detail::LgtBatch b;
  b.agents = torch::zeros({1, 1, 50, kAgentFeatures});
  auto a = b.agents.accessor<float, 4>();
  for (int t = 0; t < 50; ++t) {
    a[0][0][t][AgentFeature::kX] = static_cast<float>(speed * 0.1 * (t - 49));
    a[0][0][t][AgentFeature::kObserved] = 1.0f;
    a[0][0][t][AgentFeature::kType] = static_cast<float>(static_cast<int>(cls));
    a[0][0][t][AgentFeature::kVx] = static_cast<float>(speed);
  }
  b.paths = one_path(0.0, 0.0);
  b.paths.select(-1, PathFeature::kSpeedLimit).fill_(static_cast<float>(limit));
  b.path_info = info;
  b.path_mask = torch::ones({1, 1}, torch::kBool);
  return b;
}

// Distance driven [R] by each rule variant over the 6 s.
torch::Tensor rule_distance(const detail::LgtBatch& b, const LgtModelOptions& o) {
  return detail::rule_speeds(b, o).select(0, 0).select(0, 0).sum(-1) * 0.1;
}

TEST(LgtRule, ACarAcceleratesAtSumosMeanRateToItsOwnFactorOfTheLimit) {
  LgtModelOptions o;
  o.rule_profiles = 3;
  // Cruising at 11 m/s on a 10 m/s road (its factor 1.1) with nothing ahead: variants 0
  // and 2 hold 11 m/s (variant 1, the factor 1, slows to the limit).
  auto d = rule_distance(rule_batch(11.0, 10.0, lane_info(0.0, 0.0)), o);
  EXPECT_NEAR(d[0].item<double>(), 66.0, 1e-3);
  EXPECT_NEAR(d[2].item<double>(), 66.0, 1e-3);
  EXPECT_LT(d[1].item<double>(), 66.0 - 5.0);
  // At 4 m/s on a 14 m/s road (not near the limit: the factor 1): 2.6 x 0.75 m/s^2 until
  // 14 m/s, v(t_k) = min(4 + 0.195 k, 14); variant 2 holds 4 m/s.
  double expect = 0.0;
  for (int k = 1; k <= 60; ++k) expect += 0.1 * std::min(4.0 + 0.195 * k, 14.0);
  d = rule_distance(rule_batch(4.0, 14.0, lane_info(0.0, 0.0)), o);
  EXPECT_NEAR(d[0].item<double>(), expect, 1e-2);
  EXPECT_NEAR(d[1].item<double>(), d[0].item<double>(), 1e-4);
  EXPECT_NEAR(d[2].item<double>(), 24.0, 1e-3);
  // A truck accelerates at half the rate (1.3): 4 + 0.0975 k stays below 14.
  d = rule_distance(rule_batch(4.0, 14.0, lane_info(0.0, 0.0), lgt::core::AgentClass::kTruck), o);
  EXPECT_NEAR(d[0].item<double>(), 24.0 + 0.00975 * 1830.0, 1e-2);
}

TEST(LgtRule, ItBrakesForASlowerLimitAheadAndStopsAtARedLight) {
  LgtModelOptions o;
  o.rule_profiles = 3;
  // 14 m/s on a 14 m/s road that drops to 5 m/s from 60 m on: never faster than the
  // braking curve v^2 <= 25 + 2 x 4.5 x d before it, about 5 m/s on the slow stretch.
  auto b = rule_batch(14.0, 14.0, lane_info(0.0, 0.0));
  b.paths.select(-1, PathFeature::kSpeedLimit).slice(2, 30).fill_(5.0f);
  auto v = detail::rule_speeds(b, o).select(0, 0).select(0, 0);  // [R, H]
  for (int r = 0; r < 3; ++r) {
    double s = 0.0;
    for (int t = 0; t < 60; ++t) {
      const double vt = v[r][t].item<double>();
      const double room = 60.0 - s;
      if (room > 0) {
        EXPECT_LE(vt * vt, 25.0 + 9.0 * room + 1e-2) << r << " " << t;
      }
      if (s >= 62.0) {
        EXPECT_LE(vt, 5.5) << r << " " << t;
      }
      s += 0.1 * vt;
    }
    EXPECT_GT(s, 62.0);                        // and it drives on
    EXPECT_LT(v[r][59].item<double>(), 5.25);  // it holds the speed it has at the point
  }
  // A red light 40 m ahead: it stops about 1 m short of it (a 0.1 s step may overshoot
  // by centimetres), and stays.
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kStopM] = 40.0f;
  info[0][0][PathInfo::kStop] = 1.0f;
  const auto d = rule_distance(rule_batch(12.0, 14.0, info), o);
  for (int r = 0; r < 3; ++r) {
    EXPECT_LE(d[r].item<double>(), 39.1);
    EXPECT_GT(d[r].item<double>(), 37.0);
  }
  // An amber light it cannot stop for (12^2 / 9 = 16 m > 10 m): it drives through.
  info[0][0][PathInfo::kStopM] = 10.0f;
  info[0][0][PathInfo::kStop] = 0.5f;
  EXPECT_GT(rule_distance(rule_batch(12.0, 14.0, info), o)[0].item<double>(), 60.0);
}

TEST(LgtRule, ItStopsBehindALeaderThatMustWaitAtTheRedLightToo) {
  LgtModelOptions o;
  o.rule_profiles = 3;
  // A red light 40 m ahead and a leader at 20 m driving at the target's 10 m/s: the leader
  // waits at the light (its front 1 m before it), so the target's front stops the minimum
  // gap behind the 5 m leader, 40 - 1 - 5 - 2.5 = 31.5 m on, not 1 m before the light.
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kStopM] = 40.0f;
  info[0][0][PathInfo::kStop] = 1.0f;
  info[0][0][PathInfo::kLeaderM] = 20.0f;
  info[0][0][PathInfo::kLeaderSpeed] = 10.0f;
  auto d = rule_distance(rule_batch(10.0, 14.0, info), o);
  for (int r = 0; r < 3; ++r) {
    EXPECT_LE(d[r].item<double>(), 31.6) << r;
    EXPECT_GT(d[r].item<double>(), 30.0) << r;
  }
  // A leader already at the light (its centre within 1 + 2.5 m of it) is past the stop it
  // would wait at: the target stops 1 m before the light, as with no leader.
  info[0][0][PathInfo::kLeaderM] = 37.0f;
  d = rule_distance(rule_batch(10.0, 14.0, info), o);
  for (int r = 0; r < 3; ++r) EXPECT_GT(d[r].item<double>(), 38.0) << r;
  // An amber light does not hold the leader (it may be too close to stop): no queue.
  info[0][0][PathInfo::kLeaderM] = 20.0f;
  info[0][0][PathInfo::kStop] = 0.5f;
  d = rule_distance(rule_batch(10.0, 14.0, info), o);
  for (int r = 0; r < 3; ++r) EXPECT_GT(d[r].item<double>(), 38.0) << r;
}

TEST(LgtRule, TheFourthVariantGivesWayWhereThePathMustAndOnlyIfItCanStop) {
  LgtModelOptions o;
  o.rule_profiles = 4;
  // A give-way junction lane 40 m ahead: variant 3 stops about 1 m before it, the others
  // drive on at 12 m/s.
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kYieldM] = 40.0f;
  auto d = rule_distance(rule_batch(12.0, 14.0, info), o);
  EXPECT_LE(d[3].item<double>(), 39.1);
  EXPECT_GT(d[3].item<double>(), 37.0);
  for (int r = 0; r < 3; ++r) EXPECT_GT(d[r].item<double>(), 60.0) << r;
  // 10 m ahead at 12 m/s it cannot stop (16 m): it drives on like variant 0.
  info[0][0][PathInfo::kYieldM] = 10.0f;
  d = rule_distance(rule_batch(12.0, 14.0, info), o);
  EXPECT_NEAR(d[3].item<double>(), d[0].item<double>(), 1e-6);
  // No give-way ahead (yield_m = the path's length): the same as variant 0.
  info[0][0][PathInfo::kYieldM] = 300.0f;
  d = rule_distance(rule_batch(12.0, 14.0, info), o);
  EXPECT_NEAR(d[3].item<double>(), d[0].item<double>(), 1e-6);
}

TEST(LgtRule, ItKeepsASafeGapBehindTheLeaderAndAnInvalidPathGetsNothing) {
  LgtModelOptions o;
  o.rule_profiles = 3;
  // A stopped leader 30 m ahead (centre to centre) of a 5 m car at 10 m/s: Krauss's safe
  // speed slows it to a crawl at least the minimum gap (2.5 m) behind the leader's back.
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kLeaderM] = 30.0f;
  info[0][0][PathInfo::kLeaderSpeed] = 0.0f;
  info[0][0][PathInfo::kLengthM] = 5.0f;
  const auto v = detail::rule_speeds(rule_batch(10.0, 14.0, info), o).select(0, 0).select(0, 0);
  const auto d = v.sum(-1) * 0.1;
  for (int r = 0; r < 3; ++r) {
    EXPECT_LE(d[r].item<double>(), 30.0 - 2.5 - 2.5 - 2.5 + 1e-3);
    EXPECT_LT(v[r][59].item<double>(), 0.5);
  }
  // A leader at the same speed far enough ahead: no braking.
  info[0][0][PathInfo::kLeaderSpeed] = 10.0f;
  info[0][0][PathInfo::kLeaderM] = 60.0f;
  EXPECT_NEAR(rule_distance(rule_batch(10.0, 10.0, info), o)[0].item<double>(), 60.0, 1e-3);
  auto b = rule_batch(10.0, 10.0, lane_info(0.0, 0.0));
  b.path_mask.fill_(false);
  EXPECT_EQ(detail::rule_speeds(b, o).abs().max().item<double>(), 0.0);
}

// rule_batch with a second agent, the leader, at `at` m on the path (its box centre), that
// drove at `then` m/s a second ago and drives at `now` (its speed changed evenly).
detail::LgtBatch with_leader(detail::LgtBatch b, double at, double then, double now) {
  const auto target = b.agents;
  b.agents = torch::zeros({1, 2, 50, kAgentFeatures});
  b.agents.slice(1, 0, 1).copy_(target);
  auto a = b.agents.accessor<float, 4>();
  for (int t = 39; t < 50; ++t) {
    const double back = 0.1 * (49 - t);  // seconds before t = 0
    const double v = now - (now - then) * back;
    a[0][1][t][AgentFeature::kX] = static_cast<float>(at - 0.5 * (now + v) * back);
    a[0][1][t][AgentFeature::kObserved] = 1.0f;
    a[0][1][t][AgentFeature::kVx] = static_cast<float>(v);
  }
  b.path_info[0][0][PathInfo::kLeaderM] = static_cast<float>(at);
  b.path_info[0][0][PathInfo::kLeaderSpeed] = static_cast<float>(now);
  return b;
}

TEST(LgtRule, WithTheLeadersTrendItStopsBehindABrakingLeaderAndFollowsOneThatGoes) {
  LgtModelOptions o;
  o.rule_profiles = 3;
  auto info = lane_info(0.0, 0.0);
  info[0][0][PathInfo::kLengthM] = 5.0f;
  // A leader 30 m ahead braking from 10 to 8 m/s over the last second (-2 m/s^2): with its
  // trend it stops after 4 s, at 30 + 0.1 (8 + 7.8 + ... + 0.2) = 46.4 m, and the 5 m car
  // at 10 m/s behind it closes up to the minimum gap (2.5 m) behind its back, 2.5 m
  // behind its centre, and no closer, slowing to a crawl (Krauss's safe speed with tau 1 s
  // is still about 1 m/s a metre short of the gap); kept at 8 m/s (the option off) the
  // leader lets it drive on.
  const auto braking = with_leader(rule_batch(10.0, 14.0, info), 30.0, 10.0, 8.0);
  EXPECT_TRUE(o.rule_leader_trend);  // the default
  o.rule_leader_trend = false;
  const auto kept = rule_distance(braking, o);
  o.rule_leader_trend = true;
  const auto v = detail::rule_speeds(braking, o).select(0, 0).select(0, 0);
  const auto d = v.sum(-1) * 0.1;
  for (int r = 0; r < 3; ++r) {
    EXPECT_LE(d[r].item<double>(), 46.4 - 2.5 - 2.5 - 2.5 + 1e-3) << r;
    EXPECT_GT(d[r].item<double>(), 46.4 - 2.5 - 2.5 - 2.5 - 3.0) << r;
    EXPECT_LT(v[r][59].item<double>(), 1.5) << r;
    EXPECT_GT(kept[r].item<double>(), 50.0) << r;
  }
  // A stopped car 10 m behind a leader that set off (0 -> 2 m/s in the last second) sets
  // off behind it; with the leader kept at 2 m/s it creeps.
  const auto going = with_leader(rule_batch(0.0, 14.0, info), 10.0, 0.0, 2.0);
  const auto follows = rule_distance(going, o);
  o.rule_leader_trend = false;
  const auto creeps = rule_distance(going, o);
  for (int r : {0, 1}) {
    EXPECT_GT(follows[r].item<double>(), creeps[r].item<double>() + 10.0) << r;
  }
  // No agent at the leader's point a second ago: its speed is kept, as without the option.
  auto unseen = braking;
  unseen.agents.select(1, 1).slice(0, 39, 40).select(-1, AgentFeature::kObserved).fill_(0.0f);
  const auto off = rule_distance(unseen, o);
  o.rule_leader_trend = true;
  EXPECT_LT((rule_distance(unseen, o) - off).abs().max().item<double>(), 1e-3);
}

TEST(LgtRule, TheLoopGivesTheTensorFormsBitsOnRandomScenes) {
  // rule_speeds runs the steps one path at a time; the TorchScript mirror runs the tensor
  // form (rule_speeds_reference). The same float operations in the same order: the same
  // bits, whatever the speeds, limits, lights, leaders, classes and lengths.
  LgtModelOptions o;
  o.rule_profiles = 4;
  o.rule_leader_trend = false;  // the leader at its speed first
  torch::manual_seed(11);
  const int64_t B = 40, M = 10, N = 150, T = 50;
  detail::LgtBatch b;
  b.agents = torch::zeros({B, 1, T, kAgentFeatures});
  b.agents.select(-1, AgentFeature::kObserved).fill_(1.0f);
  b.agents.select(-1, AgentFeature::kObserved).slice(0, 0, 5).slice(2, 0, 45).fill_(0.0f);
  b.agents.select(-1, AgentFeature::kVx).copy_(torch::rand({B, 1, 1}) * 35.0);
  b.agents.select(-1, AgentFeature::kVx).slice(0, 0, 20).slice(2, T - 1).mul_(1.01);
  b.agents.select(-1, AgentFeature::kType).copy_(torch::randint(0, 6, {B, 1, 1}));
  b.paths = torch::zeros({B, M, N, kPathFeatures});
  b.paths.select(-1, PathFeature::kSpeedLimit)
      .copy_(torch::randint(0, 4, {B, M, N / 30}).repeat_interleave(30, -1) * 11.0);
  b.path_info = torch::zeros({B, M, kPathInfo});
  auto info = [&](int f) { return b.path_info.select(-1, f); };
  info(PathInfo::kLengthM).copy_(torch::rand({B, 1}) * 18.0);
  info(PathInfo::kStopM).copy_(torch::rand({B, M}) * 300.0);
  info(PathInfo::kStop).copy_(torch::randint(0, 3, {B, M}) * 0.5);
  info(PathInfo::kLeaderM).copy_(torch::rand({B, M}) * 320.0);
  info(PathInfo::kLeaderSpeed).copy_(torch::rand({B, M}) * 30.0);
  info(PathInfo::kYieldM).copy_(torch::rand({B, M}) * 320.0);
  b.path_mask = torch::rand({B, M}) > 0.3;
  const auto fast = detail::rule_speeds(b, o), ref = detail::rule_speeds_reference(b, o);
  ASSERT_EQ(fast.sizes(), ref.sizes());
  EXPECT_TRUE(torch::equal(fast, ref)) << (fast - ref).abs().max().item<double>();
  EXPECT_GT(fast.abs().sum().item<double>(), 0.0);
  // With the leader's trend: the paths' points all lie at the origin, so three more agents
  // within 2 m of it, at random speeds now and a second ago, are the leaders of most paths.
  auto agents = torch::zeros({B, 4, T, kAgentFeatures});
  agents.slice(1, 0, 1).copy_(b.agents);
  auto others = agents.slice(1, 1);
  others.select(-1, AgentFeature::kObserved).fill_(1.0f);
  others.select(-1, AgentFeature::kObserved).slice(0, 0, 8).slice(2, 0, T - 5).fill_(0.0f);
  others.select(-1, AgentFeature::kX).copy_((torch::rand({B, 3, 1}) - 0.5) * 4.0);
  others.select(-1, AgentFeature::kY).copy_((torch::rand({B, 3, 1}) - 0.5) * 4.0);
  others.select(-1, AgentFeature::kVx).copy_(torch::rand({B, 3, T}) * 30.0);
  b.agents = agents;
  o.rule_leader_trend = true;
  const auto fast_t = detail::rule_speeds(b, o), ref_t = detail::rule_speeds_reference(b, o);
  EXPECT_TRUE(torch::equal(fast_t, ref_t)) << (fast_t - ref_t).abs().max().item<double>();
  EXPECT_FALSE(torch::equal(fast_t, fast));  // the trend changed something
}

TEST(LgtRule, AModelGivenRuleProfilesKeepsItsOwnAndGivesThemATenthOfEachPath) {
  const auto o = small_options();
  const auto s = scenes();
  torch::manual_seed(0);
  LgtModel before(o);
  LgtModel wider = detail::with_rule_profiles(before, 3);
  ASSERT_EQ(wider->options.rule_profiles, 3);
  torch::NoGradGuard g;
  before->eval();
  wider->eval();
  const auto a = before->forward(batch_of(s, o));
  const auto b = wider->forward(batch_of(s, wider->options));
  const int J = o.path_profiles;
  const int64_t B = a.trajectories.size(0), M = a.trajectories.size(1) / J;
  ASSERT_EQ(b.trajectories.size(1), M * (J + 3));
  const auto ta = a.trajectories.view({B, M, J, 60, 2});
  const auto tb = b.trajectories.view({B, M, J + 3, 60, 2});
  EXPECT_LT((tb.slice(2, 0, J) - ta).abs().max().item<double>(), 1e-5);
  // Per valid path: the three rule candidates hold a tenth of the path's own probability.
  const auto pa = torch::softmax(a.confidences, -1).view({B, M, J});
  const auto pb = torch::softmax(b.confidences, -1).view({B, M, J + 3});
  const auto valid = a.mode_valid.view({B, M, J}).select(2, 0);
  const auto own = pb.slice(2, 0, J).sum(-1), rule = pb.slice(2, J).sum(-1);
  EXPECT_LT((rule - 0.1 * own).abs().masked_select(valid).max().item<double>(), 1e-5);
  EXPECT_LT((own * 1.1 - pa.sum(-1)).abs().masked_select(valid).max().item<double>(), 1e-5);
  // The rule candidates start at the target and are drivable: no sideways jump, no
  // reversing along +x on these straight-ish scenes' paths.
  const auto start = tb.slice(2, J).select(3, 0).norm(2, -1);
  EXPECT_LT(start.masked_select(valid.unsqueeze(-1).expand({B, M, 3})).max().item<double>(), 3.0);
  EXPECT_THROW(detail::with_rule_profiles(wider, 3), c10::Error);
  // A fourth profile later: the three keep their candidates and confidences.
  LgtModel four = detail::with_rule_profiles(wider, 4);
  const auto c = four->forward(batch_of(s, four->options));
  const auto tc = c.trajectories.view({B, M, J + 4, 60, 2});
  EXPECT_LT((tc.slice(2, 0, J + 3) - tb).abs().max().item<double>(), 1e-5);
  const auto cb = b.confidences.view({B, M, J + 3}), cc = c.confidences.view({B, M, J + 4});
  EXPECT_LT((cc.slice(2, 0, J + 3) - cb)
                .abs()
                .masked_select(valid.unsqueeze(-1).expand({B, M, J + 3}))
                .max()
                .item<double>(),
            1e-5);
  // The option round-trips, and a checkpoint without it had none.
  auto j = nlohmann::json::parse(to_json_string(wider->options));
  EXPECT_EQ(model_options_from_json(j.dump()).rule_profiles, 3);
  j.erase("rule_profiles");
  EXPECT_EQ(model_options_from_json(j.dump()).rule_profiles, 0);
  j["rule_profiles"] = 5;
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
  // So does the leader's trend, and a checkpoint without it gets today's default (on).
  auto trend = wider->options;
  trend.rule_leader_trend = false;
  j = nlohmann::json::parse(to_json_string(trend));
  EXPECT_FALSE(model_options_from_json(j.dump()).rule_leader_trend);
  j.erase("rule_leader_trend");
  EXPECT_TRUE(model_options_from_json(j.dump()).rule_leader_trend);
}

// A 150-point path at 2 m with an 8 m stretch at 5 m/s (a right turn's junction lane) at
// 30-38 m and a red light at 60 m: evenly spread points (every ~21 m) see neither.
TEST(LgtDecoder, NearSamplingSeesAShortSlowStretchAndAStop) {
  detail::LgtBatch b;
  b.paths = torch::zeros({1, 1, 150, 4});
  for (int n = 0; n < 150; ++n) {
    b.paths[0][0][n][0] = 2.0 * n;
    b.paths[0][0][n][2] = n >= 15 && n <= 19 ? 5.0 : 14.0;
    b.paths[0][0][n][3] = n == 30 ? 1.0 : 0.0;
  }
  LgtModelOptions o;
  o.path_sampling = "uniform";
  const auto u = detail::sampled_path_points(b, o);
  EXPECT_FLOAT_EQ(u.select(-1, 2).min().item<float>(), 14.0f);
  EXPECT_FLOAT_EQ(u.select(-1, 3).max().item<float>(), 0.0f);
  o.path_sampling = "near";
  const auto s = detail::sampled_path_points(b, o);
  ASSERT_EQ(s.sizes(), torch::IntArrayRef({1, 1, 15, 4}));
  EXPECT_FLOAT_EQ(s.select(-1, 2).min().item<float>(), 5.0f);
  EXPECT_FLOAT_EQ(s.select(-1, 3).max().item<float>(), 1.0f);
  // Positions are the path's own points, denser near the vehicle, the last one its end.
  const auto x = s.select(-1, 0)[0][0];
  EXPECT_FLOAT_EQ(x[0].item<float>(), 0.0f);
  EXPECT_FLOAT_EQ(x[1].item<float>(), 2.0f);
  EXPECT_FLOAT_EQ(x[14].item<float>(), 298.0f);
  for (int k = 1; k < 15; ++k) EXPECT_GT(x[k].item<float>(), x[k - 1].item<float>());
  // Each of the 150 points lies in exactly one point's window: the slow stretch is seen by
  // the points around 30-38 m and by no point far from it.
  const auto lim = s.select(-1, 2)[0][0];
  int slow = 0;
  for (int k = 0; k < 15; ++k) slow += lim[k].item<float>() < 6.0f;
  EXPECT_GE(slow, 1);
  EXPECT_LE(slow, 2);
}

TEST(LgtDecoder, OldCheckpointOptionsMeanTheDirectHeader) {
  auto j = nlohmann::json::parse(to_json_string(LgtModelOptions{}));
  for (const char* f : {"decoder", "decoder_knots", "max_accel_mps2", "max_decel_mps2",
                        "max_lat_accel_mps2", "max_curvature_per_m"})
    j.erase(f);
  EXPECT_EQ(model_options_from_json(j.dump()).decoder, "direct");
  j["decoder"] = "spline";
  j["decoder_knots"] = 12;
  j["max_accel_mps2"] = j["max_decel_mps2"] = j["max_lat_accel_mps2"] = 1.0;
  j["max_curvature_per_m"] = 0.2;
  EXPECT_THROW(model_options_from_json(j.dump()), InputError);
}

class Checkpoints : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgt_ckpt_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  // A lane-decoder model of random weights (torch seed `seed`) saved as `name`; its path.
  std::string random_checkpoint(const std::string& name, int seed) const {
    const auto o = small_options();
    torch::manual_seed(seed);
    LgtModel m(o);
    detail::CheckpointMeta meta;
    meta.model = o;
    detail::save_checkpoint(path(name), m, nullptr, meta);
    return path(name);
  }
  // A road that is only one straight lane along y = 0 from x = -50 to 400, 3.2 m wide.
  static maps::LaneGraph straight_lane() {
    maps::LaneSegment lane;
    lane.id = 0;
    lane.sumo_lane = "e_0";
    lane.width_m = 3.2;
    for (int i = 0; i < 10; ++i) lane.centerline.emplace_back(-50.0 + 450.0 * i / 9.0, 0.0);
    lane.length_m = 450.0;
    return maps::LaneGraph({lane}, {}, false);
  }
  fs::path dir_;
};

TEST_F(Checkpoints, SaveThenLoadGivesIdenticalOutputs) {
  const auto o = small_options();
  LgtModel m(o);
  const auto b = batch_of(scenes(), o);
  detail::CheckpointMeta meta;
  meta.model = o;
  detail::save_checkpoint(path("a.pt"), m, nullptr, meta);
  auto loaded = detail::load_checkpoint(path("a.pt"));
  EXPECT_EQ(to_json_string(loaded.meta.model), to_json_string(o));
  EXPECT_TRUE(torch::equal(run(m, b), run(loaded.model, b)));
  // And through the public forecaster: probabilities sum to 1, modes sorted.
  LgtForecaster fc(path("a.pt"));
  const auto s = scenes();
  const auto f = fc.forecast({&s[0].features, &s[1].features});
  ASSERT_EQ(f.size(), 2u);
  double sum = 0;
  for (std::size_t k = 0; k < f[0].probabilities.size(); ++k) {
    sum += f[0].probabilities[k];
    if (k > 0) {
      EXPECT_LE(f[0].probabilities[k], f[0].probabilities[k - 1]);
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-5);
  EXPECT_EQ(f[0].modes.size(), 6u);
  EXPECT_EQ(f[0].modes[0].size(), 60u);
}

// The forecaster's road check: on a road that is only the target's own straight lane
// (3.2 m wide, so the left turn and the lane changes leave it), a model with random
// weights forecasts some modes off it; with the check, none of its modes leaves it, and
// the probabilities still sum to 1. A scene with no road check keeps its forecast.
TEST_F(Checkpoints, TheRoadCheckReplacesModesThatLeaveTheRoad) {
  ASSERT_EQ(small_options().decoder, "lane");
  random_checkpoint("road.pt", 3);
  const maps::LaneGraph graph = straight_lane();
  const sim::PlausibilityChecker road({}, &graph);
  const auto s = scenes();
  const std::vector<const SceneFeatures*> in = {&s[0].features, &s[1].features};
  const auto leaving = [&](const Forecast& f) {
    int n = 0;
    for (const auto& mode : f.modes) {
      n += road.leaves_road(Eigen::Vector2d::Zero(), mode, sim::VehicleBody{4.5, 0.0}) ? 1 : 0;
    }
    return n;
  };
  LgtForecaster fc(path("road.pt"));
  const auto plain = fc.forecast(in);
  const auto checked = fc.forecast(in, {&road, nullptr});
  ASSERT_EQ(checked.size(), 2u);
  EXPECT_GT(leaving(plain[0]), 0);
  EXPECT_EQ(leaving(checked[0]), 0);
  EXPECT_EQ(checked[0].modes.size(), 6u);
  double sum = 0.0;
  for (const double p : checked[0].probabilities) sum += p;
  EXPECT_NEAR(sum, 1.0, 1e-5);
  ASSERT_EQ(checked[1].modes.size(), plain[1].modes.size());
  for (std::size_t k = 0; k < plain[1].modes.size(); ++k) {
    EXPECT_EQ(checked[1].modes[k], plain[1].modes[k]);
    EXPECT_DOUBLE_EQ(checked[1].probabilities[k], plain[1].probabilities[k]);
  }
  // Kept when asked to, and a road check per scene or none.
  LgtPredictorOptions keep;
  keep.keep_off_road_modes = true;
  LgtForecaster kept(path("road.pt"), keep);
  EXPECT_EQ(leaving(kept.forecast(in, {&road, &road})[0]), leaving(plain[0]));
  EXPECT_THROW(fc.forecast(in, {&road}), Error);
}

// Two threads split a batch into two parts, each forecast on its own thread: the same
// forecasts as one thread (within float rounding: a scene's place in a batch changes the
// products' blocking), in the same order, each scene with its own road check (scenes
// alternate between a road that only the target's lane makes and none).
TEST_F(Checkpoints, TwoWorkersGiveOneThreadsForecastsInOrder) {
  random_checkpoint("w.pt", 5);
  const maps::LaneGraph graph = straight_lane();
  const sim::PlausibilityChecker road({}, &graph);
  const auto s = scenes();
  std::vector<const SceneFeatures*> in;
  std::vector<const sim::PlausibilityChecker*> roads;
  for (int i = 0; i < 20; ++i) {  // 10 scenes a worker, above the 8 a split needs
    in.push_back(&s[i % 2].features);
    roads.push_back(i % 4 < 2 ? &road : nullptr);
  }
  LgtPredictorOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = LgtForecaster(path("w.pt"), one).forecast(in, roads);
  const auto b = LgtForecaster(path("w.pt"), two).forecast(in, roads);
  ASSERT_EQ(a.size(), in.size());
  ASSERT_EQ(b.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    ASSERT_EQ(a[i].modes.size(), b[i].modes.size()) << i;
    for (std::size_t k = 0; k < a[i].modes.size(); ++k) {
      EXPECT_NEAR(a[i].probabilities[k], b[i].probabilities[k], 1e-5) << i << " " << k;
      for (std::size_t t = 0; t < a[i].modes[k].size(); ++t) {
        EXPECT_LT((a[i].modes[k][t] - b[i].modes[k][t]).norm(), 1e-3) << i << " " << k;
      }
    }
  }
  // The two scenes' forecasts differ, so the comparison above also checks the order; the
  // scenes with a road (i % 4 < 2) keep every mode on it, in both workers' parts.
  double apart = 0.0;
  for (std::size_t t = 0; t < a[0].modes[0].size(); ++t) {
    apart = std::max(apart, (a[0].modes[0][t] - a[1].modes[0][t]).norm());
  }
  EXPECT_GT(apart, 0.1);
  for (const auto* f : {&b[0], &b[1], &b[4], &b[17]}) {
    for (const auto& mode : f->modes) {
      EXPECT_FALSE(road.leaves_road(Eigen::Vector2d::Zero(), mode, sim::VehicleBody{4.5, 0.0}));
    }
  }
}

std::string expect_input_error(const std::string& p) {
  try {
    detail::load_checkpoint(p);
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception for " << p;
  return "";
}

// lgt calibrate's writer: the same weights and optimizer state, the temperature set, the
// forecasts' modes the same and their probabilities tempered; bad input refused.
TEST_F(Checkpoints, ATemperatureIsWrittenIntoACopyOfTheCheckpoint) {
  const auto o = small_options();
  LgtModel m(o);
  torch::optim::Adam adam(m->parameters(), torch::optim::AdamOptions(1e-3));
  const auto b = batch_of(scenes(), o);
  adam.zero_grad();
  m->train();
  m->forward(b).confidences.sum().backward();
  adam.step();
  detail::CheckpointMeta meta;
  meta.model = o;
  detail::save_checkpoint(path("a.pt"), m, &adam, meta);
  write_checkpoint_with_temperature(path("a.pt"), path("t.pt"), 0.7);
  auto before = detail::load_checkpoint(path("a.pt"));
  auto after = detail::load_checkpoint(path("t.pt"));
  EXPECT_DOUBLE_EQ(after.meta.model.mode_temperature, 0.7);
  auto same = after.meta.model;
  same.mode_temperature = o.mode_temperature;
  EXPECT_EQ(to_json_string(same), to_json_string(o));
  EXPECT_FALSE(before.optimizer_blob.empty());
  EXPECT_EQ(after.optimizer_blob, before.optimizer_blob);
  EXPECT_TRUE(torch::equal(run(before.model, b), run(after.model, b)));
  const auto s = scenes();
  const auto f0 = LgtForecaster(path("a.pt")).forecast({&s[0].features});
  const auto f1 = LgtForecaster(path("t.pt")).forecast({&s[0].features});
  ASSERT_EQ(f0[0].modes.size(), f1[0].modes.size());
  double sum = 0.0;
  for (const double p : f0[0].probabilities) sum += std::pow(p, 1.0 / 0.7);
  for (std::size_t k = 0; k < f0[0].modes.size(); ++k) {
    EXPECT_EQ(f0[0].modes[k], f1[0].modes[k]) << k;
    EXPECT_NEAR(f1[0].probabilities[k], std::pow(f0[0].probabilities[k], 1.0 / 0.7) / sum, 1e-5);
  }
  // In place, and again: the last one counts.
  write_checkpoint_with_temperature(path("t.pt"), path("t.pt"), 1.25);
  EXPECT_DOUBLE_EQ(detail::load_checkpoint(path("t.pt")).meta.model.mode_temperature, 1.25);
  EXPECT_THROW(write_checkpoint_with_temperature(path("a.pt"), path("u.pt"), 0.0), InputError);
  EXPECT_THROW(write_checkpoint_with_temperature(path("none.pt"), path("u.pt"), 1.0), InputError);
  EXPECT_FALSE(fs::exists(path("u.pt")));
}

TEST_F(Checkpoints, BrokenFilesGiveAClearInputError) {
  const auto o = small_options();
  LgtModel m(o);
  detail::CheckpointMeta meta;
  meta.model = o;
  detail::save_checkpoint(path("good.pt"), m, nullptr, meta);
  std::ifstream in(path("good.pt"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(path(name), std::ios::binary) << content;
    return path(name);
  };
  EXPECT_NE(expect_input_error(path("missing.pt")).find("cannot open"), std::string::npos);
  EXPECT_NE(expect_input_error(write("empty.pt", "")).find("bad magic"), std::string::npos);
  EXPECT_NE(
      expect_input_error(write("trunc.pt", bytes.substr(0, bytes.size() / 2))).find("truncated"),
      std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5a;
  EXPECT_NE(expect_input_error(write("flip.pt", flipped)).find("checksum"), std::string::npos);
  std::string version = bytes;
  version[8] = 99;
  EXPECT_NE(expect_input_error(write("ver.pt", version)).find("version"), std::string::npos);
  EXPECT_NE(expect_input_error(write("junk.pt", std::string(4096, 'x'))).find("bad magic"),
            std::string::npos);

  // Weights that do not fit the options the header declares.
  auto other = o;
  other.d_model = 64;
  detail::CheckpointMeta lie;
  lie.model = other;
  detail::save_checkpoint(path("mismatch.pt"), m, nullptr, lie);
  const auto msg = expect_input_error(path("mismatch.pt"));
  EXPECT_NE(msg.find("shape"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mismatch.pt"), std::string::npos) << msg;
  // The public entry point reports the same way.
  EXPECT_THROW(make_lgt_predictor(path("trunc.pt")), InputError);
}

}  // namespace
}  // namespace lgt::predictor
