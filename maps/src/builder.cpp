// SUMO net -> LaneGraph. The semantics (what is a segment, left/right, marks) are documented
// in builder.h; this file is the recipe and its steps.
#include "lgt/maps/builder.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "lgt/maps/error.h"
#include "problems.h"
#include "sumo_net.h"

namespace lgt::maps {
namespace {

using internal::EdgeFunction;
using internal::SumoEdge;
using internal::SumoLane;
using internal::SumoNet;

// A usable SUMO lane and the run of segments cut from it.
struct LaneRef {
  const SumoEdge* edge = nullptr;
  const SumoLane* lane = nullptr;
  SegmentId first = 0;
  int count = 0;
  SegmentId last() const { return first + count - 1; }
};

struct Assembly {
  std::vector<LaneSegment> segments;
  std::unordered_map<std::string, LaneRef> lanes;  // by SUMO lane id
  const LaneRef* find(const std::string& lane_id) const {
    const auto it = lanes.find(lane_id);
    return it == lanes.end() ? nullptr : &it->second;
  }
};

bool usable(const SumoEdge& edge, const SumoLane& lane, const LaneGraphOptions& options) {
  if (edge.function == EdgeFunction::kOther || !internal::allows_road_vehicles(lane.allowed)) {
    return false;
  }
  const LaneType type = internal::lane_type_of(lane.allowed);
  return (type != LaneType::kBike || options.include_bike_lanes) &&
         (type != LaneType::kBus || options.include_bus_lanes);
}

// count points at arc lengths s0..s1 along a polyline with cumulative lengths cum. The end
// points are evaluated at exactly s0 and s1, so consecutive pieces share them bit for bit.
std::vector<Point2> resample(const std::vector<Point2>& shape, const std::vector<double>& cum,
                             double s0, double s1, int count) {
  std::vector<Point2> out;
  out.reserve(count);
  std::size_t j = 0;
  for (int i = 0; i < count; ++i) {
    const double s = i == count - 1 ? s1 : s0 + (s1 - s0) * i / (count - 1);
    while (j + 2 < cum.size() && cum[j + 1] < s) ++j;
    const double span = cum[j + 1] - cum[j];
    const double t = span > 0.0 ? std::clamp((s - cum[j]) / span, 0.0, 1.0) : 0.0;
    out.emplace_back(shape[j] + t * (shape[j + 1] - shape[j]));
  }
  return out;
}

// More segments than this for one lane is a broken length or --segment-length, not a map.
constexpr int kMaxPiecesPerLane = 10000;

// Step 1: a run of pieces for every usable lane; all lanes of an edge get the same count.
Assembly cut_usable_lanes(const SumoNet& net, const LaneGraphOptions& options) {
  Assembly a;
  for (const SumoEdge& edge : net.edges) {
    double longest_m = 0.0;
    for (const SumoLane& lane : edge.lanes) {
      if (usable(edge, lane, options)) longest_m = std::max(longest_m, lane.length_m);
    }
    // The count in double first: a huge ratio would overflow the int cast and cut nothing.
    const double ratio = std::ceil(longest_m / options.max_segment_length_m - 1e-9);
    if (!(ratio <= kMaxPiecesPerLane)) {
      throw InputError("edge '" + edge.id + "': a lane of " + std::to_string(longest_m) +
                       " m in pieces of at most " + std::to_string(options.max_segment_length_m) +
                       " m needs more than " + std::to_string(kMaxPiecesPerLane) +
                       " segments (raise --segment-length)");
    }
    const int pieces = std::max(1, static_cast<int>(ratio));
    for (const SumoLane& lane : edge.lanes) {
      if (!usable(edge, lane, options)) continue;
      std::vector<double> cum(lane.shape.size(), 0.0);
      for (std::size_t k = 1; k < lane.shape.size(); ++k) {
        cum[k] = cum[k - 1] + (lane.shape[k] - lane.shape[k - 1]).norm();
      }
      const LaneRef ref{&edge, &lane, static_cast<SegmentId>(a.segments.size()), pieces};
      for (int k = 0; k < pieces; ++k) {
        LaneSegment s;
        s.id = static_cast<SegmentId>(a.segments.size());
        s.sumo_lane = lane.id;
        s.piece = k;
        s.type = internal::lane_type_of(lane.allowed);
        s.is_intersection = edge.function == EdgeFunction::kInternal;
        s.centerline = resample(lane.shape, cum, cum.back() * k / pieces,
                                cum.back() * (k + 1) / pieces, options.centerline_points);
        s.width_m = lane.width_m;
        s.length_m = lane.length_m / pieces;
        s.start_m = lane.length_m * k / pieces;
        s.speed_limit_mps = lane.speed_mps;
        a.segments.push_back(std::move(s));
      }
      a.lanes.emplace(lane.id, ref);
    }
  }
  return a;
}

// Step 2: piece k -> piece k + 1 of the same lane.
void link_along_lanes(Assembly& a) {
  for (const auto& [id, ref] : a.lanes) {
    for (SegmentId s = ref.first; s < ref.last(); ++s) a.segments[s].successors.push_back(s + 1);
  }
}

// Step 3: lane end -> via lane -> ... -> target lane, from the <connection> elements.
void link_connections(const SumoNet& net, Assembly& a, internal::Problems& problems) {
  std::unordered_map<std::string, const SumoEdge*> edges;
  std::unordered_set<std::string> all_lanes;
  for (const SumoEdge& e : net.edges) {
    edges.emplace(e.id, &e);
    for (const SumoLane& l : e.lanes) all_lanes.insert(l.id);
  }
  const auto lane_id = [&](const std::string& edge, int index, const char* role,
                           const internal::SumoConnection& c) -> const std::string* {
    const auto it = edges.find(edge);
    if (it == edges.end() || index >= static_cast<int>(it->second->lanes.size())) {
      problems.add("connection " + c.from_edge + "_" + std::to_string(c.from_lane) + " -> " +
                   c.to_edge + "_" + std::to_string(c.to_lane) + ": unknown " + role + " lane " +
                   edge + "_" + std::to_string(index));
      return nullptr;
    }
    return &it->second->lanes[index].id;
  };
  const auto link = [&](const LaneRef* from, const LaneRef* to) {
    if (from != nullptr && to != nullptr) a.segments[from->last()].successors.push_back(to->first);
  };

  // Via lane -> target lane of connections from normal edges, used only for via lanes that
  // no connection of their internal edge continues (SUMO always writes those; be lenient).
  std::vector<std::pair<const LaneRef*, const LaneRef*>> via_fallbacks;
  for (const internal::SumoConnection& c : net.connections) {
    const std::string* from = lane_id(c.from_edge, c.from_lane, "from", c);
    const std::string* to = lane_id(c.to_edge, c.to_lane, "to", c);
    if (from == nullptr || to == nullptr) continue;
    if (!c.via_lane.empty() && all_lanes.count(c.via_lane) == 0) {
      problems.add("connection " + *from + " -> " + *to + ": unknown via lane " + c.via_lane);
      continue;
    }
    const LaneRef* source = a.find(*from);
    const LaneRef* target = a.find(*to);
    if (c.via_lane.empty()) {
      link(source, target);
      continue;
    }
    const LaneRef* via = a.find(c.via_lane);
    link(source, via);
    if (via != nullptr && !c.signalised && c.state.size() == 1 &&
        std::string("m=swZ").find(c.state[0]) != std::string::npos &&
        edges.at(c.from_edge)->function != EdgeFunction::kInternal) {
      for (SegmentId s = via->first; s <= via->last(); ++s) a.segments[s].yields = true;
    }
    if (edges.at(c.from_edge)->function != EdgeFunction::kInternal) {
      via_fallbacks.emplace_back(via, target);
    }
  }
  for (const auto& [via, target] : via_fallbacks) {
    if (via != nullptr && a.segments[via->last()].successors.empty()) link(via, target);
  }
}

LaneMark border_mark(bool we_may_cross, bool they_may_cross) {
  if (we_may_cross && they_may_cross) return LaneMark::kDashed;
  if (we_may_cross) return LaneMark::kDashedSolid;
  if (they_may_cross) return LaneMark::kSolidDashed;
  return LaneMark::kSolid;
}

// Step 4: left/right neighbours (geometric, see builder.h) and the marks on both borders.
void link_neighbours(const SumoNet& net, Assembly& a) {
  std::unordered_set<std::string> directions;  // "from\nto" of normal edges
  for (const SumoEdge& e : net.edges) {
    if (e.function == EdgeFunction::kNormal) directions.insert(e.from + "\n" + e.to);
  }
  const bool lh = net.lefthand;
  for (const SumoEdge& e : net.edges) {
    const bool has_opposite = e.function == EdgeFunction::kNormal && e.from != e.to &&
                              directions.count(e.to + "\n" + e.from) > 0;
    const int num_lanes = static_cast<int>(e.lanes.size());
    const auto ref_at = [&](int index) -> const LaneRef* {
      return index < 0 || index >= num_lanes ? nullptr : a.find(e.lanes[index].id);
    };
    for (int i = 0; i < num_lanes; ++i) {
      const LaneRef* self = ref_at(i);
      if (self == nullptr) continue;
      const SumoLane& lane = *self->lane;
      // Index +1 ("up") is SUMO's left; geometric left is up in right-hand nets.
      const LaneRef* left = ref_at(lh ? i - 1 : i + 1);
      const LaneRef* right = ref_at(lh ? i + 1 : i - 1);
      const bool may_left = lh ? lane.passenger_may_change_down : lane.passenger_may_change_up;
      const bool may_right = lh ? lane.passenger_may_change_up : lane.passenger_may_change_down;
      const bool inner_is_left = !lh;
      const LaneMark open_inner =
          has_opposite && i == num_lanes - 1 ? LaneMark::kDoubleSolid : LaneMark::kNone;
      LaneMark left_mark = inner_is_left ? open_inner : LaneMark::kNone;
      LaneMark right_mark = inner_is_left ? LaneMark::kNone : open_inner;
      if (left != nullptr) {
        const SumoLane& nb = *left->lane;
        left_mark =
            border_mark(may_left, lh ? nb.passenger_may_change_up : nb.passenger_may_change_down);
      }
      if (right != nullptr) {
        const SumoLane& nb = *right->lane;
        right_mark =
            border_mark(may_right, lh ? nb.passenger_may_change_down : nb.passenger_may_change_up);
      }
      for (int k = 0; k < self->count; ++k) {
        LaneSegment& s = a.segments[self->first + k];
        if (left != nullptr) s.left = left->first + k;
        if (right != nullptr) s.right = right->first + k;
        s.left_mark = left_mark;
        s.right_mark = right_mark;
      }
    }
  }
}

// Step 5: sorted, unique successors; predecessors are exactly the successors reversed.
void derive_predecessors(Assembly& a) {
  for (LaneSegment& s : a.segments) {
    std::sort(s.successors.begin(), s.successors.end());
    s.successors.erase(std::unique(s.successors.begin(), s.successors.end()), s.successors.end());
  }
  for (const LaneSegment& s : a.segments) {
    for (SegmentId v : s.successors) a.segments[v].predecessors.push_back(s.id);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open SUMO net file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return text.str();
}

}  // namespace

std::vector<std::string> validate_options(const LaneGraphOptions& o) {
  std::vector<std::string> problems;
  if (!(o.max_segment_length_m > 0.0) || !std::isfinite(o.max_segment_length_m)) {
    problems.push_back("max_segment_length_m must be > 0 (got " +
                       std::to_string(o.max_segment_length_m) + ")");
  }
  if (o.centerline_points < 2) {
    problems.push_back("centerline_points must be >= 2 (got " +
                       std::to_string(o.centerline_points) + ")");
  }
  if (o.spd_cap < 1 || o.spd_cap > 32767) {
    problems.push_back("spd_cap must be in 1..32767 (got " + std::to_string(o.spd_cap) + ")");
  }
  return problems;
}

LaneGraph build_lane_graph(const std::string& net_xml_path, const LaneGraphOptions& options) {
  return build_lane_graph_from_string(read_file(net_xml_path), options, net_xml_path);
}

LaneGraph build_lane_graph_from_string(const std::string& net_xml, const LaneGraphOptions& options,
                                       const std::string& source_name) {
  if (const auto bad = validate_options(options); !bad.empty()) {
    internal::throw_problems(source_name, bad);
  }
  const SumoNet net = internal::parse_sumo_net(net_xml, source_name);

  Assembly assembly = cut_usable_lanes(net, options);
  if (assembly.segments.empty()) {
    throw InputError(source_name + ": no lane that road vehicles may use (" +
                     std::to_string(net.edges.size()) + " edges read)");
  }
  link_along_lanes(assembly);
  internal::Problems problems(&net_xml);
  link_connections(net, assembly, problems);
  problems.throw_if_any(source_name);
  link_neighbours(net, assembly);
  derive_predecessors(assembly);

  if (const auto bad = validate_lane_graph(assembly.segments, options); !bad.empty()) {
    internal::throw_problems(source_name, bad);
  }
  LaneGraph graph(std::move(assembly.segments), options, net.lefthand);
  graph.set_junction_areas(net.junction_shapes);
  return graph;
}

}  // namespace lgt::maps
