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

bool agent_class_from_string(const std::string& s, AgentClass* out) {
  for (int i = 0; i < kNumAgentClasses; ++i) {
    if (s == to_string(static_cast<AgentClass>(i))) {
      *out = static_cast<AgentClass>(i);
      return true;
    }
  }
  return false;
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
  }
  return "left_network";
}

void RunMetrics::add(const GradedForecast& g) {
  overall.add(g.score);
  by_class[static_cast<int>(g.cls)].add(g.score);
  by_maneuver[static_cast<int>(g.maneuver)].add(g.score);
}

std::string make_scenario_id(const std::string& scenario, double t0_s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", t0_s);
  return scenario + "@" + buf;
}

Scorer::Scorer(std::string scenario, double step_length_s) : scenario_(std::move(scenario)) {
  const double ratio = kForecastStepS / step_length_s;
  steps_per_point_ = static_cast<int>(std::lround(ratio));
  if (steps_per_point_ < 1 || std::abs(ratio - steps_per_point_) > 1e-6) {
    throw InputError("step length " + std::to_string(step_length_s) +
                     " s does not divide the forecast step of 0.1 s");
  }
}

void Scorer::submit(Forecast forecast, const VehicleState& vehicle) {
  if (forecast.modes.empty()) throw Error("forecast for " + vehicle.id + " has no modes");
  for (const auto& m : forecast.modes) {
    if (static_cast<int>(m.size()) != kHorizonSteps) {
      throw Error("forecast for " + vehicle.id + " has a mode of " + std::to_string(m.size()) +
                  " steps, expected " + std::to_string(kHorizonSteps));
    }
  }
  Pending p{std::move(forecast),
            vehicle.cls,
            vehicle.road_id,
            vehicle.lane_index,
            vehicle.heading_rad,
            {},
            is_internal(vehicle.road_id),
            false,
            vehicle.heading_rad,
            vehicle.road_id};
  p.truth.reserve(kHorizonSteps);
  pending_[vehicle.id].items.push_back(std::move(p));
  ++pending_count_;
}

void Scorer::drop(const std::string& id, Unscorable why) {
  const auto it = pending_.find(id);
  if (it == pending_.end()) return;
  metrics_.unscorable[static_cast<int>(why)] += it->second.items.size();
  pending_count_ -= it->second.items.size();
  pending_.erase(it);
}

std::vector<GradedForecast> Scorer::observe(const SceneSnapshot& snapshot) {
  std::vector<GradedForecast> done;
  // A teleport or a collision removal is a jump, never motion to grade.
  for (const auto& id : snapshot.teleported) drop(id, Unscorable::kTeleported);
  for (const auto& id : snapshot.collided) drop(id, Unscorable::kCollided);
  if (pending_.empty()) return done;

  for (const auto& v : snapshot.vehicles) {
    const auto it = pending_.find(v.id);
    if (it == pending_.end()) continue;
    it->second.last_seen_step = snapshot.step;
    auto& list = it->second.items;
    for (auto& p : list) {
      // Truth points are sampled at t0 + k * 0.1 s.
      const double dt = snapshot.time_s - p.forecast.time_s;
      const long k = std::lround(dt / kForecastStepS);
      if (k < 1 || std::abs(dt - k * kForecastStepS) > 1e-6) continue;
      if (static_cast<long>(p.truth.size()) != k - 1) continue;  // a missed step: see below
      p.truth.push_back(v.center_m);
      if (is_internal(v.road_id)) p.crossed_junction = true;
      if (!is_internal(v.road_id) && v.road_id == p.start_road &&
          v.lane_index != p.start_lane_index) {
        p.changed_lane = true;
      }
      p.last_heading_rad = v.heading_rad;
      p.last_road = v.road_id;
    }
    for (auto pit = list.begin(); pit != list.end();) {
      if (static_cast<int>(pit->truth.size()) < kHorizonSteps) {
        ++pit;
        continue;
      }
      GradedForecast g;
      g.scenario_id = make_scenario_id(scenario_, pit->forecast.time_s);
      g.cls = pit->cls;
      const double turn = wrap_angle(pit->last_heading_rad - pit->start_heading_rad);
      const bool left_road = pit->last_road != pit->start_road;
      if (pit->crossed_junction || (left_road && std::abs(turn) > kTurnThresholdRad)) {
        g.maneuver = turn > kTurnThresholdRad    ? Maneuver::kTurnLeft
                     : turn < -kTurnThresholdRad ? Maneuver::kTurnRight
                                                 : Maneuver::kJunctionStraight;
      } else if (pit->changed_lane) {
        g.maneuver = Maneuver::kLaneChange;
      } else {
        g.maneuver = Maneuver::kKeepLane;
      }
      g.score = score_forecast(pit->forecast.modes, pit->forecast.probabilities, pit->truth);
      g.truth = std::move(pit->truth);
      g.forecast = std::move(pit->forecast);
      metrics_.add(g);
      done.push_back(std::move(g));
      pit = list.erase(pit);
      --pending_count_;
    }
    if (list.empty()) pending_.erase(it);
  }
  // Vehicles with pending forecasts that are gone left the network before the horizon.
  std::vector<std::string> gone;
  for (const auto& [id, list] : pending_) {
    if (list.last_seen_step != snapshot.step) gone.push_back(id);
  }
  for (const auto& id : gone) drop(id, Unscorable::kLeftNetwork);
  return done;
}

void Scorer::finish() {
  for (const auto& [id, list] : pending_) {
    metrics_.unscorable[static_cast<int>(Unscorable::kRunEnded)] += list.items.size();
  }
  pending_.clear();
  pending_count_ = 0;
}

}  // namespace lgt::sim
