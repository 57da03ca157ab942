// The two physics baselines: constant velocity, and lane-graph following.
#include <algorithm>
#include <cmath>

#include "lane_paths.h"
#include "lgt/predictor/predictor.h"

namespace lgt::predictor {
namespace {

using Eigen::Vector2d;
using internal::Branch;
using internal::enumerate_branches;
using internal::Polyline;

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

// Speeds along a branch. SUMO's own drivers keep to each lane's speed limit scaled by
// their speed factor, and netconvert gives turn lanes in junctions limits their curvature
// allows, so a lane follower slows for them as they do instead of taking a 6 m radius
// corner at 14 m/s; it also slows for the bends of its path (a lane's limit is for its
// average radius, and a roundabout's ring has none). Braking and regaining speed use SUMO's
// passenger car defaults; the current speed is never exceeded.
constexpr double kBrakeMps2 = 4.5;
constexpr double kAccelMps2 = 2.6;
constexpr double kBendLateralMps2 = 5.5;  // netconvert's design value for junction turns
constexpr double kBendChordM = 2.0;       // bends are measured over chords this long

// A piecewise-constant speed limit along a branch: each cap is in force from its start to
// the next one's (arc lengths along the branch polyline, ascending).
struct SpeedCap {
  double start_m = 0.0;
  double cap_mps = 0.0;
};

// The speed each vertex's bend allows (v² x curvature = kBendLateralMps2), the curvature
// measured between the chords to the nearest vertices at least kBendChordM away.
std::vector<SpeedCap> bend_caps(const Polyline& line) {
  std::vector<SpeedCap> out;
  const std::size_t n = line.pts.size();
  std::size_t lo = 0, hi = 1;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    while (lo + 1 < i && line.s[i] - line.s[lo + 1] >= kBendChordM) ++lo;
    hi = std::max(hi, i + 1);
    while (hi + 1 < n && line.s[hi] - line.s[i] < kBendChordM) ++hi;
    const Vector2d a = line.pts[i] - line.pts[lo], b = line.pts[hi] - line.pts[i];
    const double turn = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
    const double curvature = turn / (0.5 * (a.norm() + b.norm()));
    out.push_back({line.s[i], curvature > 1e-9 ? std::sqrt(kBendLateralMps2 / curvature) : 1e9});
  }
  return out;
}

// The minimum of two piecewise-constant limits, as one (a merge of the sorted lists).
std::vector<SpeedCap> tighter_of(const std::vector<SpeedCap>& a, const std::vector<SpeedCap>& b) {
  std::vector<SpeedCap> out;
  std::size_t i = 0, j = 0;
  double va = 1e18, vb = 1e18;  // the caps in force
  while (i < a.size() || j < b.size()) {
    const bool take_a = j == b.size() || (i < a.size() && a[i].start_m <= b[j].start_m);
    const double start = take_a ? a[i].start_m : b[j].start_m;
    (take_a ? va : vb) = take_a ? a[i++].cap_mps : b[j++].cap_mps;
    if (!out.empty() && out.back().start_m == start) out.pop_back();
    out.push_back({start, std::min(va, vb)});
  }
  return out;
}

// Arc length after each 0.1 s step from s0 at speed v0: each step the speed heads for the
// highest one from which every cap ahead can still be met braking at kBrakeMps2 (judged
// where the step would end at the present speed, so the braking curve is not overrun),
// changing by at most kBrakeMps2 / kAccelMps2 per second. Caps farther ahead than braking
// from v0 to a standstill takes cannot bind and are not looked at.
std::vector<double> progress_along(const std::vector<SpeedCap>& caps, double s0, double v0) {
  std::vector<double> out(kHorizonSteps);
  const double reach_m = v0 * v0 / (2.0 * kBrakeMps2);
  double s = s0, v = v0;
  std::size_t current = 0;  // the cap in force where the step ends
  for (int t = 0; t < kHorizonSteps; ++t) {
    const double probe = s + v * kStepS;
    while (current + 1 < caps.size() && caps[current + 1].start_m <= probe) ++current;
    double allowed = std::min(v0, caps.empty() ? v0 : caps[current].cap_mps);
    for (std::size_t j = current + 1; j < caps.size(); ++j) {
      const double ahead = caps[j].start_m - probe;
      if (ahead > reach_m) break;
      allowed = std::min(allowed,
                         std::sqrt(caps[j].cap_mps * caps[j].cap_mps + 2.0 * kBrakeMps2 * ahead));
    }
    const double next =
        std::max(0.0, std::clamp(allowed, v - kBrakeMps2 * kStepS, v + kAccelMps2 * kStepS));
    s += 0.5 * (v + next) * kStepS;
    v = next;
    out[t] = s;
  }
  return out;
}

// How much of the start offset from the centerline is left at `time_s`: 1 at 0, 0 from
// kBlendS on, with zero slope at both ends.
constexpr double kBlendS = 3.0;
double blend_weight(double time_s) {
  if (time_s >= kBlendS) return 0.0;
  return 0.5 * (1.0 + std::cos(3.14159265358979323846 * time_s / kBlendS));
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
    // The vehicle's speed factor: how fast it drives relative to its own lane's limit.
    const double start_limit = g.segment(*seg).speed_limit_mps;
    const double factor = start_limit > 0.0 ? std::max(1.0, v.speed_mps / start_limit) : 1.0;
    // A centre still behind the start of its lane (the front has just left a junction)
    // lies on the pieces it came from: the paths begin there, as LGT's do. SUMO drives by
    // the lane under the front, so those pieces' limits and bends do not count.
    const std::vector<maps::SegmentId> behind =
        internal::pieces_behind(g, *seg, 0.5 * v.length_m - v.lane_pos_m, v.center_m);
    for (auto b : enumerate_branches(g, *seg, needed_m, kModes)) {
      b.segments.insert(b.segments.begin(), behind.begin(), behind.end());
      const std::size_t lead = behind.size();
      const internal::BranchLine bl = internal::branch_line(g, b);
      const Polyline& line = bl.line;
      if (line.pts.size() < 2) continue;
      std::vector<SpeedCap> caps;
      for (std::size_t i = lead; i < bl.segment_start_m.size(); ++i) {
        const double limit = bl.speed_limit_mps[i];
        caps.push_back({bl.segment_start_m[i], limit > 0.0 ? factor * limit : v.speed_mps});
      }
      const double s0 = bl.project_up_to(v.center_m, lead);
      caps.front().start_m = std::min(caps.front().start_m, s0);  // s0 < 0: before the lane
      std::vector<SpeedCap> bends = bend_caps(line);
      bends.erase(bends.begin(),
                  std::lower_bound(bends.begin(), bends.end(), bl.segment_start_m[lead],
                                   [](const SpeedCap& c, double at) { return c.start_m < at; }));
      // A lane that ends beside one that goes on: SUMO stops the vehicle with its front
      // bumper at the end unless it changes lanes first; the follower stops there (held
      // there when braking at kBrakeMps2 cannot make it), never running off the road.
      const double end_m = internal::lane_ends_beside_another(g, b.segments.back())
                               ? std::max(s0, line.length() - 0.5 * v.length_m)
                               : 1e18;
      if (end_m < 1e18) caps = tighter_of(caps, {{end_m, 0.0}});
      std::vector<double> along = progress_along(tighter_of(caps, bends), s0, v.speed_mps);
      // The edge of the network (the lanes end, none beside goes on): the vehicle leaves
      // there, as LGT's modes end there; it does not drive on straight off the road.
      const double edge_m = g.segment(b.segments.back()).successors.empty() ? line.length() : 1e18;
      for (double& s : along) s = std::min({s, end_m, std::max(s0, edge_m)});
      // Start from where the vehicle is and blend into the centerline over 3 s, along a
      // cosine so that the blend adds no step in velocity where it ends (a linear blend
      // did: a kink at 3 s).
      const Vector2d offset = v.center_m - line.at(s0);
      std::vector<Vector2d> path(kHorizonSteps);
      for (int t = 0; t < kHorizonSteps; ++t) {
        const double time = kStepS * (t + 1);
        path[t] = line.at(along[t]) + blend_weight(time) * offset;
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
