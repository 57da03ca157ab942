#include "lgt/sim/drive.h"

#include <algorithm>
#include <cmath>

#include "lgt/sim/session.h"

namespace lgt::sim {

DrivePlan plan_of(const VehicleState& v, const Forecast& f) {
  DrivePlan p;
  p.start = v.center_m;
  p.length_m = v.length_m;
  if (f.modes.empty()) return p;
  std::size_t best = 0;
  for (std::size_t m = 1; m < f.modes.size() && m < f.probabilities.size(); ++m) {
    if (f.probabilities[m] > f.probabilities[best]) best = m;
  }
  p.centers = f.modes[best];
  double heading = v.heading_rad;
  const std::size_t n = p.centers.size();
  p.headings.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& from = k == 0 ? v.center_m : p.centers[k - 1];
    const Eigen::Vector2d d = p.centers[std::min(n - 1, k + 9)] - from;
    if (d.norm() > 0.5) heading = std::atan2(d.y(), d.x());
    p.headings.push_back(heading);
  }
  return p;
}

const char* to_string(DriveMode m) { return m == DriveMode::kFollow ? "follow" : "replay"; }

bool drive_mode_from_string(const std::string& s, DriveMode* out) {
  for (const DriveMode m : {DriveMode::kReplay, DriveMode::kFollow}) {
    if (s == to_string(m)) {
      *out = m;
      return true;
    }
  }
  return false;
}

double drive_draw(std::uint64_t seed, const std::string& id) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (const char c : id) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::uint64_t z = h ^ (seed + 0x9E3779B97F4A7C15ull);  // splitmix64's finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

DriveController::DriveController(const std::vector<std::string>& ids)
    : DriveController(DriveSelection{ids, 0.0, 0, {}, {}, DriveMode::kReplay}) {}

DriveController::DriveController(DriveSelection selection) : selection_(std::move(selection)) {
  for (const auto& id : selection_.ids) {
    if (ids_.insert(id).second) order_.push_back(id);
  }
  listed_ = order_.size();
  edges_.insert(selection_.from_edges.begin(), selection_.from_edges.end());
}

bool boxes_overlap(const VehicleState& a, const VehicleState& b) {
  const auto axes = [](const VehicleState& v) {
    const Eigen::Vector2d u(std::cos(v.heading_rad), std::sin(v.heading_rad));
    return std::pair<Eigen::Vector2d, Eigen::Vector2d>(u, Eigen::Vector2d(-u.y(), u.x()));
  };
  const auto [au, av] = axes(a);
  const auto [bu, bv] = axes(b);
  const Eigen::Vector2d d = b.center_m - a.center_m;
  // Half extent of a box along an axis n: |u.n| L/2 + |v.n| W/2.
  const auto half = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v, double l, double w,
                       const Eigen::Vector2d& n) {
    return std::abs(u.dot(n)) * l / 2 + std::abs(v.dot(n)) * w / 2;
  };
  for (const Eigen::Vector2d& n : {au, av, bu, bv}) {
    if (std::abs(d.dot(n)) >
        half(au, av, a.length_m, a.width_m, n) + half(bu, bv, b.length_m, b.width_m, n)) {
      return false;
    }
  }
  return true;
}

void DriveController::set_lane_graph(const maps::LaneGraph* graph) {
  meter_.emplace(2, realism_.accel_limit_mps2, graph, /*mixed_group=*/1);
  realism_.off_road_checked = meter_->off_road_checked();
}

DriveRealism DriveController::realism() const {
  DriveRealism r = realism_;
  if (meter_) {
    r.driven = meter_->group(0);
    r.sumo = meter_->group(1);
  }
  return r;
}

void DriveController::measure(const SceneSnapshot& s) {
  if (!meter_) set_lane_graph(nullptr);
  meter_->measure(s, [this](const std::string& id, double) { return plans_.count(id) ? 0 : 1; });
  // The spans of the driven group's steps: (previous step, this step] of a vehicle planned
  // at both, joined into stretches. driven_at_ is updated in place, as the meter's states.
  for (const std::string& id : s.teleported) driven_at_.erase(id);  // a jump: a new stretch
  for (const VehicleState& v : s.vehicles) {
    if (plans_.count(v.id) == 0) continue;
    auto [prev, first] = driven_at_.try_emplace(v.id, s.time_s);
    if (!first && s.time_s > prev->second) {
      auto& spans = spans_[v.id];
      if (!spans.empty() && spans.back().second == prev->second) {
        spans.back().second = s.time_s;
      } else {
        spans.emplace_back(prev->second, s.time_s);
      }
    }
    prev->second = s.time_s;
  }
  // Vehicles not planned in this snapshot (gone, or given back to SUMO) end their stretch.
  for (auto it = driven_at_.begin(); it != driven_at_.end();) {
    it = it->second == s.time_s ? std::next(it) : driven_at_.erase(it);
  }
}

