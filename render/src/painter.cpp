// Drawing conventions. Widths are given in metres with a floor in pixels, so that a whole-net
// view still shows every layer and a close-up keeps true proportions.
#include "painter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>

namespace lgt::render::internal {
namespace {

using maps::LaneMark;
using maps::LaneSegment;

// c over `under`, as an opaque colour (cheaper to draw than blending, see batch.h).
Rgba over(Rgba c, double a, Rgba under) {
  auto mix = [&](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(a * x + (1.0 - a) * y));
  };
  return {mix(c.r, under.r), mix(c.g, under.g), mix(c.b, under.b), 255};
}

Rgba with_alpha(Rgba c, double a) {
  c.a = static_cast<std::uint8_t>(std::lround(std::clamp(a, 0.0, 1.0) * 255.0));
  return c;
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// ":J3_0_1" -> "J3": internal lane ids are ":<junction>_<link>_<lane>".
std::string junction_of(const std::string& sumo_lane) {
  if (sumo_lane.empty() || sumo_lane[0] != ':') return sumo_lane;
  std::string s = sumo_lane.substr(1);
  for (int i = 0; i < 2; ++i) {
    const auto pos = s.rfind('_');
    if (pos == std::string::npos || pos == 0) break;
    s.resize(pos);
  }
  return s;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; counter-clockwise, no repeated end point.
std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

Rgba surface_color(const LaneSegment& s) {
  if (s.is_intersection) return palette::kJunctionLane;
  switch (s.type) {
    case maps::LaneType::kBike:
      return rgb(0xC6D6C0);
    case maps::LaneType::kBus:
      return rgb(0xD9C8C6);
    default:
      return palette::kRoad;
  }
}

// A "nice" length (1, 2 or 5 times a power of ten) not above x.
double nice_length(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double f : {5.0, 2.0, 1.0}) {
    if (f * p <= x) return f * p;
  }
  return p;
}

}  // namespace

std::vector<float> text_sizes_for(int width_px, int height_px) {
  const float base = std::clamp(std::round(std::min(width_px, height_px) / 58.0f), 9.0f, 44.0f);
  return {base, std::max(8.0f, std::round(base * 0.8f))};
}

std::vector<Vec2> Painter::px(const std::vector<Eigen::Vector2d>& w) const {
  std::vector<Vec2> out;
  out.reserve(w.size());
  for (const auto& p : w) out.push_back(view_.to_pixel(p));
  return out;
}

double Painter::m(double metres, double min_px) const {
  return std::max(metres * view_.px_per_m(), min_px);
}

// ---------------------------------------------------------------------------- lanes

void Painter::lanes(const maps::LaneGraph& graph, const Layers& layers) {
  if (!layers.lanes || graph.size() == 0) return;
  const double s = view_.px_per_m();
  Eigen::Vector2d vmin, vmax;
  view_.visible_bounds(vmin, vmax);
  std::vector<maps::SegmentId> visible;
  for (const LaneSegment& seg : graph.segments()) {
    if (seg.centerline.size() < 2) continue;
    Eigen::Vector2d lo = seg.centerline[0], hi = seg.centerline[0];
    for (const auto& p : seg.centerline) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double pad = seg.width_m;
    if (hi.x() + pad < vmin.x() || lo.x() - pad > vmax.x() || hi.y() + pad < vmin.y() ||
        lo.y() - pad > vmax.y()) {
      continue;
    }
    visible.push_back(seg.id);
  }
  const auto& segs = graph.segments();
  auto outline = [&](const LaneSegment& seg, double grow_m) {
    std::vector<Eigen::Vector2d> l = offset_polyline(seg.centerline, 0.5 * seg.width_m + grow_m);
    std::vector<Eigen::Vector2d> r = offset_polyline(seg.centerline, -0.5 * seg.width_m - grow_m);
    l.insert(l.end(), r.begin(), r.end());
    return l;
  };

  // Junction areas: the convex hull of each junction's internal lanes, under everything.
  std::map<std::string, std::vector<Vec2>> junctions;
  for (maps::SegmentId id : visible) {
    const LaneSegment& seg = segs[id];
    if (!seg.is_intersection) continue;
    std::vector<Vec2>& pts = junctions[junction_of(seg.sumo_lane)];
    for (const auto& p : outline(seg, 0.3)) pts.push_back(px(p));
  }
  for (const auto& [name, pts] : junctions) {
    b_.convex_polygon(convex_hull(pts), palette::kJunctionArea);
  }

  // Surfaces: junction lanes first, so that the roads' straight ends lie on top of them.
  const double extend = 0.25 * s;  // closes hairline gaps between consecutive pieces
  for (int pass = 0; pass < 2; ++pass) {
    for (maps::SegmentId id : visible) {
      const LaneSegment& seg = segs[id];
      if (seg.is_intersection != (pass == 0)) continue;
      b_.polyline(px(seg.centerline), m(seg.width_m, 1.0), surface_color(seg), extend);
    }
  }

  if (layers.centerlines && s >= 2.0) {
    const double w = m(0.12, 1.0);
    for (maps::SegmentId id : visible) {
      const LaneSegment& seg = segs[id];
      // Thin and translucent: the centerline is a reference, not a paint mark on the road.
      const Rgba c = seg.is_intersection ? over(palette::kCenterline, 0.35, palette::kJunctionLane)
                                         : over(palette::kCenterline, 0.55, surface_color(seg));
      b_.polyline(px(seg.centerline), w, c);
    }
  }

  if (layers.lane_marks && s >= 0.8) {
    for (maps::SegmentId id : visible) {
      const LaneSegment& seg = segs[id];
      if (seg.is_intersection) continue;  // junction lanes overlap; their borders are noise
      const double hw = 0.5 * seg.width_m;
      // Each shared border is drawn once, from the lane on its left (as the right border);
      // a border without a same-direction neighbour on the left is drawn by this lane.
      border(offset_polyline(seg.centerline, -hw), seg.right_mark, +1.0);
      if (!seg.left) border(offset_polyline(seg.centerline, hw), seg.left_mark, -1.0);
    }
  }

  if (layers.successor_arrows && s >= 0.8) arrows(graph, visible);
}

// our_side: +1 when this lane lies to the left of the border line (its right border).
void Painter::border(const std::vector<Eigen::Vector2d>& line, LaneMark mark, double our_side) {
  const double w = m(0.15, 1.0);
  const double dash = m(3.0, 5.0), gap = m(5.0, 5.0);
  // Two-line marks: each line's centre sits this far from the border, toward its side.
  const double sep_m = std::max(0.14, (0.5 * w + 0.75) / view_.px_per_m());
  auto side = [&](double sign) { return px(offset_polyline(line, sign * sep_m)); };
  switch (mark) {
    case LaneMark::kNone:
      b_.polyline(px(line), m(0.2, 1.3), palette::kRoadEdge);
      break;
    case LaneMark::kDashed:
      b_.dashed(px(line), w, dash, gap, palette::kLaneMark);
      break;
    case LaneMark::kSolid:
      b_.polyline(px(line), w, palette::kLaneMark);
      break;
    case LaneMark::kDashedSolid:  // dashed on our side: we may cross
      b_.dashed(side(our_side), w, dash, gap, palette::kLaneMark);
      b_.polyline(side(-our_side), w, palette::kLaneMark);
      break;
    case LaneMark::kSolidDashed:
      b_.polyline(side(our_side), w, palette::kLaneMark);
      b_.dashed(side(-our_side), w, dash, gap, palette::kLaneMark);
      break;
    case LaneMark::kDoubleSolid:
      b_.polyline(side(+1.0), w, palette::kOppositeMark);
      b_.polyline(side(-1.0), w, palette::kOppositeMark);
      break;
  }
}

void Painter::arrows(const maps::LaneGraph& graph, const std::vector<maps::SegmentId>& visible) {
  const auto& segs = graph.segments();
  const double w = m(0.22, 1.2);
  for (maps::SegmentId id : visible) {
    const LaneSegment& from = segs[id];
    const double len_from = polyline_length(from.centerline);
    for (maps::SegmentId to_id : from.successors) {
      if (to_id < 0 || static_cast<std::size_t>(to_id) >= segs.size()) continue;
      const LaneSegment& to = segs[to_id];
      const double len_to = polyline_length(to.centerline);
      const double a = std::min({4.0, 0.3 * len_from, 0.3 * len_to});
      if (a * view_.px_per_m() < 4.0) continue;
      std::vector<Eigen::Vector2d> path = sub_polyline(from.centerline, len_from - a, len_from);
      const std::vector<Eigen::Vector2d> tail = sub_polyline(to.centerline, 0.0, a);
      path.insert(path.end(), tail.begin(), tail.end());
      std::vector<Vec2> p = dedupe(px(path), 0.5);
      if (p.size() < 2) continue;
      const double head = std::min(m(1.6, 6.0), 0.6 * polyline_length(p));
      Vec2 dir;
      const double total = polyline_length(p);
      const Vec2 tip = point_at(p, total, &dir);
      b_.polyline(sub_polyline(p, 0.0, total - 0.7 * head), w, palette::kArrow);
      b_.arrowhead(tip, dir, head, 0.42 * head, palette::kArrow);
    }
  }
}

// ---------------------------------------------------------------------------- vehicles

bool Painter::signals(const maps::LaneGraph& graph, const ForecastScene& scene) {
  if (scene.signal_lanes == nullptr || graph.size() == 0) return false;
  const auto& lanes = *scene.signal_lanes;
  const std::size_t n = std::min(lanes.size(), scene.signal_states.size());
  Eigen::Vector2d vmin, vmax;
  view_.visible_bounds(vmin, vmax);
  bool drawn = false;
  // Green first, red last: where strokes of one approach overlap, red stays visible.
  for (const auto aspect :
       {core::SignalAspect::kGreen, core::SignalAspect::kAmber, core::SignalAspect::kRed}) {
    const Rgba color = aspect == core::SignalAspect::kRed     ? palette::kSignalRed
                       : aspect == core::SignalAspect::kAmber ? palette::kSignalAmber
                                                              : palette::kSignalGreen;
    for (std::size_t k = 0; k < n; ++k) {
      if (core::signal_aspect(scene.signal_states[k]) != aspect) continue;
      const auto& pieces = graph.pieces_of(lanes[k]);
      if (pieces.empty()) continue;
      const bool junction = !lanes[k].empty() && lanes[k][0] == ':';
      const LaneSegment& seg = graph.segment(junction ? pieces.front() : pieces.back());
      const auto& c = seg.centerline;
      if (c.size() < 2) continue;
      const Eigen::Vector2d at = junction ? c.front() : c.back();
      if ((at.array() < vmin.array() - 10.0).any() || (at.array() > vmax.array() + 10.0).any()) {
        continue;
      }
      const std::vector<Vec2> line = px(c);
      double length_px = 0.0;
      for (std::size_t i = 1; i < line.size(); ++i) length_px += (line[i] - line[i - 1]).norm();
      const double stroke_px = std::min(6.0 * view_.px_per_m(), length_px);
      const auto part =
          junction ? sub_polyline(line, 0.0, stroke_px)
                   : sub_polyline(line, std::max(0.0, length_px - 0.5 * stroke_px), length_px);
      if (part.size() < 2) continue;
      const double width = m(0.45 * seg.width_m, 2.0);
      b_.polyline(part, width + m(0.3, 1.0), rgb(0xFFFFFF));
      b_.polyline(part, width, color);
      drawn = true;
    }
  }
  return drawn;
}

bool Painter::on_picture(const core::VehicleState& v) const {
  const double len = std::max(v.length_m, 4.0 / view_.px_per_m());
  const double wid = std::max(v.width_m, 2.5 / view_.px_per_m());
  const Vec2 c = px(v.center_m);
  const double reach = 0.5 * std::hypot(len, wid) * view_.px_per_m() + m(0.6, 3.0) + 2.0;
  return c.x() >= -reach && c.y() >= -reach && c.x() <= view_.width() + reach &&
         c.y() <= view_.height() + reach;
}

void Painter::vehicles(const ForecastScene& scene, bool target_only, bool skip_target) {
  for (const core::VehicleState& v : scene.vehicles) {
    const bool is_target = !scene.target_id.empty() && v.id == scene.target_id;
    if ((target_only && !is_target) || (skip_target && is_target)) continue;
    // Off-picture vehicles are skipped: a view of a town shows few of its vehicles, and every
    // triangle costs llvmpipe set-up time even when it is clipped away.
    if (!on_picture(v)) continue;
    // Boxes keep a minimum on-screen size so that far views still show every vehicle.
    const double len = std::max(v.length_m, 4.0 / view_.px_per_m());
    const double wid = std::max(v.width_m, 2.5 / view_.px_per_m());
    const Eigen::Vector2d d(std::cos(v.heading_rad), std::sin(v.heading_rad));
    const Eigen::Vector2d n(-d.y(), d.x());
    auto at = [&](double fl, double fw) {
      return px(Eigen::Vector2d(v.center_m + fl * len * d + fw * wid * n));
    };
    const std::vector<Vec2> box = {at(0.5, 0.5), at(-0.5, 0.5), at(-0.5, -0.5), at(0.5, -0.5)};
    const bool driven =
        std::find(scene.driven_ids.begin(), scene.driven_ids.end(), v.id) != scene.driven_ids.end();
    if (driven) {  // a thick ring: the predictor, not SUMO, moves this one
      std::vector<Vec2> closed = box;
      closed.push_back(box[0]);
      closed.push_back(box[1]);
      b_.polyline(closed, m(0.9, 4.0), palette::kDriven);
    }
    if (is_target) {  // a soft halo sets the target apart from its neighbours
      const double halo = m(0.6, 3.0);
      std::vector<Vec2> closed = box;
      closed.push_back(box[0]);
      closed.push_back(box[1]);
      b_.polyline(closed, 2.0 * halo, rgb(0xFFFFFF));
    }
    b_.convex_polygon(box, class_color(v.cls));
    // Windshield: a pale band across the front third; the centre keeps the class colour.
    if (len * view_.px_per_m() >= 10.0) {
      b_.quad(at(0.36, 0.36), at(0.2, 0.4), at(0.2, -0.4), at(0.36, -0.36),
              over(rgb(0xFFFFFF), 0.6, class_color(v.cls)));
    }
    std::vector<Vec2> closed = box;
    closed.push_back(box[0]);
    closed.push_back(box[1]);
    b_.polyline(closed, is_target ? m(0.22, 2.0) : m(0.1, 1.0), palette::kOutline);
    // Turn signals: an amber light at the front and the rear corner of the signalled side
    // (both sides for hazard lights), ringed dark so that it shows on an orange car.
    for (const auto& [bit, side] :
         {std::pair{core::kLeftBlinker, 0.5}, {core::kRightBlinker, -0.5}}) {
      if ((v.blinkers & bit) == 0) continue;
      for (const double end : {0.5, -0.5}) {
        const Vec2 c = at(0.85 * end, 0.8 * side);
        const double r = m(0.45, 2.5);
        b_.disc(c, r + m(0.12, 1.0), palette::kOutline);
        b_.disc(c, r, palette::kBlinker);
      }
    }
  }
}

// ---------------------------------------------------------------------------- trajectories

void Painter::trajectories(const ForecastScene& scene, const Layers& layers) {
  if (!layers.trajectories) return;
  const core::VehicleState* target = nullptr;
  for (const auto& v : scene.vehicles) {
    if (v.id == scene.target_id) target = &v;
  }
  Eigen::Vector2d origin =
      target ? target->center_m
             : (!scene.history.empty() ? scene.history.back() : Eigen::Vector2d::Zero());
  const bool have_origin = target != nullptr || !scene.history.empty();
  auto from_origin = [&](const std::vector<Eigen::Vector2d>& pts) {
    std::vector<Eigen::Vector2d> out;
    out.reserve(pts.size() + 1);
    if (have_origin) out.push_back(origin);
    out.insert(out.end(), pts.begin(), pts.end());
    return px(out);
  };

  // Predictions, least probable first so that the likeliest lies on top.
  const std::size_t k = scene.modes.size();
  double sum = 0.0, pmax = 0.0;
  for (double p : scene.probabilities) {
    sum += std::max(p, 0.0);
    pmax = std::max(pmax, p);
  }
  std::vector<std::size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return scene.probabilities[a] < scene.probabilities[b];
  });
  const double w_pred = m(0.3, 2.2), w_true = m(0.35, 2.6);
  for (std::size_t i : order) {
    if (scene.modes[i].empty()) continue;
    const double p = sum > 0 ? std::max(scene.probabilities[i], 0.0) / sum : 1.0 / k;
    const double rel = pmax > 0 ? std::max(scene.probabilities[i], 0.0) / pmax : 1.0;
    const double alpha = 0.3 + 0.7 * rel;
    const std::vector<Vec2> line = from_origin(scene.modes[i]);
    b_.dashed(line, w_pred, m(1.4, 9.0), m(0.9, 6.0), with_alpha(palette::kPrediction, alpha));
    b_.disc(line.back(), 0.5 * w_pred + m(0.35, 2.5), with_alpha(palette::kPrediction, alpha));
    ends_.push_back({line.back(), p, alpha});
  }
  if (!scene.truth.empty()) {
    const std::vector<Vec2> line = from_origin(scene.truth);
    b_.polyline(line, w_true, palette::kTruth);
    b_.disc(line.back(), 0.5 * w_true + m(0.4, 3.0), palette::kTruth);
    b_.ring(line.back(), 0.5 * w_true + m(0.4, 3.0), 1.2, rgb(0xFFFFFF, 230));
  }
  if (scene.history.size() >= 2) b_.polyline(px(scene.history), w_true, palette::kHistory);
  if (layers.vehicles) vehicles(scene, /*target_only=*/true, false);
}

