// LGT predictor benchmarks: forecast latency per vehicle, amortised over one batched tick
// of N vehicles (default 200), and training throughput (samples/s, batch 64).
//
// Scenes are synthetic but full-size (32 agents x 50 steps, 64 lanes x 10 points, real
// relation / SPD structure of a multi-lane corridor), so the cost is that of a dense tick.
// The model is the default LgtModelOptions (or the shipped checkpoint with --shipped).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "lgt/core/omp_policy.h"
#include "lgt/maps/builder.h"
#include "lgt/predictor/dataset.h"
#include "lgt/predictor/lgt_predictor.h"
#include "lgt/predictor/train.h"

LGT_PASSIVE_OMP_WAIT_POLICY()

namespace {

using namespace lgt::predictor;

// Sweeps without recompiling: LGT_BENCH_<FIELD>=value overrides a model option / scene size.
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}
int scene_agents() { return env_int("LGT_BENCH_AGENTS", FeatureOptions{}.max_agents); }
int scene_lane_cols() { return env_int("LGT_BENCH_LANES", FeatureOptions{}.max_lanes) / 4; }
LgtModelOptions bench_model() {
  LgtModelOptions m;
  m.d_model = env_int("LGT_BENCH_D", m.d_model);
  m.hte_patch_steps = env_int("LGT_BENCH_HTE_PATCH", m.hte_patch_steps);
  m.hte_layers = env_int("LGT_BENCH_HTE_LAYERS", m.hte_layers);
  m.ne_patch_steps = env_int("LGT_BENCH_NE_PATCH", m.ne_patch_steps);
  m.ne_layers = env_int("LGT_BENCH_NE_LAYERS", m.ne_layers);
  m.lgt_layers = env_int("LGT_BENCH_LGT_LAYERS", m.lgt_layers);
  m.ain_layers = env_int("LGT_BENCH_AIN_LAYERS", m.ain_layers);
  return m;
}

