#include "lgt/sim/plausibility.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lgt/maps/error.h"
#include "lgt/sim/forecast.h"
#include "lgt/sim/metrics.h"

namespace lgt::sim {
namespace {

using Eigen::Vector2d;

constexpr int kCoarseEvery = 5;  // 0.5 s resolution: every 5th point

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The unsigned angle between two displacements, in [0, pi].
double turn_angle(const Vector2d& a, const Vector2d& b) {
  return std::abs(std::atan2(cross(a, b), a.dot(b)));
}

// Any second difference of pts (spacing dt_s) above the limit.
bool exceeds_accel(const std::vector<Vector2d>& pts, double dt_s, double limit_mps2) {
  const double limit_m = limit_mps2 * dt_s * dt_s;  // compare in metres, no division
  for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
    if ((pts[k + 1] - 2.0 * pts[k] + pts[k - 1]).norm() > limit_m) return true;
  }
  return false;
}

// Every kCoarseEvery-th point: p0, p5, ..., p60 with the origin; p5, ..., p60 without.
std::vector<Vector2d> coarse(const std::vector<Vector2d>& fine, bool has_origin) {
  std::vector<Vector2d> out;
  if (has_origin) out.push_back(fine.front());
  // With the origin fine[k] is p_k; without it fine[k] is p_(k+1).
  for (std::size_t k = has_origin ? kCoarseEvery : kCoarseEvery - 1; k < fine.size();
       k += kCoarseEvery) {
    out.push_back(fine[k]);
  }
  return out;
}

// The wiggle figure: the mean |turn| between consecutive 0.1 s displacements that are both
// at least min_step_m long; nullopt without such a pair.
std::optional<double> wiggle_of(const std::vector<Vector2d>& pts, double min_step_m) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
    const Vector2d a = pts[k] - pts[k - 1], b = pts[k + 1] - pts[k];
    if (a.norm() < min_step_m || b.norm() < min_step_m) continue;
    sum += turn_angle(a, b);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

// Yaw / curvature beyond the class's limits at some point p_k. The heading change at p_k
// is measured between the chords p_(k-j) -> p_k and p_k -> p_(k+j), with the smallest
// j <= max_chord_steps that makes both at least min_chord_m long (p_k is skipped when none
// does): a corner of a lane polyline passed at walking pace is no turn circle, while a
// sideways jump within one step still is a turn no vehicle makes.
bool impossible_turn(const std::vector<Vector2d>& pts, const ClassLimits& c,
                     const PlausibilityLimits& l) {
  const int n = static_cast<int>(pts.size());
  for (int k = 1; k + 1 < n; ++k) {
    for (int j = 1; j <= l.max_chord_steps && k - j >= 0 && k + j < n; ++j) {
      const Vector2d a = pts[k] - pts[k - j], b = pts[k + j] - pts[k];
      const double la = a.norm(), lb = b.norm();
      if (la < l.min_chord_m || lb < l.min_chord_m) continue;
      const double turn = turn_angle(a, b);
      const double s = 0.5 * (la + lb);           // the distance the heading changes over
      const double v = s / (j * kForecastStepS);  // speed
      const double curvature = turn / s;          // 1/m
      if (curvature > 1.0 / c.min_turn_radius_m || v * v * curvature > c.max_lateral_accel_mps2) {
        return true;
      }
      break;  // the shortest chords that qualify decide
    }
  }
  return false;
}

}  // namespace

std::array<ClassLimits, kNumAgentClasses> default_class_limits() {
  std::array<ClassLimits, kNumAgentClasses> l{};
  l[static_cast<int>(AgentClass::kCar)] = {4.5, 8.0};
  l[static_cast<int>(AgentClass::kBus)] = {7.0, 4.0};
  l[static_cast<int>(AgentClass::kTruck)] = {6.0, 4.0};
  l[static_cast<int>(AgentClass::kMotorcycle)] = {2.5, 8.0};
  l[static_cast<int>(AgentClass::kBicycle)] = {1.0, 5.0};
  l[static_cast<int>(AgentClass::kOther)] = {4.5, 8.0};
  return l;
}

PlausibilityChecker::PlausibilityChecker(PlausibilityLimits limits, const maps::LaneGraph* graph)
    : limits_(limits), graph_(graph) {
  if (!(limits_.max_accel_mps2 > 0.0) || !(limits_.min_step_m > 0.0) ||
      !(limits_.min_chord_m > 0.0) || limits_.max_chord_steps < 1 ||
      !(limits_.off_road_tolerance_m >= 0.0) || limits_.off_road_return_steps < 0) {
    throw InputError("plausibility limits must be positive");
  }
  for (const auto& c : limits_.classes) {
    if (!(c.min_turn_radius_m > 0.0) || !(c.max_lateral_accel_mps2 > 0.0)) {
      throw InputError("plausibility class limits must be positive");
    }
  }
}

