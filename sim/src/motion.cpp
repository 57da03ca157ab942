#include "lgt/sim/motion.h"

#include <algorithm>
#include <cmath>

#include "lgt/sim/closed_loop.h"
#include "lgt/sim/session.h"

namespace lgt::sim {
namespace {

constexpr double kCellM = 25.0;
constexpr double kLookAheadM = 60.0;  // beyond this, no leader (TTC > 1.5 s for any speed < 40)

std::int64_t cell_key(long long cx, long long cy) {
  return static_cast<std::int64_t>(cx) * 1000003LL + static_cast<std::int64_t>(cy);
}

long long cell_of(double v) { return static_cast<long long>(std::floor(v / kCellM)); }

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

std::optional<double> time_to_collision(const VehicleState& a,
                                        const std::vector<const VehicleState*>& others) {
  const Eigen::Vector2d h(std::cos(a.heading_rad), std::sin(a.heading_rad));
  const VehicleState* leader = nullptr;
  double best_s = 0.0;
  for (const VehicleState* b : others) {
    if (b->id == a.id) continue;
    const Eigen::Vector2d d = b->center_m - a.center_m;
    const double s = d.dot(h);
    if (s <= 0.0 || s > kLookAheadM) continue;
    const double lateral = std::abs(h.x() * d.y() - h.y() * d.x());
    if (lateral > (a.width_m + b->width_m) / 2) continue;
    if (std::cos(b->heading_rad - a.heading_rad) <= 0.5) continue;
    if (leader == nullptr || s < best_s) {
      leader = b;
      best_s = s;
    }
  }
  if (leader == nullptr) return std::nullopt;
  const double gap = best_s - (a.length_m + leader->length_m) / 2;
  if (gap <= 0.0) return 0.0;
  const double closing =
      a.speed_mps - leader->speed_mps * std::cos(leader->heading_rad - a.heading_rad);
  if (closing <= 1e-9) return std::nullopt;
  return gap / closing;
}

MotionMeter::MotionMeter(std::size_t groups, double accel_limit_mps2, const maps::LaneGraph* graph,
                         int mixed_group)
    : groups_(groups), accel_limit_(accel_limit_mps2), mixed_group_(mixed_group) {
  if (graph != nullptr && graph->size() > 0) road_.emplace(PlausibilityLimits{}, graph);
}

void MotionMeter::measure(const SceneSnapshot& s, const GroupOf& group_of) {
  for (const std::string& id : s.teleported) last_.erase(id);  // a jump, not motion
  for (const std::string& id : s.collided) {
    const auto it = last_.find(id);
    if (it != last_.end() && it->second.group >= 0) {
      ++groups_[static_cast<std::size_t>(it->second.group)].collisions;
    }
  }
  bool cells_built = false;
  // Updated in place (a vehicle's entry lives as long as the vehicle): no allocation per
  // step but for vehicles that appear.
  for (const VehicleState& v : s.vehicles) {
    const int group = group_of(v.id, s.time_s);
    auto [it, appeared] = last_.try_emplace(v.id);
    Last& last = it->second;
    std::optional<double> accel;
    if (!appeared && s.time_s > last.time) {
      const double dt = s.time_s - last.time;
      accel = (v.speed_mps - last.speed) / dt;
      const int counted = group == last.group ? group : mixed_group_;
      if (counted >= 0) {
        MotionSummary& m = groups_[static_cast<std::size_t>(counted)];
        ++m.steps;
        m.km += (v.center_m - last.center).norm() / 1000.0;
        if (std::abs(*accel) > accel_limit_) ++m.accel_over;
        if (*accel < -kHardBrakeMps2) ++m.decel_over;
        if (last.accel && std::abs(*accel - *last.accel) / dt > kJerkLimitMps3) ++m.jerk_over;
        if (std::abs(wrap(v.heading_rad - last.heading)) / dt > kYawRateLimitRadps) ++m.yaw_over;
        if (v.speed_mps < 0.1) ++m.standstill;
        if (road_ && !road_->on_road(v.center_m, &last.lane)) ++m.off_road;
        m.speed_hist[static_cast<std::size_t>(
            std::clamp(static_cast<int>(v.speed_mps / kSpeedBinMps), 0, kSpeedBins - 1))]++;
        m.accel_hist[static_cast<std::size_t>(
            std::clamp(static_cast<int>(std::floor((*accel - kAccelLowMps2) / kAccelBinMps2)), 0,
                       kAccelBins - 1))]++;
        if (!cells_built) {
          // Only the cells filled last step are emptied; their storage is kept.
          for (const std::int64_t key : filled_) cells_[key].clear();
          filled_.clear();
          for (const VehicleState& o : s.vehicles) {
            const std::int64_t key = cell_key(cell_of(o.center_m.x()), cell_of(o.center_m.y()));
            auto& cell = cells_[key];
            if (cell.empty()) filled_.push_back(key);
            cell.push_back(&o);
          }
          cells_built = true;
        }
        near_.clear();
        const long long cx = cell_of(v.center_m.x()), cy = cell_of(v.center_m.y());
        const int reach = static_cast<int>(std::ceil(kLookAheadM / kCellM));
        for (long long x = cx - reach; x <= cx + reach; ++x) {
          for (long long y = cy - reach; y <= cy + reach; ++y) {
            const auto c = cells_.find(cell_key(x, y));
            if (c != cells_.end()) near_.insert(near_.end(), c->second.begin(), c->second.end());
          }
        }
        const auto ttc = time_to_collision(v, near_);
        if (ttc && *ttc < kLowTtcS) ++m.low_ttc;
      }
    }
    last.center = v.center_m;
    last.speed = v.speed_mps;
    last.heading = v.heading_rad;
    last.time = s.time_s;
    last.accel = accel;
    last.group = group;
  }
  // Vehicles not in this snapshot have left.
  for (auto it = last_.begin(); it != last_.end();) {
    it = it->second.time == s.time_s ? std::next(it) : last_.erase(it);
  }
}

UndrivenComparison compare_to_undriven(const MotionSummary& d, const MotionSummary& u) {
  UndrivenComparison c;
  if (u.km > 0.0) c.progress_ratio = d.km / u.km;
  c.speed_w1_mps = wasserstein1(d.speed_hist, u.speed_hist, kSpeedBinMps);
  c.accel_w1_mps2 = wasserstein1(d.accel_hist, u.accel_hist, kAccelBinMps2);
  return c;
}

std::optional<MotionSummary> measure_undriven(Session& session, const DrivenSpans& spans,
                                              const std::vector<StepHook*>& hooks,
                                              double accel_limit_mps2, const maps::LaneGraph* graph,
                                              const std::atomic<int>* stop) {
  MotionMeter meter(1, accel_limit_mps2, graph);
  // In the group at t when some span has from <= t <= to: a step (t_prev, t] then counts
  // exactly when it lies inside a span, as the driven run counted it.
  const auto group_of = [&](const std::string& id, double t) {
    const auto it = spans.find(id);
    if (it == spans.end()) return -1;
    for (const auto& [from, to] : it->second) {
      if (t >= from - 1e-9 && t <= to + 1e-9) return 0;
    }
    return -1;
  };
  SceneSnapshot snapshot;
  while (!session.finished()) {
    if (stop != nullptr && stop->load() != 0) return std::nullopt;
    for (StepHook* h : hooks) h->before_step(session);
    session.step_into(snapshot, /*lane_positions=*/false);
    meter.measure(snapshot, group_of);
  }
  return meter.group(0);
}

}  // namespace lgt::sim
