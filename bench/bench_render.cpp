// Pictures per second of the off-screen renderer at 1024 x 1024, with and without PNG
// encoding, on a synthetic town (a grid of two-way, two-lane roads with ~150 vehicles).
// Times are process CPU time (all threads: llvmpipe rasterises in worker threads), so
// items_per_second is pictures per CPU-second = per core. For wall-clock numbers on one
// core run  LP_NUM_THREADS=0 taskset -c 0 ./bench_render  on an idle machine.
// Results: results/bench_render.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "lgt/render/demo.h"
#include "lgt/render/png.h"
#include "lgt/render/scene_renderer.h"

namespace {

using lgt::maps::LaneMark;
using lgt::maps::LaneSegment;
using lgt::maps::Point2;
using namespace lgt::render;

constexpr int kGrid = 6;           // nodes per side
constexpr double kBlockM = 120.0;  // node spacing
constexpr int kPieces = 4;         // pieces per lane

struct Town {
  lgt::maps::LaneGraph graph;
  ForecastScene scene;
};

// Straight two-way roads between grid nodes; each direction has lanes 0 (outer) and 1.
Town make_town() {
  std::vector<LaneSegment> segs;
  auto add_lane = [&](Point2 a, Point2 b, const std::string& name) {
    int first = static_cast<int>(segs.size());
    for (int k = 0; k < kPieces; ++k) {
      LaneSegment s;
      s.id = static_cast<int>(segs.size());
      s.sumo_lane = name;
      s.piece = k;
      const Point2 p0 = a + (b - a) * (static_cast<double>(k) / kPieces);
      const Point2 p1 = a + (b - a) * (static_cast<double>(k + 1) / kPieces);
      for (int i = 0; i < 10; ++i) s.centerline.push_back(p0 + (p1 - p0) * (i / 9.0));
      s.length_m = (p1 - p0).norm();
      if (k > 0) {
        segs.back().successors.push_back(s.id);
        s.predecessors.push_back(s.id - 1);
      }
      segs.push_back(s);
    }
    return first;
  };
  auto add_road = [&](Point2 a, Point2 b, const std::string& name) {
    const Point2 d = (b - a).normalized(), n(-d.y(), d.x());
    const Point2 a2 = a + 8.0 * d, b2 = b - 8.0 * d;  // leave room for the junctions
    for (int dir = 0; dir < 2; ++dir) {
      const Point2 s = dir == 0 ? a2 : b2, e = dir == 0 ? b2 : a2;
      const Point2 right = dir == 0 ? Point2(-n) : n;  // driver's right
      const int l0 = add_lane(s + right * 4.8, e + right * 4.8, (dir ? "-" : "") + name + "_0");
      const int l1 = add_lane(s + right * 1.6, e + right * 1.6, (dir ? "-" : "") + name + "_1");
      for (int k = 0; k < kPieces; ++k) {
        segs[l0 + k].left = l1 + k;
        segs[l1 + k].right = l0 + k;
        const LaneMark m = k == kPieces - 1 ? LaneMark::kSolid : LaneMark::kDashed;
        segs[l0 + k].left_mark = segs[l1 + k].right_mark = m;
        segs[l1 + k].left_mark = LaneMark::kDoubleSolid;
      }
    }
  };
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const Point2 p(i * kBlockM, j * kBlockM);
      if (i + 1 < kGrid)
        add_road(p, p + Point2(kBlockM, 0), "h" + std::to_string(i) + "_" + std::to_string(j));
      if (j + 1 < kGrid)
        add_road(p, p + Point2(0, kBlockM), "v" + std::to_string(i) + "_" + std::to_string(j));
    }
  }
  Town t;
  std::mt19937 rng(7);
  const std::size_t n = segs.size();
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int v = 0; v < 150; ++v) {
    const LaneSegment& s = segs[pick(rng)];
    lgt::core::VehicleState st;
    st.id = "veh" + std::to_string(v);
    st.cls = static_cast<lgt::core::AgentClass>(v % 7 == 0 ? 2 : v % 11 == 0 ? 1 : 0);
    st.center_m = s.centerline[4];
    const Point2 d = s.centerline[9] - s.centerline[0];
    st.heading_rad = std::atan2(d.y(), d.x());
    t.scene.vehicles.push_back(st);
  }
  const auto& tgt = t.scene.vehicles[0];
  t.scene.target_id = tgt.id;
  t.scene.time_s = 42.0;
  const Point2 d(std::cos(tgt.heading_rad), std::sin(tgt.heading_rad)), nn(-d.y(), d.x());
  for (int i = 0; i < 50; ++i)
    t.scene.history.push_back(tgt.center_m - d * (0.1 * (50 - i - 1) * 10.0));
  for (int i = 1; i <= 60; ++i) t.scene.truth.push_back(tgt.center_m + d * (i * 1.0));
  for (int k = 0; k < 6; ++k) {
    std::vector<Point2> m;
    for (int i = 1; i <= 60; ++i)
      m.push_back(tgt.center_m + d * (i * (0.7 + 0.1 * k)) + nn * (0.02 * (k - 3) * i));
    t.scene.modes.push_back(m);
    t.scene.probabilities.push_back(0.3 / (k + 1));
  }
  t.scene.metrics = lgt::core::ForecastScore{0.8, 1.6, 2.1, false, 1.0, 2.2, true, 0.3, 0};
  t.graph = lgt::maps::LaneGraph(std::move(segs), {}, false);
  return t;
}