// A corridor of 4 parallel lanes x 16 pieces of 10 m, agents driving along it.
Sample synthetic_sample(std::mt19937& rng, int agents = scene_agents(),
                        int lanes_per_row = scene_lane_cols(), int rows = 4) {
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  Sample s;
  SceneFeatures& f = s.features;
  f.history_steps = 50;
  f.lane_points = 10;
  f.num_agents = agents;
  f.num_lanes = lanes_per_row * rows;
  f.agents.assign(std::size_t(agents) * 50 * kAgentFeatures, 0.f);
  for (int a = 0; a < agents; ++a) {
    const float y0 = a == 0 ? 0.f : 3.5f * static_cast<int>((u(rng) + 1) * 2) - 3.5f;
    const float x0 = a == 0 ? 0.f : 40.f * u(rng);
    const float v = 10.f + 3.f * u(rng);
    const int first = a % 7 == 3 ? 30 : 0;  // some short histories
    for (int t = first; t < 50; ++t) {
      float* p = f.agents.data() + (std::size_t(a) * 50 + t) * kAgentFeatures;
      p[0] = x0 - v * 0.1f * (49 - t);
      p[1] = y0;
      p[2] = 1.f;
      p[3] = first == 0 ? 3.f : 2.f;
      p[4] = 0.f;
      p[5] = 0.f;
      p[6] = v;
      p[7] = 0.f;
    }
  }
  const int L = f.num_lanes;
  f.lanes.assign(std::size_t(L) * 10 * kLaneFeatures, 0.f);
  f.relations.assign(std::size_t(kRelationKinds) * L * L, 0.f);
  f.lateral.assign(std::size_t(L) * L, -1);
  const auto id = [&](int r, int c) { return r * lanes_per_row + c; };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < lanes_per_row; ++c) {
      const int l = id(r, c);
      f.lane_ids.push_back(l);
      for (int p = 0; p < 10; ++p) {
        float* q = f.lanes.data() + (std::size_t(l) * 10 + p) * kLaneFeatures;
        q[0] = -60.f + 10.f * c + p * 10.f / 9.f;
        q[1] = -3.5f + 3.5f * r;
        q[2] = 1.f;
        q[6] = 13.9f;
        q[7] = 1.f;
      }
      const auto set = [&](int k, int i, int j, float v) {
        f.relations[(std::size_t(k) * L + i) * L + j] = v;
      };
      if (c + 1 < lanes_per_row) {
        set(1, l, id(r, c + 1), 0.1f);
        set(0, id(r, c + 1), l, 0.1f);
      }
      for (int c2 = c + 1; c2 < lanes_per_row && c2 - c <= 16; ++c2) {
        set(5, l, id(r, c2), 1.f / (c2 - c));
        set(4, id(r, c2), l, 1.f / (c2 - c));
      }
      if (r + 1 < rows) {
        set(2, l, id(r + 1, c), 1.f / 3.5f);
        f.lateral[std::size_t(l) * L + id(r + 1, c)] = 1;
      }
      if (r > 0) {
        set(3, l, id(r - 1, c), 1.f / 3.5f);
        f.lateral[std::size_t(l) * L + id(r - 1, c)] = 1;
      }
    }
  }
  // The lane decoder's candidate paths, as many as the features allow (the dense case):
  // straight on in each of the 4 lanes and curving forks, 150 points 2 m apart.
  f.path_points = 150;
  f.path_spacing_m = 2.0;
  for (int m = 0; m < FeatureOptions{}.max_paths; ++m) {
    const float radius = m < 4 ? 0.f : (m % 2 == 0 ? 1.f : -1.f) * (20.f + 10.f * m);
    const float y0 = 3.5f * static_cast<float>(m % 4) - 3.5f;
    for (int n = 0; n < f.path_points; ++n) {
      const float d = 2.f * n;
      const float r = std::abs(radius);
      f.paths.push_back(radius == 0.f ? d : r * std::sin(d / r));
      f.paths.push_back(radius == 0.f ? y0 : radius * (1.f - std::cos(d / r)));
      f.paths.push_back(13.9f);
      f.paths.push_back(0.f);
    }
    // No light, no leader, no turn signal, a lane of room either side, no traffic ahead,
    // lanes that go on, a 4.5 m car.
    f.path_info.insert(f.path_info.end(), {m < 4 ? 0.f : 1.f, -y0, 0.5f, 300.f, 0.f, 300.f, 0.f,
                                           0.f, 0.f, 4.5f, 4.5f});
    for (int k = 0; k < kAheadBins; ++k)
      f.path_info.insert(f.path_info.end(), {0.f, kNoTrafficSpeedMps});
    f.path_info.push_back(kNoEndM);
    f.path_info.push_back(4.5f);
    f.path_info.push_back(300.f);  // no junction to give way at
    ++f.num_paths;
  }
  for (int t = 1; t <= 60; ++t) {
    s.future.push_back(10.f * 0.1f * t);
    s.future.push_back(0.f);
  }
  return s;
}

std::string bench_checkpoint() {
  static std::string path;
  if (!path.empty()) return path;
  path = (std::filesystem::temp_directory_path() / "lgt_bench_model.pt").string();
  std::mt19937 rng(3);
  std::vector<Sample> train;
  for (int i = 0; i < 64; ++i) train.push_back(synthetic_sample(rng));
  TrainOptions o;
  o.checkpoint = path;
  o.epochs = 1;
  o.model = bench_model();
  o.log = [](const std::string&) {};
  train_lgt(o, train, {});
  return path;
}