void DriveController::on_step(const SceneSnapshot& snapshot) {
  if (!selection_.empty()) measure(snapshot);
  if (!plans_.empty()) {
    // Contacts of the driven vehicles: a pair counts on its first step of contact.
    next_contact_.clear();
    for (const VehicleState& d : snapshot.vehicles) {
      if (plans_.count(d.id) == 0) continue;  // only while placed (SUMO drives it otherwise)
      where_[d.id] = {d.road_id, d.lane_index};
      const double reach = d.length_m + d.width_m;
      for (const VehicleState& o : snapshot.vehicles) {
        if (&o == &d) continue;
        // Distance first: the placed-pair lookup and the box test only for close pairs.
        const double r = reach + o.length_m + o.width_m;
        if ((o.center_m - d.center_m).squaredNorm() > r * r / 4) continue;
        if (plans_.count(o.id) > 0 && o.id < d.id) continue;  // a placed pair once
        if (!boxes_overlap(d, o)) continue;
        std::string key = d.id + "|" + o.id;
        if (contact_.count(key) == 0) {
          ++counts_.overlaps;
          if (overlapped_.insert(d.id).second) ++counts_.overlapping_vehicles;
          if (plans_.count(o.id) > 0 && overlapped_.insert(o.id).second) {
            ++counts_.overlapping_vehicles;
          }
        }
        next_contact_.insert(std::move(key));
      }
    }
    contact_.swap(next_contact_);
  }
  if (selection_.share <= 0.0) return;
  const auto& classes = selection_.classes;
  for (const VehicleState& v : snapshot.vehicles) {
    if (!seen_.insert(v.id).second) continue;
    if (!classes.empty() && std::find(classes.begin(), classes.end(), v.cls) == classes.end()) {
      continue;
    }
    if (!edges_.empty() && edges_.count(v.road_id) == 0) continue;
    if (drive_draw(selection_.seed, v.id) < selection_.share && ids_.insert(v.id).second) {
      order_.push_back(v.id);
    }
  }
}

void DriveController::on_forecasts(const std::vector<Forecast>& forecasts,
                                   const SceneSnapshot& snapshot, const History&) {
  if (ids_.empty()) return;
  for (const Forecast& f : forecasts) {
    if (!drives(f.vehicle_id)) continue;
    const auto v = std::find_if(snapshot.vehicles.begin(), snapshot.vehicles.end(),
                                [&](const VehicleState& s) { return s.id == f.vehicle_id; });
    if (v == snapshot.vehicles.end()) continue;
    DrivePlan p = plan_of(*v, f);
    if (p.centers.empty()) continue;
    plans_[f.vehicle_id] = std::move(p);
    ever_planned_.insert(f.vehicle_id);
  }
}

void DriveController::drive(Session& session) {
  if (selection_.mode == DriveMode::kFollow) {
    follow(session);
    return;
  }
  for (auto it = plans_.begin(); it != plans_.end();) {
    DrivePlan& plan = it->second;
    if (plan.next >= plan.centers.size()) {
      it = plans_.erase(it);
      continue;
    }
    const std::size_t ahead = std::min(plan.centers.size() - 1, plan.next + 10);
    const double next_second_m = (plan.centers[ahead] - plan.centers[plan.next]).norm();
    if (session.distance_to_route_end(it->first) < std::max(10.0, 2.0 * next_second_m)) {
      ++counts_.handed_back;
      it = plans_.erase(it);
      continue;
    }
    if (session.place(it->first, plan.centers[plan.next], plan.headings[plan.next],
                      plan.length_m)) {
      ++plan.next;
      ++counts_.placed_steps;
      ++it;
    } else {
      ++counts_.refused;  // gone, or SUMO cannot map it: SUMO drives it again
      it = plans_.erase(it);
    }
  }
}

void DriveController::follow(Session& session) {
  for (auto it = plans_.begin(); it != plans_.end();) {
    const std::string& id = it->first;
    DrivePlan& plan = it->second;
    if (plan.next >= plan.centers.size()) {  // no newer forecast: SUMO drives it again
      session.set_speed(id, -1.0);
      where_.erase(id);
      it = plans_.erase(it);
      continue;
    }
    const Eigen::Vector2d& from = plan.next == 0 ? plan.start : plan.centers[plan.next - 1];
    const double speed = (plan.centers[plan.next] - from).norm() / kForecastStepS;
    if (!session.set_speed(id, speed)) {
      ++counts_.refused;  // gone
      where_.erase(id);
      it = plans_.erase(it);
      continue;
    }
    if (plan.next % 10 == 0) {
      // Once a second: where the mode is a second ahead. Another lane of this edge: a lane
      // change; an edge the route does not reach: counted, SUMO's route stays.
      const auto target = session.road_position(
          id, plan.centers[std::min(plan.centers.size() - 1, plan.next + 10)]);
      const auto w = where_.find(id);
      if (!target.edge.empty() && target.edge[0] != ':' && w != where_.end()) {
        if (target.edge == w->second.road) {
          if (target.lane_index != w->second.lane_index &&
              session.change_lane(id, target.lane_index, 1.0)) {
            ++counts_.lane_changes;
          }
        } else {
          const auto ahead = session.route_ahead(id);
          if (std::find(ahead.begin(), ahead.end(), target.edge) == ahead.end()) {
            ++counts_.off_route;
          }
        }
      }
    }
    ++plan.next;
    ++counts_.placed_steps;
    ++it;
  }
}

std::vector<std::string> DriveController::never_driven() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < listed_; ++i) {
    const std::string& id = order_[i];
    if (ever_planned_.count(id) == 0) out.push_back(id);
  }
  return out;
}

}  // namespace lgt::sim
