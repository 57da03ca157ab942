#include "lgt/sim/events.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "lgt/core/error.h"
#include "lgt/core/forecast.h"
#include "lgt/core/run_files.h"
#include "lgt/sim/session.h"

namespace lgt::sim {
namespace {

constexpr double kHorizonS = core::kHorizonSeconds;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDefaultHoldS = 10.0;
// recovery: the next 3 one-second bins within 1.2 x the before level + 0.2 m
constexpr int kRecoveryBins = 3;
constexpr double kRecoveryFactor = 1.2, kRecoveryMarginM = 0.2;

constexpr std::pair<EventKind, const char*> kNames[] = {
    {EventKind::kBrake, "brake"},          {EventKind::kCloseLane, "close_lane"},
    {EventKind::kCloseEdge, "close_edge"}, {EventKind::kSpeedLimit, "speed_limit"},
    {EventKind::kSignal, "signal"},        {EventKind::kSurge, "surge"}};

void add(EventWindow& w, double fde6, bool miss) {
  ++w.count;
  w.sum_fde6 += fde6;
  if (miss) ++w.misses;
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json window_json(const EventWindow& w) {
  return {{"count", w.count},
          {"min_fde6", number_or_null(w.min_fde6())},
          {"mr6", number_or_null(w.mr6())}};
}

}  // namespace

const char* to_string(EventKind k) {
  for (const auto& [kind, name] : kNames) {
    if (kind == k) return name;
  }
  return "?";
}

bool event_kind_from_string(const std::string& s, EventKind* out) {
  for (const auto& [kind, name] : kNames) {
    if (s == name) {
      *out = kind;
      return true;
    }
  }
  return false;
}

double EventWindow::min_fde6() const {
  return count ? sum_fde6 / static_cast<double>(count) : kNaN;
}
double EventWindow::mr6() const {
  return count ? static_cast<double>(misses) / static_cast<double>(count) : kNaN;
}

EventScript::EventScript(std::vector<ScriptedEvent> events, EventSettings settings,
                         std::string file)
    : events_(std::move(events)),
      settings_(settings),
      file_(std::move(file)),
      state_(events_.size()) {}

void EventScript::check(const Session& session) const {
  for (const auto& e : events_) {
    const std::string where = file_ + ":" + std::to_string(e.line) + ": " + to_string(e.kind);
    const auto fail = [&](const std::string& what) { throw InputError(where + ": " + what); };
    if (!e.on_edge.empty() && !session.has_edge(e.on_edge)) {
      fail("unknown edge '" + e.on_edge + "' (on_edge)");
    }
    switch (e.kind) {
      case EventKind::kBrake:
      case EventKind::kSurge:
        break;
      case EventKind::kCloseLane:
        if (!session.has_lane(e.target)) fail("unknown lane '" + e.target + "'");
        break;
      case EventKind::kCloseEdge:
        if (!session.has_edge(e.target)) fail("unknown edge '" + e.target + "'");
        break;
      case EventKind::kSpeedLimit:
        if (!session.has_lane(e.target) && !session.has_edge(e.target)) {
          fail("unknown lane or edge '" + e.target + "'");
        }
        break;
      case EventKind::kSignal: {
        if (!session.has_signal(e.target)) fail("unknown traffic light '" + e.target + "'");
        if (e.phase >= 0 && e.phase >= session.signal_phases(e.target)) {
          fail("phase " + std::to_string(e.phase) + " of '" + e.target + "' does not exist (its " +
               "programme has " + std::to_string(session.signal_phases(e.target)) + " phases)");
        }
        if (!e.program.empty() && !session.has_signal_program(e.target, e.program)) {
          fail("traffic light '" + e.target + "' has no programme '" + e.program + "'");
        }
        break;
      }
    }
  }
}

void EventScript::before_step(Session& session) {
  // The state this step acts on is the newest one: the step about to be taken is at now.
  const double now = session.time_s();
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const ScriptedEvent& e = events_[i];
    State& s = state_[i];
    if (!s.fired) {
      bool due = false;
      if (std::isfinite(e.at_s)) {
        due = now >= e.at_s - 1e-9;
      } else if (!e.on_edge.empty()) {
        const auto v = session.vehicle_now(e.vehicle);
        due = v && v->edge == e.on_edge;
      }
      if (due) fire(session, i, now);
      continue;
    }
    if (s.ended) continue;
    if (e.kind == EventKind::kBrake && !s.holding && now >= s.hold_at_s - 1e-9) {
      // Stopped by now: held there (slowDown alone would let the driver model go on).
      session.set_speed(e.vehicle, 0.0);
      s.holding = true;
      s.end_s = now + (std::isfinite(e.duration_s) ? e.duration_s : kDefaultHoldS);
    }
    if (std::isfinite(s.end_s) && now >= s.end_s - 1e-9) finish(session, i, now);
  }
}

void EventScript::fire(Session& session, std::size_t i, double now) {
  const ScriptedEvent& e = events_[i];
  State& s = state_[i];
  s.fired = true;
  s.start_s = now;
  if (std::isfinite(e.duration_s) && e.kind != EventKind::kBrake) s.end_s = now + e.duration_s;
  const auto lanes_of = [&](const std::string& target) {
    return session.has_lane(target) ? std::vector<std::string>{target} : session.edge_lanes(target);
  };
  switch (e.kind) {
    case EventKind::kBrake: {
      const auto v = session.vehicle_now(e.vehicle);
      if (!v) {
        s.skipped = "vehicle " + e.vehicle + " not in the simulation";
        s.ended = true;
        return;
      }
      s.place = v->position_m;
      const double stop_s = std::max(0.1, v->speed_mps / e.decel_mps2);
      session.slow_down(e.vehicle, 0.0, stop_s);
      s.hold_at_s = now + stop_s;
      break;
    }
    case EventKind::kCloseLane:
    case EventKind::kCloseEdge:
      for (const auto& lane : lanes_of(e.target)) {
        s.closed_lanes.push_back(lane);
        s.old_allowed.push_back(session.lane_allowed(lane));
        session.close_lane(lane);
      }
      s.place = session.lane_midpoint(s.closed_lanes.front());
      break;
    case EventKind::kSpeedLimit: {
      const auto lanes = lanes_of(e.target);
      for (const auto& lane : lanes) {
        s.old_speeds.emplace_back(lane, session.lane_max_speed(lane));
        session.set_lane_max_speed(lane, e.speed_mps);
      }
      s.place = session.lane_midpoint(lanes.front());
      break;
    }
    case EventKind::kSignal:
      s.old_program = session.signal_program(e.target);
      if (!e.program.empty()) session.set_signal_program(e.target, e.program);
      if (e.phase >= 0) session.set_signal_phase(e.target, e.phase);
      s.place = session.signal_place(e.target);
      break;
    case EventKind::kSurge:
      s.old_scale = session.demand_scale();
      session.set_demand_scale(s.old_scale * e.factor);
      break;
  }
  const std::lock_guard<std::mutex> lock(fired_mutex_);
  fired_.push_back({i, e.name, now, s.place});
}

std::vector<FiredEvent> EventScript::fired_since(std::size_t first) const {
  const std::lock_guard<std::mutex> lock(fired_mutex_);
  if (first >= fired_.size()) return {};
  return {fired_.begin() + static_cast<std::ptrdiff_t>(first), fired_.end()};
}

void EventScript::finish(Session& session, std::size_t i, double now) {
  const ScriptedEvent& e = events_[i];
  State& s = state_[i];
  s.ended = true;
  s.end_s = now;
  switch (e.kind) {
    case EventKind::kBrake:
      session.set_speed(e.vehicle, -1.0);  // back to SUMO's driver model
      break;
    case EventKind::kCloseLane:
    case EventKind::kCloseEdge:
      for (std::size_t k = 0; k < s.closed_lanes.size(); ++k) {
        session.reopen_lane(s.closed_lanes[k], s.old_allowed[k]);
      }
      break;
    case EventKind::kSpeedLimit:
      for (const auto& [lane, v] : s.old_speeds) session.set_lane_max_speed(lane, v);
      break;
    case EventKind::kSignal:
      // A programme switch is undone; a phase switch runs on from where it was put.
      if (!e.program.empty()) session.set_signal_program(e.target, s.old_program);
      break;
    case EventKind::kSurge:
      session.set_demand_scale(s.old_scale);
      break;
  }
}

void EventScript::on_graded(const GradedForecast& g) {
  if (!g.origin_m) return;
  const double t0 = core::scenario_time(g.scenario_id);
  graded_.push_back({t0, g.score.min_fde6, *g.origin_m, g.score.miss6});
}

std::vector<EventReport> EventScript::reports(double run_end_s) const {
  std::vector<EventReport> out;
  const double w = settings_.window_s;
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const State& s = state_[i];
    EventReport r;
    r.event = events_[i];
    r.fired = s.fired && s.skipped.empty();
    r.skipped = s.fired ? s.skipped : "never triggered";
    if (!r.fired) {
      out.push_back(std::move(r));
      continue;
    }
    r.start_s = s.start_s;
    r.end_s = std::isfinite(s.end_s) && s.ended ? s.end_s : run_end_s;
    r.place_m = s.place;
    const double first = r.start_s - kHorizonS - w;
    r.timeline_start_s = first;
    const auto bins = static_cast<std::size_t>(std::max(0.0, std::ceil(r.end_s + w - first)));
    r.timeline.resize(bins);
    for (const auto& g : graded_) {
      if (r.place_m && (g.origin - *r.place_m).norm() > settings_.radius_m) continue;
      if (g.t0_s < first || g.t0_s >= r.end_s + w) continue;
      if (g.t0_s < r.start_s - kHorizonS) {
        add(r.before, g.fde6, g.miss);
      } else if (g.t0_s < r.end_s) {
        add(r.affected, g.fde6, g.miss);
      } else {
        add(r.after, g.fde6, g.miss);
      }
      const auto b = static_cast<std::size_t>(std::floor(g.t0_s - first));
      if (b < r.timeline.size()) add(r.timeline[b], g.fde6, g.miss);
    }
    if (r.before.count > 0) {
      const double limit = kRecoveryFactor * r.before.min_fde6() + kRecoveryMarginM;
      const auto from = static_cast<std::size_t>(std::ceil(r.start_s - first - 1e-9));
      for (std::size_t b = from; b + kRecoveryBins <= r.timeline.size(); ++b) {
        EventWindow next;
        for (int k = 0; k < kRecoveryBins; ++k) {
          const EventWindow& t = r.timeline[b + static_cast<std::size_t>(k)];
          next.count += t.count;
          next.sum_fde6 += t.sum_fde6;
        }
        if (next.count > 0 && next.min_fde6() <= limit) {
          r.recovery_s = first + static_cast<double>(b) - r.start_s;
          break;
        }
      }
    }
    out.push_back(std::move(r));
  }
  return out;
}

