#include "lgt/maps/av2_json.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "lgt/maps/atomic_file.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "problems.h"

namespace lgt::maps {
namespace {

using nlohmann::json;

const char* av2_lane_type(LaneType t) {
  switch (t) {
    case LaneType::kBus:
      return "BUS";
    case LaneType::kBike:
      return "BIKE";
    case LaneType::kVehicle:
      break;
  }
  return "VEHICLE";
}

// See av2_json.h: names are ordered left to right in the driving direction.
const char* av2_mark(LaneMark m, bool left_boundary) {
  switch (m) {
    case LaneMark::kNone:
      return "NONE";
    case LaneMark::kDashed:
      return "DASHED_WHITE";
    case LaneMark::kDashedSolid:
      return left_boundary ? "SOLID_DASH_WHITE" : "DASH_SOLID_WHITE";
    case LaneMark::kSolidDashed:
      return left_boundary ? "DASH_SOLID_WHITE" : "SOLID_DASH_WHITE";
    case LaneMark::kSolid:
      return "SOLID_WHITE";
    case LaneMark::kDoubleSolid:
      return "DOUBLE_SOLID_YELLOW";
  }
  return "NONE";
}

json point_json(const Point2& p) { return json{{"x", p.x()}, {"y", p.y()}, {"z", 0.0}}; }

// Centerline offset by +-half_width along the left normal (central differences).
json boundary_json(const std::vector<Point2>& c, double offset_m) {
  json out = json::array();
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point2 t = c[std::min(i + 1, c.size() - 1)] - c[i > 0 ? i - 1 : 0];
    const double len = t.norm();
    const Point2 normal = len > 0.0 ? Point2(-t.y() / len, t.x() / len) : Point2::Zero();
    out.push_back(point_json(c[i] + offset_m * normal));
  }
  return out;
}

json optional_id(const std::optional<SegmentId>& id) { return id ? json(*id) : json(nullptr); }

json segment_json(const LaneSegment& s) {
  json centerline = json::array();
  for (const Point2& p : s.centerline) centerline.push_back(point_json(p));
  return json{
      {"id", s.id},
      {"lane_type", av2_lane_type(s.type)},
      {"is_intersection", s.is_intersection},
      {"left_lane_boundary", boundary_json(s.centerline, 0.5 * s.width_m)},
      {"right_lane_boundary", boundary_json(s.centerline, -0.5 * s.width_m)},
      {"left_lane_mark_type", av2_mark(s.left_mark, true)},
      {"right_lane_mark_type", av2_mark(s.right_mark, false)},
      {"left_neighbor_id", optional_id(s.left)},
      {"right_neighbor_id", optional_id(s.right)},
      {"predecessors", s.predecessors},
      {"successors", s.successors},
      {"centerline", std::move(centerline)},
      {"lgt",
       {{"sumo_lane", s.sumo_lane},
        {"piece", s.piece},
        {"width_m", s.width_m},
        {"length_m", s.length_m},
        {"start_m", s.start_m},
        {"speed_limit_mps", s.speed_limit_mps},
        {"yields", s.yields}}},
  };
}

// Typed access with messages that name the source and the lane segment.
class Reader {
 public:
  Reader(const std::string& source, std::string where)
      : source_(source), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ": " + where_ + ": " + what);
  }
  const json& at(const json& obj, const char* key) const {
    if (!obj.is_object()) fail("expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(std::string("missing key '") + key + "'");
    return *it;
  }
  template <typename T>
  T get(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      if (!v.is_number_integer()) fail(std::string("key '") + key + "' is not an integer");
    }
    try {
      return v.get<T>();
    } catch (const json::exception&) {
      fail(std::string("key '") + key + "' has the wrong type (" + v.type_name() + ")");
    }
  }
  std::optional<SegmentId> optional_id(const json& obj, const char* key) const {
    const json& v = at(obj, key);
    if (v.is_null()) return std::nullopt;
    if (!v.is_number_integer()) fail(std::string("key '") + key + "' is not an id or null");
    return v.get<SegmentId>();
  }
  std::vector<SegmentId> ids(const json& obj, const char* key) const {
    const json& arr = at(obj, key);
    if (!arr.is_array()) fail(std::string("key '") + key + "' is not an array");
    std::vector<SegmentId> out;
    out.reserve(arr.size());
    for (const json& v : arr) {
      if (!v.is_number_integer()) fail(std::string("key '") + key + "' holds a non-integer id");
      out.push_back(v.get<SegmentId>());
    }
    return out;
  }
  std::vector<Point2> points(const json& obj, const char* key) const {
    const json& arr = at(obj, key);
    if (!arr.is_array()) fail(std::string("key '") + key + "' is not an array");
    std::vector<Point2> out;
    out.reserve(arr.size());
    for (const json& p : arr) out.emplace_back(get<double>(p, "x"), get<double>(p, "y"));
    return out;
  }
  LaneMark mark(const json& obj, const char* key, bool left_boundary) const {
    const auto name = get<std::string>(obj, key);
    for (int m = 0; m < kNumLaneMarks; ++m) {
      if (name == av2_mark(static_cast<LaneMark>(m), left_boundary)) {
        return static_cast<LaneMark>(m);
      }
    }
    fail(std::string("unknown ") + key + " '" + name + "'");
  }
  LaneType lane_type(const json& obj) const {
    const auto name = get<std::string>(obj, "lane_type");
    for (LaneType t : {LaneType::kVehicle, LaneType::kBus, LaneType::kBike}) {
      if (name == av2_lane_type(t)) return t;
    }
    fail("unknown lane_type '" + name + "'");
  }

 private:
  const std::string& source_;
  std::string where_;
};

