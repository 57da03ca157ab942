#include "lgt/render/snapshots.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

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
  core::ForecastScore m;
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

TEST(SnapshotSelector, MaySelectPrunesGradesThatCanNeverMakeTheCut) {
  SnapshotPolicy p;
  p.worst_k = 2;
  SnapshotSelector s(p);
  EXPECT_TRUE(s.may_select(0.1));  // room left
  s.offer(graded("a", 1.0, 4.0));
  s.offer(graded("b", 1.0, 6.0));
  EXPECT_FALSE(s.may_select(4.0));  // no worse than the mildest kept
  EXPECT_TRUE(s.may_select(4.5));
  SnapshotPolicy misses;
  misses.misses_only = true;
  SnapshotSelector m(misses);
  EXPECT_FALSE(m.may_select(2.0));  // a miss is strictly above 2 m
  EXPECT_TRUE(m.may_select(2.01));
  EXPECT_TRUE(SnapshotSelector(SnapshotPolicy{}).may_select(0.0));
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

// Issue 11.7: ids that differ only in punctuation shared one file, so pictures were lost and
// the index linked the wrong vehicle.
TEST(SnapshotWriter, IdsThatDifferInPunctuationGetTheirOwnFiles) {
  std::set<std::string> stems;
  for (const char* id : {"v#1", "v_1", "v:1", "v/1", "v+1", "v 1", "v_231", "", ".", ".."})
    EXPECT_TRUE(stems.insert(snapshot_file_stem(id)).second) << id;
  EXPECT_EQ(snapshot_file_stem("veh_0.1-x"), "veh_0.1-x");
  EXPECT_EQ(snapshot_file_stem("v/6"), "v+2F6");
  EXPECT_EQ(snapshot_file_stem("v#1"), "v+231");
  for (const auto& s : stems) EXPECT_EQ(s.find('/'), std::string::npos) << s;
}

// The background writer makes the same files as the plain one, from scenes handed over by
// another thread than the one that made it (as the run loop's worker does).
TEST(BackgroundSnapshotWriter, WritesTheSamePicturesFromAnotherThread) {
  const fs::path run = fs::temp_directory_path() / ("lgt_bg_snap_" + std::to_string(::getpid()));
  fs::remove_all(run);
  SnapshotOptions o;
  o.size_px = 160;
  const auto g = demo_graph();
  std::vector<ForecastScene> scenes;
  for (int i = 0; i < 5; ++i) {
    ForecastScene sc = demo_scene();
    sc.time_s = 12.0 + i;
    sc.metrics->miss6 = i % 2 == 1;
    scenes.push_back(sc);
  }
  SnapshotWriter plain(run / "plain", o);
  for (const auto& sc : scenes) plain.write(g, sc);
  BackgroundSnapshotWriter bg(run / "bg", o, g, /*queue_limit=*/2);
  std::thread feeder([&] {
    for (const auto& sc : scenes) bg.write(sc);
  });
  feeder.join();
  const auto done = bg.finish("bg run");
  ASSERT_EQ(done.records.size(), plain.records().size());
  EXPECT_GT(done.drawing_s, 0.0);
  EXPECT_FALSE(done.animation_written);
  for (std::size_t i = 0; i < done.records.size(); ++i) {
    EXPECT_EQ(done.records[i].file, plain.records()[i].file);
    EXPECT_EQ(read_png(run / "bg" / "snapshots" / done.records[i].file).rgba,
              read_png(run / "plain" / "snapshots" / plain.records()[i].file).rgba);
  }
  EXPECT_NE(slurp(run / "bg" / "snapshots" / "index.md").find("bg run"), std::string::npos);
  EXPECT_THROW(bg.finish("again"), Error);
  fs::remove_all(run);
}

TEST(BackgroundSnapshotWriter, DrawingErrorsReachTheCaller) {
  const fs::path run = fs::temp_directory_path() / ("lgt_bg_err_" + std::to_string(::getpid()));
  fs::remove_all(run);
  SnapshotOptions o;
  o.size_px = 64;
  const auto g = demo_graph();
  BackgroundSnapshotWriter bg(run, o, g);
  ForecastScene sc = demo_scene();
  sc.target_id = "not-here";
  bg.write(sc);
  try {
    bg.finish("x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not-here"), std::string::npos) << e.what();
  }
  o.size_px = 0;
  EXPECT_THROW(BackgroundSnapshotWriter(run, o, g), InputError);
  fs::remove_all(run);
}

TEST(BackgroundSnapshotWriter, StopsWithoutFinishAndScenesStillQueued) {
  const fs::path run = fs::temp_directory_path() / ("lgt_bg_stop_" + std::to_string(::getpid()));
  fs::remove_all(run);
  SnapshotOptions o;
  o.size_px = 128;
  const auto g = demo_graph();
  {
    BackgroundSnapshotWriter bg(run, o, g, /*queue_limit=*/100);
    ForecastScene sc = demo_scene();
    for (int i = 0; i < 50; ++i) {
      sc.time_s = 12.0 + i;
      bg.write(sc);
    }
  }  // returns without drawing all 50 and without an index
  EXPECT_FALSE(fs::exists(run / "snapshots" / "index.html"));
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
