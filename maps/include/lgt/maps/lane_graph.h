// The lane graph: what an Argoverse 2 map gives a model, built from SUMO semantics.
//
// A LaneGraph is immutable once built (see builder.h / av2_json.h). Segment ids are dense
// indices 0..size()-1 so that the matrices below index directly by id.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lgt/maps/error.h"

namespace lgt::maps {

using Point2 = Eigen::Vector2d;
using SegmentId = std::int32_t;

enum class LaneType : std::uint8_t { kVehicle, kBus, kBike };

// The mark on the border between a lane and its neighbour, seen from the lane itself.
// Mirrors AV2's lane mark types; derived from SUMO's changeLeft/changeRight permissions.
enum class LaneMark : std::uint8_t {
  kNone,         // road edge, nothing beyond
  kDashed,       // lane change allowed both ways across this border
  kDashedSolid,  // this lane may cross, the neighbour may not (dashed on our side)
  kSolidDashed,  // the neighbour may cross, this lane may not (solid on our side)
  kSolid,        // no lane change either way
  kDoubleSolid,  // border to opposite-direction traffic
};
inline constexpr int kNumLaneMarks = 6;

// Relations between two segments as one typed bitmask (Lanelet2's routing-graph style).
enum class Relation : std::uint8_t {
  kNone = 0,
  kSuccessor = 1,
  kPredecessor = 2,
  kLeft = 4,
  kRight = 8,
};
constexpr Relation operator|(Relation a, Relation b) {
  return static_cast<Relation>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr bool has(Relation set, Relation r) {
  return (static_cast<std::uint8_t>(set) & static_cast<std::uint8_t>(r)) != 0;
}

struct LaneSegment {
  SegmentId id = -1;
  std::string sumo_lane;  // the SUMO lane id this piece was cut from
  int piece = 0;          // index of this piece along its SUMO lane (0 = upstream end)
  LaneType type = LaneType::kVehicle;
  bool is_intersection = false;    // internal (junction) lane
  std::vector<Point2> centerline;  // fixed count of points, upstream to downstream, metres
  double width_m = 3.2;
  double length_m = 0.0;
  double speed_limit_mps = 13.89;
  std::vector<SegmentId> successors;
  std::vector<SegmentId> predecessors;
  std::optional<SegmentId> left;   // same edge, index + 1 (same direction)
  std::optional<SegmentId> right;  // same edge, index - 1
  LaneMark left_mark = LaneMark::kNone;
  LaneMark right_mark = LaneMark::kNone;
  // Position along the SUMO lane (SUMO's lane coordinate, metres) where this piece starts;
  // the piece covers [start_m, start_m + length_m].
  double start_m = 0.0;
  // A junction lane entered by a link without a signal that must give way (SUMO's link
  // state m minor, = equal (right before left), s stop, w all-way stop, Z zipper): a
  // vehicle about to enter it waits for crossing traffic. False for signalised links (their
  // lights say it) and in networks without junction lanes.
  bool yields = false;
};
bool operator==(const LaneSegment& a, const LaneSegment& b);
inline bool operator!=(const LaneSegment& a, const LaneSegment& b) { return !(a == b); }

const char* to_string(LaneType type);  // "vehicle", "bus", "bike"
const char* to_string(LaneMark mark);  // "none", "dashed", "dashed_solid", ...

struct LaneGraphOptions {
  double max_segment_length_m = 30.0;  // longer lanes are cut into pieces of at most this
  int centerline_points = 10;          // AV2 uses 10
  int spd_cap = 16;                    // hop counts beyond this are treated as unreachable
  bool include_bike_lanes = true;
  bool include_bus_lanes = true;
};
bool operator==(const LaneGraphOptions& a, const LaneGraphOptions& b);

// Dense n x n matrices, row = query segment, column = key segment.
using Matrix = Eigen::MatrixXf;
using HopMatrix = Eigen::Matrix<std::int16_t, Eigen::Dynamic, Eigen::Dynamic>;
struct HopMatrices {
  HopMatrix pre, suc;
};

// The relation matrices the LGT layer consumes for a subset of segments (indices into the
// subset, in the order given). Reciprocal distances follow the paper: 1/d for connected
// pairs (d = centre-to-centre distance in metres, floored at 1 m), 0 where unconnected;
// SPD matrices hold 1/hops (0 where unreachable or beyond the cap, 0 on the diagonal).
struct RelationMatrices {
  Matrix pred, succ, left, right;  // M_p, M_s, M_l, M_r
  Matrix pre_spd, suc_spd;         // M_pre_spd, M_suc_spd
  // M_c as one-hot lateral mark per pair: lateral_type[m](i, j) = 1 when j is i's left or
  // right neighbour and the border mark seen from i is LaneMark m.
  std::vector<Matrix> lateral_type;  // kNumLaneMarks matrices
};

class LaneGraph {
 public:
  LaneGraph() = default;
  LaneGraph(std::vector<LaneSegment> segments, LaneGraphOptions options, bool lefthand);
  // Throws lgt::maps::MapError when ids are not 0..n-1 in order, a link leaves the graph or
  // a centerline has fewer than 2 points (validate_lane_graph() in builder.h checks the rest).

  const std::vector<LaneSegment>& segments() const { return segments_; }
  const LaneSegment& segment(SegmentId id) const;  // throws lgt::maps::MapError on bad id
  std::size_t size() const { return segments_.size(); }
  const LaneGraphOptions& options() const { return options_; }
  bool lefthand() const { return lefthand_; }

  // Segments of one SUMO lane, upstream to downstream; empty if unknown.
  const std::vector<SegmentId>& pieces_of(const std::string& sumo_lane) const;
  // The piece of a SUMO lane that contains the longitudinal position pos_m along it (SUMO's
  // lane coordinate, metres); nullopt for an unknown lane or pos_m outside [0, length]
  // (1 mm tolerance at both ends).
  std::optional<SegmentId> locate(const std::string& sumo_lane, double pos_m) const;

  Relation relation(SegmentId from, SegmentId to) const;

  // All queries below throw lgt::maps::MapError on an id outside 0..size()-1; subsets must
  // not repeat a segment.

  // Hop counts along successor (suc) / predecessor (pre) links for a subset of segments,
  // by BFS from each member through the full graph (the paper's Algorithm 1):
  // suc(i, j) = fewest successor steps from subset[i] to subset[j]; 0 on the diagonal and
  // where unreachable within options().spd_cap hops. pre is suc transposed by construction.
  HopMatrices hop_matrices(const std::vector<SegmentId>& subset) const;
  // The model's relation matrices for a subset (see RelationMatrices).
  RelationMatrices relation_matrices(const std::vector<SegmentId>& subset) const;

  // Segments whose centerline passes within radius_m of p, nearest first.
  std::vector<SegmentId> near(const Point2& p, double radius_m) const;
  // The k segments whose centerline is nearest to p, nearest first.
  std::vector<SegmentId> nearest(const Point2& p, std::size_t k) const;
  // Distance from p to a segment's centerline polyline.
  double distance_to(SegmentId id, const Point2& p) const;
  // The nearest segment whose corridor holds p: p within half its width plus tolerance_m
  // of its centerline. None when p is off every lane.
  std::optional<SegmentId> lane_under(const Point2& p, double tolerance_m) const;

  // Axis-aligned bounds of all centerlines: {min, max}.
  std::pair<Point2, Point2> bounds() const;

  // Junction outlines (polygons, metres): ground between lanes that vehicles drive over,
  // with or without internal lanes. From a SUMO net's junction shapes, or an AV2 map's
  // drivable areas; none for graphs made without them.
  void set_junction_areas(std::vector<std::vector<Point2>> areas);
  const std::vector<std::vector<Point2>>& junction_areas() const { return junction_areas_; }
  // Whether p lies inside a junction outline or within tolerance_m of one.
  bool in_junction_area(const Point2& p, double tolerance_m) const;

 private:
  void build_index();
  // The cell range of grid_ that [lo, hi] meets (clamped to the grid): x0, x1, y0, y1.
  std::array<int, 4> cells_of(const Point2& lo, const Point2& hi) const;
  std::vector<LaneSegment> segments_;
  std::vector<std::vector<Point2>> junction_areas_;
  std::vector<std::pair<Point2, Point2>> junction_boxes_;  // bounding box of each area
  std::vector<std::vector<int>> junction_grid_;  // per cell of grid_: the areas whose box meets it
  LaneGraphOptions options_;
  bool lefthand_ = false;
  // see lane_graph.cpp
  std::vector<std::pair<std::string, std::vector<SegmentId>>> by_lane_;
  std::vector<std::vector<SegmentId>> grid_;
  Point2 bounds_lo_ = Point2::Zero(), bounds_hi_ = Point2::Zero();
  Point2 grid_origin_ = Point2::Zero();
  double grid_cell_m_ = 25.0;
  double max_half_width_m_ = 0.0;  // the widest segment's half width
  int grid_cols_ = 0, grid_rows_ = 0;
};

}  // namespace lgt::maps
