#include "lgt/sim/scorer.h"

#include <cmath>
#include <cstdio>

#include "lgt/maps/error.h"

namespace lgt::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurnThresholdRad = 45.0 * kPi / 180.0;

double wrap_angle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

bool is_internal(const std::string& road) { return !road.empty() && road[0] == ':'; }

}  // namespace

const char* to_string(Maneuver m) {
  switch (m) {
    case Maneuver::kKeepLane:
      return "keep_lane";
    case Maneuver::kLaneChange:
      return "lane_change";
    case Maneuver::kJunctionStraight:
      return "junction_straight";
    case Maneuver::kTurnLeft:
      return "turn_left";
    case Maneuver::kTurnRight:
      return "turn_right";
  }
  return "keep_lane";
}

bool maneuver_from_string(const std::string& s, Maneuver* out) {
  for (int i = 0; i < kNumManeuvers; ++i) {
    if (s == to_string(static_cast<Maneuver>(i))) {
      *out = static_cast<Maneuver>(i);
      return true;
    }
  }
  return false;
}

const char* to_string(HistoryBin h) {
  switch (h) {
    case HistoryBin::kUnder2s:
      return "under_2s";
    case HistoryBin::k2sToFull:
      return "2s_to_full";
    case HistoryBin::kFull:
      return "full";
  }
  return "full";
}

HistoryBin history_bin(std::size_t points, std::size_t capacity, double step_s) {
  if (points >= capacity) return HistoryBin::kFull;
  // Seen for the time from its first observed step to t0: 21 points at 0.1 s are 2 s.
  if (points < 2 || static_cast<double>(points - 1) * step_s < 2.0 - 1e-9) {
    return HistoryBin::kUnder2s;
  }
  return HistoryBin::k2sToFull;
}

const char* to_string(Unscorable u) {
  switch (u) {
    case Unscorable::kLeftNetwork:
      return "left_network";
    case Unscorable::kTeleported:
      return "teleported";
    case Unscorable::kCollided:
      return "collided";
    case Unscorable::kRunEnded:
      return "run_ended";
    case Unscorable::kDriven:
      return "driven";
  }
  return "left_network";
}

void RunMetrics::add(const GradedForecast& g) {
  overall.add(g.score);
  by_horizon.add(g.score);
  by_class[static_cast<int>(g.cls)].add(g.score);
  by_maneuver[static_cast<int>(g.maneuver)].add(g.score);
  if (g.history) by_history[static_cast<int>(*g.history)].add(g.score);
  if (!g.plausibility.modes.empty()) plausibility.add(g.plausibility);
  if (g.score.best_mode >= 0) calibration.add(g.forecast.probabilities, g.score.best_mode);
}

std::string make_scenario_id(const std::string& scenario, double t0_s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", t0_s);
  return scenario + "@" + buf;
}

Scorer::Scorer(std::string scenario, double step_length_s, PlausibilityChecker checker)
    : scenario_(std::move(scenario)), step_length_s_(step_length_s), checker_(checker) {
  metrics_.plausibility_limits = checker_.limits();
  const double ratio = kForecastStepS / step_length_s;
  steps_per_point_ = static_cast<int>(std::lround(ratio));
  if (steps_per_point_ < 1 || std::abs(ratio - steps_per_point_) > 1e-6) {
    throw InputError("step length " + std::to_string(step_length_s) +
                     " s does not divide the forecast step of 0.1 s");
  }
}

std::int64_t Scorer::step_of(double time_s) const {
  return static_cast<std::int64_t>(std::llround(time_s / step_length_s_));
}

void Scorer::Track::append(std::int64_t step, const VehicleState& v) {
  if (v.road_id != road) {
    road = v.road_id;
    ++road_epoch;
  }
  points.push_back({v.center_m, v.heading_rad, road_epoch, v.lane_index, is_internal(v.road_id)});
  last_seen_step = step;
}

void Scorer::submit(Forecast forecast, const VehicleState& vehicle, HistoryBin history) {
  if (forecast.modes.empty()) throw Error("forecast for " + vehicle.id + " has no modes");
  for (const auto& m : forecast.modes) {
    if (static_cast<int>(m.size()) != kHorizonSteps) {
      throw Error("forecast for " + vehicle.id + " has a mode of " + std::to_string(m.size()) +
                  " steps, expected " + std::to_string(kHorizonSteps));
    }
  }
  const std::int64_t t0 = step_of(forecast.time_s);
  Track& track = tracks_[vehicle.id];
  if (!track.points.empty() && track.last_seen_step == t0 - 1) {
    track.append(t0, vehicle);  // submitted before this step was observed
  } else if (track.points.empty() || track.last_seen_step != t0) {
    // A new track, or one with a hole before t0: what it still waits for cannot be graded.
    if (!track.pending.empty()) {
      metrics_.unscorable[static_cast<int>(Unscorable::kLeftNetwork)] += track.pending.size();
      pending_count_ -= track.pending.size();
      track.pending.clear();
    }
    track.points.clear();
    track.first_step = t0;
    track.append(t0, vehicle);
  }
  track.pending.push_back({std::move(forecast), vehicle.cls, history, t0, vehicle.length_m});
  ++pending_count_;
}

