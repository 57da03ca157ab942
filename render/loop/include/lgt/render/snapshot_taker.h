// Pictures of chosen forecasts of a closed-loop run, as a loop observer: keeps what the
// picture of a forecast the selector may want needs and its grade does not bring back
// (the vehicles of its tick, shared; the target's history; the traffic lights) until the
// forecast is graded, then hands the chosen scenes to a background writer. The pictures
// are drawn on the writer's own thread, so snapshots do not keep the loop serial.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "lgt/maps/lane_graph.h"
#include "lgt/render/snapshots.h"
#include "lgt/sim/events.h"
#include "lgt/sim/loop_observer.h"

namespace lgt::render {

class SnapshotTaker : public sim::LoopObserver {
 public:
  // Creates <run_dir>/snapshots (lgt::InputError on a bad size or folder). `graph` must
  // outlive the taker.
  SnapshotTaker(const std::filesystem::path& run_dir, const maps::LaneGraph& graph,
                SnapshotPolicy policy, SnapshotOptions options);

  // Also pictures, whatever the policy, of the forecasts of the `per_event` vehicles
  // nearest each scripted event (within its radius) made at the first tick at or after
  // the event starts; titled "at <event name>". Events without a place (surge) get none.
  // `events` must outlive the taker.
  void picture_events(const sim::EventScript* events, std::size_t per_event);

  void on_forecasts(const std::vector<sim::Forecast>& forecasts, const sim::SceneSnapshot& s,
                    const sim::History& h) override;
  void on_graded(const sim::GradedForecast& g) override;

  struct Finished {
    std::size_t pictures = 0;
    bool animation_written = false;
  };
  // Draws the worst-k pictures, writes index.html/index.md and, when animate_vehicle is
  // set, that vehicle's animation to animation_out. Once only; rethrows a drawing error.
  Finished finish(const std::string& title, const std::string& animate_vehicle = {},
                  const std::filesystem::path& animation_out = {});

  const std::filesystem::path& folder() const { return writer_.folder(); }
  // Time the loop spent on snapshots: keeping scenes, handing them over, and at finish()
  // waiting for the last pictures, the index and the animation.
  double loop_seconds() const { return seconds_; }
  // The drawing thread's busy time (renderer set-up, pictures, index, animation).
  double drawing_seconds() const { return drawing_s_; }
  // Forecasts kept waiting for their grade (bounded: see on_forecasts).
  std::size_t kept() const { return kept_.size(); }

 private:
  struct Kept {
    std::shared_ptr<const std::vector<sim::VehicleState>> vehicles;  // at t0, shared per tick
    std::vector<sim::HistoryPoint> history;                          // up to t0
    double t0_s = 0.0;
    std::shared_ptr<const std::vector<std::string>> signal_lanes;  // traffic lights at t0
    std::string signal_states;
    std::shared_ptr<const std::vector<std::string>> driven;  // driven vehicles at t0, per tick
    std::string event;  // "" or the scripted event it is pictured for
  };
  // Marks the forecasts at the events that started by this tick (picture_events).
  std::unordered_map<std::string, std::string> event_picks(
      const std::vector<sim::Forecast>& forecasts, const sim::SceneSnapshot& s);
  void drop_ungraded(double now_s);
  static std::string key(const std::string& id, double t);

  double seconds_ = 0.0, drawing_s_ = 0.0, next_sweep_s_ = 0.0;
  SnapshotSelector selector_;
  BackgroundSnapshotWriter writer_;
  std::unordered_map<std::string, Kept> kept_;
  const sim::EventScript* events_ = nullptr;
  std::size_t per_event_ = 0, events_pictured_ = 0;  // fired events handled so far
};

}  // namespace lgt::render
