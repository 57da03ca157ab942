#include "lgt/render/run_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lgt/maps/error.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

std::string xy(double x0, double y, int n = 60) {
  std::string s;
  for (int i = 1; i <= n; ++i) s += "," + std::to_string(x0 + i) + "," + std::to_string(y);
  return s;
}

// A two-vehicle run: "a" forecast at t0 = 1.0 and 2.0 (graded at 1.0), "b" at 1.0.
class RunFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgt_run_reader_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    put("net.net.xml", "<net/>\n");
    put("metrics.json", R"({"manifest": {"net_file": "net.net.xml"}, "overall": {}})");
    std::string hdr = "scenario_id,track_id,probability";
    for (int i = 1; i <= 60; ++i) hdr += ",x_" + std::to_string(i) + ",y_" + std::to_string(i);
    put("forecasts.csv", hdr + "\n" + "demo@1.0,a,0.7" + xy(0, 0) + "\n" + "demo@1.0,a,0.3" +
                             xy(0, 3) + "\n" + "demo@1.0,b,1.0" + xy(50, 0) + "\n" +
                             "demo@2.0,a,1.0" + xy(1, 0) + "\n");
    put("truth.csv", "scenario_id,track_id,class,maneuver" + hdr.substr(32) + "\n" +
                         "demo@1.0,a,car,keep_lane" + xy(0, 0.5) + "\n");
    put("graded.csv",
        "scenario_id,track_id,class,maneuver,min_ade6,min_fde6,miss6,brier_min_fde6,min_ade1,min_"
        "fde1,miss1,p_best\n"
        "demo@1.0,a,car,keep_lane,0.5,0.5,0,0.59,0.5,0.5,0,0.7\n");
    std::string tracks = "time_s,track_id,class,x,y,heading_rad,length_m,width_m,lane_id\n";
    for (int i = 0; i <= 20; ++i) {
      const double t = 0.1 * i;
      char row[200];
      std::snprintf(
          row, sizeof row,
          "%.1f,a,car,%.2f,0,0.0000,4.5,1.8,E0_0\n%.1f,b,truck,%.2f,0,0.0000,9,2.5,E0_1\n", t,
          -10 + t * 10, t, 40 + t * 10);
      tracks += row;
    }
    put("tracks.csv", tracks);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void put(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string error_of(const std::string& vehicle, double t) {
    try {
      load_recorded_forecast(dir_, vehicle, t);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(RunFolder, LoadsTheForecastItsTruthTracksAndMetrics) {
  const RecordedForecast r = load_recorded_forecast(dir_, "a", 1.0);
  EXPECT_EQ(r.scenario_id, "demo@1.0");
  EXPECT_EQ(r.net_file, dir_ / "net.net.xml");
  ASSERT_EQ(r.scene.modes.size(), 2u);
  EXPECT_EQ(r.scene.modes[0].size(), 60u);
  EXPECT_DOUBLE_EQ(r.scene.probabilities[1], 0.3);
  EXPECT_EQ(r.scene.truth.size(), 60u);
  ASSERT_TRUE(r.scene.metrics.has_value());
  EXPECT_DOUBLE_EQ(r.scene.metrics->brier_min_fde6, 0.59);
  EXPECT_EQ(r.scene.vehicles.size(), 2u);  // a and b at t = 1.0
  EXPECT_EQ(r.scene.history.size(), 11u);  // a from 0.0 to 1.0
  EXPECT_DOUBLE_EQ(r.scene.history.back().x(), 0.0);
}

// The fixture's tracks.csv has no blinkers column (written before it): every signal off.
// With the column, each vehicle's signals come back; a bad value is named.
TEST_F(RunFolder, BlinkersComeFromTheTracksWhenTheyHaveThem) {
  for (const auto& v : load_recorded_forecast(dir_, "a", 1.0).scene.vehicles) {
    EXPECT_EQ(v.blinkers, 0) << v.id;
  }
  const auto tracks = [&](const char* b_blinkers) {
    put("tracks.csv", std::string("time_s,track_id,class,x,y,heading_rad,length_m,width_m,lane_id,"
                                  "blinkers\n1.0,a,car,0,0,0.0,4.5,1.8,E0_0,\n1.0,b,truck,50,0,0.0,"
                                  "9,2.5,E0_1,") +
                          b_blinkers + "\n");
  };
  tracks("R");
  for (const auto& v : load_recorded_forecast(dir_, "a", 1.0).scene.vehicles) {
    EXPECT_EQ(v.blinkers, v.id == "b" ? core::kRightBlinker : 0) << v.id;
  }
  tracks("right");
  EXPECT_NE(error_of("a", 1.0).find("tracks.csv:3: blinkers 'right'"), std::string::npos)
      << error_of("a", 1.0);
}

TEST_F(RunFolder, UngradedForecastHasNoTruthNorMetrics) {
  const RecordedForecast r = load_recorded_forecast(dir_, "a", 2.0);
  EXPECT_TRUE(r.scene.truth.empty());
  EXPECT_FALSE(r.scene.metrics.has_value());
  EXPECT_EQ(r.scene.vehicles.size(), 2u);
}

TEST_F(RunFolder, UnknownVehicleNamesItAndTheVehiclesThatHaveForecasts) {
  const std::string e = error_of("zz_top", 1.0);
  EXPECT_NE(e.find("zz_top"), std::string::npos) << e;
  EXPECT_NE(e.find("a, b"), std::string::npos) << e;
}

TEST_F(RunFolder, UnknownTimeListsTheVehiclesTimes) {
  const std::string e = error_of("a", 7.5);
  EXPECT_NE(e.find("7.5"), std::string::npos) << e;
  EXPECT_NE(e.find("1.0, 2.0"), std::string::npos) << e;
}

TEST_F(RunFolder, MissingFolderOrFileIsNamed) {
  EXPECT_NE(std::string([&] {
              try {
                load_recorded_forecast(dir_ / "nope", "a", 1.0);
              } catch (const InputError& e) {
                return std::string(e.what());
              }
              return std::string();
            }())
                .find("nope"),
            std::string::npos);
  fs::remove(dir_ / "tracks.csv");
  EXPECT_NE(error_of("a", 1.0).find("tracks.csv"), std::string::npos);
}

TEST_F(RunFolder, MalformedRowsAndHeadersAreNamedByFileAndLine) {
  put("tracks.csv", "time_s,track_id,class,x,y\n0.0,a,car,1,2\n");
  EXPECT_NE(error_of("a", 1.0).find("tracks.csv:1: header column 6"), std::string::npos)
      << error_of("a", 1.0);
  put("graded.csv",
      "scenario_id,track_id,class,maneuver,min_ade6,min_fde6,miss6,brier_min_fde6,min_ade1,min_"
      "fde1,miss1,p_best\n"
      "demo@1.0,a,car,keep_lane,0.5,half,0,0.59,0.5,0.5,0,0.7\n");
  EXPECT_NE(error_of("a", 1.0).find("graded.csv:2: 'half' is not a number"), std::string::npos)
      << error_of("a", 1.0);
}

TEST_F(RunFolder, MissingNetFileIsNamed) {
  put("metrics.json", R"({"manifest": {"net_file": "/no/such/net.net.xml"}})");
  EXPECT_NE(error_of("a", 1.0).find("/no/such/net.net.xml"), std::string::npos);
}

}  // namespace
}  // namespace lgt::render
