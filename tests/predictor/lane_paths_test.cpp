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

}  // namespace
}  // namespace lgt::predictor::internal
