// build_features: what the model is fed matches the lane graph and the scene.
#include "lgt/predictor/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"

namespace lgt::predictor {
namespace {

// Two 2-lane edges in a row, lanes cut into 2 pieces of 25 m, one junction lane linking
// ab_0 to bc_0 (ab_1 -> bc_1 directly). Driving +x, index 1 is the left lane.
//
//   ab_1[0] -> ab_1[1] ------------------> bc_1[0] -> bc_1[1]      y = 3.2
//   ab_0[0] -> ab_0[1] -> :b_0_0 (5 m) -> bc_0[0] -> bc_0[1]      y = 0
//   x: 0        25        50      55      55        80       105
std::string two_edge_net() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
  <location netOffset="0.00,0.00" convBoundary="0,0,105,10" projParameter="!"/>
  <edge id=":b_0" function="internal">
    <lane id=":b_0_0" index="0" speed="8.00" length="5.00" shape="50,0 55,0"/>
  </edge>
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="13.89" length="50.00" shape="0,0 50,0"/>
    <lane id="ab_1" index="1" speed="13.89" length="50.00" shape="0,3.2 50,3.2" changeRight="ignoring"/>
  </edge>
  <edge id="bc" from="b" to="c">
    <lane id="bc_0" index="0" speed="13.89" length="50.00" shape="55,0 105,0"/>
    <lane id="bc_1" index="1" speed="13.89" length="50.00" shape="55,3.2 105,3.2"/>
  </edge>
  <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0"/>
  <connection from=":b_0" to="bc" fromLane="0" toLane="0"/>
  <connection from="ab" to="bc" fromLane="1" toLane="1"/>
</net>
)";
}

maps::LaneGraph graph() {
  maps::LaneGraphOptions o;
  o.max_segment_length_m = 25.0;
  return maps::build_lane_graph_from_string(two_edge_net(), o, "two_edge_net");
}

sim::VehicleState vehicle(const std::string& id, double x, double y, double heading, double v) {
  sim::VehicleState s;
  s.id = id;
  s.center_m = {x, y};
  s.heading_rad = heading;
  s.velocity_mps = {v * std::cos(heading), v * std::sin(heading)};
  s.speed_mps = v;
  return s;
}

struct Scene {
  sim::SceneSnapshot snap;
  sim::History history{50};
};

// Two vehicles driving +x for `steps` steps (the target "t" from x = 10, "o" behind it on
// the left lane); "late" appears only for the last 5 steps.
Scene scene(int steps = 60) {
  Scene s;
  for (int k = 0; k < steps; ++k) {
    sim::SceneSnapshot snap;
    snap.time_s = 0.1 * k;
    snap.step = k;
    snap.vehicles.push_back(vehicle("t", 10.0 + 1.0 * k * 0.1 * 10, 0.0, 0.0, 10.0));
    snap.vehicles.push_back(vehicle("o", 5.0 + 0.8 * k, 3.2, 0.0, 8.0));
    if (k >= steps - 5) snap.vehicles.push_back(vehicle("late", 30.0, 3.2, 0.1, 3.0));
    s.history.push(snap);
    s.snap = snap;
  }
  return s;
}

