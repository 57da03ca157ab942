// The closed-loop driver: steps SUMO, keeps histories, asks for forecasts on every
// prediction tick and grades them online. Knows no predictor type: forecasts come from a
// callback, so sim/ stays free of LibTorch.
#pragma once

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/sim/drive.h"
#include "lgt/sim/forecast.h"
#include "lgt/sim/loop_observer.h"
#include "lgt/sim/plausibility.h"
#include "lgt/sim/scorer.h"
#include "lgt/sim/session.h"
#include "lgt/sim/snapshot.h"

namespace lgt::sim {

// Acts on SUMO before each step, on the stepping thread (scripted events: events.h). The
// loop calls before_step(session) of every hook, in order, before every step and before
// the observers see the state it acts on (so what a hook records by a state's time is
// there when that state's forecasts reach an observer); a hook may call Session's setters
// but must not step.
class StepHook {
 public:
  virtual ~StepHook() = default;
  virtual void before_step(Session& session) = 0;
};

// Forecasts for `targets` (vehicle ids present in the snapshot), one per target, in order.
using ForecastFn =
    std::function<std::vector<Forecast>(const SceneSnapshot& snapshot, const History& history,
                                        const std::vector<std::string>& targets)>;

struct LoopOptions {
  std::string scenario = "scenario";  // name used in scenario ids
  double predict_every_s = 1.0;       // prediction tick
  double min_history_s = 1.0;         // vehicles seen for less are not forecast yet
  std::size_t history_steps = 50;     // 5 s at 10 Hz
  double progress_every_s = 1.0;      // simulated seconds between on_progress calls
  // Told about every step, grade, tick and progress (loop_observer.h); not owned, called in
  // this order.
  std::vector<LoopObserver*> observers;
  std::vector<StepHook*> step_hooks;  // not owned; see StepHook
  // true: SUMO steps on the calling thread while one worker thread keeps the histories,
  // forecasts and grades, a few steps behind (SUMO's state is read straight into a free
  // slot of a small ring the worker drains in order).
  // The results are the same either way (the worker sees every snapshot in order); the
  // observers are then called on the worker thread. false: all on the calling thread.
  bool pipelined = true;
  // Vehicles the predictor drives (drive.h: by id or by a seeded share of the departures;
  // placed along their most probable mode from each tick to the next). Their own
  // forecasts are not graded (Unscorable::kDriven). Driving needs each tick's forecasts
  // before SUMO's next step, so a loop that drives runs serially.
  DriveSelection drive;
  std::size_t pipeline_depth = 32;  // snapshots in flight before SUMO waits for the worker
  // The plausibility checks of graded forecasts (plausibility.h); the off-road check needs
  // the lane graph of the network (not owned; null: off-road is not checked).
  PlausibilityLimits plausibility;
  const maps::LaneGraph* lane_graph = nullptr;
  // Stops the run early once non-zero (a signal handler may set it: a lock-free atomic).
  // It is read before every SUMO step and, pipelined, before the worker takes the next
  // snapshot: the loop then steps no more and grades nothing more, forecasts still waiting
  // for their horizon count as Unscorable::kRunEnded, and LoopResult::stopped is set.
  // Not owned; null: the loop runs to the session's end.
  const std::atomic<int>* stop = nullptr;
};

struct LoopResult {
  RunMetrics metrics;
  // Steps graded and the simulated time of the last of them (for a stopped pipelined run,
  // SUMO may have stepped a few more that were not looked at).
  std::size_t steps = 0, forecasts = 0, max_vehicles = 0;
  double sim_time_s = 0.0;
  bool stopped = false;  // LoopOptions::stop ended the run before the session's end
  // Wall time split: SUMO stepping (step_s includes read_s, reading the states), history,
  // forecasting, scoring. Pipelined, history/predict/score are the worker's times (they
  // overlap the stepping), handoff_s is what the stepping thread spent handing snapshots
  // to the worker and stall_s what it waited for a free slot (the worker falling behind).
  double wall_s = 0.0, step_s = 0.0, read_s = 0.0, history_s = 0.0, predict_s = 0.0, score_s = 0.0;
  double handoff_s = 0.0, stall_s = 0.0;
  bool pipelined = false;
  // Steps in which a driven vehicle was placed, placements SUMO refused (the vehicle is then
  // left to SUMO until its next forecast) and plans dropped because the vehicle reached the
  // last edge of its route (SUMO finishes the trip: a placed vehicle never arrives).
  std::size_t driven_steps = 0, drive_refused = 0, drive_handed_back = 0;
  // Follow mode (DriveCounts): lane changes asked of SUMO, modes heading off the route.
  std::size_t drive_lane_changes = 0, drive_off_route = 0;
  DriveMode drive_mode = DriveMode::kReplay;
  // How the driven vehicles moved while driven, against the vehicles SUMO drove (and, once
  // the caller has made the counterfactual run, against themselves undriven).
  DriveRealism drive_realism;
  DrivenSpans driven_spans;  // when each driven vehicle was driven (measure_undriven)
  // Box overlaps of placed vehicles with others (DriveCounts::overlaps) and the placed
  // vehicles in at least one: contacts SUMO's same-lane check does not see.
  std::size_t drive_overlaps = 0, drive_overlapping_vehicles = 0;
  std::vector<std::string> never_driven;  // ids in LoopOptions::drive.ids never forecast
  std::vector<std::string> driven;        // every vehicle selected to be driven
  std::size_t collided_vehicles = 0;      // vehicles SUMO reported in collisions (removed)
  // Process CPU time (all threads) over the run.
  double cpu_s = 0.0;
};

// What a run folder's manifest records of the loop (metrics.json "manifest"): steps,
// simulated_s, forecasts, max_vehicles, pipelined, the drive counts, collided_vehicles and
// timing_s {sumo_step, read_states, history, predict, score, handoff, stall, cpu}. The
// metrics themselves are to_json(result.metrics) (results.h).
nlohmann::json to_json(const LoopResult& result);

// Runs until the session finishes (or LoopOptions::stop). `forecast` may be empty (bare stepping,
// for benchmarks).
LoopResult run_closed_loop(Session& session, const ForecastFn& forecast,
                           const LoopOptions& options);

// What history, forecasting and scoring add to bare SUMO stepping, measured in one process:
// `reps` bare runs (SessionOptions::observe = false) alternate with `reps` closed-loop runs
// of the same scenario; the best of each is kept, so background load hurts both alike.
struct OverheadReport {
  double bare_s = 0.0, full_s = 0.0;          // best wall times
  double ratio = 0.0;                         // full_s / bare_s
  double bare_cpu_s = 0.0, full_cpu_s = 0.0;  // process CPU time of those best runs
  double cpu_ratio = 0.0;                     // full_cpu_s / bare_cpu_s
  int reps = 0;
  LoopResult full;  // the last closed-loop run (its breakdown)
};
// With `baseline`, the first arm of each repetition is that closed loop instead of bare
// stepping (bare_s is then its time): e.g. the cost of driving vehicles, undriven against
// driven, as a ratio measured in one process.
OverheadReport measure_overhead(SessionOptions session_options, const ForecastFn& forecast,
                                const LoopOptions& options, int reps,
                                const std::function<void(int, const OverheadReport&)>& on_rep = {},
                                const LoopOptions* baseline = nullptr);

}  // namespace lgt::sim
