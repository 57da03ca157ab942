#include "sumo_net.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <pugixml.hpp>
#include <sstream>
#include <unordered_map>

#include "lgt/maps/error.h"
#include "problems.h"

namespace lgt::maps::internal {
namespace {

// SUMO 1.15 vehicle classes, bit i = kVClassNames[i]. Unknown names (classes of newer SUMO
// versions) count as non-road classes.
constexpr std::array<const char*, 27> kVClassNames = {
    "ignoring",  "private",       "emergency", "authority", "army",     "vip",      "pedestrian",
    "passenger", "hov",           "taxi",      "bus",       "coach",    "delivery", "truck",
    "trailer",   "motorcycle",    "moped",     "bicycle",   "evehicle", "tram",     "rail_urban",
    "rail",      "rail_electric", "rail_fast", "ship",      "custom1",  "custom2"};
constexpr VClassSet kAllClasses = (VClassSet{1} << kVClassNames.size()) - 1;

constexpr VClassSet bit(const char* name) {
  for (std::size_t i = 0; i < kVClassNames.size(); ++i) {
    const char* a = kVClassNames[i];
    const char* b = name;
    while (*a != '\0' && *a == *b) ++a, ++b;
    if (*a == '\0' && *b == '\0') return VClassSet{1} << i;
  }
  return 0;
}

constexpr VClassSet kRoadClasses = bit("private") | bit("emergency") | bit("authority") |
                                   bit("army") | bit("vip") | bit("passenger") | bit("hov") |
                                   bit("taxi") | bit("bus") | bit("coach") | bit("delivery") |
                                   bit("truck") | bit("trailer") | bit("motorcycle") |
                                   bit("moped") | bit("bicycle") | bit("evehicle");
constexpr VClassSet kBusLaneClasses = bit("bus") | bit("coach") | bit("taxi") | bit("bicycle") |
                                      bit("emergency") | bit("authority") | bit("army") |
                                      bit("vip");

VClassSet parse_vclasses(const char* text) {
  std::istringstream in(text);
  VClassSet set = 0;
  for (std::string name; in >> name;) {
    if (name == "all") return kAllClasses;
    set |= bit(name.c_str());
  }
  return set;
}

// SUMO's permission rule: allow wins over disallow; neither means every class.
VClassSet allowed_classes(const pugi::xml_node& lane) {
  if (const auto allow = lane.attribute("allow")) return parse_vclasses(allow.value());
  if (const auto disallow = lane.attribute("disallow")) {
    return kAllClasses & ~parse_vclasses(disallow.value());
  }
  return kAllClasses;
}

// changeLeft / changeRight list the classes allowed to change; absent means all.
bool passenger_may_change(const pugi::xml_node& lane, const char* attribute) {
  const auto attr = lane.attribute(attribute);
  return !attr || (parse_vclasses(attr.value()) & bit("passenger")) != 0;
}

bool parse_double(const char* text, double& out) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text, &end);
  return errno == 0 && *end == '\0' && std::isfinite(out);
}

bool parse_int(const char* text, int& out) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || v < 0 || v > 1'000'000) return false;
  out = static_cast<int>(v);
  return true;
}

// "x,y x,y ..." (an optional ",z" per point is ignored).
bool parse_shape(const char* text, std::vector<Point2>& out) {
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    const auto comma = token.find(',');
    if (comma == std::string::npos) return false;
    const auto comma2 = token.find(',', comma + 1);
    double x = 0.0, y = 0.0;
    if (!parse_double(token.substr(0, comma).c_str(), x) ||
        !parse_double(token.substr(comma + 1, comma2 - comma - 1).c_str(), y)) {
      return false;
    }
    out.emplace_back(x, y);
  }
  return out.size() >= 2;
}