void Painter::probability_labels() {
  // Most probable first gets the best spot.
  std::stable_sort(ends_.begin(), ends_.end(),
                   [](const ModeEnd& a, const ModeEnd& b) { return a.prob > b.prob; });
  for (const ModeEnd& e : ends_) {
    label(fmt("%.2f", e.prob), e.p, m(0.8, 5.0), with_alpha(rgb(0x9E1518), 0.45 + 0.55 * e.alpha),
          1);
  }
}

bool Painter::label(const std::string& text, const Vec2& anchor, double gap, Rgba color, int size) {
  const double tw = font_.text_width(text, size), asc = font_.ascent(size),
               desc = font_.descent(size);
  const double pad = 2.0, h = asc + desc * 0.6 + 2 * pad, w = tw + 2 * pad;
  // Candidate boxes around the anchor: right, left, above, below, then diagonals.
  const std::vector<Vec2> offsets = {
      {gap, -h / 2},         {-gap - w, -h / 2},  {-w / 2, -gap - h},   {-w / 2, gap},
      {gap, -gap - h},       {gap, gap},          {-gap - w, -gap - h}, {-gap - w, gap},
      {gap, -1.5 * h - gap}, {gap, 0.5 * h + gap}};
  for (const Vec2& o : offsets) {
    const Eigen::Vector4d r(anchor.x() + o.x(), anchor.y() + o.y(), anchor.x() + o.x() + w,
                            anchor.y() + o.y() + h);
    if (r[0] < 0 || r[1] < 0 || r[2] > view_.width() || r[3] > view_.height()) continue;
    bool free = true;
    for (const auto& t : taken_) {
      if (r[0] < t[2] && t[0] < r[2] && r[1] < t[3] && t[1] < r[3]) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    taken_.push_back(r);
    b_.rect(r[0], r[1], r[2], r[3], rgb(0xFFFFFF, 205));
    font_.draw(b_, text, static_cast<float>(r[0] + pad), static_cast<float>(r[1] + pad + asc), size,
               color);
    return true;
  }
  return false;
}

// ---------------------------------------------------------------------------- overlays

void Painter::panel(const std::vector<Row>& rows, bool bottom, bool right) {
  if (rows.empty()) return;
  const double margin = std::round(font_.pixel_height(0) * 0.7),
               pad = std::round(font_.pixel_height(0) * 0.5);
  const double swatch = std::round(font_.pixel_height(0) * 2.0);
  bool any_swatch = false;
  double w = 0, h = 0;
  std::vector<double> row_h;
  for (const Row& r : rows) {
    any_swatch |= r.swatch != Swatch::kNone;
    w = std::max(w, static_cast<double>(font_.text_width(r.text, r.size)));
    const double rh = std::round((font_.ascent(r.size) + font_.descent(r.size)) * 1.25);
    row_h.push_back(rh);
    h += rh;
  }
  if (any_swatch) w += swatch + pad;
  const double x0 = right ? view_.width() - margin - w - 2 * pad : margin;
  const double y0 = bottom ? view_.height() - margin - h - 2 * pad : margin;
  b_.rect(x0, y0, x0 + w + 2 * pad, y0 + h + 2 * pad, rgb(0xFFFFFF, 215));
  const Rgba frame = rgb(0x9AA0A6, 200);
  b_.polyline({{x0, y0},
               {x0 + w + 2 * pad, y0},
               {x0 + w + 2 * pad, y0 + h + 2 * pad},
               {x0, y0 + h + 2 * pad},
               {x0, y0},
               {x0 + w + 2 * pad, y0}},
              1.0, frame);
  taken_.emplace_back(x0, y0, x0 + w + 2 * pad, y0 + h + 2 * pad);
  double y = y0 + pad;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double mid = y + row_h[i] / 2;
    double tx = x0 + pad;
    if (any_swatch) {
      const double sx0 = tx, sx1 = tx + swatch, lw = std::max(2.0, font_.pixel_height(0) / 6.0);
      switch (r.swatch) {
        case Swatch::kLine:
          b_.polyline({{sx0, mid}, {sx1, mid}}, lw, r.color);
          break;
        case Swatch::kSignals: {
          const double third = (sx1 - sx0) / 3.0, w = 1.6 * lw;
          b_.polyline({{sx0, mid}, {sx0 + third, mid}}, w, palette::kSignalRed);
          b_.polyline({{sx0 + third, mid}, {sx0 + 2 * third, mid}}, w, palette::kSignalAmber);
          b_.polyline({{sx0 + 2 * third, mid}, {sx1, mid}}, w, palette::kSignalGreen);
          break;
        }
        case Swatch::kDashed:
          b_.dashed({{sx0, mid}, {sx1, mid}}, lw, swatch / 3.5, swatch / 6.0, r.color);
          break;
        case Swatch::kBox: {
          const double bh = row_h[i] * 0.55, bw = swatch * 0.6;
          const double cx = (sx0 + sx1) / 2;
          b_.rect(cx - bw / 2, mid - bh / 2, cx + bw / 2, mid + bh / 2, r.color);
          if (r.color2.a > 0) {
            b_.polyline({{cx - bw / 2, mid - bh / 2},
                         {cx + bw / 2, mid - bh / 2},
                         {cx + bw / 2, mid + bh / 2},
                         {cx - bw / 2, mid + bh / 2},
                         {cx - bw / 2, mid - bh / 2},
                         {cx + bw / 2, mid - bh / 2}},
                        1.0, r.color2);
          }
          break;
        }
        case Swatch::kLaneMark: {
          const double bh = row_h[i] * 0.7;
          b_.rect(sx0, mid - bh / 2, sx1, mid + bh / 2, r.color2);
          const Rgba& c = r.color;
          const double lw2 = std::max(1.5, lw * 0.75);
          switch (r.mark) {
            case MarkSample::kDashed:
              b_.dashed({{sx0, mid}, {sx1, mid}}, lw2, swatch / 4, swatch / 5, c);
              break;
            case MarkSample::kSolid:
              b_.polyline({{sx0, mid}, {sx1, mid}}, lw2, c);
              break;
            case MarkSample::kDashedSolid:
              b_.dashed({{sx0, mid - lw2}, {sx1, mid - lw2}}, lw2, swatch / 4, swatch / 5, c);
              b_.polyline({{sx0, mid + lw2}, {sx1, mid + lw2}}, lw2, c);
              break;
            case MarkSample::kDouble:
              b_.polyline({{sx0, mid - lw2}, {sx1, mid - lw2}}, lw2, c);
              b_.polyline({{sx0, mid + lw2}, {sx1, mid + lw2}}, lw2, c);
              break;
            case MarkSample::kEdge:
              b_.polyline({{sx0, mid + bh / 2 - lw2 / 2}, {sx1, mid + bh / 2 - lw2 / 2}}, lw2 * 1.3,
                          c);
              break;
          }
          break;
        }
        case Swatch::kArrow: {
          const double head = swatch * 0.35;
          b_.polyline({{sx0, mid}, {sx1 - head * 0.7, mid}}, std::max(1.2, lw * 0.6), r.color);
          b_.arrowhead({sx1, mid}, {1, 0}, head, head * 0.42, r.color);
          break;
        }
        case Swatch::kNone:
          break;
      }
      tx += swatch + pad;
    }
    const double base = mid + (font_.ascent(r.size) - font_.descent(r.size)) / 2;
    font_.draw(b_, r.text, static_cast<float>(tx), static_cast<float>(base), r.size,
               r.color.a > 6 && r.swatch == Swatch::kNone ? r.color : palette::kText);
    y += row_h[i];
  }
}

