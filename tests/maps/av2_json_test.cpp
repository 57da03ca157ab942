// Argoverse 2 map JSON: round trip, AV2 fields, atomic write, malformed input.
#include "lgt/maps/av2_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "test_nets.h"

namespace lgt::maps {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::fixture;

// A fresh directory per test under the system temp dir.
class Av2Json : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("lgt_av2_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
         "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expect_same_graph(const LaneGraph& a, const LaneGraph& b) {
  EXPECT_EQ(a.options(), b.options());
  EXPECT_EQ(a.lefthand(), b.lefthand());
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.segments()[i], b.segments()[i]) << a.segments()[i].sumo_lane;
  }
  EXPECT_EQ(a.junction_areas(), b.junction_areas());  // as AV2 drivable areas
}

std::string message_of(const std::string& text) {
  try {
    from_av2_json(text, "map.json");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

TEST_F(Av2Json, WriteThenReadGivesTheIdenticalGraph) {
  LaneGraphOptions odd;
  odd.max_segment_length_m = 17.3;
  odd.centerline_points = 9;
  odd.spd_cap = 5;
  for (const auto& [net, options] :
       std::vector<std::pair<std::string, LaneGraphOptions>>{{"grid3_priority.net.xml", {}},
                                                             {"three_lane_lefthand.net.xml", odd},
                                                             {"lane_types.net.xml", {}}}) {
    const LaneGraph g = build_lane_graph(fixture(net), options);
    // grid3's 9 junctions have outlines (its 6 internal junctions none); lane_types' dead
    // ends are 2-point lines, no area.
    if (net == "grid3_priority.net.xml") {
      EXPECT_EQ(g.junction_areas().size(), 9u);
    }
    if (net == "lane_types.net.xml") {
      EXPECT_TRUE(g.junction_areas().empty());
    }
    write_av2_json(g, path("lanes.json"));
    expect_same_graph(g, read_av2_json(path("lanes.json")));
  }
}

TEST_F(Av2Json, Av2FieldsBoundariesAndMarks) {
  const LaneGraph g = build_lane_graph(fixture("three_lane_righthand.net.xml"));
  const json doc = json::parse(to_av2_json(g));
  const json& lanes = doc.at("lane_segments");
  ASSERT_EQ(lanes.size(), g.size());
  for (const LaneSegment& s : g.segments()) {
    const json& j = lanes.at(std::to_string(s.id));
    EXPECT_EQ(j.at("id"), s.id);
    EXPECT_EQ(j.at("lane_type"), "VEHICLE");
    EXPECT_EQ(j.at("is_intersection"), s.is_intersection);
    EXPECT_EQ(j.at("centerline").size(), s.centerline.size());
    EXPECT_EQ(j.at("left_neighbor_id").is_null(), !s.left.has_value());
    // A shared border has one AV2 name, whichever side it is read from.
    if (s.left) {
      EXPECT_EQ(j.at("left_lane_mark_type"),
                lanes.at(std::to_string(*s.left)).at("right_lane_mark_type"));
    }
    // All lanes of this net run along x (east or west): the boundaries are +-width/2 in y,
    // the left one on the driver's left.
    const double heading_sign = s.centerline.back().x() > s.centerline.front().x() ? 1.0 : -1.0;
    for (std::size_t k = 0; k < s.centerline.size(); ++k) {
      if (s.is_intersection) break;
      EXPECT_NEAR(j.at("left_lane_boundary")[k].at("y").get<double>(),
                  s.centerline[k].y() + heading_sign * s.width_m / 2, 1e-9);
      EXPECT_NEAR(j.at("right_lane_boundary")[k].at("y").get<double>(),
                  s.centerline[k].y() - heading_sign * s.width_m / 2, 1e-9);
      EXPECT_EQ(j.at("centerline")[k].at("z"), 0.0);
    }
  }
  const LaneSegment& ab2 = g.segment(g.pieces_of("ab_2")[0]);
  EXPECT_EQ(lanes.at(std::to_string(ab2.id)).at("left_lane_mark_type"), "DOUBLE_SOLID_YELLOW");
  EXPECT_EQ(lanes.at(std::to_string(ab2.id)).at("right_lane_mark_type"), "SOLID_WHITE");
  const LaneSegment& ab0 = g.segment(g.pieces_of("ab_0")[0]);
  EXPECT_EQ(lanes.at(std::to_string(ab0.id)).at("left_lane_mark_type"), "DASHED_WHITE");
  EXPECT_EQ(lanes.at(std::to_string(ab0.id)).at("right_lane_mark_type"), "NONE");
  EXPECT_EQ(doc.at("lgt").at("options").at("centerline_points"), 10);

  // One-way borders: left boundary of a lane that may cross (dashed on its side, the right
  // part of the paint) reads SOLID_DASH left to right.
  const LaneGraph types = build_lane_graph(fixture("lane_types.net.xml"));
  const json tj = json::parse(to_av2_json(types));
  EXPECT_EQ(tj.at("lane_segments").at(std::to_string(types.pieces_of("road_1")[0])).at("lane_type"),
            "BIKE");
  EXPECT_EQ(tj.at("lane_segments").at(std::to_string(types.pieces_of("road_2")[0])).at("lane_type"),
            "BUS");
}

TEST_F(Av2Json, AtomicWriteLeavesNoTemporaryFiles) {
  const LaneGraph g = build_lane_graph(fixture("lane_types.net.xml"));
  { std::ofstream(path("lanes.json")) << "old content"; }
  write_av2_json(g, path("lanes.json"));
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "lanes.json");
  }
  EXPECT_EQ(files, 1u);
  expect_same_graph(g, read_av2_json(path("lanes.json")));
  EXPECT_THROW(write_av2_json(g, path("no/such/dir/lanes.json")), InputError);
}