TEST(Features, RelationAndSpdMatricesMatchTheLaneGraph) {
  const auto g = graph();
  const auto sc = scene();
  FeatureOptions fo;
  fo.lane_radius_m = 200.0;  // the whole net
  const auto f = build_features(sc.snap, sc.history, g, "t", fo);
  ASSERT_EQ(f.num_lanes, static_cast<int>(g.size()));
  const int L = f.num_lanes;
  const auto hops = g.hop_matrices(f.lane_ids);
  int succ_pairs = 0, lateral_pairs = 0;
  for (int i = 0; i < L; ++i) {
    for (int j = 0; j < L; ++j) {
      const auto rel = g.relation(f.lane_ids[i], f.lane_ids[j]);
      EXPECT_EQ(f.relation(1, i, j) > 0, maps::has(rel, maps::Relation::kSuccessor))
          << i << "," << j;
      EXPECT_EQ(f.relation(0, i, j) > 0, maps::has(rel, maps::Relation::kPredecessor));
      EXPECT_EQ(f.relation(2, i, j) > 0, maps::has(rel, maps::Relation::kLeft));
      EXPECT_EQ(f.relation(3, i, j) > 0, maps::has(rel, maps::Relation::kRight));
      succ_pairs += f.relation(1, i, j) > 0;
      // Reciprocal hop counts, pre = suc transposed.
      const int h = hops.suc(i, j);
      EXPECT_FLOAT_EQ(f.relation(5, i, j), h > 0 ? 1.0f / h : 0.0f);
      EXPECT_FLOAT_EQ(f.relation(4, j, i), f.relation(5, i, j));
      // The lateral type is set exactly for left / right neighbours, with the graph's mark.
      const auto& si = g.segment(f.lane_ids[i]);
      const bool lateral =
          maps::has(rel, maps::Relation::kLeft) || maps::has(rel, maps::Relation::kRight);
      EXPECT_EQ(f.lateral[std::size_t(i) * L + j] >= 0, lateral);
      if (lateral) {
        ++lateral_pairs;
        const auto mark = si.left == f.lane_ids[j] ? si.left_mark : si.right_mark;
        EXPECT_EQ(f.lateral[std::size_t(i) * L + j], static_cast<int>(mark));
      }
      // 1/d for connected pairs, with d the centre distance floored at 1 m.
      if (f.relation(1, i, j) > 0) {
        const auto& sj = g.segment(f.lane_ids[j]);
        Eigen::Vector2d ci = Eigen::Vector2d::Zero(), cj = Eigen::Vector2d::Zero();
        for (const auto& p : si.centerline) ci += p / si.centerline.size();
        for (const auto& p : sj.centerline) cj += p / sj.centerline.size();
        EXPECT_NEAR(f.relation(1, i, j), 1.0 / std::max(1.0, (ci - cj).norm()), 0.02);
      }
    }
  }
  EXPECT_EQ(succ_pairs, 7);  // 3 along ab_0 -> :b_0_0 -> bc_0, 1 + 1 + 1 along lane 1 ... see net
  EXPECT_EQ(lateral_pairs, 8);  // 4 pieces x 2 directions
}

TEST(Features, AgentsAreInTheTargetFrameAndPadded) {
  const auto g = graph();
  const auto sc = scene();
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(f.num_agents, 3);
  ASSERT_EQ(f.history_steps, 50);
  // Target at t = 0 is the origin, heading 0, velocity along +x.
  EXPECT_FLOAT_EQ(f.agent(0, 49, AgentFeature::kX), 0.0f);
  EXPECT_FLOAT_EQ(f.agent(0, 49, AgentFeature::kY), 0.0f);
  EXPECT_FLOAT_EQ(f.agent(0, 49, AgentFeature::kObserved), 1.0f);
  EXPECT_FLOAT_EQ(f.agent(0, 49, AgentFeature::kCategory), 3.0f);  // full history
  EXPECT_NEAR(f.agent(0, 49, AgentFeature::kVx), 10.0f, 1e-4);
  // 1 m per step: the oldest kept step (49 steps back) is 49 m behind.
  EXPECT_NEAR(f.agent(0, 0, AgentFeature::kX), -49.0f, 1e-4);
  // Nearest neighbour first: "o" (16.8 m away) then "late" (39 m).
  EXPECT_NEAR(f.agent(1, 49, AgentFeature::kX), 52.2f - 69.0f, 1e-3);
  EXPECT_NEAR(f.agent(1, 49, AgentFeature::kY), 3.2f, 1e-4);
  // "late" was seen for 5 steps: earlier steps are padding (all zero), category 0.
  EXPECT_FLOAT_EQ(f.agent(2, 44, AgentFeature::kObserved), 0.0f);
  EXPECT_FLOAT_EQ(f.agent(2, 44, AgentFeature::kX), 0.0f);
  EXPECT_FLOAT_EQ(f.agent(2, 45, AgentFeature::kObserved), 1.0f);
  EXPECT_FLOAT_EQ(f.agent(2, 49, AgentFeature::kCategory), 0.0f);
  EXPECT_NEAR(f.agent(2, 49, AgentFeature::kHeading), 0.1f, 1e-5);  // relative heading
}