bool PlausibilityChecker::on_road(const Vector2d& p, maps::SegmentId* hint,
                                  double* margin_m) const {
  // How far p is inside a lane's corridor (negative: outside).
  const auto inside_by = [&](maps::SegmentId id) {
    const auto& s = graph_->segment(id);
    return 0.5 * s.width_m + limits_.off_road_tolerance_m - graph_->distance_to(id, p);
  };
  const auto found = [&](maps::SegmentId id, double margin) {
    if (hint != nullptr) *hint = id;
    if (margin_m != nullptr) *margin_m = margin;
    return true;
  };
  // Consecutive points mostly stay on one lane: try the previous point's lane first.
  if (hint != nullptr && *hint >= 0) {
    const double m = inside_by(*hint);
    if (m >= 0.0) return found(*hint, m);
  }
  const auto id = graph_->lane_under(p, limits_.off_road_tolerance_m);
  if (id) return found(*id, inside_by(*id));
  // Between the lanes of a junction (a long vehicle's centre in a turn, or a net without
  // internal lanes, whose vehicles cross the junction on no lane at all).
  if (graph_->in_junction_area(p, limits_.off_road_tolerance_m)) {
    if (margin_m != nullptr) *margin_m = -1.0;  // no corridor to skip points by
    return true;
  }
  return false;
}

bool PlausibilityChecker::leaves_road(const std::optional<Vector2d>& origin,
                                      const std::vector<Vector2d>& points,
                                      const std::optional<VehicleBody>& body) const {
  if (!has_graph()) return false;
  for (const auto& p : points) {
    if (!p.allFinite()) return true;
  }
  bool off = false;
  // A point within `margin` of the last point checked is inside the same lane's corridor
  // (the triangle inequality): only the others are looked up.
  maps::SegmentId hint = -1;
  Vector2d anchor = Vector2d::Zero();
  double margin = -1.0;
  // SUMO puts a long vehicle's centre on the chord between its front and its back, both
  // on its lanes: in a sharp turn outside them. Such a centre (point k) is on the road
  // when both ends of the box along its heading are: the last 0.1 s displacement up to
  // it at least min_step_m long (before any, the vehicle's heading at p0). Only points
  // whose centre is off the road ask, so the heading is found then.
  const double half = body && body->length_m > 0.0 ? 0.5 * body->length_m : 0.0;
  const auto spans_road = [&](std::size_t k) {
    if (half == 0.0) return false;
    Vector2d h(std::cos(body->heading_rad), std::sin(body->heading_rad));
    for (std::size_t j = k + 1; j-- > 0;) {
      const Vector2d& from = j > 0 ? points[j - 1] : origin ? *origin : points[j];
      const Vector2d d = points[j] - from;
      if (d.norm() >= limits_.min_step_m) {
        h = d.normalized();
        break;
      }
    }
    return on_road(points[k] + half * h) && on_road(points[k] - half * h);
  };
  // From a centre off the road at p0 (a long vehicle's in a sharp turn): the points before
  // the first one whose centre is back on are skipped, at most off_road_return_steps of
  // them. Not back in time: every point counts, and one whose box spans no road is off.
  std::size_t first = 0;
  if (origin && !on_road(*origin)) {
    const auto lead = static_cast<std::size_t>(limits_.off_road_return_steps);
    while (first < points.size() && first <= lead && !on_road(points[first])) ++first;
    if (first > lead || first == points.size()) {
      first = 0;
      if (half == 0.0) off = true;
    }
  }
  for (std::size_t k = first; k < points.size() && !off; ++k) {
    const Vector2d& p = points[k];
    if (margin >= 0.0 && (p - anchor).norm() <= margin) continue;
    if (on_road(p, &hint, &margin)) {
      anchor = p;
      continue;
    }
    margin = -1.0;  // no corridor around p to skip the next points by
    if (spans_road(k)) continue;
    off = true;
  }
  return off;
}

TrajectoryPlausibility PlausibilityChecker::check(const std::optional<Vector2d>& origin,
                                                  const std::vector<Vector2d>& points,
                                                  AgentClass cls,
                                                  const std::optional<VehicleBody>& body) const {
  if (points.empty()) throw InputError("plausibility: a trajectory without points");
  std::vector<Vector2d> pts;
  pts.reserve(points.size() + 1);
  if (origin) pts.push_back(*origin);
  pts.insert(pts.end(), points.begin(), points.end());
  for (const auto& p : pts) {
    if (!p.allFinite()) throw InputError("plausibility: a trajectory has a non-finite point");
  }
  TrajectoryPlausibility t;
  t.accel_10hz = exceeds_accel(pts, kForecastStepS, limits_.max_accel_mps2);
  t.accel_2hz = exceeds_accel(coarse(pts, origin.has_value()), kCoarseEvery * kForecastStepS,
                              limits_.max_accel_mps2);
  t.yaw = impossible_turn(pts, limits_.classes[static_cast<int>(cls)], limits_);
  t.wiggle_rad = wiggle_of(pts, limits_.min_step_m);
  if (has_graph()) {
    t.off_road_checked = true;
    t.off_road = leaves_road(origin, points, body);
  }
  return t;
}