const Town& town() {
  static const Town t = make_town();
  return t;
}

void BM_Render(benchmark::State& state, ViewKind kind, bool encode, bool write, Antialiasing aa) {
  const Town& t = town();
  SceneRenderer r(1024, 1024, RendererOptions{aa});
  const View view = r.view_of(kind, t.graph, t.scene);
  const auto path = std::filesystem::temp_directory_path() / "bench_render.png";
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Image& img = r.render(t.graph, t.scene, view);
    if (write) {
      write_png(img, path);
    } else if (encode) {
      bytes = encode_png(img).size();
    }
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.SetItemsProcessed(state.iterations());
  if (encode) state.counters["png_kB"] = static_cast<double>(bytes) / 1024.0;
}

// What one layer costs: the target view, render only, with one layer switched off
// (subtract from BM_Render/target_view_*). `layer`: 0 none off, 1 lanes, 2 lane marks,
// 3 centerlines, 4 vehicles, 5 trajectories, 6 header, 7 legend, 8 scale bar + north arrow.
void BM_RenderWithout(benchmark::State& state, Antialiasing aa) {
  const Town& t = town();
  SceneRenderer r(1024, 1024, RendererOptions{aa});
  const View view = r.view_of(ViewKind::kTarget, t.graph, t.scene);
  Layers layers;
  bool* off[] = {nullptr,          &layers.lanes,        &layers.lane_marks, &layers.centerlines,
                 &layers.vehicles, &layers.trajectories, &layers.header,     &layers.legend,
                 &layers.scale_bar};
  const auto which = static_cast<std::size_t>(state.range(0));
  if (which > 0 && which < std::size(off)) *off[which] = false;
  for (auto _ : state)
    benchmark::DoNotOptimize(r.render(t.graph, t.scene, view, layers).rgba.data());
  state.SetItemsProcessed(state.iterations());
}

// The fixed cost of a frame: clear, 4x MSAA resolve, read back.
void BM_EmptyFrame(benchmark::State& state, Antialiasing aa) {
  SceneRenderer r(1024, 1024, RendererOptions{aa});
  const lgt::maps::LaneGraph empty;
  const ForecastScene none;
  const View view = r.view_of(ViewKind::kScene, empty, none);
  for (auto _ : state) benchmark::DoNotOptimize(r.render(empty, none, view).rgba.data());
  state.SetItemsProcessed(state.iterations());
}

// PNG encoding alone, of one target-view picture: lgt's fast deflate vs libdeflate level 1.
void BM_EncodePng(benchmark::State& state, PngCompression compression) {
  const Town& t = town();
  SceneRenderer r(1024, 1024);
  const Image img = r.render(t.graph, t.scene, r.view_of(ViewKind::kTarget, t.graph, t.scene));
  PngOptions options;
  options.compression = compression;
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes = encode_png(img, options).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["png_kB"] = static_cast<double>(bytes) / 1024.0;
}

#define LGT_RENDER_BENCHES(aa, tag)                                                           \
  BENCHMARK_CAPTURE(BM_Render, target_view_##tag, ViewKind::kTarget, false, false, aa)        \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->MeasureProcessCPUTime();                                                              \
  BENCHMARK_CAPTURE(BM_Render, target_view_png_##tag, ViewKind::kTarget, true, false, aa)     \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->MeasureProcessCPUTime();                                                              \
  BENCHMARK_CAPTURE(BM_Render, target_view_png_file_##tag, ViewKind::kTarget, true, true, aa) \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->MeasureProcessCPUTime();                                                              \
  BENCHMARK_CAPTURE(BM_Render, scene_view_png_##tag, ViewKind::kScene, true, false, aa)       \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->MeasureProcessCPUTime();                                                              \
  BENCHMARK_CAPTURE(BM_RenderWithout, tag, aa)                                                \
      ->DenseRange(0, 8)                                                                      \
      ->Unit(benchmark::kMillisecond)                                                         \
      ->MeasureProcessCPUTime();                                                              \
  BENCHMARK_CAPTURE(BM_EmptyFrame, tag, aa)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

LGT_RENDER_BENCHES(Antialiasing::kMsaa4, msaa4)
LGT_RENDER_BENCHES(Antialiasing::kNone, noaa)
BENCHMARK_CAPTURE(BM_EncodePng, fast, PngCompression::kFast)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_EncodePng, small, PngCompression::kSmall)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