// The target on ab_0 at x = 20, 0.3 m left of its centerline, with its lane position.
void put_target_on_ab0(Scene& sc) {
  for (auto& v : sc.snap.vehicles) {
    if (v.id != "t") continue;
    v.center_m = {20.0, 0.3};
    v.lane_id = "ab_0";
    v.lane_pos_m = 22.5;
    v.length_m = 5.0;
  }
}

TEST(Features, CandidatePathsFollowTheLanesFromTheTarget) {
  const auto g = graph();
  auto sc = scene();
  // The target on ab_0, its centre at x = 20 (front bumper 2.5 m ahead), 0.3 m left of
  // the centerline: its paths run through the junction lane and on along bc.
  put_target_on_ab0(sc);
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(f.num_paths, 2);  // its own lane, and the left neighbour ab_1 (lane change)
  ASSERT_EQ(f.path_points, 150);
  EXPECT_EQ(f.path_info[PathInfo::kKind], static_cast<float>(PathKind::kOwnLane));
  EXPECT_EQ(f.path_info[kPathInfo], static_cast<float>(PathKind::kLeftLane));
  // Offsets from the paths' first points: 0.3 m left of ab_0, 2.9 m right of ab_1.
  EXPECT_NEAR(f.path_info[PathInfo::kOffset], 0.3, 1e-3);
  EXPECT_NEAR(f.path_info[kPathInfo + PathInfo::kOffset], -2.9, 1e-3);
  EXPECT_FLOAT_EQ(f.path_info[PathInfo::kPrior], 1.0f);  // no fork
  // The own path's junction lane has no neighbour: 1.1 m of room on either side.
  EXPECT_NEAR(f.path_info[PathInfo::kRoomLeft], 1.6 - 0.5, 1e-4);
  EXPECT_NEAR(f.path_info[PathInfo::kRoomRight], 1.6 - 0.5, 1e-4);
  // Target frame: the own path starts under the target and runs along +x, 2 m per point,
  // with the lanes' speed limits (the junction lane's 8 m/s from x = 50 to 55).
  EXPECT_NEAR(f.path(0, 0, PathFeature::kX), 0.0, 1e-3);
  EXPECT_NEAR(f.path(0, 0, PathFeature::kY), -0.3, 1e-3);
  EXPECT_NEAR(f.path(0, 10, PathFeature::kX), 20.0, 0.05);
  EXPECT_NEAR(f.path(0, 10, PathFeature::kY), -0.3, 1e-3);
  EXPECT_NEAR(f.path(0, 5, PathFeature::kSpeedLimit), 13.89, 1e-3);
  EXPECT_NEAR(f.path(0, 16, PathFeature::kSpeedLimit), 8.0, 1e-3);  // x = 52
  EXPECT_NEAR(f.path(1, 10, PathFeature::kY), 2.9, 1e-3);
  // Beyond the known lanes the paths go straight on, and each carries where its lanes end
  // with nothing to go on to: bc ends the network at x = 105, 85 m on.
  EXPECT_NEAR(f.path(0, 149, PathFeature::kX), 298.0, 0.5);
  EXPECT_NEAR(f.path(0, 149, PathFeature::kY), -0.3, 1e-3);
  EXPECT_NEAR(f.path_info[PathInfo::kEndM], 85.0, 0.1);
  EXPECT_NEAR(f.path_info[kPathInfo + PathInfo::kEndM], 85.0, 0.1);
  // Without a lane (an unknown id): one straight path along the heading.
  for (auto& v : sc.snap.vehicles) v.lane_id = v.id == "t" ? "nowhere_0" : v.lane_id;
  const auto lost = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(lost.num_paths, 1);
  EXPECT_EQ(lost.path_info[PathInfo::kKind], static_cast<float>(PathKind::kStraight));
  EXPECT_EQ(lost.path_info[PathInfo::kEndM], kNoEndM);
  EXPECT_NEAR(lost.path(0, 3, PathFeature::kX), 6.0, 1e-4);
  EXPECT_NEAR(lost.path(0, 3, PathFeature::kY), 0.0, 1e-4);
  // And none when the options ask for none.
  FeatureOptions none;
  none.max_paths = 0;
  EXPECT_EQ(build_features(sc.snap, sc.history, g, "t", none).num_paths, 0);
}

