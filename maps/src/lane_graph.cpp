// LaneGraph queries. The per-tick ones (hop_matrices, relation_matrices, near, nearest)
// run for ~200 vehicles x ~100-segment subsets, so they work on thread-local scratch
// buffers and allocate only their results.
#include "lgt/maps/lane_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace lgt::maps {
namespace {

const std::vector<SegmentId>& empty_ids() {
  static const std::vector<SegmentId> empty;
  return empty;
}

// Squared distance from p to the segment [a, b].
double squared_distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).squaredNorm();
}

// The arc-length midpoint of a centerline; the builder resamples centerlines uniformly by
// arc length, so the middle point (or the mean of the two middle points) is that midpoint.
Point2 centre_of(const LaneSegment& s) {
  const auto& c = s.centerline;
  const std::size_t n = c.size();
  return n % 2 == 1 ? c[n / 2] : Point2(0.5 * (c[n / 2 - 1] + c[n / 2]));
}

// Per-thread scratch: a segment -> subset-position table that is all -1 between calls, and
// BFS visit stamps (a fresh stamp per BFS instead of clearing).
struct Scratch {
  std::vector<std::int32_t> subset_pos;
  std::vector<std::uint32_t> seen;
  std::uint32_t stamp = 0;
  std::vector<SegmentId> frontier, next;

  std::uint32_t new_stamp() {
    if (++stamp == 0) {
      std::fill(seen.begin(), seen.end(), 0u);
      stamp = 1;
    }
    return stamp;
  }
};

Scratch& scratch_for(std::size_t n) {
  thread_local Scratch s;
  if (s.subset_pos.size() < n) {
    s.subset_pos.resize(n, -1);
    s.seen.resize(n, 0u);
  }
  return s;
}

// Marks the positions of a subset in the scratch table for the lifetime of the object.
class SubsetMarks {
 public:
  SubsetMarks(Scratch& s, const std::vector<SegmentId>& subset, std::size_t graph_size)
      : s_(s), subset_(subset) {
    for (std::size_t i = 0; i < subset.size(); ++i) {
      const SegmentId id = subset[i];
      if (id < 0 || static_cast<std::size_t>(id) >= graph_size) {
        unmark(i);  // the destructor does not run when the constructor throws
        throw MapError("lane graph: subset holds segment id " + std::to_string(id) +
                       ", graph has " + std::to_string(graph_size) + " segments");
      }
      if (s.subset_pos[id] != -1) {
        unmark(i);
        throw MapError("lane graph: subset holds segment " + std::to_string(id) + " twice");
      }
      s.subset_pos[id] = static_cast<std::int32_t>(i);
    }
  }
  ~SubsetMarks() { unmark(subset_.size()); }
  SubsetMarks(const SubsetMarks&) = delete;
  SubsetMarks& operator=(const SubsetMarks&) = delete;

 private:
  void unmark(std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) s_.subset_pos[subset_[i]] = -1;
  }
  Scratch& s_;
  const std::vector<SegmentId>& subset_;
};

}  // namespace

bool operator==(const LaneSegment& a, const LaneSegment& b) {
  return a.id == b.id && a.sumo_lane == b.sumo_lane && a.piece == b.piece && a.type == b.type &&
         a.is_intersection == b.is_intersection && a.centerline == b.centerline &&
         a.width_m == b.width_m && a.length_m == b.length_m && a.yields == b.yields &&
         a.speed_limit_mps == b.speed_limit_mps && a.successors == b.successors &&
         a.predecessors == b.predecessors && a.left == b.left && a.right == b.right &&
         a.left_mark == b.left_mark && a.right_mark == b.right_mark && a.start_m == b.start_m;
}

bool operator==(const LaneGraphOptions& a, const LaneGraphOptions& b) {
  return a.max_segment_length_m == b.max_segment_length_m &&
         a.centerline_points == b.centerline_points && a.spd_cap == b.spd_cap &&
         a.include_bike_lanes == b.include_bike_lanes && a.include_bus_lanes == b.include_bus_lanes;
}

const char* to_string(LaneType type) {
  switch (type) {
    case LaneType::kVehicle:
      return "vehicle";
    case LaneType::kBus:
      return "bus";
    case LaneType::kBike:
      return "bike";
  }
  return "?";
}

