// lgt map: a SUMO network as an Argoverse 2 lane graph (JSON), with a one-screen summary.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.h"
#include "lgt/maps/av2_json.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/maps/summary.h"
#include "lgt/render/scene_renderer.h"
#include "run_common.h"

namespace lgt::cli {
namespace {

struct MapArgs {
  std::string net;
  std::string out;
  std::string png;
  int png_size = 2048;
  maps::LaneGraphOptions options;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(const MapArgs& a) {
  prepare_output_file("-o", a.out);
  prepare_output_file("--png", a.png);
  const auto t0 = std::chrono::steady_clock::now();
  const maps::LaneGraph graph = maps::build_lane_graph(a.net, a.options);
  const double build_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  if (!a.out.empty()) maps::write_av2_json(graph, a.out);
  const double write_s = seconds_since(t1);
  maps::print_summary(stdout, a.net, a.out, graph, build_s, write_s);
  if (!a.png.empty()) {
    const auto t2 = std::chrono::steady_clock::now();
    render::render_map_png(graph, a.png, a.png_size);
    std::printf("  picture             %s (%d px, %.3f s)\n", a.png.c_str(), a.png_size,
                seconds_since(t2));
  }
  return 0;
}

void add(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  auto* cmd = app.add_subcommand(
      "map",
      "Convert a SUMO network (.net.xml) into the lane graph the predictor uses and write it\n"
      "as Argoverse 2 map JSON (lane_segments with centerlines, boundaries, lane marks,\n"
      "neighbours, predecessors and successors; drivable_areas with the junction outlines;\n"
      "plus an \"lgt\" extension that makes the file read back into the identical graph).\n"
      "Prints a summary: segment counts by kind, lanes with lane-change prohibitions, dead\n"
      "ends, connected components, junction areas, bounds, time taken.");
  cmd->add_option("net", args->net, "SUMO network file (.net.xml), e.g. from netconvert")
      ->required();
  cmd->add_option("-o,--out", args->out,
                  "output map JSON (Argoverse 2 layout), written atomically; its folder is\n"
                  "created if needed. Without -o only the summary is printed.");
  cmd->add_option("--segment-length", args->options.max_segment_length_m,
                  "cut lanes into pieces of at most this many metres (AV2 lane segments are\n"
                  "short); all lanes of one edge get the same number of pieces")
      ->capture_default_str()
      ->check(finite_in(0.1, 1e5));
  cmd->add_option("--points", args->options.centerline_points,
                  "centerline points per segment, evenly spaced by arc length (AV2 uses 10)")
      ->capture_default_str()
      ->check(CLI::Range(2, 1000));
  cmd->add_option("--spd-cap", args->options.spd_cap,
                  "hop counts beyond this are treated as unreachable in the PRE/SUC\n"
                  "shortest-path-distance matrices (stored in the map for its users)")
      ->capture_default_str()
      ->check(CLI::Range(1, 32767));
  cmd->add_option(
      "--png", args->png,
      "also draw the lane graph to this PNG: lane surfaces, centerlines, lane marks\n"
      "(dashed = lane change allowed, solid = not), junctions tinted, successor arrows");
  cmd->add_option("--png-size", args->png_size, "picture size in pixels (square)")
      ->capture_default_str()
      ->check(CLI::Range(16, 8192));
  cmd->callback([args] { exit_code() = run(*args); });
}

LGT_REGISTER_COMMAND(20, add);

}  // namespace
}  // namespace lgt::cli
