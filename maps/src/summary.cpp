#include "lgt/maps/summary.h"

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
    for (SegmentId v : s.successors) components.join(s.id, v);
    if (s.left) components.join(s.id, *s.left);
    if (s.right) components.join(s.id, *s.right);
  }
  out.sumo_lanes = lanes.size();
  out.lanes_with_change_prohibition = prohibited.size();
  for (SegmentId i = 0; i < static_cast<SegmentId>(graph.size()); ++i) {
    out.components += components.find(i) == i ? 1 : 0;
  }
  std::tie(out.min, out.max) = graph.bounds();
  return out;
}

}  // namespace lgt::maps
