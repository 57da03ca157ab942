#include "lgt/render/snapshot_taker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string_view>
#include <unordered_set>

namespace lgt::render {
namespace {

// Adds the time until its end to `total`.
struct Timer {
  explicit Timer(double& total) : total_(total) {}
  ~Timer() {
    total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double& total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

SnapshotTaker::SnapshotTaker(const std::filesystem::path& run_dir, const maps::LaneGraph& graph,
                             SnapshotPolicy policy, SnapshotOptions options)
    : selector_(std::move(policy)), writer_(run_dir, std::move(options), graph) {}

void SnapshotTaker::picture_events(const sim::EventScript* events, std::size_t per_event) {
  events_ = events;
  per_event_ = per_event;
}

std::unordered_map<std::string, std::string> SnapshotTaker::event_picks(
    const std::vector<sim::Forecast>& forecasts, const sim::SceneSnapshot& s) {
  std::unordered_map<std::string, std::string> picks;
  if (!events_ || per_event_ == 0) return picks;
  const double radius = events_->settings().radius_m;
  std::unordered_set<std::string_view> forecast_ids;
  for (const auto& e : events_->fired_since(events_pictured_)) {
    if (e.start_s > s.time_s + 1e-6) break;  // not yet: fired after this tick's state
    ++events_pictured_;
    if (!e.place_m) continue;
    if (forecast_ids.empty()) {
      for (const auto& f : forecasts) forecast_ids.insert(f.vehicle_id);
    }
    std::vector<std::pair<double, const std::string*>> near;
    for (const auto& v : s.vehicles) {
      const double d = (v.center_m - *e.place_m).norm();
      if (d <= radius && forecast_ids.count(v.id)) near.emplace_back(d, &v.id);
    }
    std::sort(near.begin(), near.end());
    if (near.size() > per_event_) near.resize(per_event_);
    for (const auto& [d, id] : near) picks.emplace(key(*id, s.time_s), e.name);
  }
  return picks;
}

void SnapshotTaker::on_forecasts(const std::vector<sim::Forecast>& forecasts,
                                 const sim::SceneSnapshot& s, const sim::History& h) {
  const Timer t(seconds_);
  drop_ungraded(s.time_s);
  std::shared_ptr<const std::vector<sim::VehicleState>> vehicles;
  std::shared_ptr<std::vector<std::string>> driven;
  const auto picks = event_picks(forecasts, s);
  for (const auto& f : forecasts) {
    const bool wanted = selector_.wants(f.vehicle_id, f.time_s);
    const auto pick = picks.empty() ? picks.end() : picks.find(key(f.vehicle_id, f.time_s));
    if (!wanted && pick == picks.end()) continue;
    if (!vehicles) {
      vehicles = std::make_shared<const std::vector<sim::VehicleState>>(s.vehicles);
      driven = std::make_shared<std::vector<std::string>>();
      for (const auto& d : forecasts) {
        if (d.driven) driven->push_back(d.vehicle_id);
      }
    }
    // The modes come back with the grade; only what is gone by then is kept.
    Kept k{vehicles,
           {},
           f.time_s,
           s.signal_lanes,
           s.signal_states,
           driven,
           pick == picks.end() ? std::string() : pick->second};
    const auto past = h.of(f.vehicle_id);
    k.history.assign(past.begin(), past.end());
    kept_[key(f.vehicle_id, f.time_s)] = std::move(k);
  }
}

void SnapshotTaker::on_graded(const sim::GradedForecast& g) {
  const Timer t(seconds_);
  const auto it = kept_.find(key(g.forecast.vehicle_id, g.forecast.time_s));
  if (it == kept_.end()) return;
  Kept k = std::move(it->second);
  kept_.erase(it);
  // Worst-k: a grade that cannot make the cut costs no scene.
  if (k.event.empty() && !selector_.may_select(g.score.min_fde6)) return;
  auto scene = make_forecast_scene(g.forecast.vehicle_id, g.forecast.time_s, *k.vehicles, k.history,
                                   g.truth, g.forecast.modes, g.forecast.probabilities, g.score);
  scene.title = k.event.empty() ? g.scenario_id : g.scenario_id + " at " + k.event;
  scene.signal_lanes = std::move(k.signal_lanes);
  scene.signal_states = std::move(k.signal_states);
  if (k.driven) scene.driven_ids = *k.driven;
  // An event's picture is drawn as it is, not offered to the selector (no second copy).
  if (!k.event.empty()) {
    writer_.write(std::move(scene));
    return;
  }
  for (auto& chosen : selector_.offer(std::move(scene))) writer_.write(std::move(chosen));
}

SnapshotTaker::Finished SnapshotTaker::finish(const std::string& title,
                                              const std::string& animate_vehicle,
                                              const std::filesystem::path& animation_out) {
  const Timer t(seconds_);
  for (auto& chosen : selector_.finish()) writer_.write(std::move(chosen));
  const auto done = writer_.finish(title, animate_vehicle, animation_out);
  drawing_s_ = done.drawing_s;
  return {done.records.size(), done.animation_written};
}

// Forecasts of vehicles that left the network are never graded: forget them once their
// horizon is well past (every 10 simulated seconds, a pass over what is kept).
void SnapshotTaker::drop_ungraded(double now_s) {
  if (now_s < next_sweep_s_) return;
  next_sweep_s_ = now_s + 10.0;
  const double horizon_s = sim::kHorizonSteps * sim::kForecastStepS;
  for (auto it = kept_.begin(); it != kept_.end();) {
    it = it->second.t0_s < now_s - horizon_s - 2.0 ? kept_.erase(it) : std::next(it);
  }
}

std::string SnapshotTaker::key(const std::string& id, double t) {
  return id + "@" + std::to_string(std::llround(t * 10.0));
}

}  // namespace lgt::render
