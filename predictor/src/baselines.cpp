// The two physics baselines: constant velocity, and lane-graph following.
#include <algorithm>
#include <cmath>

#include "lgt/predictor/predictor.h"

namespace lgt::predictor {
namespace {

using Eigen::Vector2d;

const sim::VehicleState* find_vehicle(const sim::SceneSnapshot& s, const std::string& id) {
  for (const auto& v : s.vehicles) {
    if (v.id == id) return &v;
  }
  return nullptr;
}

std::vector<Vector2d> constant_velocity_path(const sim::VehicleState& v) {
  std::vector<Vector2d> path(kHorizonSteps);
  for (int t = 0; t < kHorizonSteps; ++t) {
    path[t] = v.center_m + v.velocity_mps * (kStepS * (t + 1));
  }
  return path;
}

class ConstantVelocity final : public Predictor {
 public:
  std::string name() const override { return "cv"; }
  std::vector<Forecast> predict(const PredictionRequest& r) override {
    std::vector<Forecast> out;
    out.reserve(r.targets.size());
    for (const auto& id : r.targets) {
      const auto* v = find_vehicle(*r.snapshot, id);
      Forecast f{id, r.snapshot->time_s, {}, {1.0}};
      f.modes.push_back(v ? constant_velocity_path(*v) : std::vector<Vector2d>(kHorizonSteps));
      out.push_back(std::move(f));
    }
    return out;
  }
};

// A polyline with cumulative arc length, for sampling positions at a distance.
struct Polyline {
  std::vector<Vector2d> pts;
  std::vector<double> s;  // cumulative arc length at each point
  void append(const std::vector<Vector2d>& more) {
    for (const auto& p : more) {
      if (!pts.empty() && (p - pts.back()).norm() < 1e-6) continue;
      s.push_back(pts.empty() ? 0.0 : s.back() + (p - pts.back()).norm());
      pts.push_back(p);
    }
  }
  double length() const { return s.empty() ? 0.0 : s.back(); }
  Vector2d at(double d) const {
    if (pts.size() == 1 || d <= 0.0) return pts.front();
    if (d >= s.back()) {
      // Beyond the known lanes: keep going straight along the last direction.
      const Vector2d dir = (pts.back() - pts[pts.size() - 2]).normalized();
      return pts.back() + dir * (d - s.back());
    }
    const auto it = std::upper_bound(s.begin(), s.end(), d);
    const std::size_t i = static_cast<std::size_t>(it - s.begin());
    const double a = (d - s[i - 1]) / std::max(1e-9, s[i] - s[i - 1]);
    return pts[i - 1] + a * (pts[i] - pts[i - 1]);
  }
  // Arc length of the point of the polyline nearest to p.
  double project(const Vector2d& p) const {
    double best = 1e18, best_s = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vector2d ab = pts[i + 1] - pts[i];
      const double len2 = std::max(1e-12, ab.squaredNorm());
      const double a = std::clamp((p - pts[i]).dot(ab) / len2, 0.0, 1.0);
      const double d = (pts[i] + a * ab - p).squaredNorm();
      if (d < best) {
        best = d;
        best_s = s[i] + a * std::sqrt(len2);
      }
    }
    return best_s;
  }
};

struct Branch {
  std::vector<maps::SegmentId> segments;
  double length_m = 0.0;
  double probability = 1.0;
};

// Enumerates successor paths from `start` until each covers `needed_m`, splitting the
// probability equally at every fork; at most `max_branches` (the most probable are kept).
std::vector<Branch> enumerate_branches(const maps::LaneGraph& g, maps::SegmentId start,
                                       double needed_m, std::size_t max_branches) {
  std::vector<Branch> open{{{start}, g.segment(start).length_m, 1.0}};
  std::vector<Branch> done;
  while (!open.empty()) {
    Branch b = std::move(open.back());
    open.pop_back();
    const auto& last = g.segment(b.segments.back());
    if (b.length_m >= needed_m || last.successors.empty() || b.segments.size() > 64) {
      done.push_back(std::move(b));
      continue;
    }
    const double p = b.probability / static_cast<double>(last.successors.size());
    for (const auto succ : last.successors) {
      Branch next = b;
      next.segments.push_back(succ);
      next.length_m += g.segment(succ).length_m;
      next.probability = p;
      open.push_back(std::move(next));
    }
    if (open.size() + done.size() > 4 * max_branches) {
      // Too many forks for the horizon: keep the most probable open branches.
      std::sort(open.begin(), open.end(),
                [](const Branch& a, const Branch& c) { return a.probability > c.probability; });
      open.resize(std::min(open.size(), max_branches));
    }
  }
  std::stable_sort(done.begin(), done.end(),
                   [](const Branch& a, const Branch& c) { return a.probability > c.probability; });
  if (done.size() > max_branches) done.resize(max_branches);
  return done;
}

class LaneFollowing final : public Predictor {
 public:
  std::string name() const override { return "lane"; }
  std::vector<Forecast> predict(const PredictionRequest& r) override {
    std::vector<Forecast> out;
    out.reserve(r.targets.size());
    for (const auto& id : r.targets) {
      const auto* v = find_vehicle(*r.snapshot, id);
      Forecast f{id, r.snapshot->time_s, {}, {}};
      if (v != nullptr && r.graph != nullptr) follow(*r.graph, *v, &f);
      if (f.modes.empty()) {
        f.modes.push_back(v ? constant_velocity_path(*v) : std::vector<Vector2d>(kHorizonSteps));
        f.probabilities = {1.0};
      }
      out.push_back(std::move(f));
    }
    return out;
  }

 private:
  static void follow(const maps::LaneGraph& g, const sim::VehicleState& v, Forecast* f) {
    // The front bumper is at lane_pos; the centre half a length behind it.
    const auto seg = g.locate(v.lane_id, std::max(0.0, v.lane_pos_m - 0.5 * v.length_m));
    if (!seg) return;
    const double travel_m = v.speed_mps * kStepS * kHorizonSteps;
    const double needed_m = travel_m + 2.0 * g.segment(*seg).length_m;
    double total_p = 0.0;
    for (const auto& b : enumerate_branches(g, *seg, needed_m, kModes)) {
      Polyline line;
      for (const auto id : b.segments) line.append(g.segment(id).centerline);
      if (line.pts.size() < 2) continue;
      const double s0 = line.project(v.center_m);
      // Start from where the vehicle is and blend into the centerline over 3 s.
      const Vector2d offset = v.center_m - line.at(s0);
      std::vector<Vector2d> path(kHorizonSteps);
      for (int t = 0; t < kHorizonSteps; ++t) {
        const double time = kStepS * (t + 1);
        const double blend = std::max(0.0, 1.0 - time / 3.0);
        path[t] = line.at(s0 + v.speed_mps * time) + blend * offset;
      }
      f->modes.push_back(std::move(path));
      f->probabilities.push_back(b.probability);
      total_p += b.probability;
    }
    for (auto& p : f->probabilities) p /= total_p > 0.0 ? total_p : 1.0;
  }
};

}  // namespace

std::unique_ptr<Predictor> make_constant_velocity() { return std::make_unique<ConstantVelocity>(); }
std::unique_ptr<Predictor> make_lane_following() { return std::make_unique<LaneFollowing>(); }

}  // namespace lgt::predictor
