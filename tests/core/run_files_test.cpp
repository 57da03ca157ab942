#include "lgt/core/run_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "lgt/core/error.h"

namespace lgt::core {
namespace {

namespace fs = std::filesystem;

class CsvFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgt_core_csv_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path put(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  // The message of the InputError `f` throws ("" when it throws none).
  template <class F>
  static std::string error_of(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST(SplitCsv, KeepsEmptyFieldsAndDropsACarriageReturn) {
  std::vector<std::string_view> f;
  split_csv("a,,b\r", f);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0], "a");
  EXPECT_EQ(f[1], "");
  EXPECT_EQ(f[2], "b");
  split_csv("", f);
  EXPECT_EQ(f.size(), 1u);
  split_csv("x,", f);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1], "");
}

TEST(CsvNumber, OnlyAWholeFiniteNumberIsANumber) {
  EXPECT_DOUBLE_EQ(csv_number("-1.5e2", "f:2"), -150.0);
  for (const char* bad : {"", "1.5x", " 1", "nan", "inf", "1e400", "0x10"}) {
    EXPECT_THROW(csv_number(bad, "f:2"), InputError) << bad;
  }
  try {
    csv_number("abc", "f.csv:7");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.csv:7: 'abc' is not a number");
  }
}

TEST(ScenarioTime, IsTheNumberAfterTheLastAt) {
  EXPECT_DOUBLE_EQ(scenario_time("default@12.3"), 12.3);
  EXPECT_DOUBLE_EQ(scenario_time("a@b@4"), 4.0);
  EXPECT_TRUE(std::isnan(scenario_time("default")));
  EXPECT_TRUE(std::isnan(scenario_time("default@12.3s")));
}

TEST(Columns, MatchTheFormatsAndTheHeaderLineJoinsThem) {
  EXPECT_EQ(graded_columns().size(), 12u);
  EXPECT_EQ(forecast_columns().size(), 3u + 120u);
  EXPECT_EQ(forecast_columns().back(), "y_60");
  EXPECT_EQ(truth_columns()[3], "maneuver");
  EXPECT_EQ(tracks_columns()[kTracksColumnsBeforeBlinkers - 1], "lane_id");
  EXPECT_EQ(tracks_columns().back(), "blinkers");
  EXPECT_EQ(csv_header_line({"a", "b"}), "a,b\n");
}

TEST(Columns, BlinkersReadBackAsWritten) {
  for (std::uint8_t b = 0; b < 4; ++b) {
    std::uint8_t back = 99;
    ASSERT_TRUE(blinkers_from_string(blinkers_to_string(b), &back)) << int(b);
    EXPECT_EQ(back, b);
  }
  EXPECT_STREQ(blinkers_to_string(kLeftBlinker), "L");
  EXPECT_STREQ(blinkers_to_string(kLeftBlinker | kRightBlinker), "LR");
  std::uint8_t out = 7;
  EXPECT_FALSE(blinkers_from_string("RL", &out));
  EXPECT_FALSE(blinkers_from_string("left", &out));
  EXPECT_EQ(out, 7);
}

TEST_F(CsvFiles, TheReaderChecksTheHeaderAndNamesFileAndLine) {
  const auto p = put("t.csv", "a,b\n1,2\n\n3,x\n");
  CsvReader in(p, {"a", "b"});
  ASSERT_TRUE(in.next());
  EXPECT_EQ(in.line_number(), 2u);
  EXPECT_DOUBLE_EQ(in.number(1), 2.0);
  ASSERT_TRUE(in.next());  // the empty line 3 is skipped
  EXPECT_EQ(in.line_number(), 4u);
  EXPECT_EQ(in.where(), p.string() + ":4");
  EXPECT_EQ(error_of([&] { in.number(1); }), p.string() + ":4: 'x' is not a number");
  EXPECT_NE(error_of([&] { in.expect_fields(3); }).find(":4: expected 3 columns, found 2"),
            std::string::npos);
  EXPECT_FALSE(in.next());

  // A missing header: the first row is not silently lost.
  EXPECT_NE(error_of([&] {
              CsvReader(put("h.csv", "1,2\n"), {"a", "b"});
            }).find("h.csv:1: header column 1 is '1', expected 'a'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              CsvReader(put("w.csv", "a,b,c\n"), {"a", "b"});
            }).find("w.csv:1: header has 3 columns, expected 2"),
            std::string::npos);
  EXPECT_EQ(error_of([&] {
              CsvReader(put("w.csv", "a,b,c\n"), {"a", "b"}, CsvReader::Header::kPrefix);
            }),
            "");
  EXPECT_NE(error_of([&] {
              CsvReader(put("n.csv", "b,c\n"), {"a"}, CsvReader::Header::kNamed);
            }).find("n.csv:1: no column 'a'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { CsvReader(put("e.csv", ""), {"a"}); }).find("e.csv: empty file"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              CsvReader(dir_ / "none.csv", {"a"}, CsvReader::Header::kExact, "no run");
            }).find("none.csv: no run"),
            std::string::npos);
}

TEST_F(CsvFiles, GradedRowsReadBackWhatTheColumnsHold) {
  const std::string header = csv_header_line(graded_columns());
  const auto p = put("graded.csv", header + "d@1.5,v1,bus,turn_left,0.5,1.25,0,1.5,2,3,1,0.4\n");
  const auto rows = read_graded_csv(p);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].scenario_id, "d@1.5");
  EXPECT_EQ(rows[0].track_id, "v1");
  EXPECT_EQ(rows[0].cls, AgentClass::kBus);
  EXPECT_EQ(rows[0].maneuver, "turn_left");
  EXPECT_DOUBLE_EQ(rows[0].t0_s, 1.5);
  EXPECT_DOUBLE_EQ(rows[0].score.min_fde6, 1.25);
  EXPECT_FALSE(rows[0].score.miss6);
  EXPECT_TRUE(rows[0].score.miss1);
  EXPECT_DOUBLE_EQ(rows[0].score.p_best, 0.4);
  EXPECT_EQ(rows[0].score.best_mode, -1);

  // Columns found by name: a later lgt may add or reorder them.
  const auto wide = put("wide.csv", "extra," + header.substr(0, header.size() - 1) +
                                        "\nz,d@2,v2,car,keep_lane,1,2,0,3,4,5,0,0.5\n");
  EXPECT_DOUBLE_EQ(read_graded_csv(wide).at(0).score.min_fde1, 5.0);

  const auto bad = [&](const std::string& row) {
    return error_of([&] { read_graded_csv(put("bad.csv", header + row + "\n")); });
  };
  EXPECT_NE(bad("d@1,v,car,keep_lane,1,2,0,3,4,5,0").find("bad.csv:2: expected 12 columns"),
            std::string::npos);
  EXPECT_NE(bad("d@1,v,car,keep_lane,1,2,2,3,4,5,0,1").find("bad.csv:2: miss6 '2' is not 0 or 1"),
            std::string::npos);
  EXPECT_NE(bad("d@1,v,lorry,keep_lane,1,2,0,3,4,5,0,1").find("unknown class 'lorry'"),
            std::string::npos);
  EXPECT_NE(bad("d,v,car,keep_lane,1,2,0,3,4,5,0,1").find("has no @<t0>"), std::string::npos);
  EXPECT_NE(bad("d@1,v,car,keep_lane,1,nan,0,3,4,5,0,1").find("'nan' is not a number"),
            std::string::npos);
}

}  // namespace
}  // namespace lgt::core