void BM_LgtForecastTick(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  LgtPredictorOptions po;
  po.threads = env_int("LGT_BENCH_THREADS", po.threads);
  LgtForecaster forecaster(bench_checkpoint(), po);
  std::mt19937 rng(5);
  std::vector<Sample> samples;
  for (int i = 0; i < n; ++i) samples.push_back(synthetic_sample(rng));
  std::vector<const SceneFeatures*> scenes;
  for (const auto& s : samples) scenes.push_back(&s.features);
  for (auto _ : state) {
    auto out = forecaster.forecast(scenes);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["ms_per_vehicle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-3,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LgtForecastTick)
    ->Arg(200)
    ->Arg(50)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The whole predictor on a real network: build_features (lane query, relation / SPD
// matrices) for every vehicle of a 200-vehicle tick, then one batched forward pass.
// Vehicles sit on random lane segments of scenarios/default, histories straight back along
// the lane direction. Uses the shipped weights when present.
void BM_LgtPredictTick(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto graph = lgt::maps::build_lane_graph(std::string(LGT_SOURCE_DIR) +
                                                 "/scenarios/default/default.net.xml");
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(graph.size()) - 1);
  lgt::sim::History history(50);
  lgt::sim::SceneSnapshot now;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cars;  // position, velocity
  std::vector<const lgt::maps::LaneSegment*> lanes;               // where each one is
  for (int i = 0; i < n; ++i) {
    const auto& seg = graph.segment(pick(rng));
    const Eigen::Vector2d p = seg.centerline[seg.centerline.size() / 2];
    Eigen::Vector2d d = seg.centerline.back() - seg.centerline.front();
    d = d.norm() > 1e-6 ? d.normalized() : Eigen::Vector2d(1, 0);
    cars.emplace_back(p, 8.0 * d);
    lanes.push_back(&seg);
  }
  for (int k = 0; k < 50; ++k) {
    lgt::sim::SceneSnapshot s;
    s.time_s = 0.1 * k;
    for (int i = 0; i < n; ++i) {
      lgt::sim::VehicleState v;
      v.id = "veh" + std::to_string(i);
      v.center_m = cars[i].first - cars[i].second * 0.1 * (49 - k);
      v.velocity_mps = cars[i].second;
      v.speed_mps = cars[i].second.norm();
      v.heading_rad = std::atan2(cars[i].second.y(), cars[i].second.x());
      // On its lane (front bumper 2.5 m ahead of the centre): the lane decoder's candidate
      // paths are built for real.
      v.lane_id = lanes[i]->sumo_lane;
      v.lane_pos_m = lanes[i]->start_m + 0.5 * lanes[i]->length_m + 2.5;
      v.length_m = 5.0;
      s.vehicles.push_back(v);
    }
    history.push(s);
    now = s;
  }
  // LGT_BENCH_MODEL=CKPT: another checkpoint than the shipped one (to compare weights).
  const char* model_env = std::getenv("LGT_BENCH_MODEL");
  const std::string shipped =
      model_env != nullptr ? std::string(model_env)
                           : std::string(LGT_SOURCE_DIR) + "/predictor/models/lgt_default.pt";
  LgtPredictorOptions po;
  po.threads = env_int("LGT_BENCH_THREADS", po.threads);
  // LGT_BENCH_MODE_SELECT=paths|medoids: the lane decoder's mode selection to time.
  if (const char* v = std::getenv("LGT_BENCH_MODE_SELECT")) po.mode_select = v;
  // LGT_BENCH_KEEP_OFF_ROAD=1: no road check of the modes (LgtPredictorOptions).
  po.keep_off_road_modes = env_int("LGT_BENCH_KEEP_OFF_ROAD", 0) != 0;
  auto predictor =
      make_lgt_predictor(std::filesystem::exists(shipped) ? shipped : bench_checkpoint(), po);
  PredictionRequest req;
  req.snapshot = &now;
  req.history = &history;
  req.graph = &graph;
  for (const auto& v : now.vehicles) req.targets.push_back(v.id);
  for (auto _ : state) {
    auto out = predictor->predict(req);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["ms_per_vehicle"] = benchmark::Counter(
      static_cast<double>(n) * 1e-3,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LgtPredictTick)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_LgtTrainEpoch(benchmark::State& state) {
  std::mt19937 rng(7);
  std::vector<Sample> train;
  for (int i = 0; i < 256; ++i) train.push_back(synthetic_sample(rng));
  const auto path = (std::filesystem::temp_directory_path() / "lgt_bench_train.pt").string();
  double sps = 0;
  for (auto _ : state) {
    TrainOptions o;
    o.checkpoint = path;
    o.epochs = 1;
    o.model = bench_model();
    o.log = [](const std::string&) {};
    const auto r = train_lgt(o, train, {});
    sps = r.samples_per_s;
  }
  state.SetItemsProcessed(state.iterations() * 256);
  state.counters["train_samples_per_s"] = sps;
}
BENCHMARK(BM_LgtTrainEpoch)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
