// Real training runs on tiny data: the loss must fall far (the model can learn), resume
// continues where a run stopped, and the time budget stops a run cleanly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <filesystem>

#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/predictor/dataset.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/train.h"
#include "lgt/sim/plausibility.h"
#include "lgt/sim/session.h"
#include "synthetic.h"

namespace lgt::predictor {
namespace {

namespace fs = std::filesystem;

std::vector<Sample> tiny_set() {
  std::vector<Sample> out;
  for (unsigned i = 0; i < 8; ++i) {
    out.push_back(test::synthetic_sample(100 + i, 6, 4, 2, 6.f + 1.5f * i, i % 2 == 1));
  }
  return out;
}

TrainOptions tiny_options(const std::string& ckpt) {
  TrainOptions o;
  o.checkpoint = ckpt;
  o.batch_size = 8;
  o.epochs = 150;
  o.lr = 2e-3;
  o.lr_final = 5e-4;
  o.lr_decay_at = 0.8;
  o.model.d_model = 32;
  o.log_every = 0;
  o.log = [](const std::string&) {};
  return o;
}

class Training : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lgt_train_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(Training, OverfitsATinyDataset) {
  const auto data = tiny_set();
  auto o = tiny_options((dir_ / "tiny.pt").string());
  const auto r = train_lgt(o, data, data);
  ASSERT_EQ(r.epochs_done, 150);
  const auto& first = r.history.front();
  const auto& last = r.history.back();
  // Where the loss ends is the data's, where it starts is the initialisation's: two inits
  // (the model with and without the turn-signal inputs, which shifts every later draw)
  // measured 7.76 -> 1.03 and 3.69 -> 1.05. So the end is held to a level, and the fall to
  // a factor every init clears (the lane decoder's confidence term is a cross-entropy over
  // 24 candidates, which 150 epochs do not take to zero).
  EXPECT_LT(last.train_loss, 1.5) << "loss " << first.train_loss << " -> " << last.train_loss;
  EXPECT_LT(last.train_loss, 0.5 * first.train_loss)
      << "loss " << first.train_loss << " -> " << last.train_loss;
  EXPECT_LT(last.val_min_fde6, 1.0) << "minFDE6 on the training samples themselves";
  EXPECT_GT(r.samples_per_s, 0.0);
  // The checkpoint predicts what the run measured.
  LgtForecaster fc(o.checkpoint);
  const auto f = fc.forecast({&data[1].features});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].modes.size(), 6u);
}

TEST_F(Training, ResumeContinuesAndTheBudgetStops) {
  const auto data = tiny_set();
  auto o = tiny_options((dir_ / "resume.pt").string());
  o.epochs = 3;
  const auto a = train_lgt(o, data, data);
  EXPECT_EQ(a.epochs_done, 3);
  o.epochs = 5;
  o.resume = true;
  const auto b = train_lgt(o, data, data);
  EXPECT_EQ(b.epochs_done, 5);
  ASSERT_EQ(b.history.size(), 5u);
  EXPECT_DOUBLE_EQ(b.history[2].train_loss, a.history[2].train_loss);
  EXPECT_GT(b.elapsed_s, a.elapsed_s);
  // A budget already used up: no further epoch, a clean return. (Half of what was used:
  // b.elapsed_s / 60 * 60 can round to just above b.elapsed_s, a budget with room left.)
  o.epochs = 50;
  o.max_minutes = 0.5 * b.elapsed_s / 60.0;
  const auto c = train_lgt(o, data, data);
  EXPECT_EQ(c.epochs_done, 5);
  EXPECT_TRUE(c.stopped_by_time);
  // Resuming from a file that is not a checkpoint is an input error.
  o.checkpoint = (dir_ / "none.pt").string();
  EXPECT_THROW(train_lgt(o, data, data), InputError);
}

TEST_F(Training, InitStartsFromTheWeightsWithAFreshClock) {
  const auto data = tiny_set();
  auto o = tiny_options((dir_ / "base.pt").string());
  o.epochs = 20;
  const auto base = train_lgt(o, data, data);
  // A calibrated base: the fine-tune's new weights start uncalibrated again.
  write_checkpoint_with_temperature(o.checkpoint, o.checkpoint, 0.8);
  auto f = tiny_options((dir_ / "tuned.pt").string());
  f.init = o.checkpoint;
  f.epochs = 1;
  f.model.d_model = 64;  // ignored: the model options come from the checkpoint
  const auto tuned = train_lgt(f, data, data);
  EXPECT_EQ(tuned.epochs_done, 1);
  ASSERT_EQ(tuned.history.size(), 1u);
  // Its first epoch starts where the base run ended, far below a fresh first epoch.
  EXPECT_LT(tuned.history[0].train_loss, 0.7 * base.history[0].train_loss)
      << base.history[0].train_loss << " -> " << tuned.history[0].train_loss;
  EXPECT_EQ(LgtForecaster(f.checkpoint).model_options().d_model, 32);
  EXPECT_DOUBLE_EQ(LgtForecaster(f.checkpoint).model_options().mode_temperature, 1.0);
  // 0 epochs: the checkpoint as --init makes it, untrained: the base's modes exactly.
  auto z = tiny_options((dir_ / "zero.pt").string());
  z.init = o.checkpoint;
  z.epochs = 0;
  EXPECT_EQ(train_lgt(z, data, data).epochs_done, 0);
  const auto fb = LgtForecaster(o.checkpoint).forecast({&data[0].features});
  const auto fz = LgtForecaster(z.checkpoint).forecast({&data[0].features});
  EXPECT_EQ(fz[0].modes, fb[0].modes);
  EXPECT_DOUBLE_EQ(LgtForecaster(z.checkpoint).model_options().mode_temperature, 1.0);
  z.init.clear();  // nothing to write without --init
  EXPECT_THROW(train_lgt(z, data, data), InputError);
  f.resume = true;  // both at once: which one would be meant?
  EXPECT_THROW(train_lgt(f, data, data), InputError);
  f.resume = false;
  f.init = (dir_ / "none.pt").string();
  EXPECT_THROW(train_lgt(f, data, data), InputError);
}

