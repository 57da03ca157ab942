// The branches of the lane graph that the lane baseline and the LGT candidate paths start
// from (predictor/src/lane_paths.cpp).
#include "lane_paths.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace lgt::predictor::internal {
namespace {

using Eigen::Vector2d;

// A root piece whose end forks three ways: x (one long road), y (forks in two) and z (forks
// in four, each of which forks in four again), every piece 50 m but the last ones (200 m).
//
//   root -+- x                          leaf probability 1/3
//         +- y -+- y0, y1               1/6 each
//         +- z -+- z0 .. z3 -+- 4 each  1/48 each
maps::LaneGraph city_blocks() {
  std::vector<maps::LaneSegment> s;
  const auto add = [&](const std::string& lane, double length, int parent) {
    maps::LaneSegment p;
    p.id = static_cast<maps::SegmentId>(s.size());
    p.sumo_lane = lane;
    p.length_m = length;
    p.speed_limit_mps = 13.9;
    const double y = 10.0 * static_cast<double>(s.size());
    p.centerline = {Vector2d(0.0, y), Vector2d(length, y)};
    if (parent >= 0) {
      p.predecessors = {static_cast<maps::SegmentId>(parent)};
      s[static_cast<std::size_t>(parent)].successors.push_back(p.id);
    }
    s.push_back(p);
    return static_cast<int>(p.id);
  };
  const int root = add("root_0", 50.0, -1);
  add("x_0", 200.0, root);
  const int y = add("y_0", 50.0, root);
  add("y0_0", 200.0, y);
  add("y1_0", 200.0, y);
  const int z = add("z_0", 50.0, root);
  for (int i = 0; i < 4; ++i) {
    const int zi = add("z" + std::to_string(i) + "_0", 50.0, z);
    for (int j = 0; j < 4; ++j) add("z" + std::to_string(i) + std::to_string(j) + "_0", 200.0, zi);
  }
  return maps::LaneGraph(s, {}, false);
}

std::string exit_of(const maps::LaneGraph& g, const Branch& b) {
  return b.segments.size() < 2 ? "" : g.segment(b.segments[1]).sumo_lane;
}

TEST(LanePaths, EveryWayOutOfTheFirstForkComesBeforeASecondVariantOfAny) {
  const maps::LaneGraph g = city_blocks();
  // Ranked by probability alone the three kept would be x, y0 and y1: the road with the
  // most forks behind it (z) would never be a candidate, however likely its first piece.
  const auto three = enumerate_branches(g, 0, 160.0, 3);
  ASSERT_EQ(three.size(), 3u);
  std::set<std::string> exits;
  for (const auto& b : three) exits.insert(exit_of(g, b));
  EXPECT_EQ(exits, (std::set<std::string>{"x_0", "y_0", "z_0"}));
  EXPECT_EQ(exit_of(g, three.front()), "x_0");  // the most probable first
  EXPECT_DOUBLE_EQ(three.front().probability, 1.0 / 3.0);
  // The fourth is y's other way (it parts from the kept ones one fork later than any z).
  const auto four = enumerate_branches(g, 0, 160.0, 4);
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(exit_of(g, four[3]), "y_0");
  // All of them when there is room: 1 + 2 + 16 leaves, probabilities summing to 1.
  const auto all = enumerate_branches(g, 0, 160.0, 100);
  ASSERT_EQ(all.size(), 19u);
  double total = 0.0;
  for (const auto& b : all) total += b.probability;
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(LanePaths, ABranchEndsOnceItIsLongEnough) {
  const maps::LaneGraph g = city_blocks();
  // 100 m are covered by root + its exit: three branches of two pieces, no deeper forks.
  const auto b = enumerate_branches(g, 0, 100.0, 10);
  ASSERT_EQ(b.size(), 3u);
  for (const auto& x : b) EXPECT_EQ(x.segments.size(), 2u);
  EXPECT_TRUE(enumerate_branches(g, 0, 100.0, 0).empty());
}

// A lane piece of 3.2 m and 13.9 m/s along `line`, its length measured, unlinked.
maps::LaneSegment lane_piece(int id, const char* lane, std::vector<Vector2d> line) {
  maps::LaneSegment p;
  p.id = id;
  p.sumo_lane = lane;
  p.centerline = std::move(line);
  for (std::size_t i = 1; i < p.centerline.size(); ++i) {
    p.length_m += (p.centerline[i] - p.centerline[i - 1]).norm();
  }
  p.width_m = 3.2;
  p.speed_limit_mps = 13.9;
  return p;
}

// A left turn: `in` east along y = 0 to x = 50, the junction piece `:j` a quarter circle of
// radius 10 about (50, 10), `out` north along x = 60; `:k` comes into `out` from the east
// (a right turn from x = 70), the other way onto the same lane.
maps::LaneGraph left_turn() {
  std::vector<maps::LaneSegment> s(4);
  const auto piece = [&](int id, const char* lane, std::vector<Vector2d> line) {
    s[static_cast<std::size_t>(id)] = lane_piece(id, lane, std::move(line));
  };
  std::vector<Vector2d> arc, arc_k;
  for (int i = 0; i <= 9; ++i) {
    const double a = -M_PI / 2 + (M_PI / 2) * i / 9.0;
    arc.emplace_back(50.0 + 10.0 * std::cos(a), 10.0 + 10.0 * std::sin(a));
    arc_k.emplace_back(70.0 - 10.0 * std::cos(a), 10.0 + 10.0 * std::sin(a));
  }
  piece(0, "in_0", {Vector2d(0, 0), Vector2d(50, 0)});
  piece(1, ":j_0", arc);
  piece(2, "out_0", {Vector2d(60, 10), Vector2d(60, 110)});
  piece(3, ":k_0", arc_k);
  s[0].successors = {1};
  s[1].predecessors = {0};
  s[1].successors = {2};
  s[3].successors = {2};
  s[2].predecessors = {3, 1};
  return maps::LaneGraph(s, {}, false);
}

TEST(LanePaths, ACentreBehindItsLaneStartLiesOnThePiecesItCameFrom) {
  const auto g = left_turn();
  // A 16.5 m articulated truck whose front is 0.25 m into `out`: its centre 8 m back along
  // the curve.
  const double a = -M_PI / 2 + (M_PI / 2) * (1.0 - 8.0 / (10.0 * M_PI / 2));
  const Vector2d centre(50.0 + 10.0 * std::cos(a), 10.0 + 10.0 * std::sin(a));
  const auto behind = pieces_behind(g, 2, 8.0, centre);
  ASSERT_EQ(behind.size(), 1u);
  EXPECT_EQ(behind[0], 1);  // :j, the turn it is on, not :k
  // Further back than the curve is long: the lane before it too, upstream first.
  EXPECT_EQ(pieces_behind(g, 2, 20.0, centre), (std::vector<maps::SegmentId>{0, 1}));
  EXPECT_TRUE(pieces_behind(g, 2, 0.0, centre).empty());            // the centre on its own lane
  EXPECT_TRUE(pieces_behind(g, 2, 8.0, Vector2d(20, 60)).empty());  // on neither turn
  // The path from the curve passes under the centre; `out` alone, extended straight back,
  // misses it by 10 m x (1 - cos 0.8) = 3 m.
  const auto gap = [&](std::vector<maps::SegmentId> segments) {
    const Polyline line = branch_line(g, Branch{std::move(segments), 0.0, 1.0}).line;
    return (line.at(line.project(centre)) - centre).norm();
  };
  EXPECT_LT(gap({1, 2}), 0.3);
  EXPECT_GT(gap({2}), 2.5);
}

// A dead-end loop: `own` east along y = 0 for 100 m, a U-turn onto `back` (west along
// y = 6.4), a U-turn at its far end onto `again`, east along y = 0.05 (a return leg over the
// vehicle's own lane, 5 cm to the left of it), which ends. Every piece 3.2 m wide.
maps::LaneGraph dead_end_loop() {
  std::vector<maps::LaneSegment> s(5);
  const auto piece = [&](int id, const char* lane, std::vector<Vector2d> line) {
    auto& p = s[static_cast<std::size_t>(id)];
    p = lane_piece(id, lane, std::move(line));
    if (id > 0) {
      p.predecessors = {id - 1};
      s[static_cast<std::size_t>(id - 1)].successors = {id};
    }
  };
  std::vector<Vector2d> east_turn, west_turn;
  for (int i = 0; i <= 9; ++i) {
    const double a = -M_PI / 2 + M_PI * i / 9.0;
    east_turn.emplace_back(100.0 + 3.2 * std::cos(a), 3.2 + 3.2 * std::sin(a));
    west_turn.emplace_back(-3.175 * std::cos(a), 3.225 - 3.175 * std::sin(a));
  }
  piece(0, "own_0", {Vector2d(0, 0), Vector2d(100, 0)});
  piece(1, ":east_0", east_turn);
  piece(2, "back_0", {Vector2d(100, 6.4), Vector2d(0, 6.4)});
  piece(3, ":west_0", west_turn);
  piece(4, "again_0", {Vector2d(0, 0.05), Vector2d(100, 0.05)});
  return maps::LaneGraph(s, {}, false);
}

TEST(LanePaths, AVehicleProjectsOntoItsOwnPieceNotWhereTheBranchComesBackOverIt) {
  const auto g = dead_end_loop();
  const BranchLine bl = branch_line(g, Branch{{0, 1, 2, 3, 4}, 0.0, 1.0});
  const Vector2d centre(40.0, 0.1);
  // The whole line's nearest point is on the return leg, some 250 m on: a path from there
  // has a few metres of lane left before it runs straight on past the dead end.
  EXPECT_GT(bl.line.project(centre), 200.0);
  const double s0 = bl.project_up_to(centre, 0);
  EXPECT_NEAR(s0, 40.0, 0.5);
  EXPECT_LT((bl.line.at(s0) - centre).norm(), 0.15);
  // Past the end of the piece it stops there; the last piece searches the whole line.
  EXPECT_NEAR(bl.project_up_to(Vector2d(150.0, 0.0), 0), bl.segment_start_m[1], 1e-9);
  EXPECT_GT(bl.project_up_to(centre, 4), 200.0);
}

}  // namespace
}  // namespace lgt::predictor::internal
