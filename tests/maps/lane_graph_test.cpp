// LaneGraph queries: lookup, relations, hop / relation matrices, spatial index.
#include "lgt/maps/lane_graph.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <queue>
#include <random>

#include "lgt/maps/builder.h"
#include "lgt/maps/summary.h"
#include "test_nets.h"

namespace lgt::maps {
namespace {

using test::fixture;
using test::net;

// A chain through a junction, plus a parallel lane on e1 (cut 30 m, 10 points):
//
//   e1_1  q0 ─> q1 ─> q2 ─> q3 ─┐  (dead end)
//   e1_0  p0 ─> p1 ─> p2 ─> p3 ─┴> :j_0_0 ─> r0 ─> r1      (e2_0, 60 m)
//         0    25    50    75   100         105     135  165  (x, metres)
const char* kChain = R"(
  <edge id=":j_0" function="internal">
    <lane id=":j_0_0" index="0" speed="10" length="5.00" shape="100,0 105,0"/>
  </edge>
  <edge id="e1" from="a" to="j">
    <lane id="e1_0" index="0" speed="13.89" length="100.00" shape="0,0 100,0"/>
    <lane id="e1_1" index="1" speed="13.89" length="100.00" shape="0,3.2 100,3.2" changeRight="bus"/>
  </edge>
  <edge id="e2" from="j" to="b">
    <lane id="e2_0" index="0" speed="13.89" length="60.00" shape="105,0 165,0"/>
  </edge>
  <connection from="e1" to="e2" fromLane="0" toLane="0" via=":j_0_0"/>
  <connection from=":j_0" to="e2" fromLane="0" toLane="0"/>
)";

LaneGraph chain(int spd_cap = 16) {
  LaneGraphOptions o;
  o.spd_cap = spd_cap;
  return build_lane_graph_from_string(net(kChain), o);
}

// The chain p0..p3, :j_0_0, r0, r1 in order.
std::vector<SegmentId> chain_ids(const LaneGraph& g) {
  std::vector<SegmentId> ids = g.pieces_of("e1_0");
  ids.push_back(g.pieces_of(":j_0_0").at(0));
  for (SegmentId r : g.pieces_of("e2_0")) ids.push_back(r);
  return ids;
}

TEST(LaneGraph, LookupAndLocate) {
  const LaneGraph g = chain();
  EXPECT_EQ(g.size(), 4u + 4u + 1u + 2u);
  EXPECT_THROW(g.segment(-1), MapError);
  EXPECT_THROW(g.segment(static_cast<SegmentId>(g.size())), MapError);
  EXPECT_TRUE(g.pieces_of("nope").empty());
  const auto& p = g.pieces_of("e1_0");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(g.locate("e1_0", 0.0), p[0]);
  EXPECT_EQ(g.locate("e1_0", 24.99), p[0]);
  EXPECT_EQ(g.locate("e1_0", 25.0), p[1]);
  EXPECT_EQ(g.locate("e1_0", 99.0), p[3]);
  EXPECT_EQ(g.locate("e1_0", 100.0), p[3]);
  EXPECT_EQ(g.locate("e1_0", 100.0005), p[3]);  // within the 1 mm tolerance
  EXPECT_EQ(g.locate("e1_0", -0.0005), p[0]);
  EXPECT_FALSE(g.locate("e1_0", 100.1).has_value());
  EXPECT_FALSE(g.locate("e1_0", -1.0).has_value());
  EXPECT_FALSE(g.locate("nope", 1.0).has_value());
  EXPECT_EQ(g.locate(":j_0_0", 2.5), g.pieces_of(":j_0_0")[0]);
}

TEST(LaneGraph, RelationBitmask) {
  const LaneGraph g = chain();
  const auto& p = g.pieces_of("e1_0");
  const auto& q = g.pieces_of("e1_1");
  EXPECT_EQ(g.relation(p[0], p[1]), Relation::kSuccessor);
  EXPECT_EQ(g.relation(p[1], p[0]), Relation::kPredecessor);
  EXPECT_EQ(g.relation(p[0], q[0]), Relation::kLeft);
  EXPECT_EQ(g.relation(q[2], p[2]), Relation::kRight);
  EXPECT_EQ(g.relation(p[0], p[2]), Relation::kNone);
  EXPECT_TRUE(has(g.relation(p[3], g.pieces_of(":j_0_0")[0]), Relation::kSuccessor));
  EXPECT_THROW(g.relation(p[0], 999), MapError);
}

TEST(LaneGraph, HopMatricesAlongTheChain) {
  const LaneGraph g = chain();
  const std::vector<SegmentId> ids = chain_ids(g);  // 7 segments in a line
  const HopMatrices h = g.hop_matrices(ids);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      EXPECT_EQ(h.suc(i, j), j > i ? j - i : 0) << i << "," << j;
      EXPECT_EQ(h.pre(i, j), i > j ? i - j : 0) << i << "," << j;
    }
  }
  // A cap of 3 hops: farther pairs count as unreachable.
  const HopMatrices capped = chain(3).hop_matrices(ids);
  EXPECT_EQ(capped.suc(0, 3), 3);
  EXPECT_EQ(capped.suc(0, 4), 0);
  EXPECT_EQ(capped.pre(6, 3), 3);
  EXPECT_EQ(capped.pre(6, 2), 0);
  // Reachable only through segments outside the subset still counts all hops.
  const HopMatrices sparse = g.hop_matrices({ids[0], ids[6]});
  EXPECT_EQ(sparse.suc(0, 1), 6);
  EXPECT_EQ(sparse.pre(1, 0), 6);

  EXPECT_THROW(g.hop_matrices({ids[0], ids[0]}), MapError);
  EXPECT_THROW(g.hop_matrices({ids[0], -3}), MapError);
  // The scratch state survives a failed call.
  EXPECT_EQ(g.hop_matrices({ids[0], ids[1]}).suc(0, 1), 1);
}

