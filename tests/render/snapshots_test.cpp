#include "lgt/render/snapshots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "lgt/maps/error.h"
#include "lgt/render/demo.h"
#include "lgt/render/png.h"

namespace lgt::render {
namespace {

namespace fs = std::filesystem;

ForecastScene graded(const std::string& id, double t0, double fde) {
  ForecastScene s;
  s.target_id = id;
  s.time_s = t0;
  ForecastMetrics m;
  m.min_fde6 = fde;
  m.miss6 = fde > 2.0;
  s.metrics = m;
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SnapshotSelector, VehicleAndMissesOnly) {
  SnapshotPolicy p;
  p.vehicle_id = "v1";
  p.misses_only = true;
  SnapshotSelector s(p);
  EXPECT_FALSE(s.wants("v2", 1.0));
  EXPECT_TRUE(s.wants("v1", 1.0));
  EXPECT_TRUE(s.offer(graded("v1", 1.0, 1.0)).empty());   // a hit
  EXPECT_EQ(s.offer(graded("v1", 1.0, 3.0)).size(), 1u);  // a miss
  EXPECT_TRUE(s.offer(graded("v2", 1.0, 9.0)).empty());   // someone else
  ForecastScene ungraded = graded("v1", 2.0, 9.0);
  ungraded.metrics.reset();
  EXPECT_TRUE(s.offer(ungraded).empty());
}

TEST(SnapshotSelector, EveryNSecondsTakesTheFirstTickAtOrAfterEachMultiple) {
  SnapshotPolicy p;
  p.every_s = 5.0;
  SnapshotSelector s(p);
  std::vector<double> chosen;
  for (double t : {0.0, 0.0, 1.5, 3.0, 4.5, 6.0, 6.0, 7.5, 9.0, 10.5, 12.0}) {
    if (!s.offer(graded("v", t, 1.0)).empty()) chosen.push_back(t);
  }
  EXPECT_EQ(chosen, (std::vector<double>{0.0, 0.0, 6.0, 6.0, 10.5}));
}

TEST(SnapshotSelector, WorstKByMinFde) {
  SnapshotPolicy p;
  p.worst_k = 2;
  SnapshotSelector s(p);
  for (double fde : {1.0, 5.0, 0.5, 7.0, 3.0})
    EXPECT_TRUE(s.offer(graded("v" + std::to_string(fde), 1.0, fde)).empty());
  const auto worst = s.finish();
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_DOUBLE_EQ(worst[0].metrics->min_fde6, 7.0);
  EXPECT_DOUBLE_EQ(worst[1].metrics->min_fde6, 5.0);
}

TEST(SnapshotSelector, ToMetricsCopiesTheScoreFields) {
  struct Score {
    double min_ade6 = 1, min_fde6 = 2, brier_min_fde6 = 3;
    bool miss6 = true;
    double min_ade1 = 4, min_fde1 = 5;
    bool miss1 = false;
  };
  const ForecastMetrics m = to_metrics(Score{});
  EXPECT_EQ(m.min_fde6, 2);
  EXPECT_EQ(m.brier_min_fde6, 3);
  EXPECT_TRUE(m.miss6);
  EXPECT_EQ(m.min_fde1, 5);
  EXPECT_FALSE(m.miss1);
}

TEST(SnapshotWriter, WritesPicturesAndBothIndexes) {
  const fs::path run = fs::temp_directory_path() / ("lgt_snapshots_" + std::to_string(::getpid()));
  fs::remove_all(run);
  SnapshotOptions o;
  o.size_px = 160;
  SnapshotWriter w(run, o);
  const auto g = demo_graph();
  ForecastScene sc = demo_scene();
  const fs::path a = w.write(g, sc);
  EXPECT_EQ(a, run / "snapshots" / "veh0_12.0.png");
  sc.time_s = 13.0;
  sc.metrics->miss6 = true;
  w.write(g, sc);
  w.write_index("test run");
  EXPECT_EQ(read_png(a).width, 160);
  const std::string html = slurp(run / "snapshots" / "index.html");
  const std::string md = slurp(run / "snapshots" / "index.md");
  EXPECT_NE(html.find("veh0_13.0.png"), std::string::npos);
  EXPECT_NE(html.find("miss"), std::string::npos);
  EXPECT_NE(md.find("| [veh0\\_12.0.png](veh0_12.0.png) | veh0 | 12.0 | 0.62 | 1.15 | hit |"),
            std::string::npos)
      << md;
  sc.target_id = "not-here";
  EXPECT_THROW(w.write(g, sc), InputError);
  fs::remove_all(run);
}

TEST(Animation, EncodesGifAndMp4WithFfmpeg) {
  const fs::path run = fs::temp_directory_path() / ("lgt_anim_" + std::to_string(::getpid()));
  fs::remove_all(run);
  SnapshotOptions o;
  o.size_px = 96;
  SnapshotWriter w(run, o);
  const auto g = demo_graph();
  ForecastScene sc = demo_scene();
  for (int i = 0; i < 3; ++i) {
    sc.time_s = 12.0 + i;
    w.write(g, sc);
  }
  AnimationOptions missing;
  missing.ffmpeg = "lgt-no-such-ffmpeg";
  EXPECT_THROW(encode_animation({w.folder() / "veh0_12.0.png"}, run / "x.gif", missing), Error);
  EXPECT_THROW(encode_animation({}, run / "x.gif"), InputError);
  EXPECT_THROW(encode_animation({w.folder() / "veh0_12.0.png"}, run / "x.avi"), InputError);
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ffmpeg not installed";
  EXPECT_TRUE(w.write_animation("veh0", run / "veh0.gif"));
  EXPECT_TRUE(w.write_animation("veh0", run / "veh0.mp4"));
  EXPECT_FALSE(w.write_animation("nobody", run / "nobody.gif"));
  EXPECT_GT(fs::file_size(run / "veh0.gif"), 100u);
  EXPECT_GT(fs::file_size(run / "veh0.mp4"), 100u);
  fs::remove_all(run);
}

}  // namespace
}  // namespace lgt::render
