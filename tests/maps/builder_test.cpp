// SUMO net -> LaneGraph: links, neighbours, marks, lane types, cutting, errors.
#include "lgt/maps/builder.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "lgt/maps/error.h"
#include "test_nets.h"

namespace lgt::maps {
namespace {

using test::fixture;
using test::net;

const LaneSegment& only_piece(const LaneGraph& g, const std::string& lane) {
  const auto& pieces = g.pieces_of(lane);
  EXPECT_EQ(pieces.size(), 1u) << lane;
  return g.segment(pieces.at(0));
}
SegmentId first(const LaneGraph& g, const std::string& lane) { return g.pieces_of(lane).at(0); }
SegmentId last(const LaneGraph& g, const std::string& lane) { return g.pieces_of(lane).back(); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return {};
}

// Invariants every built graph satisfies.
void expect_invariants(const LaneGraph& g) {
  EXPECT_TRUE(validate_lane_graph(g.segments(), g.options()).empty());
  for (const LaneSegment& s : g.segments()) {
    for (SegmentId v : s.successors) {
      const auto& back = g.segment(v).predecessors;
      EXPECT_NE(std::find(back.begin(), back.end(), s.id), back.end()) << s.sumo_lane;
    }
    for (SegmentId v : s.predecessors) {
      const auto& fwd = g.segment(v).successors;
      EXPECT_NE(std::find(fwd.begin(), fwd.end(), s.id), fwd.end()) << s.sumo_lane;
    }
    if (s.left) {
      EXPECT_EQ(g.segment(*s.left).right, s.id) << s.sumo_lane;
    }
    if (s.right) {
      EXPECT_EQ(g.segment(*s.right).left, s.id) << s.sumo_lane;
    }
    EXPECT_EQ(s.is_intersection, s.sumo_lane.front() == ':') << s.sumo_lane;
    EXPECT_EQ(static_cast<int>(s.centerline.size()), g.options().centerline_points);
    EXPECT_LE(s.length_m, g.options().max_segment_length_m + 1e-9) << s.sumo_lane;
  }
}

// Left neighbours lie to the driver's left: cross(direction, neighbour - self) > 0.
void expect_left_is_geometric_left(const LaneGraph& g) {
  int checked = 0;
  for (const LaneSegment& s : g.segments()) {
    if (!s.left) continue;
    const Point2 dir = s.centerline.back() - s.centerline.front();
    const Point2 to_left = g.segment(*s.left).centerline[4] - s.centerline[4];
    EXPECT_GT(dir.x() * to_left.y() - dir.y() * to_left.x(), 0.0) << s.sumo_lane;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// A junction b whose connection ab -> bc runs through two internal lanes (SUMO's internal
// junction: the via lane of the normal connection is continued by a connection of the
// internal edge :b_0 with its own via), and a connection ab -> bd without via.
//
//   ab_0 ──> :b_0_0 ──> :b_1_0 ──> bc_0
//     └──────────────────────────> bd_0
TEST(Builder, ConnectionsChainThroughInternalLanes) {
  const LaneGraph g = build_lane_graph_from_string(net(R"(
  <edge id=":b_0" function="internal">
    <lane id=":b_0_0" index="0" speed="8.00" length="5.00" shape="100,0 105,0"/>
  </edge>
  <edge id=":b_1" function="internal">
    <lane id=":b_1_0" index="0" speed="8.00" length="5.00" shape="105,0 110,0"/>
  </edge>
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="13.89" length="20.00" shape="80,0 100,0"/>
  </edge>
  <edge id="bc" from="b" to="c">
    <lane id="bc_0" index="0" speed="13.89" length="20.00" shape="110,0 130,0"/>
  </edge>
  <edge id="bd" from="b" to="d">
    <lane id="bd_0" index="0" speed="13.89" length="20.00" shape="100,-3 100,-23"/>
  </edge>
  <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0"/>
  <connection from="ab" to="bd" fromLane="0" toLane="0"/>
  <connection from=":b_0" to="bc" fromLane="0" toLane="0" via=":b_1_0"/>
  <connection from=":b_1" to="bc" fromLane="0" toLane="0"/>
)"));
  EXPECT_EQ(g.size(), 5u);
  const std::vector<SegmentId> from_ab{first(g, ":b_0_0"), first(g, "bd_0")};
  std::vector<SegmentId> got = only_piece(g, "ab_0").successors;
  std::sort(got.begin(), got.end());
  std::vector<SegmentId> want = from_ab;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);
  EXPECT_EQ(only_piece(g, ":b_0_0").successors, std::vector<SegmentId>{first(g, ":b_1_0")});
  EXPECT_EQ(only_piece(g, ":b_1_0").successors, std::vector<SegmentId>{first(g, "bc_0")});
  EXPECT_EQ(only_piece(g, "bc_0").predecessors, std::vector<SegmentId>{first(g, ":b_1_0")});
  EXPECT_TRUE(only_piece(g, ":b_0_0").is_intersection);
  EXPECT_TRUE(only_piece(g, ":b_1_0").is_intersection);
  EXPECT_FALSE(only_piece(g, "ab_0").is_intersection);
  EXPECT_EQ(only_piece(g, ":b_0_0").speed_limit_mps, 8.0);
  expect_invariants(g);
}

// A junction lane entered by a link that gives way yields (m minor, = right before left,
// s stop, w all-way stop, Z zipper); a major link's, an unsignalised off one's and a
// signalised one's (its light says it) do not, nor the lanes before and after.
TEST(Builder, JunctionLanesEnteredByLinksThatGiveWayYield) {
  std::string edges, connections;
  const std::vector<std::pair<std::string, std::string>> links = {
      {"m", ""}, {"=", ""}, {"s", ""}, {"w", ""}, {"Z", ""}, {"M", ""}, {"o", ""}, {"m", "j"}};
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::string i = std::to_string(k), y = std::to_string(10.0 * k);
    edges += "<edge id=\":b" + i + "\" function=\"internal\"><lane id=\":b" + i +
             "_0\" index=\"0\" speed=\"8\" length=\"5\" shape=\"100," + y + " 105," + y +
             "\"/></edge>\n<edge id=\"in" + i + "\" from=\"a\" to=\"b\"><lane id=\"in" + i +
             "_0\" index=\"0\" speed=\"13.89\" length=\"20\" shape=\"80," + y + " 100," + y +
             "\"/></edge>\n<edge id=\"out" + i + "\" from=\"b\" to=\"c\"><lane id=\"out" + i +
             "_0\" index=\"0\" speed=\"13.89\" length=\"20\" shape=\"105," + y + " 125," + y +
             "\"/></edge>\n";
    connections +=
        "<connection from=\"in" + i + "\" to=\"out" + i +
        "\" fromLane=\"0\" toLane=\"0\" via=\":b" + i + "_0\" state=\"" + links[k].first + "\"" +
        (links[k].second.empty() ? "" : " tl=\"" + links[k].second + "\" linkIndex=\"0\"") +
        "/>\n<connection from=\":b" + i + "\" to=\"out" + i +
        "\" fromLane=\"0\" toLane=\"0\" state=\"m\"/>\n";
  }
  const LaneGraph g = build_lane_graph_from_string(net(edges + connections));
  for (std::size_t k = 0; k < links.size(); ++k) {
    const std::string i = std::to_string(k);
    const bool want = k < 5;
    EXPECT_EQ(only_piece(g, ":b" + i + "_0").yields, want) << links[k].first << links[k].second;
    EXPECT_FALSE(only_piece(g, "in" + i + "_0").yields);
    EXPECT_FALSE(only_piece(g, "out" + i + "_0").yields);
  }
}

// Change permissions -> marks (right-hand). Edge ab has an opposite edge ba; cd has none.
//
//   ba_0 <────────────────────
//   ═════════════════════════  kDoubleSolid (ab_2 inner border, opposite traffic)
//   ab_2 ────────────────────>              may change right
//   ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─  ab_1 sees kSolidDashed, ab_2 sees kDashedSolid
//   ab_1 ────────────────────>  changeLeft="emergency": passenger may not change left
//   ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─ ─  kDashed both ways
//   ab_0 ────────────────────>
//   (road edge)                 kNone
//
//   cd_1 ────────────────────>  changeRight="ignoring"      left: kNone (no opposite edge)
//   ─────────────────────────  kSolid from both sides
//   cd_0 ────────────────────>  changeLeft="bus taxi"
TEST(Builder, ChangePermissionsMapToMarks) {
  const LaneGraph g = build_lane_graph_from_string(net(R"(
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="13.89" length="20.00" shape="0,-8.0 20,-8.0"/>
    <lane id="ab_1" index="1" speed="13.89" length="20.00" shape="0,-4.8 20,-4.8" changeLeft="emergency"/>
    <lane id="ab_2" index="2" speed="13.89" length="20.00" shape="0,-1.6 20,-1.6" changeLeft="all"/>
  </edge>
  <edge id="ba" from="b" to="a">
    <lane id="ba_0" index="0" speed="13.89" length="20.00" shape="20,1.6 0,1.6"/>
  </edge>
  <edge id="cd" from="c" to="d">
    <lane id="cd_0" index="0" speed="13.89" length="20.00" shape="0,50 20,50" changeLeft="bus taxi"/>
    <lane id="cd_1" index="1" speed="13.89" length="20.00" shape="0,53.2 20,53.2" changeRight="ignoring"/>
  </edge>
)"));
  const LaneSegment& ab0 = only_piece(g, "ab_0");
  const LaneSegment& ab1 = only_piece(g, "ab_1");
  const LaneSegment& ab2 = only_piece(g, "ab_2");
  EXPECT_EQ(ab0.left, ab1.id);
  EXPECT_EQ(ab1.left, ab2.id);
  EXPECT_FALSE(ab2.left.has_value());
  EXPECT_FALSE(ab0.right.has_value());
  EXPECT_EQ(ab0.right_mark, LaneMark::kNone);
  EXPECT_EQ(ab0.left_mark, LaneMark::kDashed);
  EXPECT_EQ(ab1.right_mark, LaneMark::kDashed);
  EXPECT_EQ(ab1.left_mark, LaneMark::kSolidDashed);
  EXPECT_EQ(ab2.right_mark, LaneMark::kDashedSolid);
  EXPECT_EQ(ab2.left_mark, LaneMark::kDoubleSolid);
  EXPECT_EQ(only_piece(g, "ba_0").left_mark, LaneMark::kDoubleSolid);

  const LaneSegment& cd0 = only_piece(g, "cd_0");
  const LaneSegment& cd1 = only_piece(g, "cd_1");
  EXPECT_EQ(cd0.left_mark, LaneMark::kSolid);
  EXPECT_EQ(cd1.right_mark, LaneMark::kSolid);
  EXPECT_EQ(cd1.left_mark, LaneMark::kNone);
  expect_invariants(g);
  expect_left_is_geometric_left(g);
}

// netconvert fixtures of one road, right-hand and --lefthand (fixture three_lane_*.net.xml):
// ab (3 lanes, ab_1 changeLeft="emergency", ab_2 changeRight="emergency") and ba opposite,
// then bc (3 lanes, no opposite). SUMO index 0 is the outer lane in both; in the lefthand
// net it is the leftmost, so the graph's left neighbour of index i is index i - 1.
//
//   right-hand, heading east:           lefthand, heading east:
//     ba_0..2 <───                        ab_0 ───>   (outer, north)
//     ═══════ double solid                ab_1 ───>
//     ab_2 ───>                           ab_2 ───>
//     ─────── solid (neither may cross)   ═══════ double solid
//     ab_1 ───>                           ba_2..0 <───
//     ab_0 ───>   (outer, south)
TEST(Builder, LefthandNetMirrorsNeighboursAndMarks) {
  const LaneGraph rh = build_lane_graph(fixture("three_lane_righthand.net.xml"));
  const LaneGraph lh = build_lane_graph(fixture("three_lane_lefthand.net.xml"));
  EXPECT_FALSE(rh.lefthand());
  EXPECT_TRUE(lh.lefthand());
  for (const LaneGraph* g : {&rh, &lh}) {
    expect_invariants(*g);
    expect_left_is_geometric_left(*g);
  }
  const auto seg = [](const LaneGraph& g, const std::string& lane) -> const LaneSegment& {
    return g.segment(first(g, lane));
  };
  EXPECT_EQ(seg(rh, "ab_1").left, first(rh, "ab_2"));
  EXPECT_EQ(seg(rh, "ab_1").left_mark, LaneMark::kSolid);
  EXPECT_EQ(seg(rh, "ab_2").right_mark, LaneMark::kSolid);
  EXPECT_EQ(seg(rh, "ab_2").left_mark, LaneMark::kDoubleSolid);
  EXPECT_EQ(seg(rh, "ab_0").right_mark, LaneMark::kNone);
  EXPECT_EQ(seg(rh, "bc_2").left_mark, LaneMark::kNone);

  EXPECT_EQ(seg(lh, "ab_1").right, first(lh, "ab_2"));
  EXPECT_EQ(seg(lh, "ab_1").left, first(lh, "ab_0"));
  EXPECT_EQ(seg(lh, "ab_1").right_mark, LaneMark::kSolid);
  EXPECT_EQ(seg(lh, "ab_1").left_mark, LaneMark::kDashed);
  EXPECT_EQ(seg(lh, "ab_2").left_mark, LaneMark::kSolid);
  EXPECT_EQ(seg(lh, "ab_2").right_mark, LaneMark::kDoubleSolid);
  EXPECT_EQ(seg(lh, "ab_0").left_mark, LaneMark::kNone);
  EXPECT_EQ(seg(lh, "bc_2").right_mark, LaneMark::kNone);
  // Straight on through the junction in both.
  EXPECT_EQ(rh.segment(last(rh, "ab_0")).successors, std::vector<SegmentId>{first(rh, ":b_0_0")});
  EXPECT_EQ(lh.segment(last(lh, "ab_0")).successors, std::vector<SegmentId>{first(lh, ":b_0_0")});
}

// Fixture lane_types.net.xml (netconvert --walkingareas):
//
//   road_3 ───>  default permissions  -> kVehicle
//   road_2 ───>  allow="bus coach taxi" -> kBus
//   road_1 ───>  allow="bicycle"       -> kBike
//   road_0 ───>  allow="pedestrian"    -> skipped (sidewalk), as are walking areas
//   tracks_0 ─>  allow="rail"          -> skipped
TEST(Builder, LaneTypesAndSkippedLanes) {
  const LaneGraph g = build_lane_graph(fixture("lane_types.net.xml"));
  EXPECT_EQ(g.size(), 3u * 4u);  // 100 m lanes cut into 4 pieces of 25 m
  EXPECT_EQ(g.segment(first(g, "road_3")).type, LaneType::kVehicle);
  EXPECT_EQ(g.segment(first(g, "road_2")).type, LaneType::kBus);
  EXPECT_EQ(g.segment(first(g, "road_1")).type, LaneType::kBike);
  EXPECT_EQ(g.segment(first(g, "road_1")).width_m, 1.5);
  EXPECT_TRUE(g.pieces_of("road_0").empty());
  EXPECT_TRUE(g.pieces_of("tracks_0").empty());
  EXPECT_TRUE(g.pieces_of(":a_w0_0").empty());
  EXPECT_FALSE(g.segment(first(g, "road_1")).right.has_value());
  EXPECT_EQ(g.segment(first(g, "road_1")).right_mark, LaneMark::kNone);
  expect_invariants(g);

  LaneGraphOptions no_bikes;
  no_bikes.include_bike_lanes = false;
  const LaneGraph cars_and_buses = build_lane_graph(fixture("lane_types.net.xml"), no_bikes);
  EXPECT_TRUE(cars_and_buses.pieces_of("road_1").empty());
  EXPECT_FALSE(cars_and_buses.segment(first(cars_and_buses, "road_2")).right.has_value());
  LaneGraphOptions cars_only = no_bikes;
  cars_only.include_bus_lanes = false;
  EXPECT_EQ(build_lane_graph(fixture("lane_types.net.xml"), cars_only).size(), 4u);
}

// allow / disallow as SUMO reads them: allow wins; disallow removes from "all".
//   e_0 disallow="pedestrian" -> vehicle    e_1 disallow="all" -> skipped
//   e_2 allow="all"           -> vehicle    e_3 allow="tram"   -> skipped
//   e_4 allow="bus bicycle"   -> bus        e_5 allow="pedestrian bicycle" -> bike
TEST(Builder, AllowDisallowPermissions) {
  std::string lanes;
  const char* attrs[] = {R"(disallow="pedestrian")", R"(disallow="all")",
                         R"(allow="all")",           R"(allow="tram")",
                         R"(allow="bus bicycle")",   R"(allow="pedestrian bicycle")"};
  for (int i = 0; i < 6; ++i) {
    const std::string y = std::to_string(i * 3.2);
    lanes += "<lane id=\"e_" + std::to_string(i) + "\" index=\"" + std::to_string(i) +
             "\" speed=\"10\" length=\"10\" shape=\"0," + y + " 10," + y + "\" " + attrs[i] +
             "/>\n";
  }
  const LaneGraph g =
      build_lane_graph_from_string(net("<edge id=\"e\" from=\"a\" to=\"b\">" + lanes + "</edge>"));
  EXPECT_EQ(g.size(), 4u);
  EXPECT_EQ(only_piece(g, "e_0").type, LaneType::kVehicle);
  EXPECT_TRUE(g.pieces_of("e_1").empty());
  EXPECT_EQ(only_piece(g, "e_2").type, LaneType::kVehicle);
  EXPECT_TRUE(g.pieces_of("e_3").empty());
  EXPECT_EQ(only_piece(g, "e_4").type, LaneType::kBus);
  EXPECT_EQ(only_piece(g, "e_5").type, LaneType::kBike);
  // e_0's SUMO-left lane e_1 is skipped: no neighbour there, and e_4/e_5 pair up.
  EXPECT_FALSE(only_piece(g, "e_0").left.has_value());
  EXPECT_EQ(only_piece(g, "e_4").left, first(g, "e_5"));
  expect_invariants(g);
}

// A 100 m lane (with a bend at x = 60) next to a 90 m lane, max 30 m: both cut into 4 pieces
// (the edge's count comes from its longest lane), so neighbours pair up one to one.
//
//   long_1  ──p0──┬──p1──┬──p2──┬──p3──>   90 m, pieces of 22.5 m
//   long_0  ──p0──┼──p1──┼──p2──┼──p3──>  100 m, pieces of 25 m
TEST(Builder, LongLaneCutIntoPieces) {
  LaneGraphOptions options;
  options.max_segment_length_m = 30.0;
  options.centerline_points = 7;
  const LaneGraph g = build_lane_graph_from_string(net(R"(
  <edge id="long" from="a" to="b">
    <lane id="long_0" index="0" speed="20" length="100.00" shape="0,0 60,0 60,40"/>
    <lane id="long_1" index="1" speed="20" length="90.00" shape="0,3.2 56.8,3.2 56.8,36.4"/>
  </edge>
)"),
                                                   options);
  const auto& p = g.pieces_of("long_0");
  ASSERT_EQ(p.size(), 4u);
  ASSERT_EQ(g.pieces_of("long_1").size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const LaneSegment& s = g.segment(p[k]);
    EXPECT_EQ(s.piece, k);
    EXPECT_DOUBLE_EQ(s.length_m, 25.0);
    EXPECT_DOUBLE_EQ(s.start_m, 25.0 * k);
    EXPECT_EQ(s.centerline.size(), 7u);
    EXPECT_EQ(s.left, g.pieces_of("long_1")[k]);
    EXPECT_DOUBLE_EQ(g.segment(g.pieces_of("long_1")[k]).length_m, 22.5);
    // Points are spaced evenly by arc length.
    double arc = 0.0;
    for (std::size_t i = 1; i < s.centerline.size(); ++i) {
      arc += (s.centerline[i] - s.centerline[i - 1]).norm();
    }
    EXPECT_NEAR(arc, 25.0, k == 2 ? 1.5 : 1e-9);  // piece 2's chords cut the corner (60, 0)
    if (k + 1 < 4) {
      EXPECT_EQ(s.successors, std::vector<SegmentId>{p[k + 1]});
      EXPECT_EQ(s.centerline.back(), g.segment(p[k + 1]).centerline.front());
    } else {
      EXPECT_TRUE(s.successors.empty());
    }
  }
  EXPECT_EQ(g.segment(p[0]).centerline.front(), Point2(0, 0));
  EXPECT_EQ(g.segment(p[3]).centerline.back(), Point2(60, 40));
  EXPECT_TRUE(g.segment(p[0]).predecessors.empty());
  expect_invariants(g);
}

// Dead ends and disconnected lanes are legal:
//   ab_0 ──> bc_0 ──> (dead end)        xy_0 (alone)
TEST(Builder, DeadEndsAndDisconnectedLanesAreKept) {
  const LaneGraph g = build_lane_graph_from_string(net(R"(
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="10" length="10" shape="0,0 10,0"/>
  </edge>
  <edge id="bc" from="b" to="c">
    <lane id="bc_0" index="0" speed="10" length="10" shape="10,0 20,0"/>
  </edge>
  <edge id="xy" from="x" to="y">
    <lane id="xy_0" index="0" speed="10" length="10" shape="0,50 10,50"/>
  </edge>
  <connection from="ab" to="bc" fromLane="0" toLane="0"/>
)"));
  EXPECT_EQ(g.size(), 3u);
  EXPECT_TRUE(only_piece(g, "bc_0").successors.empty());
  EXPECT_TRUE(only_piece(g, "xy_0").successors.empty());
  EXPECT_TRUE(only_piece(g, "xy_0").predecessors.empty());
  EXPECT_EQ(only_piece(g, "ab_0").successors, std::vector<SegmentId>{first(g, "bc_0")});
  expect_invariants(g);
}

// Fixture grid3_priority.net.xml: netgenerate --grid --grid.number=3 --grid.length=100 -L 2
// --no-turnarounds -j priority (left turns wait inside the junction: internal lanes chain).
TEST(Builder, RealGridNetInvariants) {
  const LaneGraph g = build_lane_graph(fixture("grid3_priority.net.xml"));
  expect_invariants(g);
  expect_left_is_geometric_left(g);
  // :A1_2_0 (first half of a left turn) continues into :A1_8_0, then A1B1_1.
  EXPECT_EQ(g.segment(last(g, ":A1_2_0")).successors, std::vector<SegmentId>{first(g, ":A1_8_0")});
  EXPECT_EQ(g.segment(last(g, ":A1_8_0")).successors, std::vector<SegmentId>{first(g, "A1B1_1")});
  std::size_t internal = 0;
  for (const LaneSegment& s : g.segments()) {
    internal += s.is_intersection;
    if (!s.is_intersection) {
      EXPECT_FALSE(s.successors.empty()) << s.sumo_lane;  // no dead ends in this grid
    }
  }
  EXPECT_GT(internal, 0u);
}

// Missing file, malformed XML, wrong root, broken lane, nothing usable, bad options, a
// connection to a lane that does not exist: one InputError line naming file and culprit.
TEST(Builder, BadInputThrowsInputError) {
  const std::string missing = fixture("does_not_exist.net.xml");
  EXPECT_NE(message_of([&] { build_lane_graph(missing); }).find(missing), std::string::npos);

  const std::string malformed = message_of(
      [] { build_lane_graph_from_string("<net>\n<edge id='a'>\n</net>", {}, "bad.net.xml"); });
  EXPECT_NE(malformed.find("bad.net.xml"), std::string::npos) << malformed;
  EXPECT_NE(malformed.find("malformed XML at line 3"), std::string::npos) << malformed;

  EXPECT_NE(message_of([] { build_lane_graph_from_string("<routes/>"); }).find("not a SUMO"),
            std::string::npos);

  const std::string broken = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="e" from="a" to="b">
      <lane id="e_0" index="0" speed="10" length="10" shape="0,0 oops"/>
      <lane id="e_1" index="1" speed="fast" length="10" shape="0,3 10,3"/></edge>)"));
  });
  EXPECT_NE(broken.find("lane 'e_0'"), std::string::npos) << broken;
  EXPECT_NE(broken.find("shape"), std::string::npos) << broken;
  EXPECT_NE(broken.find("lane 'e_1'"), std::string::npos) << broken;  // every problem listed
  EXPECT_EQ(broken.find('\n'), std::string::npos) << broken;

  const std::string sidewalk_only = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="e" from="a" to="b">
      <lane id="e_0" index="0" allow="pedestrian" speed="10" length="10" shape="0,0 10,0"/></edge>)"));
  });
  EXPECT_NE(sidewalk_only.find("no lane that road vehicles may use"), std::string::npos);

  LaneGraphOptions bad;
  bad.centerline_points = 1;
  bad.max_segment_length_m = 0.0;
  const std::string options =
      message_of([&] { build_lane_graph(fixture("lane_types.net.xml"), bad); });
  EXPECT_NE(options.find("centerline_points"), std::string::npos) << options;
  EXPECT_NE(options.find("max_segment_length_m"), std::string::npos) << options;

  const std::string dangling = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="e" from="a" to="b">
      <lane id="e_0" index="0" speed="10" length="10" shape="0,0 10,0"/></edge>
      <connection from="e" to="f" fromLane="0" toLane="0"/>)"));
  });
  EXPECT_NE(dangling.find("unknown to lane f_0"), std::string::npos) << dangling;
}