TEST_F(Av2Json, MalformedFilesThrowInputErrorNamingFileAndId) {
  EXPECT_THROW(read_av2_json(path("missing.json")), InputError);
  EXPECT_NE(message_of("{\"lane_segments\": [").find("map.json: malformed JSON"),
            std::string::npos);
  EXPECT_NE(message_of("{}").find("missing key 'lgt'"), std::string::npos);
  // Found by fuzz_av2_json: a number beyond double made nlohmann throw out_of_range, which
  // escaped as an internal error.
  const std::string huge = message_of("{\"lane_segments\": {\"0\": {\"id\": 1e99999}}}");
  EXPECT_NE(huge.find("map.json: malformed JSON: number overflow"), std::string::npos) << huge;

  const LaneGraph g = build_lane_graph(fixture("three_lane_righthand.net.xml"));
  const json good = json::parse(to_av2_json(g));

  json no_centerline = good;
  no_centerline["lane_segments"]["3"].erase("centerline");
  const std::string a = message_of(no_centerline.dump());
  EXPECT_NE(a.find("map.json: lane segment 3: missing key 'centerline'"), std::string::npos) << a;

  json bad_mark = good;
  bad_mark["lane_segments"]["4"]["left_lane_mark_type"] = "ZIGZAG";
  const std::string b = message_of(bad_mark.dump());
  EXPECT_NE(b.find("lane segment 4: unknown left_lane_mark_type 'ZIGZAG'"), std::string::npos) << b;

  json bad_type = good;
  bad_type["lane_segments"]["2"]["successors"] = "none";
  EXPECT_NE(message_of(bad_type.dump()).find("lane segment 2"), std::string::npos);

  json asymmetric = good;
  asymmetric["lane_segments"]["0"]["successors"].push_back(5);
  const std::string c = message_of(asymmetric.dump());
  EXPECT_NE(c.find("segment 0 (lane '" + g.segment(0).sumo_lane), std::string::npos) << c;

  json bad_id = good;
  bad_id["lane_segments"]["1"]["id"] = 77;
  EXPECT_NE(message_of(bad_id.dump()).find("lane segment 1"), std::string::npos);
}

}  // namespace
}  // namespace lgt::maps
