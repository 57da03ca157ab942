// The semantic check of a set of segments (builder output, or a map read from JSON).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lgt/maps/builder.h"

namespace lgt::maps {
namespace {

// The same border seen from the other side.
LaneMark mirrored(LaneMark m) {
  switch (m) {
    case LaneMark::kDashedSolid:
      return LaneMark::kSolidDashed;
    case LaneMark::kSolidDashed:
      return LaneMark::kDashedSolid;
    default:
      return m;
  }
}

bool contains(const std::vector<SegmentId>& v, SegmentId x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<std::string> validate_lane_graph(const std::vector<LaneSegment>& segments,
                                             const LaneGraphOptions& options) {
  std::vector<std::string> problems;
  const auto n = static_cast<SegmentId>(segments.size());
  const auto name = [&](const LaneSegment& s) {
    return "segment " + std::to_string(s.id) + " (lane '" + s.sumo_lane + "' piece " +
           std::to_string(s.piece) + ")";
  };
  const auto in_range = [&](SegmentId v) { return v >= 0 && v < n; };

  for (SegmentId i = 0; i < n; ++i) {
    const LaneSegment& s = segments[i];
    if (s.id != i) {
      problems.push_back(name(s) + ": id differs from its position " + std::to_string(i));
      continue;
    }
    if (static_cast<int>(s.centerline.size()) != options.centerline_points) {
      problems.push_back(name(s) + ": " + std::to_string(s.centerline.size()) +
                         " centerline points, options say " +
                         std::to_string(options.centerline_points));
    }
    if (!std::all_of(s.centerline.begin(), s.centerline.end(),
                     [](const Point2& p) { return p.allFinite(); })) {
      problems.push_back(name(s) + ": non-finite centerline coordinate");
    }
    if (!(s.width_m > 0.0) || !std::isfinite(s.width_m)) {
      problems.push_back(name(s) + ": width " + std::to_string(s.width_m) + " m is not > 0");
    }
    if (!(s.length_m >= 0.0) || !std::isfinite(s.length_m) || !std::isfinite(s.start_m)) {
      problems.push_back(name(s) + ": length or start is negative or not finite");
    }
    for (SegmentId v : s.successors) {
      if (!in_range(v)) {
        problems.push_back(name(s) + ": successor " + std::to_string(v) + " not in the graph");
      } else if (!contains(segments[v].predecessors, i)) {
        problems.push_back(name(s) + ": successor " + name(segments[v]) +
                           " does not list it as predecessor");
      }
    }
    for (SegmentId v : s.predecessors) {
      if (!in_range(v)) {
        problems.push_back(name(s) + ": predecessor " + std::to_string(v) + " not in the graph");
      } else if (!contains(segments[v].successors, i)) {
        problems.push_back(name(s) + ": predecessor " + name(segments[v]) +
                           " does not list it as successor");
      }
    }
    const auto check_side = [&](const std::optional<SegmentId>& nb, LaneMark mark, const char* side,
                                bool left) {
      if (!nb) {
        if (mark != LaneMark::kNone && mark != LaneMark::kDoubleSolid) {
          problems.push_back(name(s) + ": " + side + " mark " + to_string(mark) + " without a " +
                             side + " neighbour");
        }
        return;
      }
      if (!in_range(*nb) || *nb == i) {
        problems.push_back(name(s) + ": " + side + " neighbour " + std::to_string(*nb) +
                           " not in the graph");
        return;
      }
      const LaneSegment& o = segments[*nb];
      const auto& back = left ? o.right : o.left;
      const LaneMark back_mark = left ? o.right_mark : o.left_mark;
      if (back != i) {
        problems.push_back(name(s) + ": " + side + " neighbour " + name(o) +
                           " does not have it as " + (left ? "right" : "left") + " neighbour");
      } else if (back_mark != mirrored(mark)) {
        problems.push_back(name(s) + ": " + side + " mark " + to_string(mark) + " but " + name(o) +
                           " sees " + to_string(back_mark));
      }
      if (mark == LaneMark::kNone || mark == LaneMark::kDoubleSolid) {
        problems.push_back(name(s) + ": " + side + " mark " + to_string(mark) +
                           " towards a same-direction neighbour");
      }
    };
    check_side(s.left, s.left_mark, "left", true);
    check_side(s.right, s.right_mark, "right", false);
  }
  return problems;
}

}  // namespace lgt::maps
