// GL plumbing of the scene renderer: one batch of triangles (see batch.h) per picture, drawn
// with fixed-function GL into the context's multisampled framebuffer, its overlay runs into
// the resolved picture.
#include "lgt/render/scene_renderer.h"

#include <algorithm>
#include <cmath>

#include "font.h"
#include "gl_api.h"
#include "lgt/maps/error.h"
#include "lgt/render/context.h"
#include "lgt/render/demo.h"
#include "lgt/render/png.h"
#include "painter.h"

namespace lgt::render {

Rgba class_color(core::AgentClass c) {
  switch (c) {
    case core::AgentClass::kCar:
      return rgb(0xF28E2B);  // orange
    case core::AgentClass::kBus:
      return rgb(0x9C5FB5);  // purple
    case core::AgentClass::kTruck:
      return rgb(0x8C6239);  // brown
    case core::AgentClass::kMotorcycle:
      return rgb(0xE377C2);  // pink
    case core::AgentClass::kBicycle:
      return rgb(0x17BECF);  // cyan
    case core::AgentClass::kOther:
      return rgb(0x8C8C8C);  // grey
  }
  return rgb(0x8C8C8C);
}

const char* class_name(core::AgentClass c) {
  switch (c) {
    case core::AgentClass::kCar:
      return "car";
    case core::AgentClass::kBus:
      return "bus";
    case core::AgentClass::kTruck:
      return "truck";
    case core::AgentClass::kMotorcycle:
      return "motorcycle";
    case core::AgentClass::kBicycle:
      return "bicycle";
    case core::AgentClass::kOther:
      return "other";
  }
  return "other";
}

struct SceneRenderer::Impl {
  Context context;
  RendererOptions options;
  std::unique_ptr<internal::FontAtlas> font;
  std::vector<float> font_sizes;
  GLuint texture = 0;
  internal::Batch batch;

  Impl(int w, int h, RendererOptions o) : context(w, h, o.antialiasing), options(std::move(o)) {}

  ~Impl() {
    if (texture != 0) {
      try {
        context.begin_frame();
        internal::gl(context).glDeleteTextures(1, &texture);
      } catch (...) {  // destroying the context frees it anyway
      }
    }
  }

  // The glyph atlas for the current size, baked and uploaded once per text size.
  void ensure_font() {
    const std::vector<float> sizes = internal::text_sizes_for(context.width(), context.height());
    if (font && sizes == font_sizes) return;
    font = std::make_unique<internal::FontAtlas>(options.font_path, sizes);
    font_sizes = sizes;
    context.begin_frame();
    const auto& gl = internal::gl(context);
    if (texture == 0) gl.glGenTextures(1, &texture);
    gl.glBindTexture(GL_TEXTURE_2D, texture);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, font->width(), font->height(), 0, GL_ALPHA,
                    GL_UNSIGNED_BYTE, font->pixels().data());
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  const Image& draw() {
    context.begin_frame();
    const auto& gl = internal::gl(context);
    const Rgba bg = palette::kBackground;
    gl.glClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    const auto& v = batch.vertices();
    if (!v.empty()) {
      gl.glMatrixMode(GL_PROJECTION);
      gl.glLoadIdentity();
      // Pixel y = 0 (the image top) at GL's bottom row = OSMesa row 0 = Image row 0.
      gl.glOrtho(0.0, context.width(), 0.0, context.height(), -1.0, 1.0);
      gl.glMatrixMode(GL_MODELVIEW);
      gl.glLoadIdentity();
      gl.glDisable(GL_DEPTH_TEST);
      gl.glDisable(GL_CULL_FACE);
      // Keep destination alpha at 1: the picture stays opaque where shapes are translucent.
      gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      gl.glBindTexture(GL_TEXTURE_2D, texture);
      gl.glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      gl.glEnableClientState(GL_VERTEX_ARRAY);
      gl.glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.glEnableClientState(GL_COLOR_ARRAY);
      const GLsizei stride = sizeof(internal::Vertex);
      gl.glVertexPointer(2, GL_FLOAT, stride, &v[0].x);
      gl.glTexCoordPointer(2, GL_FLOAT, stride, &v[0].u);
      gl.glColorPointer(4, GL_UNSIGNED_BYTE, stride, &v[0].r);
      const auto& runs = batch.runs();
      for (std::size_t i = 0; i < runs.size(); ++i) {
        using S = internal::Batch::State;
        const auto& run = runs[i];
        if (i == batch.overlay_run()) context.resolve();  // same projection and viewport
        if (run.state == S::kTextured) {
          gl.glEnable(GL_TEXTURE_2D);
        } else {
          gl.glDisable(GL_TEXTURE_2D);
        }
        if (run.state == S::kOpaque) {
          gl.glDisable(GL_BLEND);
        } else {
          gl.glEnable(GL_BLEND);
        }
        gl.glDrawArrays(GL_TRIANGLES, static_cast<GLint>(run.first),
                        static_cast<GLsizei>(run.count));
      }
      gl.glDisable(GL_TEXTURE_2D);
      gl.glDisable(GL_BLEND);
      gl.glDisableClientState(GL_VERTEX_ARRAY);
      gl.glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      gl.glDisableClientState(GL_COLOR_ARRAY);
    }
    return context.end_frame();
  }