LaneGraphOptions options_from(const json& o, const Reader& r) {
  LaneGraphOptions options;
  options.max_segment_length_m = r.get<double>(o, "max_segment_length_m");
  options.centerline_points = r.get<int>(o, "centerline_points");
  options.spd_cap = r.get<int>(o, "spd_cap");
  options.include_bike_lanes = r.get<bool>(o, "include_bike_lanes");
  options.include_bus_lanes = r.get<bool>(o, "include_bus_lanes");
  return options;
}

}  // namespace

std::string to_av2_json(const LaneGraph& graph) {
  json segments = json::object();
  for (const LaneSegment& s : graph.segments()) segments[std::to_string(s.id)] = segment_json(s);
  // The junction outlines as AV2 drivable areas (ids 0.., points with z = 0).
  json areas = json::object();
  for (std::size_t k = 0; k < graph.junction_areas().size(); ++k) {
    json boundary = json::array();
    for (const Point2& p : graph.junction_areas()[k]) {
      boundary.push_back({{"x", p.x()}, {"y", p.y()}, {"z", 0.0}});
    }
    areas[std::to_string(k)] = {{"id", k}, {"area_boundary", std::move(boundary)}};
  }
  const LaneGraphOptions& o = graph.options();
  json doc{
      {"lane_segments", std::move(segments)},
      {"drivable_areas", std::move(areas)},
      {"pedestrian_crossings", json::object()},
      {"lgt",
       {{"format", "lgt-av2-map"},
        {"version", 1},
        {"lefthand", graph.lefthand()},
        {"options",
         {{"max_segment_length_m", o.max_segment_length_m},
          {"centerline_points", o.centerline_points},
          {"spd_cap", o.spd_cap},
          {"include_bike_lanes", o.include_bike_lanes},
          {"include_bus_lanes", o.include_bus_lanes}}}}},
  };
  return doc.dump();
}

void write_av2_json(const LaneGraph& graph, const std::string& path) {
  write_file_atomic(path, to_av2_json(graph));
}

LaneGraph from_av2_json(const std::string& json_text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error ...", or out_of_range.406 for a number
    // beyond double ("number overflow parsing '1e999'")
    const std::string what = e.what();
    throw InputError(source + ": malformed JSON: " + what.substr(what.find(']') + 2));
  }
  const Reader top(source, "map");
  const json& ext = top.at(doc, "lgt");
  if (top.get<std::string>(ext, "format") != "lgt-av2-map") top.fail("not an lgt map");
  if (top.get<int>(ext, "version") != 1) top.fail("unsupported lgt map version");
  const LaneGraphOptions options = options_from(top.at(ext, "options"), top);
  if (const auto bad = validate_options(options); !bad.empty()) {
    internal::throw_problems(source, bad);
  }
  const bool lefthand = top.get<bool>(ext, "lefthand");
  const json& lanes = top.at(doc, "lane_segments");
  if (!lanes.is_object()) top.fail("'lane_segments' is not an object");

  std::vector<LaneSegment> segments(lanes.size());
  std::vector<bool> seen(lanes.size(), false);
  for (const auto& [key, value] : lanes.items()) {
    const Reader r(source, "lane segment " + key);
    LaneSegment s;
    s.id = r.get<SegmentId>(value, "id");
    if (std::to_string(s.id) != key) r.fail("key and id " + std::to_string(s.id) + " differ");
    if (s.id < 0 || static_cast<std::size_t>(s.id) >= segments.size() || seen[s.id]) {
      r.fail("ids must be 0.." + std::to_string(segments.size() - 1) + ", each once");
    }
    s.type = r.lane_type(value);
    s.is_intersection = r.get<bool>(value, "is_intersection");
    s.centerline = r.points(value, "centerline");
    s.left_mark = r.mark(value, "left_lane_mark_type", true);
    s.right_mark = r.mark(value, "right_lane_mark_type", false);
    s.left = r.optional_id(value, "left_neighbor_id");
    s.right = r.optional_id(value, "right_neighbor_id");
    s.predecessors = r.ids(value, "predecessors");
    s.successors = r.ids(value, "successors");
    const json& x = r.at(value, "lgt");
    s.sumo_lane = r.get<std::string>(x, "sumo_lane");
    s.piece = r.get<int>(x, "piece");
    s.width_m = r.get<double>(x, "width_m");
    s.length_m = r.get<double>(x, "length_m");
    s.start_m = r.get<double>(x, "start_m");
    s.speed_limit_mps = r.get<double>(x, "speed_limit_mps");
    s.yields = x.contains("yields") && r.get<bool>(x, "yields");  // maps written before: none
    seen[s.id] = true;
    segments[s.id] = std::move(s);
  }
  if (const auto bad = validate_lane_graph(segments, options); !bad.empty()) {
    internal::throw_problems(source, bad);
  }
  // Drivable areas: junction outlines (maps written before them have none).
  std::vector<std::vector<Point2>> areas;
  if (doc.contains("drivable_areas")) {
    const json& da = doc["drivable_areas"];
    if (!da.is_object()) top.fail("'drivable_areas' is not an object");
    for (const auto& [key, value] : da.items()) {
      const Reader r(source, "drivable area " + key);
      areas.push_back(r.points(value, "area_boundary"));
      for (const Point2& p : areas.back()) {
        if (!p.allFinite()) r.fail("a point is not finite");
      }
    }
  }
  LaneGraph graph(std::move(segments), options, lefthand);
  graph.set_junction_areas(std::move(areas));
  return graph;
}

LaneGraph read_av2_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open map file (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  return from_av2_json(text.str(), path);
}

}  // namespace lgt::maps