TEST(LaneGraph, RelationMatricesOnTheChain) {
  const LaneGraph g = chain();
  const std::vector<SegmentId> ids = chain_ids(g);
  std::vector<SegmentId> subset = ids;
  const auto& q = g.pieces_of("e1_1");
  subset.push_back(q[1]);  // index 7: left of p1
  const RelationMatrices m = g.relation_matrices(subset);
  // Centres 25 m apart along e1; p3 (centre 87.5) -> :j_0_0 (centre 102.5) is 15 m.
  EXPECT_FLOAT_EQ(m.succ(0, 1), 1.0f / 25.0f);
  EXPECT_FLOAT_EQ(m.pred(1, 0), 1.0f / 25.0f);
  EXPECT_FLOAT_EQ(m.succ(3, 4), 1.0f / 15.0f);
  EXPECT_FLOAT_EQ(m.succ(0, 2), 0.0f);
  EXPECT_FLOAT_EQ(m.left(1, 7), 1.0f / 3.2f);
  EXPECT_FLOAT_EQ(m.right(7, 1), 1.0f / 3.2f);
  EXPECT_FLOAT_EQ(m.pre_spd(2, 0), 0.5f);
  EXPECT_FLOAT_EQ(m.suc_spd(0, 6), 1.0f / 6.0f);
  EXPECT_FLOAT_EQ(m.suc_spd(0, 0), 0.0f);
  // e1_0 may change left, e1_1 may not change right (changeRight="bus").
  ASSERT_EQ(m.lateral_type.size(), static_cast<std::size_t>(kNumLaneMarks));
  EXPECT_FLOAT_EQ(m.lateral_type[static_cast<int>(LaneMark::kDashedSolid)](1, 7), 1.0f);
  EXPECT_FLOAT_EQ(m.lateral_type[static_cast<int>(LaneMark::kSolidDashed)](7, 1), 1.0f);

  // Distances under 1 m are floored at 1 m.
  const LaneGraph tiny = build_lane_graph_from_string(net(R"(
  <edge id="a" from="x" to="y"><lane id="a_0" index="0" speed="5" length="0.4" shape="0,0 0.4,0"/></edge>
  <edge id="b" from="y" to="z"><lane id="b_0" index="0" speed="5" length="0.4" shape="0.4,0 0.8,0"/></edge>
  <connection from="a" to="b" fromLane="0" toLane="0"/>)"));
  EXPECT_FLOAT_EQ(tiny.relation_matrices({0, 1}).succ(0, 1), 1.0f);
}

// Invariants on a real net: PRE_SPD == SUC_SPD^T, pred == succ^T, left == right^T, exactly
// one lateral mark per neighbour pair, and BFS hop counts equal an independent BFS.
TEST(LaneGraph, MatrixInvariantsOnRealGrid) {
  const LaneGraph g = build_lane_graph(fixture("grid3_priority.net.xml"));
  std::mt19937 rng(7);
  std::vector<SegmentId> all(g.size());
  for (SegmentId i = 0; i < static_cast<SegmentId>(g.size()); ++i) all[i] = i;
  std::shuffle(all.begin(), all.end(), rng);
  const std::vector<SegmentId> subset(all.begin(), all.begin() + 100);

  const HopMatrices h = g.hop_matrices(subset);
  EXPECT_EQ(h.pre, HopMatrix(h.suc.transpose()));
  const RelationMatrices m = g.relation_matrices(subset);
  EXPECT_EQ(m.pre_spd, Matrix(m.suc_spd.transpose()));
  EXPECT_EQ(m.pred, Matrix(m.succ.transpose()));
  EXPECT_EQ(m.left, Matrix(m.right.transpose()));
  Matrix marks = Matrix::Zero(100, 100);
  for (const Matrix& t : m.lateral_type) marks += t;
  EXPECT_EQ(marks, Matrix(((m.left.array() > 0) || (m.right.array() > 0)).cast<float>()));

  for (int i = 0; i < 100; ++i) {
    // Independent BFS over the whole graph from subset[i].
    std::vector<int> dist(g.size(), -1);
    std::queue<SegmentId> todo;
    dist[subset[i]] = 0;
    todo.push(subset[i]);
    while (!todo.empty()) {
      const SegmentId u = todo.front();
      todo.pop();
      for (SegmentId v : g.segment(u).successors) {
        if (dist[v] < 0) {
          dist[v] = dist[u] + 1;
          todo.push(v);
        }
      }
    }
    for (int j = 0; j < 100; ++j) {
      const int d = dist[subset[j]];
      const int want = d > 0 && d <= g.options().spd_cap ? d : 0;
      ASSERT_EQ(h.suc(i, j), want) << i << "," << j;
    }
  }
}

TEST(LaneGraph, SpatialIndexMatchesBruteForce) {
  const LaneGraph g = build_lane_graph(fixture("grid3_priority.net.xml"));
  const auto [lo, hi] = g.bounds();
  Point2 blo = Point2::Constant(1e300), bhi = Point2::Constant(-1e300);
  for (const LaneSegment& s : g.segments()) {
    for (const Point2& p : s.centerline) {
      blo = blo.cwiseMin(p);
      bhi = bhi.cwiseMax(p);
    }
  }
  EXPECT_EQ(lo, blo);
  EXPECT_EQ(hi, bhi);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(lo.x() - 30, hi.x() + 30), uy(lo.y() - 30, hi.y() + 30);
  for (int trial = 0; trial < 200; ++trial) {
    const Point2 p(ux(rng), uy(rng));
    std::vector<std::pair<double, SegmentId>> brute;
    for (const LaneSegment& s : g.segments()) brute.emplace_back(g.distance_to(s.id, p), s.id);
    std::sort(brute.begin(), brute.end());

    const double r = 12.0;
    std::vector<SegmentId> want;
    for (const auto& [d, id] : brute) {
      if (d <= r) want.push_back(id);
    }
    std::vector<SegmentId> got = g.near(p, r);
    for (std::size_t k = 1; k < got.size(); ++k) {
      EXPECT_LE(g.distance_to(got[k - 1], p), g.distance_to(got[k], p));  // nearest first
    }
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want);

    const std::vector<SegmentId> k8 = g.nearest(p, 8);
    ASSERT_EQ(k8.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k) {
      EXPECT_DOUBLE_EQ(g.distance_to(k8[k], p), brute[k].first);
    }
  }
  EXPECT_EQ(g.nearest(Point2(1e5, 1e5), 3).size(), 3u);  // far away still finds some
  EXPECT_EQ(g.nearest(Point2(0, 0), g.size() + 5).size(), g.size());
  EXPECT_TRUE(g.near(Point2(1e5, 1e5), 10.0).empty());
  const LaneGraph c = chain();
  EXPECT_DOUBLE_EQ(c.distance_to(c.pieces_of("e1_0")[0], Point2(10, 4)), 4.0);
  EXPECT_DOUBLE_EQ(c.distance_to(c.pieces_of("e1_0")[0], Point2(-3, -4)), 5.0);
  EXPECT_THROW(c.distance_to(-1, Point2::Zero()), MapError);
  // The lane under a point: within half the 3.2 m width plus the tolerance of e1_0 (y = 0;
  // e1_1 is at y = 3.2), none beyond.
  const auto under = c.lane_under(Point2(10, -1.8), 0.25);
  ASSERT_TRUE(under.has_value());
  EXPECT_EQ(c.segment(*under).sumo_lane, "e1_0");
  EXPECT_FALSE(c.lane_under(Point2(10, -1.9), 0.25).has_value());
  EXPECT_FALSE(LaneGraph().lane_under(Point2::Zero(), 1.0).has_value());
}

