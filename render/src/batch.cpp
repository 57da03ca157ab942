#include "batch.h"

#include <algorithm>
#include <cmath>

namespace lgt::render::internal {
namespace {

constexpr double kMiterLimit = 3.0;  // offset length / half width beyond which we clamp
// Points of a polyline closer than this to the simplified line are dropped before it is
// triangulated. Lane centerlines come resampled to fixed point counts, so straight roads
// carry many collinear points; each costs two triangles, and llvmpipe pays per triangle
// (more with 4x MSAA). An eighth of a pixel is below what 4 samples per pixel can show.
constexpr double kSimplifyPx = 0.125;

Vec2 normal_of(const Vec2& d) { return {-d.y(), d.x()}; }

int circle_segments(double radius) {
  return std::clamp(static_cast<int>(std::ceil(radius * 1.5)), 10, 64);
}

}  // namespace

std::vector<Vec2> dedupe(const std::vector<Vec2>& pts, double eps) {
  std::vector<Vec2> out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) {
    if (!p.allFinite()) continue;
    if (out.empty() || (p - out.back()).squaredNorm() > eps * eps) out.push_back(p);
  }
  return out;
}

std::vector<Vec2> simplify(const std::vector<Vec2>& pts, double tolerance) {
  const std::size_t n = pts.size();
  if (n < 3) return pts;
  // Douglas-Peucker with an explicit stack: keep the point farthest from the chord of each
  // span while it lies more than `tolerance` off it.
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, n - 1}};
  const double tol2 = tolerance * tolerance;
  while (!spans.empty()) {
    const auto [a, b] = spans.back();
    spans.pop_back();
    const Vec2 chord = pts[b] - pts[a];
    const double len2 = chord.squaredNorm();
    double worst = tol2;
    std::size_t at = 0;
    for (std::size_t i = a + 1; i < b; ++i) {
      const Vec2 d = pts[i] - pts[a];
      double dist2;
      if (len2 <= 0.0) {
        dist2 = d.squaredNorm();
      } else {
        const double t = std::clamp(d.dot(chord) / len2, 0.0, 1.0);
        dist2 = (d - t * chord).squaredNorm();
      }
      if (dist2 > worst) {
        worst = dist2;
        at = i;
      }
    }
    if (at != 0) {
      keep[at] = 1;
      spans.emplace_back(a, at);
      spans.emplace_back(at, b);
    }
  }
  std::vector<Vec2> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(pts[i]);
  }
  return out;
}

std::vector<Vec2> offset_polyline(const std::vector<Vec2>& pts, double offset) {
  const std::size_t n = pts.size();
  std::vector<Vec2> out(n);
  if (n < 2) {
    out = pts;
    return out;
  }
  std::vector<Vec2> normals(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    normals[i] = normal_of((pts[i + 1] - pts[i]).normalized());
  }
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 m;
    double scale = 1.0;
    if (i == 0) {
      m = normals[0];
    } else if (i == n - 1) {
      m = normals[n - 2];
    } else {
      const Vec2 sum = normals[i - 1] + normals[i];
      if (sum.squaredNorm() < 1e-12) {
        m = normals[i];
      } else {
        m = sum.normalized();
        scale = 1.0 / std::max(m.dot(normals[i]), 1.0 / kMiterLimit);
      }
    }
    out[i] = pts[i] + m * (offset * scale);
  }
  return out;
}

double polyline_length(const std::vector<Vec2>& pts) {
  double len = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) len += (pts[i] - pts[i - 1]).norm();
  return len;
}

Vec2 point_at(const std::vector<Vec2>& pts, double s, Vec2* tangent) {
  if (pts.empty()) return Vec2::Zero();
  if (pts.size() == 1) {
    if (tangent) *tangent = Vec2(1, 0);
    return pts[0];
  }
  double acc = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Vec2 d = pts[i] - pts[i - 1];
    const double l = d.norm();
    if (acc + l >= s || i + 1 == pts.size()) {
      const double t = l > 0 ? std::clamp((s - acc) / l, 0.0, 1.0) : 0.0;
      if (tangent) *tangent = l > 0 ? Vec2(d / l) : Vec2(1, 0);
      return pts[i - 1] + t * d;
    }
    acc += l;
  }
  return pts.back();
}

