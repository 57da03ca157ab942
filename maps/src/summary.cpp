#include "lgt/maps/summary.h"

#include <cstdio>
#include <numeric>
#include <unordered_set>

namespace lgt::maps {
namespace {

// Union-find with path halving, for the component count.
struct Components {
  explicit Components(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), SegmentId{0});
  }
  SegmentId find(SegmentId x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(SegmentId a, SegmentId b) { parent[find(a)] = find(b); }
  std::vector<SegmentId> parent;
};

bool prohibits_change(const LaneSegment& s) {
  const auto solid = [](LaneMark m) {
    return m == LaneMark::kSolid || m == LaneMark::kSolidDashed;
  };
  return (s.left && solid(s.left_mark)) || (s.right && solid(s.right_mark));
}

}  // namespace

LaneGraphSummary summarize(const LaneGraph& graph) {
  LaneGraphSummary out;
  out.segments = graph.size();
  std::unordered_set<std::string> lanes, prohibited;
  Components components(graph.size());
  for (const LaneSegment& s : graph.segments()) {
    lanes.insert(s.sumo_lane);
    out.internal_segments += s.is_intersection ? 1 : 0;
    out.vehicle += s.type == LaneType::kVehicle ? 1 : 0;
    out.bus += s.type == LaneType::kBus ? 1 : 0;
    out.bike += s.type == LaneType::kBike ? 1 : 0;
    if (prohibits_change(s)) prohibited.insert(s.sumo_lane);
    out.dead_ends += s.successors.empty() ? 1 : 0;
    for (SegmentId v : s.successors) {
      components.join(s.id, v);
      const LaneSegment& next = graph.segment(v);
      out.links_without_junction_lane +=
          !s.is_intersection && !next.is_intersection && next.sumo_lane != s.sumo_lane ? 1 : 0;
    }
    if (s.left) components.join(s.id, *s.left);
    if (s.right) components.join(s.id, *s.right);
  }
  out.sumo_lanes = lanes.size();
  out.lanes_with_change_prohibition = prohibited.size();
  for (SegmentId i = 0; i < static_cast<SegmentId>(graph.size()); ++i) {
    out.components += components.find(i) == i ? 1 : 0;
  }
  out.junction_areas = graph.junction_areas().size();
  std::tie(out.min, out.max) = graph.bounds();
  return out;
}

std::string junction_lane_note(const LaneGraph& graph, const std::string& net) {
  const std::size_t n = summarize(graph).links_without_junction_lane;
  if (n == 0) return "";
  return net + " has " + std::to_string(n) +
         " lane-to-lane links without a junction lane (--no-internal-links?): SUMO's vehicles "
         "jump those junctions in one step, which the networks LGT was trained on never show; "
         "expect larger errors there";
}

void print_summary(std::FILE* out, const std::string& net, const std::string& written,
                   const LaneGraph& g, double build_s, double write_s) {
  const LaneGraphSummary s = summarize(g);
  const LaneGraphOptions& o = g.options();
  std::fprintf(out, "lgt map: %s -> %s\n", net.c_str(),
               written.empty() ? "(not written)" : written.c_str());
  std::fprintf(out, "  segments            %zu (cut from %zu SUMO lanes; %zu internal segments)\n",
               s.segments, s.sumo_lanes, s.internal_segments);
  std::fprintf(out, "  lane types          vehicle %zu, bus %zu, bike %zu segments\n", s.vehicle,
               s.bus, s.bike);
  std::fprintf(out, "  lane-change limits  %zu SUMO lanes may not change to a neighbour\n",
               s.lanes_with_change_prohibition);
  std::fprintf(out, "  dead ends           %zu segments without successors\n", s.dead_ends);
  if (s.links_without_junction_lane > 0) {
    std::fprintf(out,
                 "  no junction lanes   %zu links from lane to lane (built with "
                 "--no-internal-links?): SUMO's vehicles jump those junctions in one step\n",
                 s.links_without_junction_lane);
  }
  std::fprintf(out, "  components          %zu (connected by successor and neighbour links)\n",
               s.components);
  std::fprintf(out, "  junction areas      %zu outlines (road for the off-road check)\n",
               s.junction_areas);
  std::fprintf(out, "  bounds              x %.1f .. %.1f m, y %.1f .. %.1f m%s\n", s.min.x(),
               s.max.x(), s.min.y(), s.max.y(), g.lefthand() ? " (lefthand net)" : "");
  std::fprintf(out,
               "  options             segments <= %g m, %d centerline points, SPD cap %d hops\n",
               o.max_segment_length_m, o.centerline_points, o.spd_cap);
  std::fprintf(out, "  time                %.3f s (build %.3f s, write %.3f s)\n",
               build_s + write_s, build_s, write_s);
}

}  // namespace lgt::maps
