#include "lane_paths.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lgt::predictor::internal {

using Eigen::Vector2d;

void Polyline::append(const std::vector<Vector2d>& more) {
  for (const auto& p : more) {
    if (!pts.empty() && (p - pts.back()).norm() < 1e-6) continue;
    s.push_back(pts.empty() ? 0.0 : s.back() + (p - pts.back()).norm());
    pts.push_back(p);
  }
}

Vector2d Polyline::at(double d) const {
  if (pts.size() == 1) return pts.front();
  if (d <= 0.0) {
    // Before the known lanes: a vehicle whose centre is still behind the start of its
    // lane (its front has just entered it) is there.
    const Vector2d dir = (pts[1] - pts[0]).normalized();
    return pts.front() + dir * d;
  }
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

Vector2d Polyline::direction(double d) const {
  if (pts.size() < 2) return Vector2d(1.0, 0.0);
  std::size_t i = 1;
  if (d >= s.back()) {
    i = pts.size() - 1;
  } else if (d > 0.0) {
    i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), d) - s.begin());
  }
  const Vector2d dir = pts[i] - pts[i - 1];
  return dir.norm() > 1e-9 ? Vector2d(dir.normalized()) : Vector2d(1.0, 0.0);
}

double Polyline::project(const Vector2d& p, double up_to_s) const {
  double best = 1e18, best_s = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size() && (i == 0 || s[i] < up_to_s); ++i) {
    const Vector2d ab = pts[i + 1] - pts[i];
    const double len2 = std::max(1e-12, ab.squaredNorm());
    // The piece's share before up_to_s (the first piece is always searched).
    const double upper = std::clamp((up_to_s - s[i]) / std::sqrt(len2), 0.0, 1.0);
    const double a = std::clamp((p - pts[i]).dot(ab) / len2, i == 0 ? -1e9 : 0.0, upper);
    const double d = (pts[i] + a * ab - p).squaredNorm();
    if (d < best) {
      best = d;
      best_s = s[i] + a * std::sqrt(len2);
    }
  }
  return best_s;
}

Polyline Polyline::smoothed(int iterations) const {
  std::vector<Vector2d> p = pts;
  for (int it = 0; it < iterations && p.size() > 2; ++it) {
    std::vector<Vector2d> q = {p.front()};
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      if (i > 0) q.emplace_back(0.75 * p[i] + 0.25 * p[i + 1]);
      if (i + 2 < p.size()) q.emplace_back(0.25 * p[i] + 0.75 * p[i + 1]);
    }
    q.push_back(p.back());
    p = std::move(q);
  }
  Polyline out;
  out.append(p);
  return out;
}

namespace {

std::size_t shared_prefix(const Branch& a, const Branch& b) {
  std::size_t n = 0;
  while (n < a.segments.size() && n < b.segments.size() && a.segments[n] == b.segments[n]) ++n;
  return n;
}

// The branches reordered for variety: the most probable first, then each time the one that
// parts from every branch taken so far the earliest (the shortest prefix shared with the
// nearest taken one), the more probable on a tie. Every way out of the first fork comes
// before a second variant of any of them, however many forks lie behind it: ranking by
// probability alone dropped the straight way through a cluster of junctions (a third split
// again at each of three forks) for a U-turn before it.
std::vector<Branch> by_variety(std::vector<Branch> all, std::size_t keep) {
  std::stable_sort(all.begin(), all.end(),
                   [](const Branch& a, const Branch& c) { return a.probability > c.probability; });
  std::vector<Branch> out;
  std::vector<std::size_t> nearest(all.size(), 0);  // longest prefix shared with a taken one
  std::vector<char> taken(all.size(), 0);
  while (out.size() < std::min(keep, all.size())) {
    std::size_t pick = all.size();
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!taken[i] && (pick == all.size() || nearest[i] < nearest[pick])) pick = i;
    }
    taken[pick] = 1;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!taken[i]) nearest[i] = std::max(nearest[i], shared_prefix(all[i], all[pick]));
    }
    out.push_back(std::move(all[pick]));
  }
  return out;
}

}  // namespace

std::vector<Branch> enumerate_branches(const maps::LaneGraph& g, maps::SegmentId start,
                                       double needed_m, std::size_t max_branches) {
  // A bound on the work in dense networks (every fork within reach multiplies the
  // branches); far more than are kept, so the choice below sees the variety.
  const std::size_t max_open = std::max<std::size_t>(64, 8 * max_branches);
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
    if (open.size() > max_open) open = by_variety(std::move(open), max_open / 2);
  }
  return by_variety(std::move(done), max_branches);
}

double BranchLine::limit_at(double s) const {
  double limit = speed_limit_mps.empty() ? 0.0 : speed_limit_mps.front();
  for (std::size_t i = 0; i < segment_start_m.size() && segment_start_m[i] <= s; ++i) {
    limit = speed_limit_mps[i];
  }
  return limit;
}

