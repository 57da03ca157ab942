// Counts that describe a lane graph at a glance (what `lgt map` prints).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include "lgt/maps/lane_graph.h"

namespace lgt::maps {

struct LaneGraphSummary {
  std::size_t segments = 0;
  std::size_t sumo_lanes = 0;                  // distinct SUMO lanes the segments were cut from
  std::size_t internal_segments = 0;           // is_intersection
  std::size_t vehicle = 0, bus = 0, bike = 0;  // segments by LaneType
  // SUMO lanes with a same-direction neighbour they may not change to (kSolid/kSolidDashed).
  std::size_t lanes_with_change_prohibition = 0;
  std::size_t dead_ends = 0;  // segments without successors
  // Successor links from one SUMO lane straight to another, neither a junction lane: a
  // junction without internal lanes (a net built with --no-internal-links), which SUMO's
  // vehicles cross in one step, jumping the gap. 0 where every junction has its lanes.
  std::size_t links_without_junction_lane = 0;
  std::size_t components = 0;  // weakly connected, over successor and neighbour links
  std::size_t junction_areas =
      0;  // LaneGraph::junction_areas(): outlines the off-road check counts as road
  Point2 min = Point2::Zero(), max = Point2::Zero();  // LaneGraph::bounds()
};

LaneGraphSummary summarize(const LaneGraph& graph);

// For a graph with links_without_junction_lane: one sentence for the user that `net` has
// them and what that means for forecasts ("" when it has none); lgt run and lgt collect
// print it as a note.
std::string junction_lane_note(const LaneGraph& graph, const std::string& net);

// The summary `lgt map` prints: `net` converted to `written` ("" = not written), the counts
// above, the graph's options and the build and write times.
void print_summary(std::FILE* out, const std::string& net, const std::string& written,
                   const LaneGraph& graph, double build_s, double write_s);

}  // namespace lgt::maps
