// Build a LaneGraph from a SUMO network (.net.xml).
//
// What becomes a segment: every lane of a normal edge and every internal (junction, id
// starting with ':') lane that road vehicles may use, per its allow/disallow. Lanes only for
// pedestrians, rail, trams or ships are skipped, as are crossings, walking areas and district
// connectors. Type: kBike when bicycles are the only road vehicles allowed, kBus when only
// bus/coach (plus taxi, bicycle, emergency-like classes) are allowed, else kVehicle.
//
// Cutting: all lanes of one edge are cut into the same number of pieces,
// ceil(longest lane / max_segment_length_m), equal in length along each lane, so that
// neighbouring pieces pair up one to one; each piece is resampled to centerline_points
// points by arc length (consecutive pieces share their end points).
//
// Links: consecutive pieces of a lane; a lane's last piece -> the internal lane(s) -> the
// target lane, from <connection from fromLane to toLane via> (connections of internal edges
// chain internal lanes; a connection without via links the lanes directly). Predecessors are
// the successors reversed. Dead ends and disconnected lanes are kept.
//
// Left / right are geometric, as seen by the driver. In a right-hand net the left neighbour
// is the lane with SUMO index + 1; in a lefthand net (lefthand="true") SUMO mirrors the
// geometry but keeps index 0 as the outer lane, so the left neighbour is index - 1.
// SUMO's changeLeft / changeRight name the classes allowed to change towards index + 1 /
// index - 1; a lane may change towards a neighbour when that attribute is absent, "all", or
// lists "passenger". The mark of a border with a neighbour is then kDashed (both may cross),
// kDashedSolid (only this lane), kSolidDashed (only the neighbour) or kSolid (neither). The
// innermost lane (highest index) of an edge whose reverse edge (from/to swapped) exists gets
// kDoubleSolid on its inner side; other borders without a neighbour get kNone.
#pragma once

#include <string>
#include <vector>

#include "lgt/maps/lane_graph.h"

namespace lgt::maps {

// Reads and converts a net file. Throws lgt::InputError (one line, naming the file) when the
// file is missing or unreadable, is not well-formed XML, is not a SUMO net, holds a lane
// whose attributes are missing or malformed (the message names the lane), has no lane that
// vehicles may use, or when the options are out of range.
LaneGraph build_lane_graph(const std::string& net_xml_path, const LaneGraphOptions& options = {});

// Same from the XML text itself; source_name stands for the file name in messages.
LaneGraph build_lane_graph_from_string(const std::string& net_xml,
                                       const LaneGraphOptions& options = {},
                                       const std::string& source_name = "<net string>");

// Every problem of a set of segments, one message per problem naming the segment and its SUMO
// lane: ids not 0..n-1, links out of range, successor/predecessor or left/right asymmetry,
// mismatched marks across a border, centerline point count != options.centerline_points,
// non-finite coordinates, non-positive width, negative length. Empty when valid.
std::vector<std::string> validate_lane_graph(const std::vector<LaneSegment>& segments,
                                             const LaneGraphOptions& options);

// Problems with the options themselves (max_segment_length_m > 0, centerline_points >= 2,
// spd_cap in 1..32767). Empty when valid.
std::vector<std::string> validate_options(const LaneGraphOptions& options);

}  // namespace lgt::maps