void Painter::forecast_header(const ForecastScene& scene) {
  std::vector<Row> rows;
  std::string first;
  const core::VehicleState* target = nullptr;
  for (const auto& v : scene.vehicles) {
    if (v.id == scene.target_id) target = &v;
  }
  if (!scene.target_id.empty()) {
    first = "vehicle " + scene.target_id;
    if (target) first += " (" + std::string(class_name(target->cls)) + ")";
    first += "   ";
  }
  first += "t0 = " + fmt("%.1f s", scene.time_s);
  rows.push_back({first, Swatch::kNone, palette::kText, {}, 0});
  if (scene.metrics) {
    const core::ForecastScore& mt = *scene.metrics;
    rows.push_back({"minADE6 " + fmt("%.2f m", mt.min_ade6) + "   minFDE6 " +
                        fmt("%.2f m", mt.min_fde6) + (mt.miss6 ? "   miss" : "   hit"),
                    Swatch::kNone,
                    mt.miss6 ? rgb(0xB3261E) : palette::kText,
                    {},
                    0});
    rows.push_back({"brier-minFDE6 " + fmt("%.2f m", mt.brier_min_fde6) + "   minFDE1 " +
                        fmt("%.2f m", mt.min_fde1),
                    Swatch::kNone,
                    palette::kText,
                    {},
                    1});
  } else if (!scene.modes.empty()) {
    rows.push_back({"not graded", Swatch::kNone, rgb(0x5F6368), {}, 1});
  }
  if (!scene.title.empty()) rows.push_back({scene.title, Swatch::kNone, rgb(0x5F6368), {}, 1});
  panel(rows, false, false);
}

