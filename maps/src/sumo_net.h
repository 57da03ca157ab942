// The parts of a SUMO .net.xml the lane graph needs, as plain values (private to lgt_maps).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"

namespace lgt::maps::internal {

// Bit set of SUMO vehicle classes (vClass), see sumo_net.cpp for the names.
using VClassSet = std::uint32_t;

enum class EdgeFunction : std::uint8_t { kNormal, kInternal, kOther };

struct SumoLane {
  std::string id;
  int index = 0;
  double length_m = 0.0;
  double speed_mps = 0.0;
  double width_m = 3.2;  // SUMO's default lane width
  std::vector<Point2> shape;
  VClassSet allowed = 0;
  bool passenger_may_change_up = true;    // changeLeft: towards index + 1
  bool passenger_may_change_down = true;  // changeRight: towards index - 1
};

struct SumoEdge {
  std::string id, from, to;
  EdgeFunction function = EdgeFunction::kNormal;
  std::vector<SumoLane> lanes;  // sorted by index
};

struct SumoConnection {
  std::string from_edge, to_edge, via_lane;  // via_lane empty when absent
  int from_lane = 0, to_lane = 0;
  std::string state;        // SUMO's link state (M, m, =, s, w, Z, G, ...); may be empty
  bool signalised = false;  // has a traffic light (tl)
};

struct SumoNet {
  bool lefthand = false;
  std::vector<SumoEdge> edges;
  std::vector<SumoConnection> connections;
  // The outline of each junction that has one (at least 3 points; SUMO's `shape`): the
  // ground vehicles drive over between lanes, with or without internal lanes.
  std::vector<std::vector<Point2>> junction_shapes;
};

// Parses the net XML text. Throws lgt::InputError naming source (and the lane or connection)
// for malformed XML, a non-net root, or missing/malformed attributes; lists every problem.
SumoNet parse_sumo_net(const std::string& xml, const std::string& source);

// Classes of road vehicles and the lane type they imply.
bool allows_road_vehicles(VClassSet allowed);
LaneType lane_type_of(VClassSet allowed);

}  // namespace lgt::maps::internal
