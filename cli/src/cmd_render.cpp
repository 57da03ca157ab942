// lgt render: one recorded forecast of a run folder as a PNG (headless, OSMesa).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "lgt/maps/builder.h"
#include "lgt/maps/error.h"
#include "lgt/render/context.h"
#include "lgt/render/png.h"
#include "lgt/render/run_reader.h"
#include "lgt/render/scene_renderer.h"
#include "lgt/render/snapshots.h"

namespace lgt::cli {
namespace {

struct RenderArgs {
  std::string run_dir;
  std::string vehicle;
  double time_s = 0.0;
  int size = 1024;
  std::string view = "target";
  double extent_m = 160.0;
  std::string out;
};

int run(const RenderArgs& a) {
  render::check_image_size(a.size, a.size);  // before any file is read: fail fast
  if (a.view != "target" && a.view != "scene") {
    throw InputError("--view must be 'target' or 'scene', got '" + a.view + "'");
  }
  const render::RecordedForecast rec =
      render::load_recorded_forecast(a.run_dir, a.vehicle, a.time_s);
  const maps::LaneGraph graph = maps::build_lane_graph(rec.net_file.string());
  render::SceneRenderer renderer(a.size, a.size);
  const auto kind = a.view == "target" ? render::ViewKind::kTarget : render::ViewKind::kScene;
  render::View view = renderer.view_of(kind, graph, rec.scene, a.extent_m);
  if (kind == render::ViewKind::kTarget) {
    view = render::SceneRenderer::showing_future(view, rec.scene);
  }
  std::string out = a.out;
  if (out.empty()) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f", rec.scene.time_s);
    out = render::snapshot_file_stem(a.vehicle) + "_" + t + ".png";  // ids like v/6
  }
  render::write_png(renderer.render(graph, rec.scene, view), out);
  std::cout << out << "\n";
  return 0;
}

void add(CLI::App& app) {
  auto opts = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand(
      "render",
      "Draw one recorded forecast of a run folder (made with 'lgt run --save-forecasts'):\n"
      "lanes, vehicles, the target's history (blue), true future (green) and predicted\n"
      "futures (red, dashed, opacity by probability), rendered off-screen to a PNG.");
  cmd->add_option("run_dir", opts->run_dir,
                  "run folder (holds forecasts.csv, truth.csv, tracks.csv, "
                  "graded.csv, metrics.json)")
      ->required();
  cmd->add_option("--vehicle", opts->vehicle, "SUMO id of the forecast vehicle")->required();
  cmd->add_option("--time", opts->time_s,
                  "t0 of the forecast, s (as in scenario_id '<scenario>@<t0>')")
      ->required();
  cmd->add_option("--size", opts->size, "picture width = height, px (1..8192)")
      ->capture_default_str();
  cmd->add_option(
         "--view", opts->view,
         "target: the vehicle, its heading up, with its truth and modes in the frame; scene: the "
         "whole map")
      ->capture_default_str();
  cmd->add_option("--extent", opts->extent_m,
                  "metres across the target view (at least: it widens to show where the truth and "
                  "every mode end)")
      ->capture_default_str();
  cmd->add_option("-o,--out", opts->out, "output PNG (default: <vehicle>_<t0>.png)");
  cmd->callback([opts] { exit_code() = run(*opts); });
}

LGT_REGISTER_COMMAND(40, add);

}  // namespace
}  // namespace lgt::cli