void Painter::map_header(const maps::LaneGraph& graph) {
  std::size_t junction = 0;
  std::map<std::string, int> lanes;
  for (const auto& s : graph.segments()) {
    junction += s.is_intersection ? 1 : 0;
    lanes[s.sumo_lane] = 1;
  }
  const auto [lo, hi] = [&] {
    Eigen::Vector2d a = Eigen::Vector2d::Constant(1e300), b = Eigen::Vector2d::Constant(-1e300);
    for (const auto& s : graph.segments()) {
      for (const auto& p : s.centerline) {
        a = a.cwiseMin(p);
        b = b.cwiseMax(p);
      }
    }
    return std::make_pair(a, b);
  }();
  std::vector<Row> rows;
  rows.push_back({"lane graph: " + std::to_string(graph.size()) + " segments, " +
                      std::to_string(junction) + " in junctions",
                  Swatch::kNone,
                  palette::kText,
                  {},
                  0});
  rows.push_back({std::to_string(lanes.size()) + " SUMO lanes   " + fmt("%.0f", hi.x() - lo.x()) +
                      " m x " + fmt("%.0f m", hi.y() - lo.y()) +
                      (graph.lefthand() ? "   left-hand traffic" : ""),
                  Swatch::kNone,
                  rgb(0x5F6368),
                  {},
                  1});
  panel(rows, false, false);
}

