// Triangles in pixel space (x right, y down), drawn in submission order. Consecutive
// triangles of one state (opaque, translucent, textured text) form a run, one draw call
// each: llvmpipe pays per fragment for texturing and blending, so opaque shapes are drawn
// with neither (most of the picture), and layers use opaque colours where they can. Runs
// from begin_overlay() on are drawn after the multisample resolve, at one sample per pixel.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "lgt/render/image.h"

namespace lgt::render::internal {

using Vec2 = Eigen::Vector2d;

struct Vertex {
  float x, y, u, v;
  std::uint8_t r, g, b, a;
};

class Batch {
 public:
  enum class State : std::uint8_t { kOpaque, kBlended, kTextured };
  struct Run {
    std::size_t first = 0, count = 0;
    State state = State::kOpaque;
  };
  void clear() {
    verts_.clear();
    runs_.clear();
    overlay_run_ = kNoOverlay;
  }
  const std::vector<Run>& runs() const { return runs_; }
  // What is added from now on is the overlay, drawn after the multisample resolve.
  void begin_overlay() {
    if (overlay_run_ == kNoOverlay) overlay_run_ = runs_.size();
  }
  // Index of the first overlay run (runs().size() when there is none).
  std::size_t overlay_run() const { return std::min(overlay_run_, runs_.size()); }
  void set_white_texel(float u, float v) {
    wu_ = u;
    wv_ = v;
  }
  const std::vector<Vertex>& vertices() const { return verts_; }

  void triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba color);
  void quad(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d,
            Rgba color);  // a b c d around
  void rect(double x0, double y0, double x1, double y1, Rgba color);
  void convex_polygon(const std::vector<Vec2>& pts, Rgba color);  // triangle fan
  void disc(const Vec2& c, double radius, Rgba color, int segments = 0);
  void ring(const Vec2& c, double radius, double width, Rgba color, int segments = 0);
  // A thick polyline with miter joins (bevelled past a miter limit); width in pixels;
  // extend_px lengthens both ends along their tangents.
  void polyline(const std::vector<Vec2>& pts, double width, Rgba color, double extend_px = 0.0);
  // Dashes of dash_px with gaps of gap_px along the polyline, starting with a dash.
  void dashed(const std::vector<Vec2>& pts, double width, double dash_px, double gap_px,
              Rgba color);
  // A filled arrowhead with its tip at `tip`, pointing along `dir` (unit).
  void arrowhead(const Vec2& tip, const Vec2& dir, double length, double half_width, Rgba color);
  void textured_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                     Rgba color);

 private:
  void begin(State s, std::size_t n) {
    if (runs_.empty() || runs_.back().state != s || runs_.size() == overlay_run_) {
      runs_.push_back({verts_.size(), 0, s});
    }
    runs_.back().count += n;
  }
  void vertex(const Vec2& p, Rgba c) {
    verts_.push_back(
        {static_cast<float>(p.x()), static_cast<float>(p.y()), wu_, wv_, c.r, c.g, c.b, c.a});
  }
  std::vector<Vertex> verts_;
  static constexpr std::size_t kNoOverlay = static_cast<std::size_t>(-1);
  std::vector<Run> runs_;
  std::size_t overlay_run_ = kNoOverlay;
  float wu_ = 0.0f, wv_ = 0.0f;
};

// Removes points closer than eps to their predecessor.
std::vector<Vec2> dedupe(const std::vector<Vec2>& pts, double eps = 1e-3);
// The polyline without the interior points that lie within `tolerance` of the line through
// the points kept (Douglas-Peucker); the end points are always kept.
std::vector<Vec2> simplify(const std::vector<Vec2>& pts, double tolerance);
// The polyline shifted sideways by `offset` (positive = to the left of travel in a y-up
// frame, i.e. toward the normal (-dy, dx)), with mitered corners.
std::vector<Vec2> offset_polyline(const std::vector<Vec2>& pts, double offset);
double polyline_length(const std::vector<Vec2>& pts);
// The point at arc length s (clamped) and the unit tangent there.
Vec2 point_at(const std::vector<Vec2>& pts, double s, Vec2* tangent = nullptr);
// The piece of the polyline between arc lengths s0 < s1.
std::vector<Vec2> sub_polyline(const std::vector<Vec2>& pts, double s0, double s1);

}  // namespace lgt::render::internal