// The junction lane :b_0_0 entered by a minor link: the own path gives way there, 30 m
// ahead of the target's centre (x = 20 -> 50); the left lane's path, which joins bc
// without a junction lane, has none (its length, 300 m). A major link: none either.
TEST(Features, EveryPathCarriesTheDistanceToWhereItGivesWay) {
  maps::LaneGraphOptions o;
  o.max_segment_length_m = 25.0;
  std::string net = two_edge_net();
  const std::string major = R"(via=":b_0_0"/>)";
  const auto at = net.find(major);
  ASSERT_NE(at, std::string::npos);
  net.replace(at, major.size(), R"(via=":b_0_0" state="m"/>)");
  const auto g = maps::build_lane_graph_from_string(net, o, "minor_net");
  auto sc = scene();
  put_target_on_ab0(sc);
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(f.num_paths, 2);
  EXPECT_NEAR(f.path_info[PathInfo::kYieldM], 30.0, 1e-3);
  EXPECT_FLOAT_EQ(f.path_info[kPathInfo + PathInfo::kYieldM], 300.0f);
  const auto plain = build_features(sc.snap, sc.history, graph(), "t");
  EXPECT_FLOAT_EQ(plain.path_info[PathInfo::kYieldM], 300.0f);
  // On the junction lane itself: 0.
  for (auto& v : sc.snap.vehicles) {
    if (v.id != "t") continue;
    v.lane_id = ":b_0_0";
    v.lane_pos_m = 4.0;
    v.center_m = {52.5, 0.0};
    v.length_m = 3.0;
  }
  EXPECT_FLOAT_EQ(build_features(sc.snap, sc.history, g, "t").path_info[PathInfo::kYieldM], 0.0f);
}

TEST(Features, EveryPathCarriesTheTargetsTurnSignals) {
  const auto g = graph();
  auto sc = scene();
  put_target_on_ab0(sc);
  const auto blinkers = [&](std::uint8_t on) {
    for (auto& v : sc.snap.vehicles) v.blinkers = v.id == "t" ? on : sim::kRightBlinker;
    const auto f = build_features(sc.snap, sc.history, g, "t");
    std::vector<std::pair<float, float>> out;
    for (int m = 0; m < f.num_paths; ++m) {
      out.emplace_back(f.path_info[m * kPathInfo + PathInfo::kBlinkLeft],
                       f.path_info[m * kPathInfo + PathInfo::kBlinkRight]);
    }
    return out;
  };
  using P = std::vector<std::pair<float, float>>;
  // The target's own signals only (the neighbours' right blinkers are not its).
  EXPECT_EQ(blinkers(0), (P{{0.f, 0.f}, {0.f, 0.f}}));
  EXPECT_EQ(blinkers(sim::kLeftBlinker), (P{{1.f, 0.f}, {1.f, 0.f}}));
  EXPECT_EQ(blinkers(sim::kRightBlinker), (P{{0.f, 1.f}, {0.f, 1.f}}));
  EXPECT_EQ(blinkers(sim::kLeftBlinker | sim::kRightBlinker), (P{{1.f, 1.f}, {1.f, 1.f}}));
}

// A two-lane road whose right lane becomes an exit at x = 50, bending away to the south
// east; the left lane goes on east.
std::string exit_net() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
  <location netOffset="0.00,0.00" convBoundary="0,-40,150,10" projParameter="!"/>
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="30.00" length="50.00" shape="0,0 50,0"/>
    <lane id="ab_1" index="1" speed="30.00" length="50.00" shape="0,3.2 50,3.2"/>
  </edge>
  <edge id="bc" from="b" to="c">
    <lane id="bc_0" index="0" speed="30.00" length="100.00" shape="50,3.2 150,3.2"/>
  </edge>
  <edge id="bd" from="b" to="d">
    <lane id="bd_0" index="0" speed="30.00" length="56.57" shape="50,0 90,-40"/>
  </edge>
  <connection from="ab" to="bc" fromLane="1" toLane="0"/>
  <connection from="ab" to="bd" fromLane="0" toLane="0"/>