void Painter::forecast_legend(const ForecastScene& scene, bool signals_drawn) {
  std::vector<Row> rows;
  if (!scene.history.empty()) rows.push_back({"history", Swatch::kLine, palette::kHistory, {}, 1});
  if (!scene.truth.empty()) rows.push_back({"ground truth", Swatch::kLine, palette::kTruth, {}, 1});
  if (!scene.modes.empty()) {
    rows.push_back(
        {std::to_string(scene.modes.size()) +
             (scene.modes.size() == 1 ? " prediction" : " predictions (opacity: probability)"),
         Swatch::kDashed,
         palette::kPrediction,
         {},
         1});
  }
  // Only what the picture shows: a scene's vehicles reach beyond its frame.
  std::vector<const core::VehicleState*> shown;
  for (const auto& v : scene.vehicles) {
    if (on_picture(v)) shown.push_back(&v);
  }
  bool seen[core::kNumAgentClasses] = {};
  for (const auto* v : shown) seen[static_cast<int>(v->cls)] = true;
  for (int c = 0; c < core::kNumAgentClasses; ++c) {
    if (!seen[c]) continue;
    const auto cls = static_cast<core::AgentClass>(c);
    rows.push_back({class_name(cls), Swatch::kBox, class_color(cls), palette::kOutline, 1});
  }
  bool any_driven = false;
  for (const auto* v : shown) {
    any_driven = any_driven || std::find(scene.driven_ids.begin(), scene.driven_ids.end(), v->id) !=
                                   scene.driven_ids.end();
  }
  if (any_driven) {
    rows.push_back({"driven by the predictor", Swatch::kBox, rgb(0xFFFFFF), palette::kDriven, 1});
  }
  if (std::any_of(shown.begin(), shown.end(),
                  [](const core::VehicleState* v) { return v->blinkers != 0; })) {
    rows.push_back({"turn signal on", Swatch::kBox, palette::kBlinker, palette::kOutline, 1});
  }
  if (signals_drawn) {
    rows.push_back({"traffic light red / amber / green", Swatch::kSignals, {}, {}, 1});
  }
  panel(rows, true, false);
}