// Issue 11.3: a lane id on two edges was accepted and the graph silently wrong; duplicate
// edge ids and two lanes with one index got misleading messages. Each names both places.
TEST(Builder, DuplicateIdsNameBothPlaces) {
  const std::string lane = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="a" from="x" to="y">
      <lane id="l_0" index="0" speed="10" length="10" shape="0,0 10,0"/></edge>
      <edge id="b" from="y" to="z">
      <lane id="l_0" index="0" speed="10" length="10" shape="10,0 20,0"/></edge>
)"),
                                 {}, "dup.net.xml");
  });
  EXPECT_NE(lane.find("dup.net.xml"), std::string::npos) << lane;
  EXPECT_NE(lane.find("lane 'l_0' of edge 'b' (line 7): duplicate lane id, first defined as "
                      "lane 'l_0' of edge 'a' (line 5)"),
            std::string::npos)
      << lane;
  const std::string edge = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="a" from="x" to="y">
      <lane id="a_0" index="0" speed="10" length="10" shape="0,0 10,0"/></edge>
      <edge id="a" from="y" to="z">
      <lane id="a_1" index="0" speed="10" length="10" shape="10,0 20,0"/></edge>
)"));
  });
  EXPECT_NE(edge.find("edge 'a' (line 6): duplicate edge id, first defined as edge 'a' (line 4)"),
            std::string::npos)
      << edge;
  const std::string index = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="a" from="x" to="y">
      <lane id="a_0" index="0" speed="10" length="10" shape="0,0 10,0"/>
      <lane id="a_1" index="0" speed="10" length="10" shape="0,3 10,3"/></edge>
)"));
  });
  EXPECT_NE(index.find("lanes 'a_0' and 'a_1' both have index 0"), std::string::npos) << index;
}