std::vector<Vec2> sub_polyline(const std::vector<Vec2>& pts, double s0, double s1) {
  std::vector<Vec2> out;
  if (pts.size() < 2 || s1 <= s0) return out;
  out.push_back(point_at(pts, s0));
  double acc = 0.0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    acc += (pts[i] - pts[i - 1]).norm();
    if (acc > s0 && acc < s1) out.push_back(pts[i]);
    if (acc >= s1) break;
  }
  out.push_back(point_at(pts, s1));
  return dedupe(out);
}

void Batch::triangle(const Vec2& a, const Vec2& b, const Vec2& c, Rgba color) {
  begin(color.a == 255 ? State::kOpaque : State::kBlended, 3);
  vertex(a, color);
  vertex(b, color);
  vertex(c, color);
}

void Batch::quad(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Rgba color) {
  triangle(a, b, c, color);
  triangle(a, c, d, color);
}

void Batch::rect(double x0, double y0, double x1, double y1, Rgba color) {
  quad({x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, color);
}

void Batch::convex_polygon(const std::vector<Vec2>& pts, Rgba color) {
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) triangle(pts[0], pts[i], pts[i + 1], color);
}

void Batch::disc(const Vec2& c, double radius, Rgba color, int segments) {
  const int n = segments > 0 ? segments : circle_segments(radius);
  Vec2 prev = c + Vec2(radius, 0);
  for (int i = 1; i <= n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    const Vec2 p = c + radius * Vec2(std::cos(a), std::sin(a));
    triangle(c, prev, p, color);
    prev = p;
  }
}

void Batch::ring(const Vec2& c, double radius, double width, Rgba color, int segments) {
  const int n = segments > 0 ? segments : circle_segments(radius);
  const double ri = std::max(radius - 0.5 * width, 0.0), ro = radius + 0.5 * width;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * M_PI * i / n, a1 = 2.0 * M_PI * (i + 1) / n;
    const Vec2 u0(std::cos(a0), std::sin(a0)), u1(std::cos(a1), std::sin(a1));
    quad(c + ri * u0, c + ro * u0, c + ro * u1, c + ri * u1, color);
  }
}

void Batch::polyline(const std::vector<Vec2>& raw, double width, Rgba color, double extend_px) {
  std::vector<Vec2> pts = simplify(dedupe(raw), kSimplifyPx);
  if (pts.size() < 2 || width <= 0.0) return;
  if (extend_px > 0.0) {
    pts.front() -= (pts[1] - pts[0]).normalized() * extend_px;
    const std::size_t n = pts.size();
    pts.back() += (pts[n - 1] - pts[n - 2]).normalized() * extend_px;
  }
  const std::vector<Vec2> left = offset_polyline(pts, 0.5 * width);
  const std::vector<Vec2> right = offset_polyline(pts, -0.5 * width);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    quad(left[i], right[i], right[i + 1], left[i + 1], color);
  }
}

void Batch::dashed(const std::vector<Vec2>& raw, double width, double dash_px, double gap_px,
                   Rgba color) {
  const std::vector<Vec2> pts = simplify(dedupe(raw), kSimplifyPx);
  if (pts.size() < 2) return;
  if (dash_px <= 0.0 || gap_px <= 0.0) return polyline(pts, width, color);
  const double total = polyline_length(pts);
  for (double s = 0.0; s < total; s += dash_px + gap_px) {
    polyline(sub_polyline(pts, s, std::min(s + dash_px, total)), width, color);
  }
}

void Batch::arrowhead(const Vec2& tip, const Vec2& dir, double length, double half_width,
                      Rgba color) {
  const Vec2 base = tip - dir * length;
  const Vec2 n = normal_of(dir) * half_width;
  triangle(tip, base + n, base - n, color);
}

void Batch::textured_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1,
                          float v1, Rgba c) {
  begin(State::kTextured, 6);
  const Vertex a{x0, y0, u0, v0, c.r, c.g, c.b, c.a}, b{x1, y0, u1, v0, c.r, c.g, c.b, c.a},
      d{x1, y1, u1, v1, c.r, c.g, c.b, c.a}, e{x0, y1, u0, v1, c.r, c.g, c.b, c.a};
  verts_.insert(verts_.end(), {a, b, d, a, d, e});
}

}  // namespace lgt::render::internal