int line_of(const std::string& text, std::ptrdiff_t offset) {
  offset = std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

// "lane 'x' of edge 'e' (line n)", built only when there is a problem to report.
std::string describe_lane(const pugi::xml_node& node, const std::string& id,
                          const std::string& edge_id, const Problems& problems) {
  return "lane '" + (id.empty() ? std::string("?") : id) + "' of edge '" + edge_id + "' (line " +
         std::to_string(problems.line_of(node)) + ")";
}

// Absolute slack of the length-versus-shape check, for very short lanes.
constexpr double kLengthSlackM = 100.0;

bool is_true(const pugi::xml_attribute& a) {
  return a && (std::strcmp(a.value(), "true") == 0 || std::strcmp(a.value(), "1") == 0);
}

SumoLane parse_lane(const pugi::xml_node& node, const std::string& edge_id, Problems& problems) {
  SumoLane lane;
  lane.id = node.attribute("id").value();
  const auto who = [&] { return describe_lane(node, lane.id, edge_id, problems); };
  if (lane.id.empty()) problems.add(who() + ": missing id");
  if (!parse_int(node.attribute("index").value(), lane.index)) {
    problems.add(who() + ": missing or malformed index '" +
                 std::string(node.attribute("index").value()) + "'");
  }
  if (!parse_double(node.attribute("length").value(), lane.length_m) || lane.length_m < 0.0) {
    problems.add(who() + ": missing or malformed length '" +
                 std::string(node.attribute("length").value()) + "'");
  }
  if (!parse_double(node.attribute("speed").value(), lane.speed_mps) || lane.speed_mps <= 0.0) {
    problems.add(who() + ": missing or malformed speed '" +
                 std::string(node.attribute("speed").value()) + "'");
  }
  if (const auto width = node.attribute("width")) {
    if (!parse_double(width.value(), lane.width_m) || lane.width_m <= 0.0) {
      problems.add(who() + ": malformed width '" + std::string(width.value()) + "'");
    }
  }
  if (!parse_shape(node.attribute("shape").value(), lane.shape)) {
    problems.add(who() + ": missing or malformed shape (need at least 2 'x,y' points)");
  } else if (lane.length_m >= 0.0) {
    // SUMO lets `length` differ from the geometry (a custom edge length), but not by orders
    // of magnitude: 1e7 would cut a short lane into 333k pieces, 1e12 overflow the count.
    double shape_m = 0.0;
    for (std::size_t i = 1; i < lane.shape.size(); ++i) {
      shape_m += (lane.shape[i] - lane.shape[i - 1]).norm();
    }
    const double limit_m = 10.0 * shape_m + kLengthSlackM;
    if (!std::isfinite(shape_m) || lane.length_m > limit_m) {
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    ": length %g m does not fit its shape of %.2f m (allowed up to 10x + %g m)",
                    lane.length_m, shape_m, kLengthSlackM);
      problems.add(who() + buf);
    }
  }
  lane.allowed = allowed_classes(node);
  lane.passenger_may_change_up = passenger_may_change(node, "changeLeft");
  lane.passenger_may_change_down = passenger_may_change(node, "changeRight");
  return lane;
}

}  // namespace

bool allows_road_vehicles(VClassSet allowed) { return (allowed & kRoadClasses) != 0; }

LaneType lane_type_of(VClassSet allowed) {
  const VClassSet road = allowed & kRoadClasses;
  if (road == bit("bicycle")) return LaneType::kBike;
  if ((road & ~kBusLaneClasses) == 0 && (road & (bit("bus") | bit("coach"))) != 0) {
    return LaneType::kBus;
  }
  return LaneType::kVehicle;
}