ForecastPlausibility check_forecast(const PlausibilityChecker& checker,
                                    const std::optional<Vector2d>& origin,
                                    const std::vector<std::vector<Vector2d>>& modes,
                                    const std::vector<double>& probabilities,
                                    const std::vector<Vector2d>& truth, AgentClass cls,
                                    const std::optional<VehicleBody>& body) {
  if (modes.empty() || modes.size() != probabilities.size()) {
    throw InputError("plausibility: " + std::to_string(modes.size()) + " modes but " +
                     std::to_string(probabilities.size()) + " probabilities");
  }
  ForecastPlausibility f;
  for (const int k : ranked_modes(probabilities, kGradedModes)) {
    f.modes.push_back(checker.check(origin, modes[k], cls, body));
  }
  f.truth = checker.check(origin, truth, cls, body);
  return f;
}

void PlausibilityAccumulator::add(const TrajectoryPlausibility& t) {
  ++n_;
  accel_10hz_ += t.accel_10hz ? 1 : 0;
  accel_2hz_ += t.accel_2hz ? 1 : 0;
  yaw_ += t.yaw ? 1 : 0;
  off_road_checked_ += t.off_road_checked ? 1 : 0;
  off_road_ += t.off_road_checked && t.off_road ? 1 : 0;
  if (!t.wiggle_rad) return;
  ++wiggle_n_;
  wiggle_sum_ += *t.wiggle_rad;
  if (wiggle_hist_.empty() && wiggles_.size() < kExactWiggles) {
    wiggles_.push_back(*t.wiggle_rad);
    return;
  }
  if (wiggle_hist_.empty()) {  // switch to the histogram: the exact values move into it
    wiggle_hist_.assign(kWiggleBins, 0);
    for (const double w : wiggles_) bin(w);
    std::vector<double>().swap(wiggles_);
  }
  bin(*t.wiggle_rad);
}

void PlausibilityAccumulator::bin(double wiggle) {
  constexpr double kPi = 3.14159265358979323846;
  const double u = std::clamp(wiggle / kPi, 0.0, 1.0) * static_cast<double>(kWiggleBins);
  ++wiggle_hist_[std::min(kWiggleBins - 1, static_cast<std::size_t>(u))];
}

PlausibilitySummary PlausibilityAccumulator::summary() const {
  PlausibilitySummary s;
  s.count = n_;
  if (n_ > 0) {
    const double n = static_cast<double>(n_);
    s.accel_10hz = static_cast<double>(accel_10hz_) / n;
    s.accel_2hz = static_cast<double>(accel_2hz_) / n;
    s.yaw = static_cast<double>(yaw_) / n;
  }
  s.off_road_count = off_road_checked_;
  if (off_road_checked_ > 0) {
    s.off_road = static_cast<double>(off_road_) / static_cast<double>(off_road_checked_);
  }
  s.wiggle_count = wiggle_n_;
  if (wiggle_n_ > 0) s.wiggle_mean_rad = wiggle_sum_ / static_cast<double>(wiggle_n_);
  if (!wiggle_hist_.empty()) {
    // Median from the histogram: the centre of the bin holding the middle value.
    constexpr double kPi = 3.14159265358979323846;
    const std::size_t middle = (wiggle_n_ + 1) / 2;
    std::size_t seen = 0, k = 0;
    for (; k + 1 < kWiggleBins; ++k) {
      seen += wiggle_hist_[k];
      if (seen >= middle) break;
    }
    s.wiggle_median_rad = (static_cast<double>(k) + 0.5) * kPi / static_cast<double>(kWiggleBins);
  } else if (!wiggles_.empty()) {
    // Median: the middle value, or the mean of the two middle values.
    std::vector<double> v = wiggles_;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    double median = v[mid];
    if (v.size() % 2 == 0) {
      median = 0.5 * (median +
                      *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
    }
    s.wiggle_median_rad = median;
  }
  return s;
}

void RunPlausibility::add(const ForecastPlausibility& f) {
  for (const auto& m : f.modes) modes.add(m);
  if (!f.modes.empty()) top_mode.add(f.modes.front());
  truth.add(f.truth);
}

}  // namespace lgt::sim
