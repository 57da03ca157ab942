#include "lgt/predictor/features.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "lane_paths.h"
#include "lgt/maps/error.h"

namespace lgt::predictor {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

// Resamples a polyline to n points evenly spaced by arc length.
std::vector<maps::Point2> resample(const std::vector<maps::Point2>& line, int n) {
  if (static_cast<int>(line.size()) == n || line.empty()) return line;
  if (line.size() == 1) return std::vector<maps::Point2>(n, line[0]);
  std::vector<double> cum(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) {
    cum[i] = cum[i - 1] + (line[i] - line[i - 1]).norm();
  }
  std::vector<maps::Point2> out;
  out.reserve(n);
  std::size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double s = n == 1 ? 0.0 : cum.back() * k / (n - 1);
    while (seg + 1 < line.size() && cum[seg] < s) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double u = len > 1e-9 ? std::clamp((s - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.emplace_back(line[seg - 1] + u * (line[seg] - line[seg - 1]));
  }
  return out;
}

struct Frame {
  Eigen::Vector2d origin;
  double c, s, heading;
  Eigen::Vector2d point(const Eigen::Vector2d& w) const {
    const Eigen::Vector2d d = w - origin;
    return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  }
  Eigen::Vector2d vector(const Eigen::Vector2d& w) const {
    return {c * w.x() + s * w.y(), -s * w.x() + c * w.y()};
  }
};

// Fills one agent's T x 8 block from its history (oldest first) and current state.
void fill_agent(float* out, sim::HistoryView hist, const sim::VehicleState& now, double t0,
                const Frame& frame, const FeatureOptions& opt) {
  const int T = opt.history_steps;
  std::vector<const sim::HistoryPoint*> slot(T, nullptr);
  const sim::HistoryPoint current{t0, now.center_m, now.heading_rad, now.velocity_mps};
  for (const auto& h : hist) {
    if (h.time_s > t0 + 1e-6) continue;
    const long back = std::lround((t0 - h.time_s) / opt.step_s);
    if (back < 0 || back >= T) continue;
    slot[T - 1 - back] = &h;
  }
  // The snapshot state is t = 0 whatever the history says.
  slot[T - 1] = &current;
  int observed = 0;
  for (const auto* p : slot) observed += p != nullptr;
  const float category = static_cast<float>(category_of_history(observed, T));
  const float type = static_cast<float>(static_cast<int>(now.cls));
  for (int t = 0; t < T; ++t) {
    float* f = out + static_cast<std::size_t>(t) * kAgentFeatures;
    const auto* p = slot[t];
    if (p == nullptr) continue;  // padded step: zeros
    const Eigen::Vector2d pos = frame.point(p->center_m);
    const Eigen::Vector2d vel = frame.vector(p->velocity_mps);
    f[AgentFeature::kX] = static_cast<float>(pos.x());
    f[AgentFeature::kY] = static_cast<float>(pos.y());
    f[AgentFeature::kObserved] = 1.0f;
    f[AgentFeature::kCategory] = category;
    f[AgentFeature::kType] = type;
    f[AgentFeature::kHeading] = static_cast<float>(wrap_angle(p->heading_rad - frame.heading));
    f[AgentFeature::kVx] = static_cast<float>(vel.x());
    f[AgentFeature::kVy] = static_cast<float>(vel.y());
  }
}

constexpr int kPathSmoothingPasses = 4;
// A path into a lane that ends beside one that goes on merges into that lane over this
// long at the target's speed before the end: a cosine move of 3.2 m over 2.5 s peaks at
// 3.2 pi^2 / (2 x 2.5^2) = 2.5 m/s^2 sideways. At least kMergeMinM (slow traffic).
constexpr double kMergeSeconds = 2.5;
constexpr double kMergeMinM = 20.0;

// Whether the lane decoder's move onto a neighbour's path stays on the lanes: the target's
// offset from the path fades out along a cosine over the first max(16 m, 3 s x speed) of
// it (lgt_model.cpp, the progress clock). Where the neighbour's lane parts from the
// target's (an exit that bends away at its gore) that move crosses the ground between
// them: the lane change came too late, and no future of the target follows that path.
bool lane_change_stays_on_lanes(const maps::LaneGraph& g, const internal::Polyline& line, double s0,
                                double offset_m, double speed_mps) {
  constexpr double kMarginM = 0.25;
  const double fade_m = std::max(16.0, 3.0 * speed_mps);
  const auto at = [&](double d) {
    const double w = 0.5 * (1.0 + std::cos(3.14159265358979323846 * std::min(1.0, d / fade_m)));
    const Eigen::Vector2d dir = line.direction(s0 + d);
    return Eigen::Vector2d(line.at(s0 + d) + w * offset_m * Eigen::Vector2d(-dir.y(), dir.x()));
  };
  if (!g.lane_under(at(0.0), kMarginM)) return true;  // off the lanes already: nothing to tell
  for (double d = 2.0; d < fade_m; d += 2.0) {
    if (!g.lane_under(at(d), kMarginM)) return false;
  }
  return true;
}

// Path feature "stop" of a segment: 1 red, 0.5 amber, 0 otherwise.
float stop_level(const LaneSignals& signals, maps::SegmentId id) {
  if (id < 0 || static_cast<std::size_t>(id) >= signals.size()) return 0.0f;
  switch (static_cast<sim::SignalAspect>(signals[static_cast<std::size_t>(id)])) {
    case sim::SignalAspect::kRed:
      return 1.0f;
    case sim::SignalAspect::kAmber:
      return 0.5f;
    default:
      return 0.0f;
  }
}

// A vehicle counts as on path m (whose points are already in out.paths) when its box
// centre is within half a lane of a path point past the first and it heads along the path
// there: the leader and the traffic ahead judge it so.
constexpr double kOnPathLateralM = 1.6, kOnPathMinCos = 0.7;

// The path's unit direction at its point `nearest` (the one nearest the vehicle) when a
// vehicle heading along `heading` (a unit vector) heads along the path; nullopt otherwise.
std::optional<Eigen::Vector2d> heading_along(const SceneFeatures& out, int m, int nearest,
                                             const Eigen::Vector2d& heading) {
  const int n1 = std::min(nearest + 1, out.path_points - 1), n0 = n1 - 1;
  Eigen::Vector2d dir(out.path(m, n1, PathFeature::kX) - out.path(m, n0, PathFeature::kX),
                      out.path(m, n1, PathFeature::kY) - out.path(m, n0, PathFeature::kY));
  if (dir.norm() < 1e-9) return std::nullopt;
  dir.normalize();
  if (dir.dot(heading) < kOnPathMinCos) return std::nullopt;
  return dir;
}

// The nearest other agent ahead on path m: (arc length, speed along the path), or
// (length, 0) when there is none.
std::pair<double, double> leader_on(const SceneFeatures& out, int m, double length) {
  const int N = out.path_points, T = out.history_steps;
  double best = length, speed = 0.0;
  for (int a = 1; a < out.num_agents; ++a) {
    if (out.agent(a, T - 1, AgentFeature::kObserved) < 0.5f) continue;
    const Eigen::Vector2d p(out.agent(a, T - 1, AgentFeature::kX),
                            out.agent(a, T - 1, AgentFeature::kY));
    int nearest = -1;
    double nearest_d2 = kOnPathLateralM * kOnPathLateralM;
    for (int n = 0; n < N; ++n) {
      const double d2 =
          (Eigen::Vector2d(out.path(m, n, PathFeature::kX), out.path(m, n, PathFeature::kY)) - p)
              .squaredNorm();
      if (d2 < nearest_d2) {
        nearest_d2 = d2;
        nearest = n;
      }
    }
    if (nearest < 1 || nearest * out.path_spacing_m >= best) continue;
    const double h = out.agent(a, T - 1, AgentFeature::kHeading);
    const auto dir = heading_along(out, m, nearest, Eigen::Vector2d(std::cos(h), std::sin(h)));
    if (!dir) continue;
    best = nearest * out.path_spacing_m;
    speed = dir->dot(Eigen::Vector2d(out.agent(a, T - 1, AgentFeature::kVx),
                                     out.agent(a, T - 1, AgentFeature::kVy)));
  }
  return {best, speed};
}

// A vehicle of the snapshot near enough to be on one of the target's paths (target frame).
struct Nearby {
  Eigen::Vector2d centre, heading, velocity;
};

std::vector<Nearby> vehicles_near(const sim::SceneSnapshot& snapshot,
                                  const sim::VehicleState& target, const Frame& frame,
                                  double radius_m) {
  std::vector<Nearby> out;
  for (const auto& v : snapshot.vehicles) {
    if (&v == &target || (v.center_m - target.center_m).squaredNorm() > radius_m * radius_m) {
      continue;
    }
    out.push_back({frame.point(v.center_m),
                   frame.vector(Eigen::Vector2d(std::cos(v.heading_rad), std::sin(v.heading_rad))),
                   frame.vector(v.velocity_mps)});
  }
  return out;
}

// Path info "traffic ahead" of path m: per arc-length bin, the vehicles of the whole
// snapshot on the path (judged as for the leader) and the slowest one's speed along it.
// The nearest point is found coarse to fine: the snapshot can hold hundreds of vehicles.
void traffic_ahead(const SceneFeatures& out, int m, const std::vector<Nearby>& near, float* dst) {
  constexpr int kCoarse = 4;  // points; the fine search looks this far either side
  const int N = out.path_points;
  const auto point = [&](int n) {
    return Eigen::Vector2d(out.path(m, n, PathFeature::kX), out.path(m, n, PathFeature::kY));
  };
  Eigen::Vector2d lo = point(0), hi = point(0);
  for (int n = 1; n < N; ++n) {
    lo = lo.cwiseMin(point(n));
    hi = hi.cwiseMax(point(n));
  }
  lo.array() -= kOnPathLateralM;  // a vehicle outside the path's box is on none of it
  hi.array() += kOnPathLateralM;
  int count[kAheadBins] = {};
  float slowest[kAheadBins];
  std::fill_n(slowest, kAheadBins, kNoTrafficSpeedMps);
  for (const Nearby& v : near) {
    if ((v.centre.array() < lo.array()).any() || (v.centre.array() > hi.array()).any()) continue;
    int nearest = 0;
    double nearest_d2 = (point(0) - v.centre).squaredNorm();
    for (int n = kCoarse; n < N; n += kCoarse) {
      const double d2 = (point(n) - v.centre).squaredNorm();
      if (d2 < nearest_d2) {
        nearest_d2 = d2;
        nearest = n;
      }
    }
    const int from = std::max(0, nearest - kCoarse), to = std::min(N - 1, nearest + kCoarse);
    for (int n = from; n <= to; ++n) {
      const double d2 = (point(n) - v.centre).squaredNorm();
      if (d2 < nearest_d2) {
        nearest_d2 = d2;
        nearest = n;
      }
    }
    if (nearest < 1 || nearest_d2 > kOnPathLateralM * kOnPathLateralM) continue;
    const double arc = nearest * out.path_spacing_m;
    const int bin = static_cast<int>(
        std::upper_bound(kAheadBinEndM, kAheadBinEndM + kAheadBins, arc) - kAheadBinEndM);
    if (bin >= kAheadBins) continue;
    const auto dir = heading_along(out, m, nearest, v.heading);
    if (!dir) continue;
    ++count[bin];
    slowest[bin] = std::min(slowest[bin], static_cast<float>(std::max(0.0, dir->dot(v.velocity))));
  }
  for (std::size_t k = 0; k < static_cast<std::size_t>(kAheadBins); ++k) {
    dst[2 * k] = static_cast<float>(count[k]);
    dst[2 * k + 1] = slowest[k];
  }
}

// The lane decoder's candidate paths: successor paths of the target's lane (the most
// probable first) and of its left and right neighbours; straight ahead when the target is
// on no known lane.
void fill_paths(SceneFeatures& out, const sim::VehicleState& v, const maps::LaneGraph& graph,
                const Frame& frame, const FeatureOptions& opt, const LaneSignals* signals,
                const std::vector<Nearby>& near) {
  const int N = opt.path_points;
  const double step = opt.path_spacing_m;
  out.path_points = N;
  out.path_spacing_m = step;
  std::vector<Eigen::Vector2d> pts(N), tmp(N);
  const double length = N * step;
  struct Bounds {
    double room_left_m, room_right_m;
    double end_m = kNoEndM;  // where the lanes end with nothing to go on to
  };
  const Bounds unbounded{kUnboundedRoomM, kUnboundedRoomM};
  const auto add = [&](PathKind kind, const std::function<Eigen::Vector2d(double)>& at,
                       const std::function<double(double)>& limit,
                       const std::function<float(double)>& stop, double offset, double prior,
                       const Bounds& bounds, double yield_m) {
    for (int n = 0; n < N; ++n) pts[n] = at(n * step);
    // Binomial smoothing, the end points fixed: the lane graph's centerlines keep corners of
    // 10-20 degrees at some joins even after corner cutting, and a mode that follows a
    // corner turns within one 0.1 s step (an acceleration spike). Four passes spread a
    // corner over about +-3 m and move a 10 m radius bend inwards by about 0.4 m.
    for (int pass = 0; pass < kPathSmoothingPasses && N > 2; ++pass) {
      tmp = pts;
      for (int n = 1; n + 1 < N; ++n) pts[n] = 0.25 * tmp[n - 1] + 0.5 * tmp[n] + 0.25 * tmp[n + 1];
    }
    double stop_m = length;
    float stop_aspect = 0.0f;
    for (int n = 0; n < N; ++n) {
      const Eigen::Vector2d p = frame.point(pts[n]);
      const float light = stop(n * step);
      out.paths.push_back(static_cast<float>(p.x()));
      out.paths.push_back(static_cast<float>(p.y()));
      out.paths.push_back(static_cast<float>(limit(n * step)));
      out.paths.push_back(light);
      if (light > 0.0f && stop_aspect == 0.0f) {
        stop_m = n * step;
        stop_aspect = light;
      }
    }
    const auto [leader_m, leader_speed] = leader_on(out, out.num_paths, length);
    out.path_info.push_back(static_cast<float>(static_cast<int>(kind)));
    out.path_info.push_back(static_cast<float>(offset));
    out.path_info.push_back(static_cast<float>(prior));
    out.path_info.push_back(static_cast<float>(stop_m));
    out.path_info.push_back(stop_aspect);
    out.path_info.push_back(static_cast<float>(leader_m));
    out.path_info.push_back(static_cast<float>(leader_speed));
    out.path_info.push_back((v.blinkers & sim::kLeftBlinker) != 0 ? 1.0f : 0.0f);
    out.path_info.push_back((v.blinkers & sim::kRightBlinker) != 0 ? 1.0f : 0.0f);
    out.path_info.push_back(static_cast<float>(bounds.room_left_m));
    out.path_info.push_back(static_cast<float>(bounds.room_right_m));
    constexpr std::size_t kAheadValues = std::size_t{2} * kAheadBins;
    out.path_info.resize(out.path_info.size() + kAheadValues);
    traffic_ahead(out, out.num_paths, near,
                  out.path_info.data() + out.path_info.size() - kAheadValues);
    out.path_info.push_back(static_cast<float>(std::min<double>(bounds.end_m, kNoEndM)));
    out.path_info.push_back(static_cast<float>(std::max(0.0, v.length_m)));
    out.path_info.push_back(static_cast<float>(yield_m));
    ++out.num_paths;
  };
  const auto seg = graph.size() > 0 && !v.lane_id.empty()
                       ? graph.locate(v.lane_id, std::max(0.0, v.lane_pos_m - 0.5 * v.length_m))
                       : std::nullopt;
  if (seg) {
    const auto& own = graph.segment(*seg);
    std::vector<std::pair<PathKind, maps::SegmentId>> starts = {{PathKind::kOwnLane, *seg}};
    if (own.left) starts.emplace_back(PathKind::kLeftLane, *own.left);
    if (own.right) starts.emplace_back(PathKind::kRightLane, *own.right);
    constexpr int kPerNeighbour = 2;
    const int neighbours = static_cast<int>(starts.size()) - 1;
    const double reach_m = std::min(N * step, v.speed_mps * 6.0 + 60.0);
    // A centre behind the start of its lane (the front has just entered it) lies on the
    // pieces it came from, often a junction's curve: the own lane's paths begin there.
    const std::vector<maps::SegmentId> behind =
        internal::pieces_behind(graph, *seg, 0.5 * v.length_m - v.lane_pos_m, v.center_m);
    for (const auto& [kind, start] : starts) {
      const int room = opt.max_paths - out.num_paths;
      const int quota = kind == PathKind::kOwnLane
                            ? std::max(1, opt.max_paths - kPerNeighbour * neighbours)
                            : kPerNeighbour;
      if (room <= 0) break;
      const double needed_m = reach_m + graph.segment(start).length_m;
      const std::size_t lead = kind == PathKind::kOwnLane ? behind.size() : 0;
      for (auto b : internal::enumerate_branches(graph, start, needed_m,
                                                 static_cast<std::size_t>(std::min(room, quota)))) {
        b.segments.insert(b.segments.begin(), behind.begin(), behind.begin() + lead);
        const internal::BranchLine bl = internal::branch_line(graph, b);
        if (bl.line.pts.size() < 2) continue;
        const double s0 = bl.project_up_to(v.center_m, lead);
        const Eigen::Vector2d dir = bl.line.direction(s0);
        const Eigen::Vector2d rel = v.center_m - bl.line.at(s0);
        const double offset = dir.x() * rel.y() - dir.y() * rel.x();
        if (kind != PathKind::kOwnLane &&
            !lane_change_stays_on_lanes(graph, bl.line, s0, offset, v.speed_mps)) {
          continue;
        }
        // Past the end of a lane that ends beside one that goes on (an acceleration lane, a
        // lane drop) it reads as a red light, and the path merges into that lane over the
        // last kMergeSeconds at the target's speed before the end (at least kMergeMinM).
        const bool lane_ends = internal::lane_ends_beside_another(graph, b.segments.back());
        // A point reads the light of every piece since the point before it: a junction lane
        // shorter than the points' spacing (rw_ramp's ramp meter: 0.1 m) lies under none.
        const auto stop = [&](double d) {
          const int i = bl.segment_at(s0 + d);
          if (i < 0) return lane_ends ? 1.0f : 0.0f;
          if (signals == nullptr) return 0.0f;
          const double since = d > 0.0 ? s0 + d - step : s0 + d;
          float level = 0.0f;
          // Pieces behind the front (j < lead): it has passed their lights.
          for (int j = i; j >= 0 && static_cast<std::size_t>(j) >= lead; --j) {
            level = std::max(level, stop_level(*signals, b.segments[static_cast<std::size_t>(j)]));
            if (bl.segment_start_m[static_cast<std::size_t>(j)] <= since) break;
          }
          return level;
        };
        bool merged_ends = false;
        const auto merged = internal::merged_line(
            graph, b, bl.line,
            std::max(s0, bl.line.length() - std::max(kMergeMinM, kMergeSeconds * v.speed_mps)),
            length, &merged_ends);
        const internal::Polyline& line = merged ? *merged : bl.line;
        Bounds bounds = unbounded;
        for (std::size_t i = lead; i < b.segments.size(); ++i) {  // not behind the front
          const double from = bl.segment_start_m[i];
          const double to =
              i + 1 < b.segments.size() ? bl.segment_start_m[i + 1] : bl.line.length();
          if (to <= s0 || from >= s0 + reach_m) continue;
          const auto& lane = graph.segment(b.segments[i]);
          const auto beside = [&](const std::optional<maps::SegmentId>& n) {
            return 0.5 * lane.width_m + (n ? graph.segment(*n).width_m : 0.0) - kRoomMarginM;
          };
          bounds.room_left_m = std::min(bounds.room_left_m, beside(lane.left));
          bounds.room_right_m = std::min(bounds.room_right_m, beside(lane.right));
        }
        // The edge of the network (or a dead end): the lanes end and no lane beside goes on,
        // or the lanes a path merges into end so.
        if (merged ? merged_ends : graph.segment(b.segments.back()).successors.empty()) {
          bounds.end_m = std::max(0.0, line.length() - s0);
        }
        // The first junction lane ahead that must give way (not behind the front).
        double yield_m = length;
        for (std::size_t i = lead; i < b.segments.size(); ++i) {
          if (!graph.segment(b.segments[i]).yields) continue;
          const double to =
              i + 1 < b.segments.size() ? bl.segment_start_m[i + 1] : bl.line.length();
          if (to <= s0) continue;
          yield_m = std::clamp(bl.segment_start_m[i] - s0, 0.0, length);
          break;
        }
        add(
            kind, [&](double d) { return line.at(s0 + d); },
            [&](double d) { return bl.limit_at(s0 + d); }, stop, offset, b.probability, bounds,
            yield_m);
      }
    }
  }
  if (out.num_paths == 0) {
    const Eigen::Vector2d dir(std::cos(v.heading_rad), std::sin(v.heading_rad));
    add(
        PathKind::kStraight, [&](double d) { return Eigen::Vector2d(v.center_m + d * dir); },
        [&](double) { return v.speed_mps; }, [](double) { return 0.0f; }, 0.0, 1.0, unbounded,
        length);
  }
}

}  // namespace

void SceneFeatures::validate() const {
  const auto need = [](std::size_t got, std::size_t want, const char* what) {
    if (got != want) {
      throw Error(std::string("SceneFeatures: ") + what + " has " + std::to_string(got) +
                  " values, expected " + std::to_string(want));
    }
  };
  if (num_agents < 1) throw Error("SceneFeatures: no agents (the target is agent 0)");
  need(agents.size(), std::size_t(num_agents) * history_steps * kAgentFeatures, "agents");
  need(lanes.size(), std::size_t(num_lanes) * lane_points * kLaneFeatures, "lanes");
  need(relations.size(), std::size_t(kRelationKinds) * num_lanes * num_lanes, "relations");
  need(lateral.size(), std::size_t(num_lanes) * num_lanes, "lateral");
  need(paths.size(), std::size_t(num_paths) * path_points * kPathFeatures, "paths");
  need(path_info.size(), std::size_t(num_paths) * kPathInfo, "path_info");
}

LaneSignals lane_signals(const sim::SceneSnapshot& snapshot, const maps::LaneGraph& graph) {
  LaneSignals out;
  if (snapshot.signal_lanes == nullptr || snapshot.signal_states.empty()) return out;
  const auto& lanes = *snapshot.signal_lanes;
  if (lanes.size() != snapshot.signal_states.size()) {
    throw Error("lane_signals: " + std::to_string(lanes.size()) + " signal lanes but " +
                std::to_string(snapshot.signal_states.size()) + " states");
  }
  out.assign(graph.size(), static_cast<std::uint8_t>(sim::SignalAspect::kNone));
  for (std::size_t k = 0; k < lanes.size(); ++k) {
    const auto aspect = static_cast<std::uint8_t>(sim::signal_aspect(snapshot.signal_states[k]));
    const auto& pieces = graph.pieces_of(lanes[k]);
    if (pieces.empty()) continue;
    const auto mark = [&](maps::SegmentId id) {
      // An approach lane can carry several links: the most restrictive light wins.
      auto& slot = out[static_cast<std::size_t>(id)];
      slot = std::max(slot, aspect);
    };
    if (!lanes[k].empty() && lanes[k][0] == ':') {
      for (const auto id : pieces) mark(id);
    } else {
      mark(pieces.back());
    }
  }
  return out;
}

int category_of_history(int observed_steps, int history_steps) {
  if (observed_steps >= history_steps) return 3;
  if (observed_steps >= 30) return 2;
  if (observed_steps >= 10) return 1;
  return 0;
}

Eigen::Vector2d to_target_frame(const SceneFeatures& f, const Eigen::Vector2d& world) {
  const Frame fr{f.origin_m, std::cos(f.heading_rad), std::sin(f.heading_rad), f.heading_rad};
  return fr.point(world);
}

Eigen::Vector2d to_world_frame(const SceneFeatures& f, const Eigen::Vector2d& local) {
  const double c = std::cos(f.heading_rad), s = std::sin(f.heading_rad);
  return f.origin_m + Eigen::Vector2d(c * local.x() - s * local.y(), s * local.x() + c * local.y());
}

SceneFeatures build_features(const sim::SceneSnapshot& snapshot, const sim::History& history,
                             const maps::LaneGraph& graph, const std::string& target_id,
                             const FeatureOptions& opt, const LaneSignals* given_signals) {
  LaneSignals own_signals;
  if (given_signals == nullptr) own_signals = lane_signals(snapshot, graph);
  const LaneSignals* signals = given_signals != nullptr ? given_signals : &own_signals;
  const sim::VehicleState* target = nullptr;
  for (const auto& v : snapshot.vehicles) {
    if (v.id == target_id) target = &v;
  }
  if (target == nullptr) {
    throw InputError("build_features: vehicle '" + target_id +
                     "' is not in the snapshot at t=" + std::to_string(snapshot.time_s) + " s");
  }
  SceneFeatures out;
  out.origin_m = target->center_m;
  out.heading_rad = target->heading_rad;
  const Frame frame{target->center_m, std::cos(target->heading_rad), std::sin(target->heading_rad),
                    target->heading_rad};

  // Agents: the target first, then the nearest neighbours within the radius.
  std::vector<std::pair<double, const sim::VehicleState*>> others;
  for (const auto& v : snapshot.vehicles) {
    if (&v == target) continue;
    const double d = (v.center_m - target->center_m).norm();
    if (d <= opt.agent_radius_m) others.emplace_back(d, &v);
  }
  std::sort(others.begin(), others.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second->id < b.second->id);
  });
  const int max_others = std::max(0, opt.max_agents - 1);
  if (static_cast<int>(others.size()) > max_others) others.resize(max_others);
  out.num_agents = 1 + static_cast<int>(others.size());
  out.history_steps = opt.history_steps;
  out.agents.assign(std::size_t(out.num_agents) * opt.history_steps * kAgentFeatures, 0.0f);
  const std::size_t block = std::size_t(opt.history_steps) * kAgentFeatures;
  fill_agent(out.agents.data(), history.of(target->id), *target, snapshot.time_s, frame, opt);
  for (std::size_t i = 0; i < others.size(); ++i) {
    fill_agent(out.agents.data() + (i + 1) * block, history.of(others[i].second->id),
               *others[i].second, snapshot.time_s, frame, opt);
  }

  // Lanes: nearest segments around a point a little ahead of the target.
  const Eigen::Vector2d dir(std::cos(target->heading_rad), std::sin(target->heading_rad));
  const double ahead = std::min(opt.lane_lookahead_max_m, target->speed_mps * opt.lane_lookahead_s);
  const Eigen::Vector2d query = target->center_m + std::max(0.0, ahead) * dir;
  std::vector<maps::SegmentId> subset;
  if (graph.size() > 0 && opt.max_lanes > 0) {
    subset = graph.near(query, opt.lane_radius_m);
    if (subset.empty()) subset = graph.nearest(query, static_cast<std::size_t>(opt.max_lanes));
    if (static_cast<int>(subset.size()) > opt.max_lanes) subset.resize(opt.max_lanes);
  }
  const int L = static_cast<int>(subset.size());
  const int P = opt.lane_points;
  out.num_lanes = L;
  out.lane_points = P;
  out.lane_ids = subset;
  out.lanes.assign(std::size_t(L) * P * kLaneFeatures, 0.0f);
  for (int l = 0; l < L; ++l) {
    const auto& seg = graph.segment(subset[l]);
    const auto pts = resample(seg.centerline, P);
    const auto light = static_cast<std::size_t>(subset[l]) < signals->size()
                           ? static_cast<sim::SignalAspect>(signals->at(subset[l]))
                           : sim::SignalAspect::kNone;
    for (int p = 0; p < P && p < static_cast<int>(pts.size()); ++p) {
      const Eigen::Vector2d pos = frame.point(pts[p]);
      Eigen::Vector2d d = p + 1 < static_cast<int>(pts.size()) ? pts[p + 1] - pts[p]
                          : p > 0                              ? pts[p] - pts[p - 1]
                                                               : Eigen::Vector2d(1, 0);
      if (d.norm() > 1e-9) d.normalize();
      const Eigen::Vector2d dl = frame.vector(d);
      float* f = out.lanes.data() + (std::size_t(l) * P + p) * kLaneFeatures;
      f[LaneFeature::kX] = static_cast<float>(pos.x());
      f[LaneFeature::kY] = static_cast<float>(pos.y());
      f[LaneFeature::kDx] = static_cast<float>(dl.x());
      f[LaneFeature::kDy] = static_cast<float>(dl.y());
      f[LaneFeature::kLaneType] = static_cast<float>(static_cast<int>(seg.type));
      f[LaneFeature::kIsIntersection] = seg.is_intersection ? 1.0f : 0.0f;
      f[LaneFeature::kSpeedLimit] = static_cast<float>(seg.speed_limit_mps);
      f[LaneFeature::kValid] = 1.0f;
      // SignalAspect kGreen, kAmber, kRed are 1, 2, 3: the channels kGreen, kAmber, kRed.
      if (light != sim::SignalAspect::kNone) {
        f[LaneFeature::kGreen - 1 + static_cast<int>(light)] = 1.0f;
      }
    }
  }
  out.relations.assign(std::size_t(kRelationKinds) * L * L, 0.0f);
  out.lateral.assign(std::size_t(L) * L, static_cast<std::int8_t>(-1));
  if (L > 0) {
    const maps::RelationMatrices rm = graph.relation_matrices(subset);
    const maps::Matrix* mats[kRelationKinds] = {&rm.pred,  &rm.succ,    &rm.left,
                                                &rm.right, &rm.pre_spd, &rm.suc_spd};
    for (int k = 0; k < kRelationKinds; ++k) {
      if (mats[k]->rows() != L || mats[k]->cols() != L) {
        throw Error("build_features: relation matrix " + std::to_string(k) + " is " +
                    std::to_string(mats[k]->rows()) + "x" + std::to_string(mats[k]->cols()) +
                    ", expected " + std::to_string(L) + "x" + std::to_string(L));
      }
      for (int i = 0; i < L; ++i) {
        for (int j = 0; j < L; ++j) {
          out.relations[(std::size_t(k) * L + i) * L + j] = (*mats[k])(i, j);
        }
      }
    }
    for (int m = 0; m < static_cast<int>(rm.lateral_type.size()); ++m) {
      const auto& mt = rm.lateral_type[m];
      if (mt.rows() != L || mt.cols() != L) continue;
      for (int i = 0; i < L; ++i) {
        for (int j = 0; j < L; ++j) {
          if (mt(i, j) > 0.5f) out.lateral[std::size_t(i) * L + j] = static_cast<std::int8_t>(m);
        }
      }
    }
  }
  if (opt.max_paths > 0) {
    const double reach_m = opt.path_points * opt.path_spacing_m + 2.0;
    fill_paths(out, *target, graph, frame, opt, signals,
               vehicles_near(snapshot, *target, frame, reach_m));
  }
  return out;
}

}  // namespace lgt::predictor