nlohmann::json to_json(const std::vector<EventReport>& reports, const EventSettings& settings) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : reports) {
    nlohmann::json j = {{"name", r.event.name},
                        {"type", to_string(r.event.kind)},
                        {"line", r.event.line},
                        {"fired", r.fired}};
    if (!r.fired) {
      j["skipped"] = r.skipped;
      list.push_back(std::move(j));
      continue;
    }
    j["start_s"] = r.start_s;
    j["end_s"] = r.end_s;
    j["place"] = r.place_m ? nlohmann::json::array({r.place_m->x(), r.place_m->y()})
                           : nlohmann::json(nullptr);
    j["before"] = window_json(r.before);
    j["affected"] = window_json(r.affected);
    j["after"] = window_json(r.after);
    j["recovery_s"] = r.recovery_s ? nlohmann::json(*r.recovery_s) : nlohmann::json(nullptr);
    nlohmann::json t = nlohmann::json::array();
    for (std::size_t b = 0; b < r.timeline.size(); ++b) {
      t.push_back({r.timeline_start_s + static_cast<double>(b), r.timeline[b].count,
                   number_or_null(r.timeline[b].min_fde6())});
    }
    j["timeline"] = {{"columns", {"t0_s", "count", "min_fde6"}}, {"bins", std::move(t)}};
    list.push_back(std::move(j));
  }
  return {{"radius_m", settings.radius_m},
          {"window_s", settings.window_s},
          {"horizon_s", kHorizonS},
          {"list", std::move(list)}};
}

}  // namespace lgt::sim
