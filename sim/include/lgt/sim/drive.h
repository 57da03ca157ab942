// Vehicles the predictor drives, so the forecasts change the traffic they are graded in.
// From each prediction tick to the next, such a vehicle follows its most probable forecast
// mode in one of two ways (DriveMode):
//  - replay: placed on the mode's points (libsumo moveToXY), ignoring car following, so it
//    can drive into others (box overlaps are counted);
//  - follow: the mode's speed profile is asked of SUMO (setSpeed, capped by SUMO's safe
//    speed: it still brakes for the vehicle ahead and red lights) and the mode's lane is
//    asked for by a lane change; SUMO keeps the vehicle on its route, and a mode heading
//    for an edge off that route is counted, not followed.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lgt/sim/forecast.h"
#include "lgt/sim/loop_observer.h"
#include "lgt/sim/motion.h"
#include "lgt/sim/plausibility.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

class Session;

// The most probable mode of a forecast, one box centre and heading per 0.1 s step. The
// heading is that of the chord over the next second of the mode (so the 0.1 s wobble of a
// forecast does not swing it); where the mode (nearly) stands, the last heading is kept,
// starting from the vehicle's own. No modes: an empty plan.
struct DrivePlan {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // the vehicle's centre at t0
  std::vector<Eigen::Vector2d> centers;
  std::vector<double> headings;
  double length_m = 0.0;
  std::size_t next = 0;  // the step placed next
};
DrivePlan plan_of(const VehicleState& vehicle, const Forecast& forecast);

// Which vehicles the predictor drives. A vehicle is driven when its id is listed, or when
// `share` > 0 and it passes the draw: on its first step, a hash of (seed, id) falls below
// `share` (the same seed and ids give the same vehicles, whatever else the run does),
// counting only vehicles of `classes` departing on `from_edges` when those are given
// (empty: any).
enum class DriveMode : std::uint8_t { kReplay, kFollow };
const char* to_string(DriveMode m);  // "replay", "follow"
bool drive_mode_from_string(const std::string& s, DriveMode* out);

struct DriveSelection {
  std::vector<std::string> ids;
  double share = 0.0;  // [0, 1]
  std::uint64_t seed = 0;
  std::vector<AgentClass> classes;
  std::vector<std::string> from_edges;  // SUMO edge ids (the road of the first step)
  DriveMode mode = DriveMode::kReplay;  // how the selected vehicles are driven
  bool empty() const { return ids.empty() && share <= 0.0; }
};
// The draw of one vehicle: uniform in [0, 1), from a fixed hash (FNV-1a, splitmix64).
double drive_draw(std::uint64_t seed, const std::string& vehicle_id);

struct DriveCounts {
  std::size_t placed_steps = 0;  // steps in which a driven vehicle was placed / given a speed
  std::size_t refused = 0;       // placements SUMO refused (SUMO drives it until its next tick)
  std::size_t handed_back = 0;   // replay: plans dropped on the route's last edge (SUMO ends it)
  // Follow mode, checked once a second of each plan against the mode's point a second
  // ahead: lane changes asked of SUMO, and modes heading for an edge off the route (SUMO's
  // route kept: the predictor does not reroute).
  std::size_t lane_changes = 0;
  std::size_t off_route = 0;
  // Box overlaps of a placed vehicle (one with a plan) with any other vehicle (placing
  // ignores car following, so it can drive into others): `overlaps` counts each pair's
  // first step of contact (a pair that stays in contact counts once; apart and in contact
  // again counts again), `overlapping_vehicles` the driven vehicles in at least one.
  std::size_t overlaps = 0;
  std::size_t overlapping_vehicles = 0;
};

// How the vehicles moved (motion.h): the driven vehicles while the predictor drives them,
// the vehicles SUMO drives in the same run, and (when the counterfactual run was made) the
// driven vehicles over the same spans of time in the same run left to SUMO.
struct DriveRealism {
  MotionSummary driven, sumo;
  std::optional<MotionSummary> undriven;
  double accel_limit_mps2 = 10.0;  // PlausibilityLimits::max_accel_mps2
  bool off_road_checked = false;   // a lane graph was given (set_lane_graph)
};

// Whether two vehicles' boxes (centre, heading, length x width) overlap: the separating
// axis test over the four edge directions. Touching counts as overlap.
bool boxes_overlap(const VehicleState& a, const VehicleState& b);

class DriveController : public LoopObserver {
 public:
  explicit DriveController(const std::vector<std::string>& vehicle_ids);
  explicit DriveController(DriveSelection selection);

  bool empty() const { return selection_.empty(); }
  bool drives(const std::string& vehicle_id) const { return ids_.count(vehicle_id) > 0; }
  // Draws the vehicles seen for the first time (a share selection) and counts the box
  // overlaps of the driven ones; call on every step before the step's forecasts.
  void on_step(const SceneSnapshot& snapshot) override;
  // Every vehicle selected so far, in the order selected (listed ids first).
  const std::vector<std::string>& selected() const { return order_; }
  // Plans every driven vehicle that has a forecast in this tick.
  void on_forecasts(const std::vector<Forecast>& forecasts, const SceneSnapshot& snapshot,
                    const History& history) override;
  // Before each SUMO step. Replay: places each planned vehicle at its plan's next point; a
  // vehicle within max(10 m, the next second's travel) of its route's end is handed back to
  // SUMO (a placed vehicle never passes its arrival point). Follow: sets each planned
  // vehicle's speed to its plan's next step (and once a second asks for the plan's lane);
  // a plan that ends gives the vehicle back to SUMO.
  void drive(Session& session);

  const DriveCounts& counts() const { return counts_; }
  DriveRealism realism() const;
  // When each vehicle was driven (the driven group's steps), for measure_undriven.
  const DrivenSpans& driven_spans() const { return spans_; }
  // The graph the off-road check of the motion summaries uses (not owned; null: none).
  void set_lane_graph(const maps::LaneGraph* graph);
  // The ids listed that never got a plan (no such vehicle, or never forecast).
  std::vector<std::string> never_driven() const;

 private:
  void follow(Session& session);

  DriveSelection selection_;
  std::vector<std::string> order_;  // listed, then drawn
  std::size_t listed_ = 0;          // the first listed_ of order_ were listed by id
  std::unordered_set<std::string> ids_, ever_planned_, seen_, edges_;
  std::unordered_map<std::string, DrivePlan> plans_;
  struct Where {
    std::string road;
    int lane_index = 0;
  };
  std::unordered_map<std::string, Where> where_;  // planned vehicles at the last step
  DriveCounts counts_;
  std::unordered_set<std::string> contact_, overlapped_;  // pairs "a|b" in contact; drivers
  std::unordered_set<std::string> next_contact_;
  std::optional<MotionMeter> meter_;  // group 0 = driven, 1 = SUMO's
  DrivenSpans spans_;
  std::unordered_map<std::string, double> driven_at_;  // planned vehicles: the last step's time
  DriveRealism realism_;  // the limits and the off-road flag; the summaries are the meter's
  void measure(const SceneSnapshot& snapshot);
};

}  // namespace lgt::sim