// Issue 11.8: length="1e7" on a 10 m shape built 333k segments (6.4 GB); 1e12 or a tiny
// --segment-length overflowed the piece count and cut nothing.
TEST(Builder, LengthsAreCheckedAgainstTheShapeAndPieceCountsBounded) {
  for (const char* len : {"1e7", "1e12"}) {
    const std::string m = message_of([&] {
      build_lane_graph_from_string(net(std::string(R"(<edge id="a" from="x" to="y">
      <lane id="a_0" index="0" speed="10" length=")") +
                                       len +
                                       R"(" shape="0,0 10,0"/></edge>
)"));
    });
    EXPECT_NE(m.find("lane 'a_0' of edge 'a' (line 5): length"), std::string::npos) << m;
    EXPECT_NE(m.find("does not fit its shape of 10.00 m"), std::string::npos) << m;
  }
  LaneGraphOptions tiny;
  tiny.max_segment_length_m = 1e-9;
  const std::string m = message_of([&] {
    build_lane_graph_from_string(net(R"(<edge id="a" from="x" to="y">
      <lane id="a_0" index="0" speed="10" length="10" shape="0,0 10,0"/></edge>
)"),
                                 tiny);
  });
  EXPECT_NE(m.find("edge 'a'"), std::string::npos) << m;
  EXPECT_NE(m.find("segments"), std::string::npos) << m;
}

// Fuzz finding (CI, net_xml): two short lanes 6e19 m apart overflowed the lane index's
// cell count (UBSan: float to long). The span is refused by name instead.
TEST(Builder, CoordinatesSpanningMoreThanAnyRoadNetworkAreRefused) {
  const std::string m = message_of([] {
    build_lane_graph_from_string(net(R"(<edge id="a" from="x" to="y">
      <lane id="a_0" index="0" speed="10" length="10" shape="0,0 10,0"/></edge>
<edge id="b" from="y" to="z">
      <lane id="b_0" index="0" speed="10" length="10" shape="5.9e19,0 5.9e19,10"/></edge>
)"));
  });
  EXPECT_NE(m.find("lane graph: the centerlines span"), std::string::npos) << m;
  EXPECT_NE(m.find("metres"), std::string::npos) << m;
}

TEST(Builder, ValidatorReportsEveryProblemWithLaneId) {
  LaneGraph g = build_lane_graph(fixture("three_lane_righthand.net.xml"));
  std::vector<LaneSegment> segments = g.segments();
  segments[0].successors.push_back(5);  // 5 does not list 0 as predecessor
  segments[1].width_m = -1.0;
  segments[2].centerline.pop_back();
  const auto problems = validate_lane_graph(segments, g.options());
  ASSERT_GE(problems.size(), 3u);
  EXPECT_NE(problems[0].find(segments[0].sumo_lane), std::string::npos) << problems[0];
}

}  // namespace
}  // namespace lgt::maps
