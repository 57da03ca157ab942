// Online grading: forecasts wait until the simulation reaches the end of their horizon.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "lgt/sim/calibration.h"
#include "lgt/sim/forecast.h"
#include "lgt/sim/metrics.h"
#include "lgt/sim/plausibility.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

// What the vehicle did over the horizon, from what SUMO knows (roads and lanes driven):
// a junction passage is a turn when the heading changed by more than 45 degrees.
enum class Maneuver : std::uint8_t {
  kKeepLane,
  kLaneChange,
  kJunctionStraight,
  kTurnLeft,
  kTurnRight
};
inline constexpr int kNumManeuvers = 5;
const char* to_string(Maneuver m);
bool maneuver_from_string(const std::string& s, Maneuver* out);

// How long the vehicle had been seen when it was forecast: under 2 s, 2 s up to the full
// history window, the full window (50 steps at 10 Hz, what the predictor reads). Vehicles
// just inserted are forecast from little history; on the held-out motorway ramp they
// missed 2-3 times as often as the others (results/lgt_eval.md).
enum class HistoryBin : std::uint8_t { kUnder2s, k2sToFull, kFull };
inline constexpr int kNumHistoryBins = 3;
const char* to_string(HistoryBin h);
// The bin of a history of `points` observed steps `step_s` apart (seen for (points - 1) x
// step_s), out of a window of `capacity`.
HistoryBin history_bin(std::size_t points, std::size_t capacity, double step_s);

// Why a forecast could not be graded.
// kDriven: the predictor drove the vehicle (LoopOptions::drive), so its own forecasts would
// be graded against themselves.
enum class Unscorable : std::uint8_t { kLeftNetwork, kTeleported, kCollided, kRunEnded, kDriven };
inline constexpr int kNumUnscorable = 5;
const char* to_string(Unscorable u);

struct GradedForecast {
  std::string scenario_id;  // "<scenario>@<t0>"
  AgentClass cls = AgentClass::kCar;
  Maneuver maneuver = Maneuver::kKeepLane;
  std::optional<HistoryBin> history;  // unset: not known (lgt score), in no history group
  ForecastScore score;
  Forecast forecast;
  std::vector<Eigen::Vector2d> truth;       // kHorizonSteps points
  std::optional<Eigen::Vector2d> origin_m;  // the position at t0, when known
  // The plausibility checks of the graded modes and the truth (empty modes: not checked).
  ForecastPlausibility plausibility;
};

// Aggregates over a run: overall, by class, by manoeuvre, by history, plus unscorable
// counts; the plausibility of the modes and of the truth, and the calibration of the
// probabilities (both over the whole run).
struct RunMetrics {
  MetricAccumulator overall;
  HorizonAccumulator by_horizon;  // all graded forecasts, error at 1 ... 6 s
  std::array<MetricAccumulator, kNumAgentClasses> by_class;
  std::array<MetricAccumulator, kNumManeuvers> by_maneuver;
  std::array<MetricAccumulator, kNumHistoryBins> by_history;
  std::array<std::size_t, kNumUnscorable> unscorable{};
  RunPlausibility plausibility;
  CalibrationAccumulator calibration;
  PlausibilityLimits plausibility_limits;  // what the plausibility was checked against
  bool plausibility_has_origin = true;     // trajectories started at the t0 position
  void add(const GradedForecast& g);
};

std::string make_scenario_id(const std::string& scenario, double t0_s);

class Scorer {
 public:
  // step_length_s: the simulation step; must divide the forecast step (0.1 s). Every
  // graded forecast is also checked for plausibility by `checker` (from the position at
  // t0; off-road when the checker has a lane graph).
  Scorer(std::string scenario, double step_length_s,
         PlausibilityChecker checker = PlausibilityChecker());

  // Queues a forecast made at snapshot time t0 for `vehicle` (its state at t0), seen for
  // `history` when it was made.
  void submit(Forecast forecast, const VehicleState& vehicle,
              HistoryBin history = HistoryBin::kFull);
  // Feeds the state after one more step; returns the forecasts whose horizon ended now.
  std::vector<GradedForecast> observe(const SceneSnapshot& snapshot);
  // Counts a forecast that is not submitted, by cause (e.g. kDriven).
  void not_graded(Unscorable why) { ++metrics_.unscorable[static_cast<int>(why)]; }
  // Ends the run: what is still pending is counted as kRunEnded.
  void finish();

  const RunMetrics& metrics() const { return metrics_; }
  std::size_t pending() const { return pending_count_; }

 private:
  // What the scorer keeps of a vehicle's drive at each step since its oldest pending t0.
  // One point per vehicle per step, shared by all its pending forecasts: grading reads the
  // truth and the manoeuvre off this track instead of every forecast copying its own.
  struct TrackPoint {
    Eigen::Vector2d center_m;
    double heading_rad;
    std::int32_t road_epoch;  // +1 each time the vehicle is on a different road
    std::int32_t lane_index;
    bool internal;  // on a junction-internal lane
  };
  struct Pending {
    Forecast forecast;
    AgentClass cls;
    HistoryBin history;
    std::int64_t t0_step;
    double length_m;  // the vehicle's, for the off-road check of its centre
  };
  struct Track {
    std::vector<TrackPoint> points;  // points[i] is the state at step first_step + i
    std::int64_t first_step = 0;
    std::string road;  // the road of the newest point
    std::int32_t road_epoch = 0;
    std::int64_t last_seen_step = -1;
    std::vector<Pending> pending;  // in submission order, so oldest t0 first
    void append(std::int64_t step, const VehicleState& v);
  };
  std::int64_t step_of(double time_s) const;
  GradedForecast grade(const Track& track, Pending&& p) const;
  void drop(const std::string& id, Unscorable why);

  std::string scenario_;
  double step_length_s_;
  PlausibilityChecker checker_;
  int steps_per_point_;
  std::unordered_map<std::string, Track> tracks_;  // vehicles with pending forecasts
  std::size_t pending_count_ = 0;
  RunMetrics metrics_;
};

}  // namespace lgt::sim