</net>
)";
}

TEST(Features, ALaneChangeThatWouldCrossTheGoreIsNoCandidate) {
  // On ab_1 beside the exit lane ab_0: at 25 m/s from x = 40 the move onto the exit's path
  // (its offset fading over 75 m) would still be half across where the exit has bent away
  // south: no candidate. At 5 m/s from x = 5 (16 m) it is done long before the gore.
  maps::LaneGraphOptions o;
  o.max_segment_length_m = 25.0;
  const auto g = maps::build_lane_graph_from_string(exit_net(), o, "exit_net");
  const auto kinds = [&](double x, double speed) {
    Scene sc = scene();
    for (auto& v : sc.snap.vehicles) {
      if (v.id != "t") continue;
      v.center_m = {x, 3.2};
      v.velocity_mps = {speed, 0.0};
      v.speed_mps = speed;
      v.lane_id = "ab_1";
      v.length_m = 5.0;
      v.lane_pos_m = x + 2.5;
    }
    const auto f = build_features(sc.snap, sc.history, g, "t");
    std::vector<float> out;
    for (int m = 0; m < f.num_paths; ++m)
      out.push_back(f.path_info[m * kPathInfo + PathInfo::kKind]);
    return out;
  };
  const float own = static_cast<float>(PathKind::kOwnLane);
  const float right = static_cast<float>(PathKind::kRightLane);
  EXPECT_EQ(kinds(40.0, 25.0), (std::vector<float>{own}));
  EXPECT_EQ(kinds(5.0, 5.0), (std::vector<float>{own, right}));
}

TEST(Features, APathPastTheEndOfALaneThatEndsReadsAsARedLightAndMerges) {
  // ab_0 without its connection: it ends at x = 50 beside ab_1, which goes on (an
  // acceleration lane). bc's lanes both end at x = 105, the edge of the network.
  std::string net = two_edge_net();
  for (const char* line :
       {R"(<connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0"/>)",
        R"(<connection from=":b_0" to="bc" fromLane="0" toLane="0"/>)"}) {
    const auto at = net.find(line);
    ASSERT_NE(at, std::string::npos) << line;
    net.erase(at, std::string(line).size());
  }
  maps::LaneGraphOptions o;
  o.max_segment_length_m = 25.0;
  const auto g = maps::build_lane_graph_from_string(net, o, "lane_drop_net");
  auto sc = scene();
  put_target_on_ab0(sc);
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(f.num_paths, 2);  // its own lane, and the left neighbour ab_1
  // Own lane: clear up to its end 30 m ahead (x = 50), a red from there on.
  EXPECT_EQ(f.path(0, 14, PathFeature::kStop), 0.0f);  // x = 48
  EXPECT_EQ(f.path(0, 16, PathFeature::kStop), 1.0f);  // x = 52
  EXPECT_EQ(f.path(0, 149, PathFeature::kStop), 1.0f);
  EXPECT_NEAR(f.path_info[PathInfo::kStopM], 32.0, 1e-4);  // the first point past the end
  EXPECT_EQ(f.path_info[PathInfo::kStop], 1.0f);
  // The lane that goes on runs into the network's edge: no stop there.
  for (int n = 0; n < f.path_points; ++n) EXPECT_EQ(f.path(1, n, PathFeature::kStop), 0.0f) << n;
  EXPECT_EQ(f.path_info[kPathInfo + PathInfo::kStop], 0.0f);
  // Both paths end there, 85 m on (the merged one a little later: it moves across).
  EXPECT_NEAR(f.path_info[kPathInfo + PathInfo::kEndM], 85.0, 0.1);
  EXPECT_GT(f.path_info[PathInfo::kEndM], 85.0);
  EXPECT_LT(f.path_info[PathInfo::kEndM], 85.5);
  // The own path merges into ab_1 / bc_1 (3.2 m to the left, 2.9 m in the target frame)
  // over the last 25 m before the end (2.5 s at 10 m/s): on ab_0 up to x = 25, on the lane
  // that goes on from x = 50, in between moving across, never backwards.
  EXPECT_NEAR(f.path(0, 0, PathFeature::kY), -0.3, 1e-3);
  EXPECT_NEAR(f.path(0, 1, PathFeature::kY), -0.3, 0.02);  // x = 22 (smoothed)
  for (int n = 18; n < f.path_points; ++n) {
    EXPECT_NEAR(f.path(0, n, PathFeature::kY), 2.9, 0.02) << n;  // x >= 56
  }
  for (int n = 1; n < f.path_points; ++n) {
    EXPECT_GE(f.path(0, n, PathFeature::kY), f.path(0, n - 1, PathFeature::kY) - 1e-4) << n;
    EXPECT_GT(f.path(0, n, PathFeature::kX), f.path(0, n - 1, PathFeature::kX)) << n;
  }
  // The most it moves across in one 2 m step: a cosine over 25 m, 2.9 pi / 2 / 12.5 per
  // metre, 0.73 m per step at its middle.
  for (int n = 1; n < f.path_points; ++n) {
    EXPECT_LE(f.path(0, n, PathFeature::kY) - f.path(0, n - 1, PathFeature::kY), 0.75) << n;
  }
  // Room beside each path (lanes 3.2 m wide, less the 0.5 m margin): ab_0 has ab_1 on its
  // left and nothing on its right; ab_1 and bc_1 have a lane on their right.
  EXPECT_NEAR(f.path_info[PathInfo::kRoomLeft], 1.6 + 3.2 - 0.5, 1e-4);
  EXPECT_NEAR(f.path_info[PathInfo::kRoomRight], 1.6 - 0.5, 1e-4);
  EXPECT_NEAR(f.path_info[kPathInfo + PathInfo::kRoomLeft], 1.6 - 0.5, 1e-4);
  EXPECT_NEAR(f.path_info[kPathInfo + PathInfo::kRoomRight], 1.6 + 3.2 - 0.5, 1e-4);
}