int BranchLine::segment_at(double s) const {
  if (segment_start_m.empty() || s > line.length()) return -1;
  int index = 0;
  for (std::size_t i = 0; i < segment_start_m.size() && segment_start_m[i] <= s; ++i) {
    index = static_cast<int>(i);
  }
  return index;
}

double BranchLine::project_up_to(const Vector2d& p, std::size_t piece) const {
  const double up_to = piece + 1 < segment_start_m.size() ? segment_start_m[piece + 1]
                                                          : std::numeric_limits<double>::infinity();
  return line.project(p, up_to);
}

std::vector<maps::SegmentId> pieces_behind(const maps::LaneGraph& g, maps::SegmentId start,
                                           double behind_m, const Vector2d& centre) {
  constexpr int kMaxPieces = 3;
  constexpr double kReachM = 2.0;
  const auto gap = [&](maps::SegmentId p) {
    return g.distance_to(p, centre) - 0.5 * g.segment(p).width_m;
  };
  std::vector<maps::SegmentId> chain;
  double nearest = 1e18;
  maps::SegmentId cur = start;
  while (behind_m > 0.0 && static_cast<int>(chain.size()) < kMaxPieces) {
    const auto& preds = g.segment(cur).predecessors;
    if (preds.empty()) break;
    cur = *std::min_element(preds.begin(), preds.end(),
                            [&](maps::SegmentId a, maps::SegmentId b) { return gap(a) < gap(b); });
    chain.push_back(cur);
    nearest = std::min(nearest, gap(cur));
    behind_m -= g.segment(cur).length_m;
  }
  if (nearest > kReachM) return {};  // the centre is on none of them
  std::reverse(chain.begin(), chain.end());
  return chain;
}

BranchLine branch_line(const maps::LaneGraph& g, const Branch& b) {
  BranchLine out;
  Polyline raw;
  for (const auto id : b.segments) {
    out.segment_start_m.push_back(raw.length());
    out.speed_limit_mps.push_back(std::max(0.0, g.segment(id).speed_limit_mps));
    raw.append(g.segment(id).centerline);
  }
  // Smoothing shortens the path a little at its bends: the lanes' starts move along.
  out.line = raw.smoothed(kSmoothingPasses);
  const double ratio = raw.length() > 0.0 ? out.line.length() / raw.length() : 1.0;
  for (auto& s : out.segment_start_m) s *= ratio;
  return out;
}

std::optional<maps::SegmentId> lane_that_goes_on(const maps::LaneGraph& g, maps::SegmentId last) {
  const auto& seg = g.segment(last);
  if (!seg.successors.empty()) return std::nullopt;
  for (const auto& n : {seg.left, seg.right}) {
    if (n && !g.segment(*n).successors.empty()) return n;
  }
  return std::nullopt;
}

std::optional<Polyline> merged_line(const maps::LaneGraph& g, const Branch& b, const Polyline& line,
                                    double from_s, double reach_m, bool* ends) {
  if (b.segments.empty() || line.pts.size() < 2) return std::nullopt;
  const auto onto_id = lane_that_goes_on(g, b.segments.back());
  if (!onto_id) return std::nullopt;
  const auto onto_branches =
      enumerate_branches(g, *onto_id, reach_m + g.segment(*onto_id).length_m, 1);
  if (onto_branches.empty()) return std::nullopt;
  const Polyline onto = branch_line(g, onto_branches.front()).line;
  if (onto.pts.size() < 2) return std::nullopt;
  if (ends != nullptr) {
    *ends = g.segment(onto_branches.front().segments.back()).successors.empty();
  }
  const double end = line.length();
  const double start = std::clamp(from_s, 0.0, end);
  Polyline out;
  std::vector<Vector2d> pts;
  for (std::size_t i = 0; i < line.pts.size() && line.s[i] <= start; ++i) {
    pts.push_back(line.pts[i]);
  }
  // Across, a point every metre (at least 8 in all).
  const int n = std::max(8, static_cast<int>(std::ceil(end - start)));
  for (int k = 0; k <= n; ++k) {
    const double s = start + (end - start) * k / n;
    const Vector2d p = line.at(s);
    const Vector2d q = onto.at(onto.project(p));
    const double w = 0.5 * (1.0 - std::cos(3.14159265358979323846 * k / n));
    pts.emplace_back(p + w * (q - p));
  }
  const double on_from = onto.project(line.pts.back());
  for (std::size_t i = 0; i < onto.pts.size(); ++i) {
    if (onto.s[i] > on_from + 1e-6) pts.push_back(onto.pts[i]);
  }
  out.append(pts);
  return out;
}

}  // namespace lgt::predictor::internal