// A fine-tune that adds an input (`init` "on") to a checkpoint without it: the tuned
// checkpoint reads it; taking it away again ("off") is refused.
void expect_init_adds_but_cannot_remove(const fs::path& dir, const std::vector<Sample>& data,
                                        bool LgtModelOptions::*input,
                                        std::string TrainOptions::*init) {
  auto o = tiny_options((dir / "base.pt").string());
  o.model.*input = false;
  o.epochs = 1;
  train_lgt(o, data, data);
  EXPECT_FALSE(LgtForecaster(o.checkpoint).model_options().*input);
  auto f = tiny_options((dir / "tuned.pt").string());
  f.init = o.checkpoint;
  f.epochs = 1;
  f.*init = "on";
  EXPECT_EQ(train_lgt(f, data, data).epochs_done, 1);
  EXPECT_TRUE(LgtForecaster(f.checkpoint).model_options().*input);
  auto g = tiny_options((dir / "again.pt").string());
  g.init = f.checkpoint;
  g.*init = "off";
  EXPECT_THROW(train_lgt(g, data, data), InputError);
}

TEST_F(Training, InitCanAddTheTrafficAheadButNotTakeItAway) {
  expect_init_adds_but_cannot_remove(dir_, tiny_set(), &LgtModelOptions::traffic_ahead,
                                     &TrainOptions::init_traffic_ahead);
}

TEST_F(Training, InitCanAddTheJunctionPriorityButNotTakeItAway) {
  expect_init_adds_but_cannot_remove(dir_, tiny_set(), &LgtModelOptions::junction_priority,
                                     &TrainOptions::init_junction_priority);
}

TEST_F(Training, InitCanAddRuleProfilesOnce) {
  const auto data = tiny_set();
  auto o = tiny_options((dir_ / "base.pt").string());
  o.epochs = 1;
  train_lgt(o, data, data);
  EXPECT_EQ(LgtForecaster(o.checkpoint).model_options().rule_profiles, 0);
  auto f = tiny_options((dir_ / "tuned.pt").string());
  f.init = o.checkpoint;
  f.epochs = 2;
  f.init_rule_profiles = 3;
  EXPECT_EQ(train_lgt(f, data, data).epochs_done, 2);
  EXPECT_EQ(LgtForecaster(f.checkpoint).model_options().rule_profiles, 3);
  auto g = tiny_options((dir_ / "again.pt").string());
  g.init = f.checkpoint;
  g.init_rule_profiles = 2;  // it has 3 already
  EXPECT_THROW(train_lgt(g, data, data), InputError);
  // The rule's leader trend (on by default): switched off and on again with --init (no
  // weights of its own), and refused for a checkpoint without rule profiles.
  EXPECT_TRUE(LgtForecaster(f.checkpoint).model_options().rule_leader_trend);
  auto h = tiny_options((dir_ / "kept.pt").string());
  h.init = f.checkpoint;
  h.epochs = 1;
  h.init_rule_leader_trend = "off";
  EXPECT_EQ(train_lgt(h, data, data).epochs_done, 1);
  EXPECT_FALSE(LgtForecaster(h.checkpoint).model_options().rule_leader_trend);
  auto k = tiny_options((dir_ / "trend.pt").string());
  k.init = h.checkpoint;
  k.epochs = 1;
  k.init_rule_leader_trend = "on";
  train_lgt(k, data, data);
  EXPECT_TRUE(LgtForecaster(k.checkpoint).model_options().rule_leader_trend);
  auto none = tiny_options((dir_ / "none.pt").string());
  none.init = o.checkpoint;
  none.init_rule_leader_trend = "on";
  EXPECT_THROW(train_lgt(none, data, data), InputError);
  // At inference (lgt eval --rule-leader-trend) likewise.
  LgtPredictorOptions po;
  po.rule_leader_trend = "off";
  EXPECT_FALSE(LgtForecaster(f.checkpoint, po).model_options().rule_leader_trend);
  po.rule_leader_trend = "on";
  EXPECT_TRUE(LgtForecaster(h.checkpoint, po).model_options().rule_leader_trend);
  EXPECT_THROW(LgtForecaster(o.checkpoint, po), InputError);
}