TEST(Features, TrafficLightsAndLeadersReachLanesAndPaths) {
  const auto g = graph();
  auto sc = scene();
  put_target_on_ab0(sc);
  // Red on the junction lane ab_0 -> bc_0; amber for ab_1, a link without a junction lane
  // (its approach lane's last piece carries it).
  sc.snap.signal_lanes =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{":b_0_0", "ab_1"});
  sc.snap.signal_states = "ry";
  const LaneSignals signals = lane_signals(sc.snap, g);
  ASSERT_EQ(signals.size(), g.size());
  for (const auto id : g.pieces_of(":b_0_0")) {
    EXPECT_EQ(signals[id], static_cast<std::uint8_t>(sim::SignalAspect::kRed));
  }
  EXPECT_EQ(signals[g.pieces_of("ab_1").back()],
            static_cast<std::uint8_t>(sim::SignalAspect::kAmber));
  EXPECT_EQ(signals[g.pieces_of("ab_1").front()],
            static_cast<std::uint8_t>(sim::SignalAspect::kNone));
  EXPECT_EQ(signals[g.pieces_of("bc_0").front()],
            static_cast<std::uint8_t>(sim::SignalAspect::kNone));

  const auto f = build_features(sc.snap, sc.history, g, "t");
  // Lane features: one-hot green / amber / red in channels 8..10.
  int red_lanes = 0;
  for (int l = 0; l < f.num_lanes; ++l) {
    const bool junction = g.segment(f.lane_ids[l]).sumo_lane == ":b_0_0";
    EXPECT_EQ(f.lane(l, 0, LaneFeature::kRed), junction ? 1.0f : 0.0f);
    EXPECT_EQ(f.lane(l, 0, LaneFeature::kGreen), 0.0f);
    red_lanes += junction;
  }
  EXPECT_EQ(red_lanes, 1);
  ASSERT_EQ(f.num_paths, 2);
  // Own path: red from the junction lane on, 30 m ahead (x = 50); nobody ahead in the lane.
  const float* own = f.path_info.data();
  EXPECT_NEAR(own[3], 30.0, 2.01);
  EXPECT_FLOAT_EQ(own[4], 1.0f);
  EXPECT_FLOAT_EQ(f.path(0, 10, PathFeature::kStop), 0.0f);  // x = 40
  EXPECT_FLOAT_EQ(f.path(0, 16, PathFeature::kStop), 1.0f);  // x = 52
  EXPECT_FLOAT_EQ(f.path(0, 30, PathFeature::kStop), 0.0f);  // x = 80, past the junction
  EXPECT_FLOAT_EQ(own[5], 300.0f);
  EXPECT_FLOAT_EQ(own[6], 0.0f);
  // Left path: amber on ab_1's last piece (x from 25), and "late" (x = 30, 3 m/s) leads.
  const float* left = f.path_info.data() + kPathInfo;
  EXPECT_NEAR(left[3], 6.0, 2.01);
  EXPECT_FLOAT_EQ(left[4], 0.5f);
  EXPECT_NEAR(left[5], 10.0, 2.01);
  EXPECT_NEAR(left[6], 3.0 * std::cos(0.1), 0.05);
  // Without signals in the snapshot: no light anywhere.
  sc.snap.signal_lanes.reset();
  sc.snap.signal_states.clear();
  const auto dark = build_features(sc.snap, sc.history, g, "t");
  EXPECT_FLOAT_EQ(dark.path_info[PathInfo::kStopM], 300.0f);
  EXPECT_FLOAT_EQ(dark.path_info[PathInfo::kStop], 0.0f);
}

