// Model inputs for one target vehicle, built from a snapshot + history + lane graph.
//
// This is the single code path shared by `lgt collect` (dataset samples) and inference
// (make_lgt_predictor): both call build_features(). No LibTorch here: the tensors are flat
// float vectors that the model side collates into batches.
//
// Frame: the target agent's frame at t = 0 (its last observed state): origin at its box
// centre, x along its heading, y to its left. Units: metres, radians, m/s.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/sim/snapshot.h"

namespace lgt::predictor {

// The features of each kind are named by the index enums below (AgentFeature::kVx, ...).
// Per history step of one agent, the paper's P_i^t:
//   0 x, 1 y            position (target frame, m)
//   2 padding           1 = observed at this step, 0 = absent (then all features are 0)
//   3 category          history quality 0..3 (3 = full history; see category_of_history)
//   4 type              sim::AgentClass as a number (0 car .. 5 other)
//   5 heading           relative to the target's heading at t = 0, wrapped to (-pi, pi]
//   6 vx, 7 vy          velocity (target frame, m/s)
inline constexpr int kAgentFeatures = 8;
struct AgentFeature {
  enum : int { kX, kY, kObserved, kCategory, kType, kHeading, kVx, kVy, kCount };
};
static_assert(AgentFeature::kCount == kAgentFeatures);
// Per centerline point of one lane segment:
//   0 x, 1 y            position (target frame, m)
//   2 dx, 3 dy          unit direction of the centerline at this point (target frame)
//   4 lane_type         maps::LaneType as a number (0 vehicle, 1 bus, 2 bike)
//   5 is_intersection   1 for internal junction lanes
//   6 speed_limit_mps
//   7 valid             1 (padded lanes are all-zero)
//   8 green, 9 amber, 10 red
//                       the traffic light of the link this lane belongs to at t = 0 (one-hot;
//                       all 0 where no light controls it; see lane_signals)
inline constexpr int kLaneFeatures = 11;
struct LaneFeature {
  enum : int {
    kX,
    kY,
    kDx,
    kDy,
    kLaneType,
    kIsIntersection,
    kSpeedLimit,
    kValid,
    kGreen,
    kAmber,
    kRed,
    kCount
  };
};
static_assert(LaneFeature::kCount == kLaneFeatures);
// Relation matrices per scene, in this order: M_p, M_s, M_l, M_r, M_pre_spd, M_suc_spd.
inline constexpr int kRelationKinds = 6;
// Per point of a candidate path (the lane decoder's anchors), evenly spaced by arc length
// from the target's projection onto the path:
//   0 x, 1 y            position (target frame, m)
//   2 speed_limit_mps   of the lane under the point (0 beyond the known lanes)
//   3 stop              the lane under the point has a red (1) or amber (0.5) light; 1
//                       also past the end of a lane that ends beside one that goes on (an
//                       acceleration lane, a lane drop), where the path merges into that
//                       lane (it must change lanes there, or stop)
inline constexpr int kPathFeatures = 4;
struct PathFeature {
  enum : int { kX, kY, kSpeedLimit, kStop, kCount };
};
static_assert(PathFeature::kCount == kPathFeatures);
// Per candidate path:
//   0 kind              0 the target's own lane, 1 its left neighbour's, 2 its right
//                       neighbour's (lane change), 3 straight ahead (no lane known)
//   1 offset_m          the target's signed distance from the path's first point (left +)
//   2 prior             share of the path among the forks of its start lane (1 = no fork)
//   3 stop_m            arc length to the first point with a red or amber light (the path's
//                       length when there is none) ...
//   4 stop              ... and that light: 1 red, 0.5 amber, 0 none
//   5 leader_m          arc length to the nearest other agent on the path ahead, box centre
//                       to box centre (the path's length when there is none) ...
//   6 leader_speed_mps  ... and its speed along the path (0 when none)
//   7 blink_left        the target's left turn signal at t = 0 (1 on, 0 off), the same for
//   8 blink_right       all its paths: SUMO signals the next turn and lane change
//   9 room_left_m       how far the lane decoder's learned offset may take the centre to
//  10 room_right_m      the left / right of the path: the least, over the lanes of the
//                       path's first speed x 6 s + 60 m, of half the lane's width plus the
//                       width of its neighbour on that side, less kRoomMarginM (not an
//                       input of the network)
//  11-18 traffic ahead  per arc-length bin of the path ahead, [0, 40), [40, 80), [80, 160),
//                       [160, 300) m (kAheadBinEndM): how many vehicles of the whole
//                       snapshot are on the path there (box centre within 1.6 m of it,
//                       heading along it), then the slowest one's speed along the path
//                       (kNoTrafficSpeedMps when the bin is empty); bin 0's pair first.
//                       It reaches past the scene's agents (50 m): a queue 150 m ahead
//                       of a car at 30 m/s decides its next 6 s
//  19 end_m             arc length to where the path's lanes end with nothing to go on to
//                       (the edge of the network, a dead end; kNoEndM when they go on or
//                       merge into a lane that does): the lane decoder's progress stops
//                       there. No true future passes it, since a vehicle that leaves the
//                       network within 6 s is no sample (not an input of the network)
//  20 length_m          the target's length, the same for all its paths: the lane decoder
//                       puts its centre on the chord between its front and back on the path,
//                       as SUMO does (not an input of the network)
//  21 yield_m           arc length to the first junction lane ahead that the path enters by
//                       a link that must give way (maps::LaneSegment::yields: a minor road,
//                       right before left, a stop sign; no signal), the path's length
//                       (path_points x spacing) when there is none; pieces behind the front
//                       do not count. Read by models with junction_priority
inline constexpr int kAheadBins = 4;
inline constexpr double kAheadBinEndM[kAheadBins] = {40.0, 80.0, 160.0, 300.0};
inline constexpr float kNoTrafficSpeedMps = 40.0f;
inline constexpr int kPathInfo = 14 + 2 * kAheadBins;
inline constexpr double kRoomMarginM = 0.5;
// room_left_m / room_right_m of shards written before they existed: no bound.
inline constexpr float kUnboundedRoomM = 1e3f;
// end_m of a path whose lanes go on (and of shards written before it existed).
inline constexpr float kNoEndM = 1e3f;
struct PathInfo {
  enum : int {
    kKind,
    kOffset,
    kPrior,
    kStopM,
    kStop,
    kLeaderM,
    kLeaderSpeed,
    kBlinkLeft,
    kBlinkRight,
    kRoomLeft,
    kRoomRight,
    kAheadFirst,  // kAheadFirst + 2 k: count in bin k; + 2 k + 1: its slowest speed
    kEndM = kAheadFirst + 2 * kAheadBins,
    kLengthM,
    kYieldM,
    kCount
  };
};
static_assert(PathInfo::kCount == kPathInfo);
enum class PathKind : int { kOwnLane = 0, kLeftLane = 1, kRightLane = 2, kStraight = 3 };

struct FeatureOptions {
  int history_steps = 50;              // T: 5 s at 10 Hz, the last one is t = 0
  double step_s = 0.1;                 // history sampling period
  int max_agents = 16;                 // target + up to 15 neighbours (CPU latency budget)
  double agent_radius_m = 50.0;        // neighbours farther than this are left out
  int max_lanes = 32;                  // nearest lane segments kept (CPU latency budget)
  double lane_radius_m = 50.0;         // around the lane query point
  double lane_lookahead_s = 2.0;       // lane query point = position + heading * speed * this ...
  double lane_lookahead_max_m = 40.0;  // ... capped at this distance
  int lane_points = 10;                // centerline points per segment (resampled if needed)
  // Candidate paths for the lane decoder: successor paths of the target's lane and of its
  // left and right neighbours, each smoothed and resampled. 0 = none (models with another
  // decoder: LgtModelOptions::feature_options decides).
  int max_paths = 10;
  int path_points = 150;        // points per path ...
  double path_spacing_m = 2.0;  // ... this far apart (150 x 2 m covers 6 s at 50 m/s)
};

struct SceneFeatures {
  int num_agents = 0;                                  // A >= 1, agent 0 is the target
  int history_steps = 0;                               // T
  int num_lanes = 0;                                   // L >= 0
  int lane_points = 0;                                 // P
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // target frame origin (world)
  double heading_rad = 0.0;                            // target frame x axis (world)
  std::vector<float> agents;                           // [A][T][kAgentFeatures]
  std::vector<float> lanes;                            // [L][P][kLaneFeatures]
  std::vector<float> relations;                        // [kRelationKinds][L][L], row = query lane
  std::vector<std::int8_t> lateral;       // [L][L]: maps::LaneMark of the border i->j, -1 none
  std::vector<maps::SegmentId> lane_ids;  // the lane subset (graph ids), nearest first
  int num_paths = 0;                      // M >= 1 when options.max_paths > 0
  int path_points = 0;                    // N
  double path_spacing_m = 0.0;
  std::vector<float> paths;      // [M][N][kPathFeatures]
  std::vector<float> path_info;  // [M][kPathInfo]