TEST_F(Training, AStopSavesTheEpochSoFarWithoutValidationOrANewBest) {
  const auto data = tiny_set();
  auto o = tiny_options((dir_ / "stopped.pt").string());
  o.batch_size = 2;  // 4 batches an epoch
  o.log_every = 1;
  std::atomic<int> stop{0};
  o.stop = &stop;
  int batches = 0;
  o.log = [&](const std::string& line) {
    if (line.rfind("epoch 1 batch", 0) == 0 && ++batches == 2) stop = 15;  // a SIGTERM
  };
  const auto r = train_lgt(o, data, data);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.epochs_done, 1);
  EXPECT_EQ(r.samples_seen, 4u);  // two batches of two
  ASSERT_EQ(r.history.size(), 1u);
  EXPECT_EQ(r.history[0].val_count, 0u);  // no validation: the save comes at once
  EXPECT_TRUE(fs::exists(o.checkpoint));
  // A partial epoch is not a best: nothing was measured.
  EXPECT_FALSE(fs::exists(dir_ / "stopped.best.pt"));
  // --resume continues from it and validates the next epoch.
  stop = 0;
  o.resume = true;
  o.epochs = 2;
  const auto next = train_lgt(o, data, data);
  EXPECT_FALSE(next.interrupted);
  EXPECT_EQ(next.epochs_done, 2);
  EXPECT_GT(next.history.back().val_count, 0u);
  EXPECT_TRUE(fs::exists(dir_ / "stopped.best.pt"));
}

// A tiny dataset from a real network (an OpenStreetMap extract with randomTrips demand,
// simulated by libsumo) is overfit, and what the overfit model forecasts is as drivable as
// SUMO's own futures by lgt's plausibility check: the share of modes over the acceleration
// (0.1 s, 0.5 s) or yaw limits at most the truth's plus 5 points (the network's own tight
// corners put SUMO's vehicles over the yaw limit too), and no most probable mode off-road.
TEST_F(Training, OverfitsARealNetworkAndItsModesAreDrivable) {
  sim::SessionOptions so;
  so.sumocfg = LGT_SOURCE_DIR "/tests/scenarios/data/osm_small/osm_small.sumocfg";
  so.seed = 3;
  so.end_s = 60.0;
  sim::Session session(so);
  const maps::LaneGraph graph = maps::build_lane_graph(session.net_file());
  CollectorOptions co;
  co.sample_period_s = 4.0;
  SampleCollector collector(graph, SampleMeta{}, co);
  std::vector<Sample> data;
  while (!session.finished() && data.size() < 16) {
    collector.push(session.step());
    for (auto& s : collector.take_completed()) {
      if (data.size() < 16) data.push_back(std::move(s));
    }
  }
  ASSERT_GE(data.size(), 8u) << "osm_small gave too few samples";

  auto o = tiny_options((dir_ / "osm.pt").string());
  o.batch_size = 16;
  o.epochs = 200;
  const auto r = train_lgt(o, data, data);
  const auto& first = r.history.front();
  const auto& last = r.history.back();
  EXPECT_LT(last.train_loss, 0.25 * first.train_loss)
      << "loss " << first.train_loss << " -> " << last.train_loss;
  EXPECT_LT(last.val_min_fde6, 1.5) << "minFDE6 on the training samples themselves";

  const sim::PlausibilityChecker checker({}, &graph);
  LgtForecaster fc(o.checkpoint);
  std::vector<const SceneFeatures*> scenes;
  for (const auto& s : data) scenes.push_back(&s.features);
  const auto forecasts = fc.forecast(scenes);
  ASSERT_EQ(forecasts.size(), data.size());
  const auto over = [](const sim::TrajectoryPlausibility& v) {
    return std::array<int, 3>{v.accel_10hz, v.accel_2hz, v.yaw};
  };
  std::array<int, 3> modes_over{}, truth_over{};
  std::size_t modes = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto& f = forecasts[i];
    const Eigen::Vector2d origin = data[i].features.origin_m;
    const auto t = over(checker.check(origin, truth_world(data[i]), data[i].meta.cls));
    for (int c = 0; c < 3; ++c) truth_over[c] += t[c];
    for (std::size_t k = 0; k < f.modes.size(); ++k) {
      const auto v = checker.check(origin, f.modes[k], data[i].meta.cls);
      const auto m = over(v);
      for (int c = 0; c < 3; ++c) modes_over[c] += m[c];
      ++modes;
      if (k == 0) {
        EXPECT_FALSE(v.off_road) << "sample " << i << ": most probable mode off-road";
      }
    }
  }
  const char* names[3] = {"acceleration at 0.1 s", "acceleration at 0.5 s", "yaw"};
  for (int c = 0; c < 3; ++c) {
    const double share = double(modes_over[c]) / double(modes);
    const double truth = double(truth_over[c]) / double(data.size());
    EXPECT_LE(share, truth + 0.05) << names[c] << ": modes " << share << ", truth " << truth;
  }
}

}  // namespace
}  // namespace lgt::predictor