const char* to_string(LaneMark mark) {
  switch (mark) {
    case LaneMark::kNone:
      return "none";
    case LaneMark::kDashed:
      return "dashed";
    case LaneMark::kDashedSolid:
      return "dashed_solid";
    case LaneMark::kSolidDashed:
      return "solid_dashed";
    case LaneMark::kSolid:
      return "solid";
    case LaneMark::kDoubleSolid:
      return "double_solid";
  }
  return "?";
}

LaneGraph::LaneGraph(std::vector<LaneSegment> segments, LaneGraphOptions options, bool lefthand)
    : segments_(std::move(segments)), options_(options), lefthand_(lefthand) {
  const auto n = static_cast<SegmentId>(segments_.size());
  const auto check = [&](const LaneSegment& s, SegmentId link, const char* what) {
    if (link < 0 || link >= n) {
      throw MapError("lane graph: segment " + std::to_string(s.id) + " (" + s.sumo_lane +
                     "): " + what + " " + std::to_string(link) + " is not in the graph");
    }
  };
  for (SegmentId i = 0; i < n; ++i) {
    const LaneSegment& s = segments_[i];
    if (s.id != i) {
      throw MapError("lane graph: segment at index " + std::to_string(i) + " has id " +
                     std::to_string(s.id) + " (ids must be 0..n-1 in order)");
    }
    if (s.centerline.size() < 2) {
      throw MapError("lane graph: segment " + std::to_string(i) + " (" + s.sumo_lane +
                     ") has fewer than 2 centerline points");
    }
    for (SegmentId v : s.successors) check(s, v, "successor");
    for (SegmentId v : s.predecessors) check(s, v, "predecessor");
    if (s.left) check(s, *s.left, "left neighbour");
    if (s.right) check(s, *s.right, "right neighbour");
  }

  // Pieces per SUMO lane, sorted by lane id for binary search, pieces by position.
  std::unordered_map<std::string, std::vector<SegmentId>> groups;
  for (const LaneSegment& s : segments_) groups[s.sumo_lane].push_back(s.id);
  by_lane_.reserve(groups.size());
  for (auto& [lane, ids] : groups) {
    std::sort(ids.begin(), ids.end(),
              [&](SegmentId a, SegmentId b) { return segments_[a].piece < segments_[b].piece; });
    by_lane_.emplace_back(lane, std::move(ids));
  }
  std::sort(by_lane_.begin(), by_lane_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  build_index();
}

const LaneSegment& LaneGraph::segment(SegmentId id) const {
  if (id < 0 || static_cast<std::size_t>(id) >= segments_.size()) {
    throw MapError("lane graph: no segment " + std::to_string(id) + " (graph has " +
                   std::to_string(segments_.size()) + " segments)");
  }
  return segments_[id];
}

const std::vector<SegmentId>& LaneGraph::pieces_of(const std::string& sumo_lane) const {
  const auto it =
      std::lower_bound(by_lane_.begin(), by_lane_.end(), sumo_lane,
                       [](const auto& entry, const std::string& key) { return entry.first < key; });
  if (it == by_lane_.end() || it->first != sumo_lane) return empty_ids();
  return it->second;
}

std::optional<SegmentId> LaneGraph::locate(const std::string& sumo_lane, double pos_m) const {
  constexpr double kToleranceM = 1e-3;
  const auto& pieces = pieces_of(sumo_lane);
  if (pieces.empty() || !std::isfinite(pos_m)) return std::nullopt;
  const LaneSegment& last = segments_[pieces.back()];
  if (pos_m < -kToleranceM || pos_m > last.start_m + last.length_m + kToleranceM) {
    return std::nullopt;
  }
  // The last piece that starts at or before pos_m.
  const auto it =
      std::upper_bound(pieces.begin(), pieces.end(), pos_m,
                       [&](double pos, SegmentId id) { return pos < segments_[id].start_m; });
  return it == pieces.begin() ? pieces.front() : *(it - 1);
}

Relation LaneGraph::relation(SegmentId from, SegmentId to) const {
  const LaneSegment& a = segment(from);
  segment(to);  // range check
  Relation r = Relation::kNone;
  const auto contains = [](const std::vector<SegmentId>& v, SegmentId x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  if (contains(a.successors, to)) r = r | Relation::kSuccessor;
  if (contains(a.predecessors, to)) r = r | Relation::kPredecessor;
  if (a.left == to) r = r | Relation::kLeft;
  if (a.right == to) r = r | Relation::kRight;
  return r;
}

HopMatrices LaneGraph::hop_matrices(const std::vector<SegmentId>& subset) const {
  const auto m = static_cast<Eigen::Index>(subset.size());
  HopMatrices out{HopMatrix::Zero(m, m), HopMatrix::Zero(m, m)};
  Scratch& s = scratch_for(segments_.size());
  const SubsetMarks marks(s, subset, segments_.size());

  // One capped BFS along successors per member; fill row i of suc.
  for (Eigen::Index i = 0; i < m; ++i) {
    const SegmentId source = subset[i];
    const std::uint32_t stamp = s.new_stamp();
    s.seen[source] = stamp;
    s.frontier.assign(1, source);
    Eigen::Index found = 0;
    for (int hop = 1; hop <= options_.spd_cap && !s.frontier.empty() && found < m - 1; ++hop) {
      s.next.clear();
      for (SegmentId u : s.frontier) {
        for (SegmentId v : segments_[u].successors) {
          if (s.seen[v] == stamp) continue;
          s.seen[v] = stamp;
          s.next.push_back(v);
          const std::int32_t j = s.subset_pos[v];
          if (j >= 0) {
            out.suc(i, j) = static_cast<std::int16_t>(hop);
            ++found;
          }
        }
      }
      s.frontier.swap(s.next);
    }
  }
  out.pre = out.suc.transpose();
  return out;
}

RelationMatrices LaneGraph::relation_matrices(const std::vector<SegmentId>& subset) const {
  const HopMatrices hops = hop_matrices(subset);  // also range- and duplicate-checks subset
  const auto m = static_cast<Eigen::Index>(subset.size());
  RelationMatrices out;
  for (Matrix* mat : {&out.pred, &out.succ, &out.left, &out.right}) *mat = Matrix::Zero(m, m);
  const auto reciprocal_hops = [](std::int16_t h) { return h > 0 ? 1.0f / h : 0.0f; };
  out.pre_spd = hops.pre.unaryExpr(reciprocal_hops);
  out.suc_spd = hops.suc.unaryExpr(reciprocal_hops);
  out.lateral_type.assign(kNumLaneMarks, Matrix::Zero(m, m));

  Scratch& s = scratch_for(segments_.size());
  const SubsetMarks marks(s, subset, segments_.size());
  std::vector<Point2> centres(subset.size());
  for (Eigen::Index i = 0; i < m; ++i) centres[i] = centre_of(segments_[subset[i]]);
  const auto inverse_distance = [&](Eigen::Index i, Eigen::Index j) {
    return static_cast<float>(1.0 / std::max(1.0, (centres[i] - centres[j]).norm()));
  };

  for (Eigen::Index i = 0; i < m; ++i) {
    const LaneSegment& a = segments_[subset[i]];
    for (SegmentId v : a.successors) {
      if (const std::int32_t j = s.subset_pos[v]; j >= 0) out.succ(i, j) = inverse_distance(i, j);
    }
    for (SegmentId v : a.predecessors) {
      if (const std::int32_t j = s.subset_pos[v]; j >= 0) out.pred(i, j) = inverse_distance(i, j);
    }
    if (a.left) {
      if (const std::int32_t j = s.subset_pos[*a.left]; j >= 0) {
        out.left(i, j) = inverse_distance(i, j);
        out.lateral_type[static_cast<int>(a.left_mark)](i, j) = 1.0f;
      }
    }
    if (a.right) {
      if (const std::int32_t j = s.subset_pos[*a.right]; j >= 0) {
        out.right(i, j) = inverse_distance(i, j);
        out.lateral_type[static_cast<int>(a.right_mark)](i, j) = 1.0f;
      }
    }
  }
  return out;
}

// Uniform grid over the bounds; a segment is listed in every cell that the bounding box of
// one of its centerline pieces touches (a superset of the cells its polyline crosses).
void LaneGraph::build_index() {
  grid_.clear();
  grid_cols_ = grid_rows_ = 0;
  bounds_lo_ = bounds_hi_ = Point2::Zero();
  max_half_width_m_ = 0.0;
  for (const LaneSegment& s : segments_) {
    max_half_width_m_ = std::max(max_half_width_m_, 0.5 * s.width_m);
  }
  if (segments_.empty()) return;
  Point2 lo = Point2::Constant(std::numeric_limits<double>::infinity());
  Point2 hi = -lo;
  for (const LaneSegment& s : segments_) {
    for (const Point2& q : s.centerline) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  }
  if (!lo.allFinite() || !hi.allFinite()) {
    throw MapError("lane graph: a centerline has a non-finite coordinate");
  }
  // A span no road network has (10 000 km) is a broken file; beyond it the cell counts
  // below would not fit an integer.
  constexpr double kMaxSpanM = 1e7;
  const Point2 span = hi - lo;
  if (!(span.maxCoeff() <= kMaxSpanM)) {
    throw InputError("lane graph: the centerlines span " + std::to_string(span.maxCoeff()) +
                     " m, more than " + std::to_string(static_cast<long>(kMaxSpanM)) +
                     " m (are the coordinates in metres?)");
  }
  bounds_lo_ = lo;
  bounds_hi_ = hi;
  grid_origin_ = lo;
  const double seg_m = options_.max_segment_length_m;
  grid_cell_m_ = std::isfinite(seg_m) ? std::clamp(seg_m, 10.0, 100.0) : 100.0;
  // Cell counts in double: they are cast to int only once they fit.
  const auto dims = [&](double cell) {
    return std::pair<double, double>(std::floor(span.x() / cell) + 1.0,
                                     std::floor(span.y() / cell) + 1.0);
  };
  // Keep the grid at most a few cells per segment so that memory stays linear.
  const double max_cells = 4.0 * static_cast<double>(segments_.size()) + 1024.0;
  while (dims(grid_cell_m_).first * dims(grid_cell_m_).second > max_cells) grid_cell_m_ *= 2.0;
  grid_cols_ = static_cast<int>(dims(grid_cell_m_).first);
  grid_rows_ = static_cast<int>(dims(grid_cell_m_).second);
  grid_.assign(static_cast<std::size_t>(grid_cols_) * grid_rows_, {});

  const auto cell_x = [&](double x) {
    return std::clamp(static_cast<int>((x - grid_origin_.x()) / grid_cell_m_), 0, grid_cols_ - 1);
  };
  const auto cell_y = [&](double y) {
    return std::clamp(static_cast<int>((y - grid_origin_.y()) / grid_cell_m_), 0, grid_rows_ - 1);
  };
  for (const LaneSegment& s : segments_) {
    for (std::size_t k = 0; k + 1 < s.centerline.size(); ++k) {
      const Point2& a = s.centerline[k];
      const Point2& b = s.centerline[k + 1];
      for (int cy = cell_y(std::min(a.y(), b.y())); cy <= cell_y(std::max(a.y(), b.y())); ++cy) {
        for (int cx = cell_x(std::min(a.x(), b.x())); cx <= cell_x(std::max(a.x(), b.x())); ++cx) {
          auto& cell = grid_[static_cast<std::size_t>(cy) * grid_cols_ + cx];
          if (cell.empty() || cell.back() != s.id) cell.push_back(s.id);
        }
      }
    }
  }
}

std::array<int, 4> LaneGraph::cells_of(const Point2& lo, const Point2& hi) const {
  const auto cell = [&](double v, double origin, int count) {
    return static_cast<int>(
        std::clamp(std::floor((v - origin) / grid_cell_m_), 0.0, static_cast<double>(count - 1)));
  };
  return {cell(lo.x(), grid_origin_.x(), grid_cols_), cell(hi.x(), grid_origin_.x(), grid_cols_),
          cell(lo.y(), grid_origin_.y(), grid_rows_), cell(hi.y(), grid_origin_.y(), grid_rows_)};
}

std::vector<SegmentId> LaneGraph::near(const Point2& p, double radius_m) const {
  std::vector<SegmentId> out;
  if (grid_.empty() || !(radius_m >= 0.0) || !p.allFinite()) return out;
  if ((p.array() + radius_m < bounds_lo_.array()).any() ||
      (p.array() - radius_m > bounds_hi_.array()).any()) {
    return out;
  }
  const auto [x0, x1, y0, y1] = cells_of(p.array() - radius_m, p.array() + radius_m);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const auto& cell = grid_[static_cast<std::size_t>(cy) * grid_cols_ + cx];
      out.insert(out.end(), cell.begin(), cell.end());
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());

  std::vector<std::pair<double, SegmentId>> hits;
  hits.reserve(out.size());
  const double r2 = radius_m * radius_m;
  for (SegmentId id : out) {
    const auto& c = segments_[id].centerline;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < c.size(); ++k) {
      best = std::min(best, squared_distance_to_segment(p, c[k], c[k + 1]));
    }
    if (best <= r2) hits.emplace_back(best, id);
  }
  std::sort(hits.begin(), hits.end());
  out.resize(hits.size());
  for (std::size_t k = 0; k < hits.size(); ++k) out[k] = hits[k].second;
  return out;
}

