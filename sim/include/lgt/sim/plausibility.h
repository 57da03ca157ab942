// Plausibility of trajectories: could a vehicle drive this? The same checks grade every
// predictor's modes and SUMO's own futures (the ground truth), so a run shows what "as
// smooth as real traffic" means on its network. Definitions (docs/formats.md):
//
// A trajectory is the current position p0 (when known) followed by the 60 points of a mode
// (or of the truth) at 0.1 s spacing; d_k = p_k - p_(k-1) are its 0.1 s displacements.
// - accel_10hz: some |p_(k+1) - 2 p_k + p_(k-1)| / 0.1^2 > max_accel_mps2.
// - accel_2hz: the same on q_j = p_(5j) (p0, p5, p10, ..., p60) with 0.5 s spacing.
// - yaw: at some point p_k, the heading change |turn| between the chords p_(k-j) -> p_k and
//   p_k -> p_(k+j) (the smallest j <= max_chord_steps that makes both at least min_chord_m
//   long; p_k is skipped when none does), over s = the mean chord length, gives a curvature
//   |turn| / s above 1 / min_turn_radius_m of the class, or a lateral acceleration v² |turn|
//   / s (v = s / (j 0.1 s)) above its max_lateral_accel_mps2.
// - off_road: some point p_1..p_60 is farther from every lane centerline of the lane graph
//   than half that lane's width plus off_road_tolerance_m, and farther than that outside
//   every junction outline (LaneGraph::in_junction_area); for a vehicle whose body is known
//   (VehicleBody), a point whose two box ends along its heading are both on the road is on
//   it (SUMO puts a long vehicle's centre on the chord between its front and back, both on
//   its lanes: in a sharp turn outside them). When p0 itself is off the road
//   (SUMO puts a long vehicle's centre half a length behind its front along the heading,
//   outside the lanes in a sharp turn), the points before the first one back on do not
//   count, if at most off_road_return_steps of them come before it; leaving again later
//   counts. Without p0 every point counts.
// - wiggle_rad: the mean |turn angle| between consecutive displacements, over the turns
//   whose two displacements are at least min_step_m long (undefined when there is none).
// Without p0 (`lgt score` without tracks) the trajectory starts at p1: one second
// difference and one turn fewer at 0.1 s, and q_j = p5, p10, ..., p60 at 0.5 s.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

// What a vehicle class can do: the tightest circle its box centre can drive (full lock)
// and the lateral acceleration beyond which it slides or rolls over.
struct ClassLimits {
  double min_turn_radius_m = 4.5;
  double max_lateral_accel_mps2 = 8.0;
};

// car 4.5 m / 8 m/s² (a turning circle of ~10-11 m kerb to kerb; tyre friction ~0.8 g on a
// dry road), bus 7.0 m / 4 (EU buses turn within a 12.5 m outer radius; rollover and
// standing passengers), truck 6.0 m / 4 (rigid trucks; static rollover threshold ~0.35 g),
// motorcycle 2.5 m / 8 (lean ~40 degrees), bicycle 1.0 m / 5, other as car.
std::array<ClassLimits, kNumAgentClasses> default_class_limits();

struct PlausibilityLimits {
  double max_accel_mps2 = 10.0;
  double min_step_m = 0.2;   // wiggle: shorter 0.1 s displacements (< 2 m/s) carry no heading
  double min_chord_m = 1.0;  // yaw: the heading change is measured between chords this long
  int max_chord_steps = 10;  // ... of at most this many 0.1 s steps (slower: not measured)
  double off_road_tolerance_m = 0.5;
  int off_road_return_steps = 10;  // 1 s: how long a trajectory from off the road may take back
  std::array<ClassLimits, kNumAgentClasses> classes = default_class_limits();
};

// The vehicle a trajectory is of, for the off-road check of its centre: its length and its
// heading at p0 (as VehicleState::heading_rad: 0 = +x, counter-clockwise).
struct VehicleBody {
  double length_m = 0.0;
  double heading_rad = 0.0;
};

// One trajectory's verdict (see the top of this file).
struct TrajectoryPlausibility {
  bool accel_10hz = false, accel_2hz = false, yaw = false, off_road = false;
  bool off_road_checked = false;  // false without a lane graph
  std::optional<double> wiggle_rad;
};

