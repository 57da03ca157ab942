// Forecast and map pictures of a lane graph, drawn off-screen (OSMesa) with 4x MSAA.
//
// Figure conventions (the paper's qualitative figures): the target's history in blue
// (solid), its true future in green (solid), the predicted futures in red (dashed, opacity
// by probability, each endpoint labelled with its probability); vehicles as oriented boxes
// coloured by class (palette below); lanes drawn with their width, border marks by LaneMark
// (dashed: lane change allowed, solid: not allowed, mixed: one way, double yellow: opposite
// direction, dark grey: road edge), junction lanes tinted, successor arrows on map views.
// A legend, a scale bar, the time and the forecast's minADE6/minFDE6 are written as text.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lgt/core/forecast.h"
#include "lgt/core/scene.h"
#include "lgt/maps/lane_graph.h"
#include "lgt/render/context.h"
#include "lgt/render/image.h"
#include "lgt/render/view.h"

namespace lgt::render {

// ---- palette (fixed; documented in render/README.md) ----
Rgba class_color(core::AgentClass c);  // car orange, bus purple, truck brown, ...
const char* class_name(core::AgentClass c);
namespace palette {
inline constexpr Rgba kBackground = rgb(0xF4F4F1);
inline constexpr Rgba kRoad = rgb(0xBDC2CA);
inline constexpr Rgba kJunctionArea = rgb(0xE9DFC9);
inline constexpr Rgba kJunctionLane = rgb(0xD8CAA8);
inline constexpr Rgba kRoadEdge = rgb(0x687079);
inline constexpr Rgba kLaneMark = rgb(0xFFFFFF);
inline constexpr Rgba kOppositeMark = rgb(0xE2A90B);
inline constexpr Rgba kCenterline = rgb(0x8E959E);
inline constexpr Rgba kArrow = rgb(0x3F4A56);
inline constexpr Rgba kHistory = rgb(0x1565C0);
inline constexpr Rgba kTruth = rgb(0x2E9D3A);
inline constexpr Rgba kPrediction = rgb(0xD62728);
inline constexpr Rgba kText = rgb(0x1E2328);
inline constexpr Rgba kOutline = rgb(0x202428);
inline constexpr Rgba kDriven = rgb(0x00695C);   // ring of a vehicle the predictor drives
inline constexpr Rgba kBlinker = rgb(0xFFC107);  // a turn signal that is on
// Traffic lights, drawn along the first metres of each controlled junction lane; darker
// and lighter than the prediction red and the truth green so that they do not read as
// trajectories.
inline constexpr Rgba kSignalRed = rgb(0x9B1414);
inline constexpr Rgba kSignalAmber = rgb(0xF2A900);
inline constexpr Rgba kSignalGreen = rgb(0x7BC043);
}  // namespace palette

inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Everything one forecast picture shows. World frame, metres, box centres.
struct ForecastScene {
  std::string title;      // e.g. the scenario id "<scenario>@<t0>"; may be empty
  double time_s = 0.0;    // t0
  std::string target_id;  // the forecast vehicle; empty: no target (a plain traffic picture)
  std::vector<core::VehicleState> vehicles;         // every vehicle at t0 (the target among them)
  std::vector<Eigen::Vector2d> history;             // target centres, oldest first, ending at t0
  std::vector<Eigen::Vector2d> truth;               // t0 + 0.1 s ... (empty: unknown)
  std::vector<std::vector<Eigen::Vector2d>> modes;  // predicted futures, t0 + 0.1 s ...
  std::vector<double> probabilities;                // one per mode (any scale, >= 0)
  std::optional<core::ForecastScore> metrics;       // absent: "not graded"
  // Vehicles the predictor drives (lgt run --drive*): outlined in palette::kDriven.
  std::vector<std::string> driven_ids;
  // Traffic lights at t0, as in core::SceneSnapshot (lane of each signalised link, SUMO's
  // state letter); none when signal_lanes is null.
  std::shared_ptr<const std::vector<std::string>> signal_lanes;
  std::string signal_states;
};

enum class ViewKind { kTarget, kScene };

inline constexpr int kMinOverlaySizePx = 200;
inline constexpr int kMinLegendSizePx = 400;

struct Layers {
  bool lanes = true;
  bool centerlines = true;
  bool lane_marks = true;
  bool successor_arrows = false;  // on by default in map pictures only
  bool signals = true;            // traffic lights, when the scene has them
  bool vehicles = true;
  bool trajectories = true;
  bool probability_labels = true;
  // The header is left out of pictures smaller than kMinOverlaySizePx, the legend out of
  // those smaller than kMinLegendSizePx (shorter side): they would cover the scene.
  bool header = true;  // time, vehicle, metrics (forecasts) or graph summary (maps)
  bool legend = true;
  bool scale_bar = true;  // and a north arrow in rotated views
};

struct RendererOptions {
  Antialiasing antialiasing = Antialiasing::kMsaa4;  // see context.h
  std::string font_path = kDefaultFontPath;
};

// Draws pictures at a fixed size; owns an OSMesa Context, so it belongs to the thread that
// made it (one renderer per thread). Nothing is drawn but the background when the graph is
// empty and the scene holds no vehicle and no trajectory (no legend, no scale bar either).
class SceneRenderer {
 public:
  // Throws lgt::InputError on a size outside 1..kMaxImageSizePx, lgt::Error when OSMesa or
  // the font (options.font_path, Debian package fonts-dejavu-core) is unavailable.
  SceneRenderer(int width_px, int height_px, RendererOptions options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  void resize(int width_px, int height_px);  // same errors as the constructor
  int width() const;
  int height() const;

  // The view of a kind at this renderer's size. kTarget: centred on the target at t0,
  // rotated so that its heading points up, extent_m across the shorter side; throws
  // lgt::InputError naming the target when it is not among scene.vehicles. kScene: the
  // graph's bounds (lane widths included) fitted, north up; an empty graph fits the scene's
  // vehicles and trajectories instead.
  View view_of(ViewKind kind, const maps::LaneGraph& graph, const ForecastScene& scene,
               double extent_m = 160.0) const;
  // A target view zoomed out and shifted, its heading kept, until the target, its true
  // future and every mode lie inside with the margin View::fit leaves; unchanged when they
  // already do. At motorway speed a 6 s future runs 200 m ahead, past a 160 m view's edge:
  // snapshots and `lgt render` frame with this so the picture shows where the futures end.
  static View showing_future(const View& view, const ForecastScene& scene);

  // One forecast picture. Throws lgt::Error when modes and probabilities differ in count.
  // The picture is the renderer's own frame buffer, not a copy: it stays valid until the
  // next render, a resize or the renderer's end (copy it to keep it).
  const Image& render(const maps::LaneGraph& graph, const ForecastScene& scene, const View& view,
                      const Layers& layers = {});
  // A map picture: the whole graph fitted, with successor arrows and a lane-mark legend.
  const Image& render_map(const maps::LaneGraph& graph);  // same lifetime as render()

  // Draws the demo scene (demo.h) once and PNG-encodes it, discarding both, so that
  // llvmpipe compiles its shaders and the encoder's buffers exist before the first real
  // picture (~0.1 s that would otherwise fall on it). For renderers made ahead of need.
  void warm_up();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `lgt map NET --png lanes.png`: the graph's map picture (size x size) written to `path`
// atomically. Throws lgt::InputError on a bad size or an unwritable path.
void render_map_png(const maps::LaneGraph& graph, const std::filesystem::path& path,
                    int size_px = 2048);

}  // namespace lgt::render
