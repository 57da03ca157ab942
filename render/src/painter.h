// The layers of a picture, each appending triangles to a Batch in pixel space. Split from
// scene_renderer.cpp (GL plumbing) so that the drawing conventions read in one place.
#pragma once

#include <string>
#include <vector>

#include "batch.h"
#include "font.h"
#include "lgt/maps/lane_graph.h"
#include "lgt/render/scene_renderer.h"

namespace lgt::render::internal {

// Text sizes for an image: index 0 = normal, 1 = small.
std::vector<float> text_sizes_for(int width_px, int height_px);

class Painter {
 public:
  Painter(Batch& batch, const FontAtlas& font, const View& view)
      : b_(batch), font_(font), view_(view) {}

  void lanes(const maps::LaneGraph& graph, const Layers& layers);
  // Each red, amber or green light as a thick stroke along the first 6 m of its junction
  // lane (the last 3 m of the approach lane in networks without junction lanes). Returns
  // whether any was drawn.
  bool signals(const maps::LaneGraph& graph, const ForecastScene& scene);
  void vehicles(const ForecastScene& scene, bool target_only, bool skip_target);
  void trajectories(const ForecastScene& scene, const Layers& layers);
  // The probability at each predicted endpoint drawn by trajectories() (a separate call so
  // that the labels can go into the overlay, over everything else).
  void probability_labels();
  void forecast_header(const ForecastScene& scene);
  void map_header(const maps::LaneGraph& graph);
  void forecast_legend(const ForecastScene& scene, bool signals_drawn = false);
  void map_legend();
  void scale_bar();
  void north_arrow();

 private:
  Vec2 px(const Eigen::Vector2d& w) const { return view_.to_pixel(w); }
  std::vector<Vec2> px(const std::vector<Eigen::Vector2d>& w) const;
  double m(double metres, double min_px) const;  // metres -> pixels, at least min_px
  // Whether v's box (at its minimum on-screen size) reaches into the picture: vehicles()
  // draws only these, and the legend names only what they show.
  bool on_picture(const core::VehicleState& v) const;
  void border(const std::vector<Eigen::Vector2d>& world_line, maps::LaneMark mark, double our_side);
  void arrows(const maps::LaneGraph& graph, const std::vector<maps::SegmentId>& visible);
  // A text label with a translucent box; avoids earlier labels. Returns false if it was
  // dropped (no free place).
  bool label(const std::string& text, const Vec2& anchor, double gap, Rgba color, int size);
  // A panel of rows; each row: an optional swatch drawer and a text.
  // What a legend row draws before its text.
  enum class Swatch : std::uint8_t {
    kNone,      // text only, in `color` when it is opaque enough
    kLine,      // a solid line in `color`
    kDashed,    // a dashed line in `color`
    kBox,       // a box in `color`, outlined in `color2` when that is not transparent
    kLaneMark,  // a lane-mark sample (`mark`) in `color` on a strip of road in `color2`
    kArrow,     // an arrow in `color`
    kSignals,   // the three traffic-light colours side by side
  };
  // The lane-mark samples of the map legend.
  enum class MarkSample : std::uint8_t { kDashed, kSolid, kDashedSolid, kDouble, kEdge };
  struct Row {
    std::string text;
    Swatch swatch = Swatch::kNone;
    Rgba color{}, color2{};
    int size = 1;
    MarkSample mark = MarkSample::kEdge;  // for Swatch::kLaneMark
  };
  void panel(const std::vector<Row>& rows, bool bottom, bool right);

  Batch& b_;
  const FontAtlas& font_;
  const View& view_;
  std::vector<Eigen::Vector4d> taken_;  // label boxes x0 y0 x1 y1
  struct ModeEnd {
    Vec2 p;
    double prob;
    double alpha;
  };
  std::vector<ModeEnd> ends_;  // endpoints of the modes drawn by trajectories()
};

}  // namespace lgt::render::internal