// A signalled junction lane shorter than the path points' spacing (rw_ramp's ramp meter
// has one of 0.1 m) lies under no point: the first point past it reads its light.
TEST(Features, ALightOnAJunctionLaneShorterThanThePointSpacingReachesThePath) {
  std::string net = two_edge_net();
  const auto swap = [&](const std::string& from, const std::string& to) {
    const auto at = net.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    net.replace(at, from.size(), to);
  };
  // ab_0 ends at x = 51, the junction lane runs to 51.1, bc from there: the own path's
  // points lie at x = 20 + 2 n, none of them on it.
  swap(R"(length="5.00" shape="50,0 55,0")", R"(length="0.10" shape="51,0 51.1,0")");
  swap(R"(length="50.00" shape="0,0 50,0")", R"(length="51.00" shape="0,0 51,0")");
  swap(R"(length="50.00" shape="55,0 105,0")", R"(length="53.90" shape="51.1,0 105,0")");
  maps::LaneGraphOptions o;
  o.max_segment_length_m = 25.0;
  const auto g = maps::build_lane_graph_from_string(net, o, "short_junction_lane");
  auto sc = scene();
  put_target_on_ab0(sc);
  sc.snap.signal_lanes =
      std::make_shared<const std::vector<std::string>>(std::vector<std::string>{":b_0_0"});
  sc.snap.signal_states = "r";
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_GE(f.num_paths, 1);
  EXPECT_FLOAT_EQ(f.path(0, 15, PathFeature::kStop), 0.0f);  // x = 50
  EXPECT_FLOAT_EQ(f.path(0, 16, PathFeature::kStop), 1.0f);  // x = 52, past the light
  EXPECT_FLOAT_EQ(f.path(0, 17, PathFeature::kStop), 0.0f);  // x = 54
  EXPECT_FLOAT_EQ(f.path_info[PathInfo::kStop], 1.0f);
  EXPECT_NEAR(f.path_info[PathInfo::kStopM], 32.0, 1e-3);
}

