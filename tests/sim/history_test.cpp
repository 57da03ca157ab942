// Per-vehicle history windows: order, capacity, departures and teleports.
#include <gtest/gtest.h>

#include "lgt/sim/snapshot.h"

namespace lgt::sim {
namespace {

SceneSnapshot at_step(int step, const std::vector<std::string>& ids) {
  SceneSnapshot s;
  s.step = step;
  s.time_s = step * 0.1;
  for (const auto& id : ids) {
    VehicleState v;
    v.id = id;
    v.center_m = {static_cast<double>(step), id == "a" ? 0.0 : 1.0};
    s.vehicles.push_back(v);
  }
  return s;
}

TEST(History, KeepsTheNewestCapacityPointsOldestFirstAcrossManyPushes) {
  History h(5);
  for (int step = 0; step < 37; ++step) {  // several compactions of the window
    h.push(at_step(step, {"a", "b"}));
    const auto a = h.of("a");
    ASSERT_EQ(a.size(), static_cast<std::size_t>(std::min(step + 1, 5)));
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_DOUBLE_EQ(a[i].center_m.x(), step - static_cast<double>(a.size() - 1 - i));
    }
    EXPECT_DOUBLE_EQ(a.back().time_s, step * 0.1);
    EXPECT_DOUBLE_EQ(h.of("b").front().center_m.y(), 1.0);
  }
}

TEST(History, DropsVehiclesThatAreGoneAndRestartsTeleportedOnes) {
  History h(50);
  for (int step = 0; step < 10; ++step) h.push(at_step(step, {"a", "b"}));
  h.push(at_step(10, {"a"}));
  EXPECT_TRUE(h.of("b").empty());
  EXPECT_EQ(h.of("a").size(), 11u);
  SceneSnapshot jump = at_step(11, {"a"});
  jump.teleported = {"a"};
  h.push(jump);
  EXPECT_TRUE(h.of("a").empty()) << "a teleport is a jump, not motion";
  h.push(at_step(12, {"a"}));
  EXPECT_EQ(h.of("a").size(), 1u);
  EXPECT_TRUE(h.of("nobody").empty());
}

TEST(History, ACapacityOfOneKeepsTheLatestPoint) {
  History h(1);
  for (int step = 0; step < 5; ++step) h.push(at_step(step, {"a"}));
  ASSERT_EQ(h.of("a").size(), 1u);
  EXPECT_DOUBLE_EQ(h.of("a")[0].center_m.x(), 4.0);
}

}  // namespace
}  // namespace lgt::sim