void Painter::map_legend() {
  const auto mark = [](const char* text, MarkSample sample, Rgba c) {
    return Row{text, Swatch::kLaneMark, c, palette::kRoad, 1, sample};
  };
  std::vector<Row> rows = {
      mark("lane change allowed", MarkSample::kDashed, palette::kLaneMark),
      mark("no lane change", MarkSample::kSolid, palette::kLaneMark),
      mark("one way (dashed side may cross)", MarkSample::kDashedSolid, palette::kLaneMark),
      mark("opposite direction", MarkSample::kDouble, palette::kOppositeMark),
      mark("road edge", MarkSample::kEdge, palette::kRoadEdge),
      {"junction", Swatch::kBox, palette::kJunctionLane, palette::kJunctionArea, 1},
      {"successor", Swatch::kArrow, palette::kArrow, {}, 1},
  };
  panel(rows, true, false);
}

void Painter::scale_bar() {
  const double s = view_.px_per_m();
  const double len_m = nice_length(0.2 * view_.width() / s);
  const double len_px = len_m * s;
  const double margin = std::round(font_.pixel_height(0) * 0.9);
  const double x1 = view_.width() - margin, x0 = x1 - len_px, y = view_.height() - margin;
  const double tick = std::round(font_.pixel_height(1) * 0.5),
               lw = std::max(2.0, font_.pixel_height(0) / 8.0);
  const std::string text =
      len_m >= 1000 ? fmt("%.0f km", len_m / 1000) : fmt(len_m < 1 ? "%.1f m" : "%.0f m", len_m);
  const double tw = font_.text_width(text, 1);
  b_.rect(x0 - 6, y - tick - font_.pixel_height(1) * 1.3 - 4, x1 + 6, y + lw + 4,
          rgb(0xFFFFFF, 190));
  b_.rect(x0, y - lw / 2, x1, y + lw / 2, palette::kText);
  b_.rect(x0 - lw / 2, y - tick, x0 + lw / 2, y + lw / 2, palette::kText);
  b_.rect(x1 - lw / 2, y - tick, x1 + lw / 2, y + lw / 2, palette::kText);
  font_.draw(b_, text, static_cast<float>((x0 + x1) / 2 - tw / 2), static_cast<float>(y - tick - 2),
             1, palette::kText);
}

void Painter::north_arrow() {
  const double r = std::round(font_.pixel_height(0) * 1.2);
  const double margin = std::round(font_.pixel_height(0) * 0.7);
  const Vec2 c(view_.width() - margin - r, margin + r);
  const double a = view_.screen_angle(M_PI / 2.0);  // where world north points on screen
  const Vec2 dir(std::cos(a), -std::sin(a));
  b_.disc(c, r, rgb(0xFFFFFF, 215));
  b_.ring(c, r, 1.0, rgb(0x9AA0A6, 220));
  const Vec2 n(-dir.y(), dir.x());
  b_.triangle(c + dir * (0.8 * r), c + n * (0.32 * r), c - n * (0.32 * r), palette::kText);
  b_.triangle(c - dir * (0.8 * r), c + n * (0.32 * r), c - n * (0.32 * r), rgb(0xB0B5BB));
  const float tw = font_.text_width("N", 1);
  taken_.emplace_back(c.x() - r - tw - 6.0, c.y() - r, c.x() + r, c.y() + r);  // labels keep off
  font_.draw(b_, "N", static_cast<float>(c.x() - r - tw - 4),
             static_cast<float>(c.y() + font_.ascent(1) / 2), 1, palette::kText);
}

}  // namespace lgt::render::internal