TEST(LaneGraph, Summary) {
  const LaneGraphSummary s = summarize(chain());
  EXPECT_EQ(s.segments, 11u);
  EXPECT_EQ(s.sumo_lanes, 4u);
  EXPECT_EQ(s.internal_segments, 1u);
  EXPECT_EQ(s.vehicle, 11u);
  EXPECT_EQ(s.lanes_with_change_prohibition, 1u);  // e1_1
  EXPECT_EQ(s.dead_ends, 2u);                      // q3, r1
  EXPECT_EQ(s.components, 1u);                     // joined by the neighbour links
  EXPECT_EQ(s.max, Point2(165, 3.2));
  EXPECT_EQ(s.junction_areas, 0u);               // made without outlines
  EXPECT_EQ(s.links_without_junction_lane, 0u);  // e1_0 reaches e2_0 through :j_0_0
  // The same junction without its lane (netconvert --no-internal-links): e1_0 -> e2_0.
  const LaneGraph bare = build_lane_graph_from_string(net(R"(
  <edge id="e1" from="a" to="j">
    <lane id="e1_0" index="0" speed="13.89" length="100.00" shape="0,0 100,0"/>
  </edge>
  <edge id="e2" from="j" to="b">
    <lane id="e2_0" index="0" speed="13.89" length="60.00" shape="105,0 165,0"/>
  </edge>
  <connection from="e1" to="e2" fromLane="0" toLane="0"/>
)"));
  EXPECT_EQ(summarize(bare).links_without_junction_lane, 1u);
  LaneGraph g = chain();
  g.set_junction_areas({{Point2(0, 0), Point2(1, 0), Point2(0, 1)}});
  EXPECT_EQ(summarize(g).junction_areas, 1u);
}

TEST(LaneGraph, EmptyGraphAndBadConstruction) {
  const LaneGraph empty;
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_TRUE(empty.near(Point2::Zero(), 10).empty());
  EXPECT_TRUE(empty.nearest(Point2::Zero(), 3).empty());
  std::vector<LaneSegment> segments = chain().segments();
  segments[2].successors.push_back(42);
  EXPECT_THROW(LaneGraph(segments, {}, false), MapError);
  segments = chain().segments();
  std::swap(segments[0], segments[1]);
  EXPECT_THROW(LaneGraph(segments, {}, false), MapError);
}

}  // namespace
}  // namespace lgt::maps