std::vector<SegmentId> LaneGraph::nearest(const Point2& p, std::size_t k) const {
  if (k == 0 || segments_.empty() || !p.allFinite()) return {};
  // Grow the radius until k segments are within it: anything outside is farther than all of
  // them. Beyond the farthest bounds corner every segment is within the radius.
  const Point2& lo = bounds_lo_;
  const Point2& hi = bounds_hi_;
  const double reach =
      std::max({(p - lo).norm(), (p - hi).norm(), (p - Point2(lo.x(), hi.y())).norm(),
                (p - Point2(hi.x(), lo.y())).norm()});
  for (double r = grid_cell_m_;; r *= 2.0) {
    std::vector<SegmentId> hits = near(p, r);
    if (hits.size() >= k || r > reach) {
      if (hits.size() > k) hits.resize(k);
      return hits;
    }
  }
}

std::optional<SegmentId> LaneGraph::lane_under(const Point2& p, double tolerance_m) const {
  for (const SegmentId id : near(p, max_half_width_m_ + tolerance_m)) {
    if (distance_to(id, p) <= 0.5 * segments_[id].width_m + tolerance_m) return id;
  }
  return std::nullopt;
}

double LaneGraph::distance_to(SegmentId id, const Point2& p) const {
  const auto& c = segment(id).centerline;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < c.size(); ++k) {
    best = std::min(best, squared_distance_to_segment(p, c[k], c[k + 1]));
  }
  return std::sqrt(best);
}