SumoNet parse_sumo_net(const std::string& xml, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_buffer(xml.data(), xml.size());
  if (!parsed) {
    throw InputError(source + ": malformed XML at line " +
                     std::to_string(line_of(xml, parsed.offset)) + ": " + parsed.description());
  }
  const pugi::xml_node root = doc.child("net");
  if (!root) {
    const char* found = doc.first_child().name();
    throw InputError(source + ": not a SUMO network (root element is '" +
                     std::string(*found != '\0' ? found : "none") + "', expected 'net')");
  }

  Problems problems(&xml);
  SumoNet net;
  net.lefthand =
      is_true(root.attribute("lefthand")) || is_true(root.child("location").attribute("lefthand"));
  // Where each edge and lane id was first defined: a second definition would silently
  // merge or shadow the first in the graph.
  std::unordered_map<std::string, std::string> edge_at, lane_at;
  // Junction outlines are optional (SUMO writes them, hand-made nets often have none); one
  // that does not parse or has fewer than 3 points is left out, not an error.
  for (const pugi::xml_node j : root.children("junction")) {
    std::vector<Point2> shape;
    if (parse_shape(j.attribute("shape").value(), shape) && shape.size() >= 3) {
      net.junction_shapes.push_back(std::move(shape));
    }
  }
  for (const pugi::xml_node e : root.children("edge")) {
    SumoEdge edge;
    edge.id = e.attribute("id").value();
    edge.from = e.attribute("from").value();
    edge.to = e.attribute("to").value();
    const std::string function = e.attribute("function").value();
    edge.function = function.empty() || function == "normal" ? EdgeFunction::kNormal
                    : function == "internal"                 ? EdgeFunction::kInternal
                                                             : EdgeFunction::kOther;
    const std::string edge_where =
        "edge '" + edge.id + "' (line " + std::to_string(problems.line_of(e)) + ")";
    if (edge.id.empty()) {
      problems.add("edge at line " + std::to_string(problems.line_of(e)) + ": missing id");
    } else if (const auto [it, fresh] = edge_at.emplace(edge.id, edge_where); !fresh) {
      problems.add(edge_where + ": duplicate edge id, first defined as " + it->second);
    }
    for (const pugi::xml_node l : e.children("lane")) {
      edge.lanes.push_back(parse_lane(l, edge.id, problems));
      const std::string& lane_id = edge.lanes.back().id;
      if (lane_id.empty()) continue;
      const std::string where = describe_lane(l, lane_id, edge.id, problems);
      if (const auto [it, fresh] = lane_at.emplace(lane_id, where); !fresh) {
        problems.add(where + ": duplicate lane id, first defined as " + it->second);
      }
    }
    std::sort(edge.lanes.begin(), edge.lanes.end(),
              [](const SumoLane& a, const SumoLane& b) { return a.index < b.index; });
    for (std::size_t i = 0; i < edge.lanes.size(); ++i) {
      if (i > 0 && edge.lanes[i].index == edge.lanes[i - 1].index) {
        problems.add("edge '" + edge.id + "': lanes '" + edge.lanes[i - 1].id + "' and '" +
                     edge.lanes[i].id + "' both have index " + std::to_string(edge.lanes[i].index));
        break;
      }
      if (edge.lanes[i].index != static_cast<int>(i)) {
        problems.add("edge '" + edge.id + "': lane indices are not 0.." +
                     std::to_string(edge.lanes.size() - 1));
        break;
      }
    }
    net.edges.push_back(std::move(edge));
  }
  for (const pugi::xml_node c : root.children("connection")) {
    SumoConnection con;
    con.from_edge = c.attribute("from").value();
    con.to_edge = c.attribute("to").value();
    con.via_lane = c.attribute("via").value();
    con.state = c.attribute("state").value();
    con.signalised = !std::string(c.attribute("tl").value()).empty();
    if (con.from_edge.empty() || con.to_edge.empty() ||
        !parse_int(c.attribute("fromLane").value(), con.from_lane) ||
        !parse_int(c.attribute("toLane").value(), con.to_lane)) {
      problems.add("connection at line " + std::to_string(problems.line_of(c)) +
                   ": missing or malformed from/to/fromLane/toLane");
      continue;
    }
    net.connections.push_back(std::move(con));
  }
  problems.throw_if_any(source);
  return net;
}

}  // namespace lgt::maps::internal