  void begin_batch() {
    ensure_font();
    batch.clear();
    batch.set_white_texel(font->white_u(), font->white_v());
  }
};

SceneRenderer::SceneRenderer(int width_px, int height_px, RendererOptions options)
    : impl_(std::make_unique<Impl>(width_px, height_px, std::move(options))) {
  impl_->ensure_font();
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::resize(int width_px, int height_px) {
  impl_->context.resize(width_px, height_px);
}
int SceneRenderer::width() const { return impl_->context.width(); }
int SceneRenderer::height() const { return impl_->context.height(); }

namespace {

void graph_bounds(const maps::LaneGraph& graph, Eigen::Vector2d& lo, Eigen::Vector2d& hi,
                  bool& any) {
  for (const auto& s : graph.segments()) {
    for (const auto& p : s.centerline) {
      const Eigen::Vector2d pad = Eigen::Vector2d::Constant(0.5 * s.width_m);
      lo = lo.cwiseMin(p - pad);
      hi = hi.cwiseMax(p + pad);
      any = true;
    }
  }
}

bool scene_empty(const maps::LaneGraph& graph, const ForecastScene& scene) {
  return graph.size() == 0 && scene.vehicles.empty() && scene.history.empty() &&
         scene.truth.empty() && scene.modes.empty();
}

}  // namespace

View SceneRenderer::view_of(ViewKind kind, const maps::LaneGraph& graph, const ForecastScene& scene,
                            double extent_m) const {
  const int w = width(), h = height();
  if (kind == ViewKind::kTarget) {
    for (const auto& v : scene.vehicles) {
      if (v.id == scene.target_id) return View::centered(v.center_m, v.heading_rad, extent_m, w, h);
    }
    throw InputError("target vehicle '" + scene.target_id + "' is not among the " +
                     std::to_string(scene.vehicles.size()) +
                     " vehicles of the scene at t = " + std::to_string(scene.time_s) + " s");
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  bool any = false;
  graph_bounds(graph, lo, hi, any);
  if (!any) {
    auto add = [&](const Eigen::Vector2d& p) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      any = true;
    };
    for (const auto& v : scene.vehicles) add(v.center_m);
    for (const auto& p : scene.history) add(p);
    for (const auto& p : scene.truth) add(p);
    for (const auto& mode : scene.modes) {
      for (const auto& p : mode) add(p);
    }
  }
  if (!any) return View::centered(Eigen::Vector2d::Zero(), M_PI / 2.0, 100.0, w, h);
  return View::fit(lo, hi, w, h);
}

View SceneRenderer::showing_future(const View& view, const ForecastScene& scene) {
  constexpr double kMarginFrac = 0.04;  // View::fit's
  const double w = view.width(), h = view.height();
  const double margin = kMarginFrac * std::min(w, h);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = Eigen::Vector2d::Constant(-1e300);
  const auto add = [&](const Eigen::Vector2d& world) {
    if (!world.allFinite()) return;
    const Eigen::Vector2d p = view.to_pixel(world);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& v : scene.vehicles) {
    if (v.id == scene.target_id) add(v.center_m);
  }
  for (const auto& p : scene.truth) add(p);
  for (const auto& mode : scene.modes) {
    for (const auto& p : mode) add(p);
  }
  if (!(lo.x() <= hi.x())) return view;  // nothing to frame
  if (lo.x() >= margin && lo.y() >= margin && hi.x() <= w - margin && hi.y() <= h - margin) {
    return view;
  }
  // The box in the view's pixels, at the view's scale; the new scale fits it into the
  // free area, never closer in than the view was.
  const Eigen::Vector2d size = (hi - lo).cwiseMax(Eigen::Vector2d(1.0, 1.0));
  const double shrink =
      std::min({1.0, (w - 2.0 * margin) / size.x(), (h - 2.0 * margin) / size.y()});
  const Eigen::Vector2d centre = view.to_world(0.5 * (lo + hi));
  return View::centered(centre, view.rotation_rad() + M_PI / 2.0,
                        std::min(w, h) / (view.px_per_m() * shrink), view.width(), view.height());
}

const Image& SceneRenderer::render(const maps::LaneGraph& graph, const ForecastScene& scene,
                                   const View& view, const Layers& layers) {
  if (scene.modes.size() != scene.probabilities.size()) {
    throw Error("render: forecast of '" + scene.target_id + "' has " +
                std::to_string(scene.modes.size()) + " modes but " +
                std::to_string(scene.probabilities.size()) + " probabilities");
  }
  if (view.width() != width() || view.height() != height()) {
    throw Error("render: view is " + std::to_string(view.width()) + "x" +
                std::to_string(view.height()) + " px but the renderer draws " +
                std::to_string(width()) + "x" + std::to_string(height()));
  }
  impl_->begin_batch();
  if (!scene_empty(graph, scene)) {
    internal::Painter p(impl_->batch, *impl_->font, view);
    p.lanes(graph, layers);
    const bool signals = layers.signals && p.signals(graph, scene);
    if (layers.vehicles) p.vehicles(scene, false, /*skip_target=*/layers.trajectories);
    p.trajectories(scene, layers);
    // The north arrow turns with the view: its slanted edges are drawn multisampled. The
    // rest is axis-aligned boxes, lines and text: drawn after the resolve, at one sample.
    if (layers.scale_bar && !view.north_up()) p.north_arrow();
    impl_->batch.begin_overlay();
    if (layers.trajectories && layers.probability_labels) p.probability_labels();
    const int side = std::min(width(), height());
    if (layers.header && side >= kMinOverlaySizePx) p.forecast_header(scene);
    if (layers.legend && side >= kMinLegendSizePx) p.forecast_legend(scene, signals);
    if (layers.scale_bar) p.scale_bar();
  }
  return impl_->draw();
}

const Image& SceneRenderer::render_map(const maps::LaneGraph& graph) {
  const ForecastScene none;
  const View view = view_of(ViewKind::kScene, graph, none);
  Layers layers;
  layers.successor_arrows = true;
  impl_->begin_batch();
  if (graph.size() > 0) {
    internal::Painter p(impl_->batch, *impl_->font, view);
    p.lanes(graph, layers);
    impl_->batch.begin_overlay();
    const int side = std::min(width(), height());
    if (side >= kMinOverlaySizePx) p.map_header(graph);
    if (side >= kMinLegendSizePx) p.map_legend();
    p.scale_bar();
  }
  return impl_->draw();
}

void SceneRenderer::warm_up() {
  const maps::LaneGraph graph = demo_graph();
  const ForecastScene scene = demo_scene();
  encode_png(render(graph, scene, view_of(ViewKind::kTarget, graph, scene)));
}

void render_map_png(const maps::LaneGraph& graph, const std::filesystem::path& path, int size_px) {
  check_image_size(size_px, size_px);
  SceneRenderer renderer(size_px, size_px);
  write_png(renderer.render_map(graph), path);
}

}  // namespace lgt::render