  float agent(int a, int t, int f) const {
    return agents[(static_cast<std::size_t>(a) * history_steps + t) * kAgentFeatures + f];
  }
  float lane(int l, int p, int f) const {
    return lanes[(static_cast<std::size_t>(l) * lane_points + p) * kLaneFeatures + f];
  }
  float relation(int kind, int i, int j) const {
    return relations[(static_cast<std::size_t>(kind) * num_lanes + i) * num_lanes + j];
  }
  float path(int m, int n, int f) const {
    return paths[(static_cast<std::size_t>(m) * path_points + n) * kPathFeatures + f];
  }
  // Throws lgt::Error when the vector sizes disagree with the counts.
  void validate() const;
};

// The traffic light of every lane segment at the snapshot's time, indexed by SegmentId
// (sim::SignalAspect as a number): the pieces of a signalised link's internal lane, or the
// last piece of its approach lane where the network has no internal lanes; kNone
// elsewhere. Empty when the snapshot carries no signals. Computed once per snapshot and
// handed to build_features for each target.
using LaneSignals = std::vector<std::uint8_t>;
LaneSignals lane_signals(const sim::SceneSnapshot& snapshot, const maps::LaneGraph& graph);

// 3 for a full history, 2 for >= 3 s, 1 for >= 1 s, 0 below (the paper's "category").
int category_of_history(int observed_steps, int history_steps);

// Builds the inputs for `target_id`. Its states come from `history` (oldest first, placed
// by time relative to the snapshot time) plus the snapshot state itself if the history
// does not end at the snapshot time. Throws lgt::InputError if the target is not in the
// snapshot. `signals` is lane_signals(snapshot, graph), computed here when not given.
SceneFeatures build_features(const sim::SceneSnapshot& snapshot, const sim::History& history,
                             const maps::LaneGraph& graph, const std::string& target_id,
                             const FeatureOptions& options = {},
                             const LaneSignals* signals = nullptr);

// Frame helpers.
Eigen::Vector2d to_target_frame(const SceneFeatures& f, const Eigen::Vector2d& world);
Eigen::Vector2d to_world_frame(const SceneFeatures& f, const Eigen::Vector2d& local);

}  // namespace lgt::predictor
