// A LaneGraph as Argoverse 2 map JSON (the "log_map_archive_*.json" layout).
//
//   {"lane_segments": {"<id>": {"id", "lane_type": "VEHICLE"|"BUS"|"BIKE", "is_intersection",
//      "left_lane_boundary", "right_lane_boundary", "centerline": [{"x","y","z"}, ...],
//      "left_lane_mark_type", "right_lane_mark_type", "left_neighbor_id", "right_neighbor_id",
//      "predecessors", "successors",
//      "lgt": {"sumo_lane", "piece", "width_m", "length_m", "start_m", "speed_limit_mps",
//              "yields" (read as false when absent)}}},
//    "drivable_areas": {}, "pedestrian_crossings": {},
//    "lgt": {"format": "lgt-av2-map", "version": 1, "lefthand", "options": {...}}}
//
// The "lgt" objects carry what AV2 lacks, so that write -> read gives the identical graph
// (doubles are written in shortest round-trip form). Boundaries are the centerline offset by
// +-width/2 along the local normal (z = 0); they are written for AV2 tools and ignored on
// reading. Marks use AV2 names, ordered left to right in the driving direction, so that a
// shared border has one name from both sides: kDashed DASHED_WHITE, kSolid SOLID_WHITE,
// kDoubleSolid DOUBLE_SOLID_YELLOW, kNone NONE; on a left boundary kDashedSolid (only we may
// cross, dashed on our = right side) is SOLID_DASH_WHITE and kSolidDashed DASH_SOLID_WHITE;
// on a right boundary the other way round.
#pragma once

#include <string>

#include "lgt/maps/lane_graph.h"

namespace lgt::maps {

// Serialises the graph (compact JSON).
std::string to_av2_json(const LaneGraph& graph);

// Writes atomically: a temporary file in the same directory, fsync, rename over path.
// Throws lgt::InputError naming the path when it cannot be written.
void write_av2_json(const LaneGraph& graph, const std::string& path);

// Parses a map written by write_av2_json. Throws lgt::InputError naming source and the
// offending lane segment id for malformed JSON, missing or mistyped keys, unknown names,
// ids that are not 0..n-1, or a graph that fails validate_lane_graph().
LaneGraph from_av2_json(const std::string& json_text, const std::string& source = "<json>");
LaneGraph read_av2_json(const std::string& path);

}  // namespace lgt::maps
