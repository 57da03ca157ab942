// Scripted events (lgt run --events FILE.json, docs/formats.md): what happens to the traffic
// at a time or when a vehicle reaches an edge — a vehicle brakes hard to a stop, a lane or
// an edge closes, a speed limit changes, a traffic light switches phase or programme,
// demand surges — applied through libsumo on the stepping thread; and the forecast error
// of the vehicles around each event before, during and after it, with the time the
// forecasts take to recover.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lgt/sim/closed_loop.h"
#include "lgt/sim/loop_observer.h"

namespace lgt::sim {

enum class EventKind { kBrake, kCloseLane, kCloseEdge, kSpeedLimit, kSignal, kSurge };
// "brake", "close_lane", "close_edge", "speed_limit", "signal", "surge".
const char* to_string(EventKind k);
bool event_kind_from_string(const std::string& s, EventKind* out);

struct ScriptedEvent {
  EventKind kind = EventKind::kBrake;
  std::string name;  // for tables and file names (default "<type> <target>")
  int line = 0;      // where it is in the events file (messages)
  // The trigger: at `at_s` simulated seconds, or (NaN) when `vehicle` first drives on
  // `on_edge` (SUMO edge id).
  double at_s = std::numeric_limits<double>::quiet_NaN();
  std::string on_edge;
  std::string vehicle;  // brake: who brakes; on_edge triggers: who reaches the edge
  std::string target;   // the lane, edge or traffic light (tls id) it acts on
  // How long it lasts: brake = held at a stop after stopping; the others until they are
  // undone (lane/edge reopened, old limit, programme and demand back). NaN: to the end of
  // the run (a brake: 10 s).
  double duration_s = std::numeric_limits<double>::quiet_NaN();
  double decel_mps2 = 7.5;  // brake
  double speed_mps = 0.0;   // speed_limit
  int phase = -1;           // signal: switch to this phase index ...
  std::string program;      // ... or to this programme
  double factor = 1.0;      // surge: demand scale multiplied by this
};

struct EventSettings {
  double radius_m = 150.0;  // forecasts of vehicles this close to the event's place count
  double window_s = 30.0;   // the before and after windows
};

// What an event did and how the forecasts around it fared. Windows by forecast time t0,
// with tf the event's start, te its end and 6 s the horizon: before = [tf - 6 - W, tf - 6)
// (graded entirely before the event), affected = [tf - 6, te) (horizons overlapping it),
// after = [te, te + W). The timeline has one bin per second of t0 over [tf - 6 - W, te + W).
// recovery_s: the first t0 >= tf from which the mean minFDE6 of the next 3 one-second bins
// is within the tolerance of the before level (<= 1.2 x before + 0.2 m), minus tf; null
// when it never gets there in the window (or nothing was graded before).
struct EventWindow {
  std::size_t count = 0, misses = 0;
  double sum_fde6 = 0.0;
  double min_fde6() const;  // NaN when empty
  double mr6() const;
};

struct EventReport {
  ScriptedEvent event;
  bool fired = false;
  std::string skipped;  // why it did not act (e.g. the vehicle had left), "" otherwise
  double start_s = std::numeric_limits<double>::quiet_NaN();
  double end_s = std::numeric_limits<double>::quiet_NaN();
  std::optional<Eigen::Vector2d> place_m;  // none for a surge: every vehicle counts
  EventWindow before, affected, after;
  std::optional<double> recovery_s;
  double timeline_start_s = 0.0;      // t0 of the first bin
  std::vector<EventWindow> timeline;  // one-second bins
};

// An event that has acted, as observers on the other thread may read it while the loop
// runs (EventScript::fired_so_far).
struct FiredEvent {
  std::size_t index = 0;  // in file order
  std::string name;
  double start_s = 0.0;
  std::optional<Eigen::Vector2d> place_m;  // none for a surge
};

// The step hook that applies the events and the observer that collects the graded
// forecasts around them (LoopOptions::step_hooks and ::observers: both on one object; the
// two threads touch separate state, read together by reports() after the loop).
class EventScript : public StepHook, public LoopObserver {
 public:
  EventScript(std::vector<ScriptedEvent> events, EventSettings settings, std::string file);
  // Checks every lane, edge and traffic light against the loaded network; throws
  // lgt::InputError "<file>:<line>: ..." naming the id. Call once the session is loaded.
  void check(const Session& session) const;
  void before_step(Session& session) override;
  void on_graded(const GradedForecast& g) override;
  // After the loop: one report per event, in file order. `run_end_s` closes the events
  // that last to the end.
  std::vector<EventReport> reports(double run_end_s) const;
  const std::vector<ScriptedEvent>& events() const { return events_; }
  const EventSettings& settings() const { return settings_; }
  // The events that have acted so far, in firing order, from the `first`-th on (an
  // observer that keeps count asks only for the new ones); safe to call from any thread
  // (e.g. an observer's, which runs behind the stepping thread).
  std::vector<FiredEvent> fired_since(std::size_t first) const;

 private:
  struct State {
    bool fired = false, ended = false, holding = false;
    std::string skipped;
    double start_s = std::numeric_limits<double>::quiet_NaN();
    double end_s = std::numeric_limits<double>::quiet_NaN();
    double hold_at_s = std::numeric_limits<double>::quiet_NaN();  // brake: stopped by then
    std::optional<Eigen::Vector2d> place;
    // What to restore at the end.
    std::vector<std::pair<std::string, double>> old_speeds;  // lane -> max speed
    std::vector<std::string> closed_lanes;
    std::vector<std::vector<std::string>> old_allowed;
    std::string old_program;
    double old_scale = 1.0;
  };
  void fire(Session& session, std::size_t i, double now_s);
  void finish(Session& session, std::size_t i, double now_s);
  struct Graded {
    double t0_s, fde6;
    Eigen::Vector2d origin;
    bool miss;
  };
  std::vector<ScriptedEvent> events_;
  EventSettings settings_;
  std::string file_;
  std::vector<State> state_;    // stepping thread
  std::vector<Graded> graded_;  // worker thread
  mutable std::mutex fired_mutex_;
  std::vector<FiredEvent> fired_;  // written by the stepping thread, read by any
};

// metrics.json "events": one object per report (docs/formats.md).
nlohmann::json to_json(const std::vector<EventReport>& reports, const EventSettings& settings);

}  // namespace lgt::sim
