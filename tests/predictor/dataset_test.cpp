// Dataset shards (round trip, broken files) and the sample collector.
#include "lgt/predictor/dataset.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/evaluate.h"
#include "synthetic.h"

namespace lgt::predictor {
namespace {

namespace fs = std::filesystem;

class Shards : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgt_shard_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& n) const { return (dir_ / n).string(); }
  fs::path dir_;
};

TEST_F(Shards, RoundTripIsExact) {
  std::vector<Sample> in{test::synthetic_sample(1), test::synthetic_sample(2, 3, 2, 1)};
  in[0].meta.net_file = "x.net.xml";
  in[0].meta.seed = 7;
  in[0].meta.lane_id = ":j_0_0";
  in[0].features.origin_m = {12.5, -3.25};
  in[0].features.heading_rad = 0.75;
  write_shard(path("a.lgtds"), in, FeatureOptions{}, "train");
  ShardInfo info;
  const auto out = read_shard(path("a.lgtds"), &info);
  EXPECT_EQ(info.split, "train");
  EXPECT_EQ(info.count, 2u);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i].features.agents, in[i].features.agents);
    EXPECT_EQ(out[i].features.lanes, in[i].features.lanes);
    EXPECT_EQ(out[i].features.relations, in[i].features.relations);
    EXPECT_EQ(out[i].features.lateral, in[i].features.lateral);
    EXPECT_EQ(out[i].features.lane_ids, in[i].features.lane_ids);
    EXPECT_EQ(out[i].features.num_paths, in[i].features.num_paths);
    EXPECT_EQ(out[i].features.path_points, in[i].features.path_points);
    EXPECT_EQ(out[i].features.paths, in[i].features.paths);
    EXPECT_EQ(out[i].features.path_info, in[i].features.path_info);
    EXPECT_EQ(out[i].future, in[i].future);
    EXPECT_EQ(out[i].meta.vehicle_id, in[i].meta.vehicle_id);
  }
  EXPECT_EQ(out[0].meta.lane_id, ":j_0_0");
  EXPECT_EQ(out[0].meta.seed, 7);
  EXPECT_EQ(out[0].features.origin_m, in[0].features.origin_m);
  EXPECT_EQ(out[0].features.heading_rad, 0.75);
  EXPECT_EQ(find_shards(dir_.string()), std::vector<std::string>{path("a.lgtds")});
  // The world-frame truth goes back through the sample's frame.
  const auto truth = truth_world(out[0]);
  ASSERT_EQ(truth.size(), 60u);
  EXPECT_NEAR(truth[9].x(), 12.5 + 10.0 * std::cos(0.75), 1e-4);
}

