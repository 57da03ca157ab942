// Lane graph benchmarks: SUMO net conversion, and the per-tick queries the predictor makes
// (relation matrices over a ~100-segment subset, nearest lanes to an agent).
//
// Nets: a netgenerate 20x20 grid (100 m blocks, 2 lanes, written next to this executable
// on first run), plus $LGT_BENCH_NET if set, else the first scenarios/default/*.net.xml.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>
#include <string>

#include "lgt/maps/av2_json.h"
#include "lgt/maps/builder.h"

namespace {

namespace fs = std::filesystem;
using lgt::maps::LaneGraph;
using lgt::maps::Point2;
using lgt::maps::SegmentId;

std::string generated_grid() {
  const fs::path dir = fs::read_symlink("/proc/self/exe").parent_path();
  const fs::path net = dir / "bench_grid20.net.xml";
  if (!fs::exists(net)) {
    if (std::getenv("SUMO_HOME") == nullptr) setenv("SUMO_HOME", "/usr/share/sumo", 0);
    const std::string cmd =
        "netgenerate --grid --grid.number=20 --grid.length=100 -L 2 --no-turnarounds -o '" +
        net.string() + "' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0 || !fs::exists(net)) {
      std::cerr << "bench_maps: netgenerate failed: " << cmd << "\n";
      std::exit(1);
    }
  }
  return net.string();
}

// The nets to measure: the generated grid always (comparable across machines), plus
// $LGT_BENCH_NET or the default scenario's net when there is one.
struct Net {
  std::string name, path;
};
std::vector<Net> nets() {
  std::vector<Net> out{{"grid20", generated_grid()}};
  if (const char* env = std::getenv("LGT_BENCH_NET")) {
    out.push_back({"env", env});
    return out;
  }
  const fs::path scenario = fs::path(LGT_SOURCE_DIR) / "scenarios" / "default";
  if (fs::is_directory(scenario)) {
    for (const auto& entry : fs::directory_iterator(scenario)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 8 && name.compare(name.size() - 8, 8, ".net.xml") == 0) {
        out.push_back({"default", entry.path().string()});
        break;
      }
    }
  }
  return out;
}

const LaneGraph& graph_of(const std::string& path) {
  static std::map<std::string, LaneGraph> cache;
  auto it = cache.find(path);
  if (it == cache.end()) it = cache.emplace(path, lgt::maps::build_lane_graph(path)).first;
  return it->second;
}

// The n segments nearest to the middle of the map: what one agent's local map looks like.
std::vector<SegmentId> local_subset(const LaneGraph& g, std::size_t n) {
  const auto [lo, hi] = g.bounds();
  return g.nearest(0.5 * (lo + hi), n);
}

std::vector<Point2> random_points(const LaneGraph& g, unsigned seed) {
  const auto [lo, hi] = g.bounds();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::vector<Point2> points(1024);
  for (Point2& p : points) p = Point2(ux(rng), uy(rng));
  return points;
}

void BM_BuildLaneGraph(benchmark::State& state, const std::string& path) {
  std::size_t segments = 0;
  for (auto _ : state) {
    const LaneGraph g = lgt::maps::build_lane_graph(path);
    segments = g.size();
    benchmark::DoNotOptimize(segments);
  }
  state.counters["segments"] = static_cast<double>(segments);
  state.SetLabel(path);
}

void BM_ToAv2Json(benchmark::State& state, const std::string& path) {
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = lgt::maps::to_av2_json(graph_of(path));
    bytes = text.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_HopMatrices(benchmark::State& state, const std::string& path) {
  const LaneGraph& g = graph_of(path);
  const auto subset = local_subset(g, static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(g.hop_matrices(subset));
}

void BM_RelationMatrices(benchmark::State& state, const std::string& path) {
  const LaneGraph& g = graph_of(path);
  const auto subset = local_subset(g, static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(g.relation_matrices(subset));
  state.counters["subset"] = static_cast<double>(subset.size());
}

void BM_Nearest(benchmark::State& state, const std::string& path) {
  const LaneGraph& g = graph_of(path);
  const auto points = random_points(g, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        g.nearest(points[i++ % points.size()], static_cast<std::size_t>(state.range(0))));
  }
}

void BM_Near50m(benchmark::State& state, const std::string& path) {
  const LaneGraph& g = graph_of(path);
  const auto points = random_points(g, 5);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(g.near(points[i++ % points.size()], 50.0));
}

}  // namespace

int main(int argc, char** argv) {
  for (const Net& net : nets()) {
    const auto name = [&](const char* bench) { return std::string(bench) + "/" + net.name; };
    benchmark::RegisterBenchmark(name("BM_BuildLaneGraph").c_str(), BM_BuildLaneGraph, net.path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(name("BM_ToAv2Json").c_str(), BM_ToAv2Json, net.path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(name("BM_HopMatrices").c_str(), BM_HopMatrices, net.path)
        ->Arg(100)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(name("BM_RelationMatrices").c_str(), BM_RelationMatrices, net.path)
        ->Arg(50)
        ->Arg(100)
        ->Arg(200)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(name("BM_Nearest").c_str(), BM_Nearest, net.path)
        ->Arg(1)
        ->Arg(32)
        ->Arg(100)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(name("BM_Near50m").c_str(), BM_Near50m, net.path)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
