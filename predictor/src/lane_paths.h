// Internal: paths along the lane graph, shared by the lane-following baseline and the
// candidate paths of the LGT lane decoder (features.cpp).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "lgt/maps/lane_graph.h"

namespace lgt::predictor::internal {

// A polyline with cumulative arc length, for sampling positions at a distance.
struct Polyline {
  std::vector<Eigen::Vector2d> pts;
  std::vector<double> s;  // cumulative arc length at each point
  void append(const std::vector<Eigen::Vector2d>& more);
  double length() const { return s.empty() ? 0.0 : s.back(); }
  // The point at arc length d; before the start and beyond the end the first and the last
  // piece are extended straight.
  Eigen::Vector2d at(double d) const;
  // Unit direction at arc length d (of the piece d falls on; the end pieces extended).
  Eigen::Vector2d direction(double d) const;
  // Arc length of the point of the polyline nearest to p; negative for a point behind the
  // start (the first piece extended backwards), so that the distance to it stays lateral.
  // Only the line up to arc length `up_to_s` is searched (the result is at most that).
  double project(const Eigen::Vector2d& p,
                 double up_to_s = std::numeric_limits<double>::infinity()) const;
  // Chaikin's corner cutting, `iterations` times (the end points stay): each corner of a
  // lane polyline becomes a gentle bend, so a vehicle following it does not swing its
  // heading at every vertex. Resampled to 10 points per piece, the lane graph's centerlines
  // are coarser than SUMO's own lane shapes, and their corners, at joins and on rings,
  // read as 10-20 m/s² jolts at 0.1 s. Each pass moves a corner inwards by at most a
  // quarter of its shorter piece.
  Polyline smoothed(int iterations) const;
};

struct Branch {
  std::vector<maps::SegmentId> segments;
  double length_m = 0.0;
  double probability = 1.0;
};

// Enumerates successor paths from `start` until each covers `needed_m`, splitting the
// probability equally at every fork; at most `max_branches`: the most probable, then those
// that part earliest from the ones kept (every way out of the first fork before a second
// variant of any), in that order.
std::vector<Branch> enumerate_branches(const maps::LaneGraph& g, maps::SegmentId start,
                                       double needed_m, std::size_t max_branches);

// The pieces upstream of `start` that hold a point `behind_m` before its beginning, upstream
// first: a vehicle whose front has just entered a lane has its centre on the lane it came
// from, often a junction's curve, which a path from `start` alone extends straight back.
// Each step takes the predecessor whose centerline is nearest to `centre`; at most three
// pieces, and none unless one of them passes within half its width + 2 m of the centre.
std::vector<maps::SegmentId> pieces_behind(const maps::LaneGraph& g, maps::SegmentId start,
                                           double behind_m, const Eigen::Vector2d& centre);

// Corner cutting passes applied to every branch polyline.
inline constexpr int kSmoothingPasses = 2;

// A branch's centerline, smoothed, with each segment's speed limit from where it starts
// (arc lengths of the smoothed line).
struct BranchLine {
  Polyline line;
  std::vector<double> segment_start_m;  // one per branch segment, ascending
  std::vector<double> speed_limit_mps;  // one per branch segment (0 = unknown)
  double limit_at(double s) const;
  // Index into the branch's segments of the one under arc length s (0 before the start),
  // -1 beyond the end of the line.
  int segment_at(double s) const;
  // Where p projects onto the line up to the end of segment `piece` (the one the vehicle
  // is on). A branch can come back over the same lane (a U-turn onto the opposite lane, a
  // U-turn at its far end, back onto the vehicle's own lane), and a projection onto the
  // whole line could pick that second pass, equally near, and start the path there.
  double project_up_to(const Eigen::Vector2d& p, std::size_t piece) const;
};
BranchLine branch_line(const maps::LaneGraph& g, const Branch& b);

// When segment `last` has no successor while a lateral neighbour has one (a lane that
// ends, whose vehicles must change lanes: an acceleration lane, a lane drop; not the edge
// of the network, where all lanes end), that neighbour, the left one when both go on.
// SUMO stops a vehicle that has not changed lanes with its front bumper at the end.
std::optional<maps::SegmentId> lane_that_goes_on(const maps::LaneGraph& g, maps::SegmentId last);
inline bool lane_ends_beside_another(const maps::LaneGraph& g, maps::SegmentId last) {
  return lane_that_goes_on(g, last).has_value();
}

// For a branch whose last lane ends beside one that goes on: its line merged into that
// lane, the way a driver who has not changed lanes yet must. The line as it is up to
// `from_s`, then moved across along a cosine onto the neighbour's line (the neighbour and
// its most probable successors, on for `reach_m` beyond the end) so that it is on it at
// the end, then the neighbour's line on from there. None for any other branch (its line
// stays as it is). `ends` (out, may be null): whether the lanes it merges into end within
// reach with nothing to go on to (the edge of the network), where the merged line ends.
std::optional<Polyline> merged_line(const maps::LaneGraph& g, const Branch& b, const Polyline& line,
                                    double from_s, double reach_m, bool* ends = nullptr);

}  // namespace lgt::predictor::internal