TEST_F(Shards, BrokenShardsGiveAClearInputError) {
  write_shard(path("good.lgtds"), {test::synthetic_sample(1), test::synthetic_sample(2)},
              FeatureOptions{}, "val");
  std::ifstream in(path("good.lgtds"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto bad = [&](const std::string& content, const std::string& expect) {
    std::ofstream(path("bad.lgtds"), std::ios::binary) << content;
    try {
      read_shard(path("bad.lgtds"));
      ADD_FAILURE() << "no error, expected " << expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.lgtds"), std::string::npos) << e.what();
    }
  };
  bad(bytes.substr(0, bytes.size() - 20), "truncated");
  bad(bytes.substr(0, bytes.size() / 2), "truncated");
  bad("not a shard at all", "bad magic");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x11;
  bad(flipped, "corrupted");
  std::string version = bytes;
  version[8] = 42;
  bad(version, "version");
  EXPECT_THROW(find_shards(path("nothing-here")), InputError);
}

// Shards of older versions: 7 (before the yield distance, 21 numbers per path) reads with
// no yield on the path, 6 (before the path ends and the target's length, path info 19
// numbers per path) reads with lanes that go on and the sample's length, 5 (before the traffic
// ahead, 11 numbers) also with empty bins, 4 (before the room too, 9 numbers) also with no bound, 3
// (before the turn signals too, 7 numbers) also with the signals off. Made from a current shard of
// one record: path info ends the record, so an older record is the current one less the last
// numbers of each path.
TEST_F(Shards, OlderShardsReadWithTheNewerPathInfoNeutral) {
  auto sample = test::synthetic_sample(1, 3, 2, 1);
  const int M = sample.features.num_paths;
  ASSERT_GT(M, 1);
  for (int m = 0; m < M; ++m) {
    float* info = sample.features.path_info.data() + m * kPathInfo;
    info[PathInfo::kBlinkLeft] = 1;
    info[PathInfo::kRoomLeft] = 1.5f;
    info[PathInfo::kRoomRight] = 4.5f;
    for (int k = 0; k < 2 * kAheadBins; ++k) info[PathInfo::kAheadFirst + k] = 3.0f + k;
    info[PathInfo::kEndM] = 42.0f;
    info[PathInfo::kYieldM] = 17.0f;
  }
  write_shard(path("new.lgtds"), {sample}, FeatureOptions{}, "train");
  std::ifstream in(path("new.lgtds"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const auto fnv1a = [](const std::string& d) {
    std::uint64_t h = 1469598103934665603ull;
    for (const char c : d) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    return h;
  };
  const std::size_t rec_at = 16 + u32(12), len = u32(rec_at);
  const std::string rec = bytes.substr(rec_at + 4, len);
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + rec_at + 4 + len, 8);
  ASSERT_EQ(sum, fnv1a(rec)) << "the shard layout this test assumes changed";
  const std::size_t info_at = rec.size() - std::size_t(M) * kPathInfo * sizeof(float);
  const auto older = [&](std::uint32_t version, int keep) {
    std::string old_info;
    for (int m = 0; m < M; ++m) {
      old_info +=
          rec.substr(info_at + std::size_t(m) * kPathInfo * sizeof(float), keep * sizeof(float));
    }
    const std::string old_rec = rec.substr(0, info_at) + old_info;
    std::string out = bytes.substr(0, 8);
    const std::uint32_t new_len = static_cast<std::uint32_t>(old_rec.size());
    const std::uint64_t new_sum = fnv1a(old_rec);
    out.append(reinterpret_cast<const char*>(&version), 4);
    out += bytes.substr(12, rec_at - 12);
    out.append(reinterpret_cast<const char*>(&new_len), 4);
    out += old_rec;
    out.append(reinterpret_cast<const char*>(&new_sum), 8);
    out += bytes.substr(rec_at + 4 + len + 8);
    const std::string file = path("v" + std::to_string(version) + ".lgtds");
    std::ofstream(file, std::ios::binary) << out;
    return read_shard(file);
  };
  for (const auto& [version, keep] : {std::pair<std::uint32_t, int>{7, PathInfo::kYieldM},
                                      std::pair<std::uint32_t, int>{6, PathInfo::kEndM},
                                      std::pair<std::uint32_t, int>{5, PathInfo::kAheadFirst},
                                      std::pair<std::uint32_t, int>{4, PathInfo::kRoomLeft},
                                      std::pair<std::uint32_t, int>{3, PathInfo::kBlinkLeft}}) {
    const auto out = older(version, keep);
    ASSERT_EQ(out.size(), 1u);
    ASSERT_EQ(out[0].features.path_info.size(), sample.features.path_info.size());
    for (int m = 0; m < M; ++m) {
      for (int k = 0; k < kPathInfo; ++k) {
        float want = k < keep ? sample.features.path_info[m * kPathInfo + k] : 0.0f;
        if (version < 5 && (k == PathInfo::kRoomLeft || k == PathInfo::kRoomRight)) {
          want = kUnboundedRoomM;
        }
        if (version < 6 && k >= PathInfo::kAheadFirst && k < PathInfo::kEndM &&
            (k - PathInfo::kAheadFirst) % 2 == 1) {
          want = kNoTrafficSpeedMps;  // an empty bin: no vehicle, nobody slower
        }
        if (version < 7 && k == PathInfo::kEndM) want = kNoEndM;  // lanes that go on
        if (version < 7 && k == PathInfo::kLengthM) {
          want = static_cast<float>(sample.meta.length_m);
        }
        if (k == PathInfo::kYieldM) want = 300.0f;  // no yield on the path (150 x 2 m)
        EXPECT_EQ(out[0].features.path_info[m * kPathInfo + k], want)
            << "version " << version << " path " << m << " " << k;
      }
    }
    EXPECT_EQ(out[0].features.paths, sample.features.paths);
  }
}

// The collector: one sample per vehicle per second once 6 s of future are known; a vehicle
// that leaves before that is dropped and counted.
TEST_F(Shards, LoadKeepsTheSameFractionOfEachShardEveryTimeAndCapsPerShard) {
  std::vector<Sample> a, b;
  for (unsigned i = 0; i < 200; ++i) a.push_back(test::synthetic_sample(i, 2, 2, 1));
  for (unsigned i = 200; i < 260; ++i) b.push_back(test::synthetic_sample(i, 2, 2, 1));
  write_shard(path("a.lgtds"), a, FeatureOptions{}, "train");
  write_shard(path("b.lgtds"), b, FeatureOptions{}, "train");
  ShardLoadOptions o;
  o.fraction = 0.5;
  FeatureOptions features;
  const auto half = load_shards({dir_.string()}, o, &features);
  EXPECT_GT(half.size(), 90u);  // about 130 of 260 by the per-sample draw
  EXPECT_LT(half.size(), 170u);
  const auto again = load_shards({dir_.string()}, o, nullptr);
  ASSERT_EQ(again.size(), half.size());
  for (std::size_t i = 0; i < half.size(); ++i) {
    EXPECT_EQ(again[i].meta.vehicle_id, half[i].meta.vehicle_id);
    EXPECT_TRUE(keep_sample(half[i], 0.5));
  }
  o.fraction = 1.0;
  o.per_shard = 30;  // 200 -> about 30, 60 -> about 30
  const auto capped = load_shards({dir_.string()}, o, nullptr);
  EXPECT_GT(capped.size(), 35u);
  EXPECT_LT(capped.size(), 90u);
  o.per_shard = 0;
  o.max_samples = 7;
  EXPECT_EQ(load_shards({dir_.string()}, o, nullptr).size(), 7u);
  o.fraction = 0.0;
  EXPECT_THROW(load_shards({dir_.string()}, o, nullptr), InputError);
}

TEST(Evaluate, TheManoeuvreComesFromTheTruthsLastMetre) {
  EXPECT_EQ(maneuver_of(test::synthetic_sample(1)), "straight");
  Sample left = test::synthetic_sample(1, 12, 8, 3, 10.f, true);
  EXPECT_EQ(maneuver_of(left), "turn_left");
  for (std::size_t i = 1; i < left.future.size(); i += 2) left.future[i] = -left.future[i];
  EXPECT_EQ(maneuver_of(left), "turn_right");
  EXPECT_EQ(maneuver_of(test::synthetic_sample(1, 12, 8, 3, 0.01f)), "stationary");
}

// The log score's temperature: calibrated probabilities keep T = 1, under-confident ones
// are sharpened to the grid's end, over-confident ones flattened to its other end.
TEST(Evaluate, TheTemperatureFitFindsWhereTheProbabilitiesMeanWhatTheySay) {
  // Mode 0 has p 0.75 and is the best 3 times in 4: calibrated.
  const std::vector<std::vector<double>> calibrated(4, {0.75, 0.25});
  const auto fit = fit_temperature(calibrated, {0, 0, 0, 1}, {1.0, 1.0, 1.0, 1.0});
  EXPECT_EQ(fit.samples, 4u);
  ASSERT_EQ(fit.rows.size(), 271u);
  EXPECT_NEAR(fit.rows.front().temperature, 0.30, 1e-12);
  EXPECT_NEAR(fit.rows.back().temperature, 3.00, 1e-12);
  const auto& best = fit.rows[fit.best];
  EXPECT_NEAR(best.temperature, 1.0, 1e-9);
  EXPECT_NEAR(best.nll, -(3 * std::log(0.75) + std::log(0.25)) / 4, 1e-9);
  EXPECT_NEAR(best.brier_min_fde6, 1.0 + (3 * 0.0625 + 0.5625) / 4, 1e-9);
  EXPECT_NEAR(best.top_mean_p, 0.75, 1e-9);
  EXPECT_NEAR(best.top_best_freq, 0.75, 1e-9);
  EXPECT_NEAR(best.top_ece, 0.0, 1e-9);
  // T = 0.5 squares them: 0.5625 / 0.625 = 0.9 for mode 0 (any scale given).
  const auto& half = fit.rows[20];
  EXPECT_NEAR(half.temperature, 0.5, 1e-12);
  EXPECT_NEAR(half.top_mean_p, 0.9, 1e-9);
  EXPECT_NEAR(half.nll, -(3 * std::log(0.9) + std::log(0.1)) / 4, 1e-9);
  EXPECT_NEAR(fit_temperature({{3.0, 1.0}}, {0}, {0.0}).rows[20].top_mean_p, 0.9, 1e-9);
  // Even odds, and mode 0 is always the best: sharpen as far as the grid goes.
  EXPECT_NEAR(
      fit_temperature({{0.5, 0.5}, {0.5, 0.5}}, {0, 0}, {0.0, 0.0}).rows.front().temperature, 0.30,
      1e-12);
  const auto sure = fit_temperature({{0.9, 0.1}, {0.9, 0.1}}, {0, 1}, {0.0, 0.0});
  EXPECT_NEAR(sure.rows[sure.best].temperature, 3.00, 1e-12);
  // Bad input.
  EXPECT_THROW(fit_temperature({}, {}, {}), InputError);
  EXPECT_THROW(fit_temperature(calibrated, {0, 0, 0}, {1.0, 1.0, 1.0, 1.0}), InputError);
  EXPECT_THROW(fit_temperature({{0.5, 0.5}}, {2}, {0.0}), InputError);
}

TEST(Collector, SamplesOncePerSecondWithTheFullFuture) {
  const std::string net = R"(<?xml version="1.0" encoding="UTF-8"?>
<net version="1.9">
  <location netOffset="0.00,0.00" convBoundary="0,0,400,10" projParameter="!"/>
  <edge id="ab" from="a" to="b">
    <lane id="ab_0" index="0" speed="13.89" length="400.00" shape="0,0 400,0"/>
  </edge>
</net>
)";
  const auto g = maps::build_lane_graph_from_string(net, {}, "line");
  CollectorOptions co;
  SampleCollector c(g, SampleMeta{}, co);
  // "a" drives for 12 s at 10 m/s; "b" leaves after 4 s.
  for (int k = 0; k <= 120; ++k) {
    sim::SceneSnapshot s;
    s.time_s = 0.1 * k;
    s.step = k;
    sim::VehicleState a;
    a.id = "a";
    a.center_m = {1.0 * k, 0.0};
    a.velocity_mps = {10.0, 0.0};
    a.speed_mps = 10.0;
    s.vehicles.push_back(a);
    if (k <= 40) {
      sim::VehicleState b = a;
      b.id = "b";
      b.center_m = {100.0 + 0.5 * k, 0.0};
      s.vehicles.push_back(b);
    }
    c.push(s);
  }
  const auto out = c.take_completed();
  // Ticks at 1 s .. 6 s have 6 s of future for "a" within 12 s (history >= 1 s from t = 1 s).
  ASSERT_EQ(out.size(), 6u);
  for (const auto& s : out) {
    EXPECT_EQ(s.meta.vehicle_id, "a");
    ASSERT_EQ(s.horizon_steps(), 60);
    // The future in the target frame: 1 m per step straight ahead.
    EXPECT_NEAR(s.future[0], 1.0, 1e-5);
    EXPECT_NEAR(s.future[2 * 59], 60.0, 1e-4);
    EXPECT_NEAR(s.future[2 * 59 + 1], 0.0, 1e-5);
  }
  EXPECT_EQ(out[0].meta.time_s, 1.0);
  EXPECT_EQ(out[0].features.agent(0, 49, AgentFeature::kCategory),
            1.0f);             // 11 observed steps -> category 1
  EXPECT_EQ(c.dropped(), 4u);  // "b": the samples started at 1, 2, 3 and 4 s
  EXPECT_EQ(c.pending(), 6u);  // "a" at 7 .. 12 s
}

}  // namespace
}  // namespace lgt::predictor