void Scorer::drop(const std::string& id, Unscorable why) {
  const auto it = tracks_.find(id);
  if (it == tracks_.end()) return;
  metrics_.unscorable[static_cast<int>(why)] += it->second.pending.size();
  pending_count_ -= it->second.pending.size();
  tracks_.erase(it);
}

GradedForecast Scorer::grade(const Track& track, Pending&& p) const {
  // Truth point k (k = 1..60) is the state at t0 + k * 0.1 s.
  const auto at = [&](std::int64_t k) -> const TrackPoint& {
    return track
        .points[static_cast<std::size_t>(p.t0_step - track.first_step + k * steps_per_point_)];
  };
  const TrackPoint& start = at(0);
  const TrackPoint& last = at(kHorizonSteps);
  GradedForecast g;
  g.truth.reserve(kHorizonSteps);
  bool crossed_junction = start.internal, changed_lane = false;
  for (int k = 1; k <= kHorizonSteps; ++k) {
    const TrackPoint& q = at(k);
    g.truth.push_back(q.center_m);
    crossed_junction = crossed_junction || q.internal;
    // A lane change: another lane of the road the vehicle started on, same passage.
    changed_lane = changed_lane || (!q.internal && q.road_epoch == start.road_epoch &&
                                    q.lane_index != start.lane_index);
  }
  g.scenario_id = make_scenario_id(scenario_, p.forecast.time_s);
  g.cls = p.cls;
  g.history = p.history;
  const double turn = wrap_angle(last.heading_rad - start.heading_rad);
  const bool left_road = last.road_epoch != start.road_epoch;
  if (crossed_junction || (left_road && std::abs(turn) > kTurnThresholdRad)) {
    g.maneuver = turn > kTurnThresholdRad    ? Maneuver::kTurnLeft
                 : turn < -kTurnThresholdRad ? Maneuver::kTurnRight
                                             : Maneuver::kJunctionStraight;
  } else if (changed_lane) {
    g.maneuver = Maneuver::kLaneChange;
  } else {
    g.maneuver = Maneuver::kKeepLane;
  }
  g.score = score_forecast(p.forecast.modes, p.forecast.probabilities, g.truth);
  g.origin_m = start.center_m;
  g.plausibility = check_forecast(checker_, g.origin_m, p.forecast.modes, p.forecast.probabilities,
                                  g.truth, g.cls, VehicleBody{p.length_m, start.heading_rad});
  g.forecast = std::move(p.forecast);
  return g;
}

std::vector<GradedForecast> Scorer::observe(const SceneSnapshot& snapshot) {
  std::vector<GradedForecast> done;
  // A teleport or a collision removal is a jump, never motion to grade.
  for (const auto& id : snapshot.teleported) drop(id, Unscorable::kTeleported);
  for (const auto& id : snapshot.collided) drop(id, Unscorable::kCollided);
  if (tracks_.empty()) return done;

  const std::int64_t step = step_of(snapshot.time_s);
  const std::int64_t horizon = std::int64_t{kHorizonSteps} * steps_per_point_;
  std::size_t current = 0;  // tracks that are still open and have this step
  std::vector<std::string> gapped;
  for (const auto& v : snapshot.vehicles) {
    const auto it = tracks_.find(v.id);
    if (it == tracks_.end()) continue;
    Track& track = it->second;
    if (track.last_seen_step == step) {  // already has this step (submitted first)
      ++current;
      continue;
    }
    if (track.last_seen_step != step - 1) {
      gapped.push_back(v.id);  // a missed step: the track is not the motion any more
      continue;
    }
    track.append(step, v);
    // Grade what is complete: pending is oldest first, so stop at the first open one.
    std::size_t n_done = 0;
    while (n_done < track.pending.size() && track.pending[n_done].t0_step + horizon <= step) {
      GradedForecast g = grade(track, std::move(track.pending[n_done]));
      metrics_.add(g);
      done.push_back(std::move(g));
      ++n_done;
    }
    if (n_done > 0) {
      track.pending.erase(track.pending.begin(),
                          track.pending.begin() + static_cast<std::ptrdiff_t>(n_done));
      pending_count_ -= n_done;
      if (track.pending.empty()) {
        tracks_.erase(it);
        continue;
      }
      // Forget the points before the oldest open t0.
      const auto keep_from = track.pending.front().t0_step - track.first_step;
      track.points.erase(track.points.begin(), track.points.begin() + keep_from);
      track.first_step = track.pending.front().t0_step;
    }
    ++current;
  }
  for (const auto& id : gapped) drop(id, Unscorable::kLeftNetwork);
  // Vehicles with pending forecasts that are gone left the network before the horizon.
  if (current != tracks_.size()) {
    std::vector<std::string> gone;
    for (const auto& [id, track] : tracks_) {
      if (track.last_seen_step != step) gone.push_back(id);
    }
    for (const auto& id : gone) drop(id, Unscorable::kLeftNetwork);
  }
  return done;
}

void Scorer::finish() {
  for (const auto& [id, track] : tracks_) {
    metrics_.unscorable[static_cast<int>(Unscorable::kRunEnded)] += track.pending.size();
  }
  tracks_.clear();
  pending_count_ = 0;
}

}  // namespace lgt::sim