std::pair<Point2, Point2> LaneGraph::bounds() const { return {bounds_lo_, bounds_hi_}; }

void LaneGraph::set_junction_areas(std::vector<std::vector<Point2>> areas) {
  junction_areas_.clear();
  junction_boxes_.clear();
  for (auto& a : areas) {
    const bool finite =
        std::all_of(a.begin(), a.end(), [](const Point2& p) { return p.allFinite(); });
    if (a.size() < 3 || !finite) continue;  // no area to speak of
    Point2 lo = a.front(), hi = a.front();
    for (const auto& p : a) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    junction_boxes_.emplace_back(lo, hi);
    junction_areas_.push_back(std::move(a));
  }
  // Listed in the lane grid's cells: a point off every lane looks at the areas near it only.
  junction_grid_.assign(grid_.size(), {});
  if (grid_.empty()) return;
  for (std::size_t k = 0; k < junction_boxes_.size(); ++k) {
    const auto [x0, x1, y0, y1] = cells_of(junction_boxes_[k].first, junction_boxes_[k].second);
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        junction_grid_[static_cast<std::size_t>(cy) * grid_cols_ + cx].push_back(
            static_cast<int>(k));
      }
    }
  }
}

bool LaneGraph::in_junction_area(const Point2& p, double tolerance_m) const {
  if (junction_areas_.empty() || !p.allFinite()) return false;
  const auto inside_or_near = [&](std::size_t k) {
    const auto& [lo, hi] = junction_boxes_[k];
    if ((p.array() < lo.array() - tolerance_m).any() ||
        (p.array() > hi.array() + tolerance_m).any()) {
      return false;
    }
    const auto& a = junction_areas_[k];
    bool inside = false;  // even-odd rule: crossings of a ray towards +x
    double nearest2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = a.size() - 1; i < a.size(); j = i++) {
      const Point2& u = a[i];
      const Point2& v = a[j];
      if ((u.y() > p.y()) != (v.y() > p.y()) &&
          p.x() < u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y())) {
        inside = !inside;
      }
      const Point2 d = v - u;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p - u).dot(d) / len2, 0.0, 1.0) : 0.0;
      nearest2 = std::min(nearest2, (u + t * d - p).squaredNorm());
    }
    return inside || nearest2 <= tolerance_m * tolerance_m;
  };
  if (grid_.empty()) {  // a graph without lanes has no grid: look at every area
    for (std::size_t k = 0; k < junction_areas_.size(); ++k) {
      if (inside_or_near(k)) return true;
    }
    return false;
  }
  const auto [x0, x1, y0, y1] = cells_of(p.array() - tolerance_m, p.array() + tolerance_m);
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      for (const int k : junction_grid_[static_cast<std::size_t>(cy) * grid_cols_ + cx]) {
        if (inside_or_near(static_cast<std::size_t>(k))) return true;
      }
    }
  }
  return false;
}

}  // namespace lgt::maps
