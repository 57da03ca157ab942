// How vehicles moved, step to step, for the realism of driven vehicles (lgt run --drive*):
// distance, collisions, kinematic limits, time to collision, off-road steps and speed and
// acceleration histograms of a group of vehicles, from their states in consecutive
// snapshots. Modelled on nuPlan's closed-loop comfort metrics and the Waymo Sim Agents
// challenge's distribution matching (docs/formats.md, "Driving").
#pragma once

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lgt/sim/plausibility.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

inline constexpr double kHardBrakeMps2 = 4.5;       // a hard brake, as nuPlan's comfort limits
inline constexpr double kJerkLimitMps3 = 8.37;      // nuPlan's limit of |jerk|
inline constexpr double kYawRateLimitRadps = 0.95;  // nuPlan's limit of |yaw rate|
inline constexpr double kLowTtcS = 1.5;             // a time to collision below this is unsafe
// Histogram bins: speed 0..40 m/s by 1 m/s, acceleration -10..+10 m/s² by 0.5; the last
// bin of each also takes what lies beyond (and the first what lies below).
inline constexpr int kSpeedBins = 40;
inline constexpr double kSpeedBinMps = 1.0;
inline constexpr int kAccelBins = 40;
inline constexpr double kAccelBinMps2 = 0.5;
inline constexpr double kAccelLowMps2 = -10.0;

// One group's steps. A step counts when the vehicle is in both snapshots, in the group in
// both, and did not teleport in between.
struct MotionSummary {
  std::size_t steps = 0;
  double km = 0.0;             // distance travelled by the box centre
  std::size_t collisions = 0;  // vehicles of the group SUMO reported in a collision
  std::size_t accel_over = 0;  // steps with |speed change| / dt above the limit
  std::size_t decel_over = 0;  // steps braking harder than kHardBrakeMps2
  std::size_t jerk_over = 0;   // steps whose acceleration changed faster than kJerkLimitMps3
  std::size_t yaw_over = 0;    // steps turning faster than kYawRateLimitRadps
  std::size_t low_ttc = 0;     // steps with a time to collision below kLowTtcS
  std::size_t standstill = 0;  // steps below 0.1 m/s
  std::size_t off_road = 0;    // steps ending off every lane (with a lane graph)
  std::array<std::size_t, kSpeedBins> speed_hist{};
  std::array<std::size_t, kAccelBins> accel_hist{};
  double collisions_per_km() const { return km > 0.0 ? static_cast<double>(collisions) / km : 0.0; }
  double share(std::size_t n) const {
    return steps > 0 ? static_cast<double>(n) / static_cast<double>(steps) : 0.0;
  }
};

// Time to collision of `a` with the vehicle ahead of it: the nearest vehicle whose centre is
// ahead along a's heading, whose box overlaps a's corridor sideways (half the two widths)
// and which heads the same way (cos > 0.5); gap = the centre distance along the heading
// minus half the two lengths, closing speed = a's speed minus the other's along a's
// heading. nullopt when nobody is ahead or the gap is opening; 0 when the boxes touch.
// `others` may contain a itself (skipped by id).
std::optional<double> time_to_collision(const VehicleState& a,
                                        const std::vector<const VehicleState*>& others);

// Earth mover's distance between two histograms of the same bins, in the bins' unit:
// sum over bins of |CDF_a - CDF_b| x bin width. nullopt when either is empty.
template <std::size_t N>
std::optional<double> wasserstein1(const std::array<std::size_t, N>& a,
                                   const std::array<std::size_t, N>& b, double bin_width) {
  double na = 0, nb = 0;
  for (std::size_t k = 0; k < N; ++k) {
    na += static_cast<double>(a[k]);
    nb += static_cast<double>(b[k]);
  }
  if (na <= 0 || nb <= 0) return std::nullopt;
  double ca = 0, cb = 0, w = 0;
  for (std::size_t k = 0; k < N; ++k) {
    ca += static_cast<double>(a[k]) / na;
    cb += static_cast<double>(b[k]) / nb;
    w += std::abs(ca - cb) * bin_width;
  }
  return w;
}

// Driven vehicles against themselves undriven (the counterfactual): distance driven over
// distance undriven, and the earth mover's distances of the speed and acceleration
// histograms. Each nullopt when a side has nothing to compare.
struct UndrivenComparison {
  std::optional<double> progress_ratio, speed_w1_mps, accel_w1_mps2;
};
UndrivenComparison compare_to_undriven(const MotionSummary& driven, const MotionSummary& undriven);

// Measures the steps of the vehicles of every snapshot into the group summaries.
class MotionMeter {
 public:
  // group_of(id, time) -> the index of the vehicle's group, or -1 for none. A step whose
  // two ends are in different groups counts in `mixed_group` (-1: in none).
  using GroupOf = std::function<int(const std::string& id, double time_s)>;
  MotionMeter(std::size_t groups, double accel_limit_mps2, const maps::LaneGraph* graph,
              int mixed_group = -1);

  void measure(const SceneSnapshot& snapshot, const GroupOf& group_of);
  const MotionSummary& group(std::size_t g) const { return groups_[g]; }
  bool off_road_checked() const { return road_.has_value(); }

 private:
  struct Last {
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    double speed = 0.0, heading = 0.0, time = 0.0;
    std::optional<double> accel;  // of the step before
    int group = -1;
    maps::SegmentId lane = -1;  // the on-road check's hint (-1: none yet)
  };
  std::vector<MotionSummary> groups_;
  double accel_limit_;
  int mixed_group_;
  std::optional<PlausibilityChecker> road_;
  std::unordered_map<std::string, Last> last_;
  // Vehicles per 25 m cell for the leader search of time_to_collision.
  std::unordered_map<std::int64_t, std::vector<const VehicleState*>> cells_;
  std::vector<std::int64_t> filled_;  // the cells holding vehicles of the current snapshot
  std::vector<const VehicleState*> near_;
};

// When a vehicle was driven: (from, to] spans of simulated time, one per stretch.
using DrivenSpans = std::unordered_map<std::string, std::vector<std::pair<double, double>>>;

class Session;
class StepHook;

// The counterfactual of a run with driven vehicles: steps `session` (the same scenario,
// seed and scale, nobody driven) to its end, calling `hooks` before every step (scripted
// events), and measures each vehicle of `spans` over its spans. Returns the summary, or
// nullopt when `stop` was set before the end.
std::optional<MotionSummary> measure_undriven(Session& session, const DrivenSpans& spans,
                                              const std::vector<StepHook*>& hooks,
                                              double accel_limit_mps2, const maps::LaneGraph* graph,
                                              const std::atomic<int>* stop);

}  // namespace lgt::sim