TEST(Features, TrafficAheadCountsTheWholeSnapshotPerStretchOfThePath) {
  const auto g = graph();
  auto sc = scene();
  put_target_on_ab0(sc);  // centre x = 20: a vehicle at x is about x - 20 m along its path
  const auto add = [&](const char* id, double x, double y, double heading, double v) {
    sc.snap.vehicles.push_back(vehicle(id, x, y, heading, v));
  };
  add("near", 45.0, 0.0, 0.0, 5.0);       // own path, 25 m: [0, 40)
  add("mid", 80.0, 0.0, 0.0, 9.0);        // 60 m: [40, 80)
  add("far", 200.0, 0.0, 0.0, 12.0);      // 180 m: [160, 300), beyond the scene's 50 m
  add("farther", 230.0, 0.0, 0.0, 6.0);   // 210 m: the same stretch, slower
  add("past_end", 330.0, 0.0, 0.0, 1.0);  // 310 m: beyond the path
  add("oncoming", 150.0, 0.0, 3.14159, 10.0);
  add("beside", 150.0, 3.2, 0.0, 11.0);  // 130 m along the left lane: [80, 160) there only
  const auto f = build_features(sc.snap, sc.history, g, "t");
  ASSERT_EQ(f.num_paths, 2);
  const auto bins = [&](int m) {
    std::vector<float> out(f.path_info.begin() + m * kPathInfo + PathInfo::kAheadFirst,
                           f.path_info.begin() + m * kPathInfo + PathInfo::kEndM);
    return out;
  };
  const float none = kNoTrafficSpeedMps;
  EXPECT_EQ(bins(0), (std::vector<float>{1, 5, 1, 9, 0, none, 2, 6}));
  // The left path: "late" (10 m, 3 m/s at 0.1 rad) and "o" (32 m, 8 m/s), then "beside".
  const auto left = bins(1);
  ASSERT_EQ(left.size(), 8u);
  EXPECT_EQ(left[0], 2.0f);
  EXPECT_NEAR(left[1], 3.0 * std::cos(0.1), 1e-4);
  EXPECT_EQ(std::vector<float>(left.begin() + 2, left.end()),
            (std::vector<float>{0, none, 1, 11, 0, none}));
  // The leader is still the nearest of the scene's agents: "near", 25 m ahead.
  EXPECT_NEAR(f.path_info[PathInfo::kLeaderM], 25.0, 1.01);
  EXPECT_NEAR(f.path_info[PathInfo::kLeaderSpeed], 5.0, 1e-4);
}

TEST(Features, RotationIntoTheTargetFrame) {
  // A target heading +y: a neighbour 5 m further along +y is at (5, 0) in its frame.
  const auto g = graph();
  sim::SceneSnapshot snap;
  snap.time_s = 1.0;
  snap.vehicles = {vehicle("t", 20, 1, M_PI / 2, 4.0), vehicle("n", 20, 6, M_PI / 2, 4.0)};
  sim::History h(50);
  h.push(snap);
  const auto f = build_features(snap, h, g, "t");
  ASSERT_EQ(f.num_agents, 2);
  EXPECT_NEAR(f.agent(1, 49, AgentFeature::kX), 5.0, 1e-5);
  EXPECT_NEAR(f.agent(1, 49, AgentFeature::kY), 0.0, 1e-5);
  EXPECT_NEAR(f.agent(0, 49, AgentFeature::kVx), 4.0, 1e-5);  // velocity along its own x
  EXPECT_NEAR(f.agent(0, 49, AgentFeature::kVy), 0.0, 1e-5);
  // Padding: only one observed step, the rest zero, category 0.
  EXPECT_FLOAT_EQ(f.agent(0, 48, AgentFeature::kObserved), 0.0f);
  EXPECT_FLOAT_EQ(f.agent(0, 49, AgentFeature::kCategory), 0.0f);
  // Lane points too: lane ab_0 runs along +x in world = -y in the target frame.
  bool found = false;
  for (int l = 0; l < f.num_lanes; ++l) {
    if (g.segment(f.lane_ids[l]).sumo_lane == "ab_0") {
      found = true;
      EXPECT_NEAR(f.lane(l, 0, LaneFeature::kDy), -1.0, 1e-5);  // direction dy in the target frame
    }
  }
  EXPECT_TRUE(found);
  const Eigen::Vector2d back = to_world_frame(f, to_target_frame(f, {3.0, -7.0}));
  EXPECT_NEAR(back.x(), 3.0, 1e-9);
  EXPECT_NEAR(back.y(), -7.0, 1e-9);
}

TEST(Features, UnknownTargetIsAnInputError) {
  const auto g = graph();
  const auto sc = scene(3);
  EXPECT_THROW(build_features(sc.snap, sc.history, g, "nobody"), InputError);
}

}  // namespace
}  // namespace lgt::predictor