// Checks trajectories against limits and, when given one, a lane graph (kept by pointer:
// it must outlive the checker). const and stateless between calls, so one checker may
// serve several threads.
class PlausibilityChecker {
 public:
  explicit PlausibilityChecker(PlausibilityLimits limits = {},
                               const maps::LaneGraph* graph = nullptr);

  // points: the 60 points after p0 (any count >= 1 works). Throws lgt::InputError on a
  // non-finite point.
  TrajectoryPlausibility check(const std::optional<Eigen::Vector2d>& origin,
                               const std::vector<Eigen::Vector2d>& points, AgentClass cls,
                               const std::optional<VehicleBody>& body = std::nullopt) const;
  // The off-road verdict of check() alone (false without a lane graph; true for a
  // non-finite point), for a decoder that drops modes leaving the road.
  bool leaves_road(const std::optional<Eigen::Vector2d>& origin,
                   const std::vector<Eigen::Vector2d>& points,
                   const std::optional<VehicleBody>& body = std::nullopt) const;
  // True when p is within half a lane width plus the tolerance of some lane of the graph.
  // `hint` (in/out, may be null) is the lane found for the previous point of a trajectory:
  // it is tried first. `margin_m` (out, may be null): how far inside that lane's corridor
  // p is.
  bool on_road(const Eigen::Vector2d& p, maps::SegmentId* hint = nullptr,
               double* margin_m = nullptr) const;

  const PlausibilityLimits& limits() const { return limits_; }
  bool has_graph() const { return graph_ != nullptr && graph_->size() > 0; }

 private:
  PlausibilityLimits limits_;
  const maps::LaneGraph* graph_ = nullptr;
};

// One graded forecast: every mode the scorer grades (the top 6 by probability, in that
// order), which of them is the most probable (index 0 of `modes`), and the truth.
struct ForecastPlausibility {
  std::vector<TrajectoryPlausibility> modes;
  TrajectoryPlausibility truth;
};
// Throws lgt::InputError as score_forecast does for mismatched modes and probabilities.
ForecastPlausibility check_forecast(const PlausibilityChecker& checker,
                                    const std::optional<Eigen::Vector2d>& origin,
                                    const std::vector<std::vector<Eigen::Vector2d>>& modes,
                                    const std::vector<double>& probabilities,
                                    const std::vector<Eigen::Vector2d>& truth, AgentClass cls,
                                    const std::optional<VehicleBody>& body = std::nullopt);

// Shares over the trajectories added (fractions in [0, 1]); off_road over those checked
// against a lane graph (nullopt when none was); wiggle mean and median over the
// trajectories that have a wiggle (nullopt when none has).
struct PlausibilitySummary {
  std::size_t count = 0;
  double accel_10hz = 0.0, accel_2hz = 0.0, yaw = 0.0;
  std::size_t off_road_count = 0;
  std::optional<double> off_road;
  std::size_t wiggle_count = 0;
  std::optional<double> wiggle_mean_rad, wiggle_median_rad;
};

class PlausibilityAccumulator {
 public:
  void add(const TrajectoryPlausibility& t);
  PlausibilitySummary summary() const;
  std::size_t count() const { return n_; }

 private:
  std::size_t n_ = 0, accel_10hz_ = 0, accel_2hz_ = 0, yaw_ = 0, off_road_checked_ = 0,
              off_road_ = 0;
  // Wiggles for the mean (exact) and the median: exact while there are at most
  // kExactWiggles, then a histogram over [0, pi] of kWiggleBins bins (the median to within
  // 2.4e-5 rad). A run keeps one value per graded trajectory otherwise: a 4-hour soak run
  // grew by ~30 MB per simulated hour with a vector of every wiggle.
  static constexpr std::size_t kExactWiggles = std::size_t(1) << 16;
  static constexpr std::size_t kWiggleBins = std::size_t(1) << 16;
  void bin(double wiggle);
  std::size_t wiggle_n_ = 0;
  double wiggle_sum_ = 0.0;
  std::vector<double> wiggles_;
  std::vector<std::uint32_t> wiggle_hist_;
};

// A run's plausibility: all graded modes, the most probable mode of each forecast, and the
// truth of the same forecasts.
struct RunPlausibility {
  PlausibilityAccumulator modes, top_mode, truth;
  void add(const ForecastPlausibility& f);
};

}  // namespace lgt::sim
