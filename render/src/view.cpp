#include "lgt/render/view.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lgt/maps/error.h"
#include "lgt/render/context.h"

namespace lgt::render {

View View::centered(const Eigen::Vector2d& center, double up_heading_rad, double extent_m,
                    int width_px, int height_px) {
  check_image_size(width_px, height_px);
  if (!(extent_m > 0.0) || !std::isfinite(extent_m)) {
    throw InputError("view extent must be a positive number of metres, got " +
                     std::to_string(extent_m));
  }
  if (!center.allFinite() || !std::isfinite(up_heading_rad)) {
    throw InputError("view centre or heading is not finite");
  }
  View v;
  v.center_ = center;
  // Rotate the world by -(heading - pi/2) so that the heading points along screen +y (up).
  v.rotation_rad_ = up_heading_rad - M_PI / 2.0;
  v.cos_ = std::cos(v.rotation_rad_);
  v.sin_ = std::sin(v.rotation_rad_);
  v.width_ = width_px;
  v.height_ = height_px;
  v.px_per_m_ = std::min(width_px, height_px) / extent_m;
  return v;
}

View View::fit(const Eigen::Vector2d& min, const Eigen::Vector2d& max, int width_px, int height_px,
               double margin_frac) {
  check_image_size(width_px, height_px);
  const Eigen::Vector2d c = 0.5 * (min + max);
  const Eigen::Vector2d size = (max - min).cwiseMax(Eigen::Vector2d(20.0, 20.0));
  const double free_w = width_px - 2.0 * margin_frac * std::min(width_px, height_px);
  const double free_h = height_px - 2.0 * margin_frac * std::min(width_px, height_px);
  const double ppm = std::min(std::max(free_w, 1.0) / size.x(), std::max(free_h, 1.0) / size.y());
  View v = centered(c, M_PI / 2.0, std::min(width_px, height_px) / ppm, width_px, height_px);
  v.rotation_rad_ = 0.0;
  v.cos_ = 1.0;
  v.sin_ = 0.0;
  return v;
}

Eigen::Vector2d View::to_pixel(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d d = world - center_;
  // Local frame: rotate by -rotation_rad_.
  const double lx = cos_ * d.x() + sin_ * d.y();
  const double ly = -sin_ * d.x() + cos_ * d.y();
  return {0.5 * width_ + lx * px_per_m_, 0.5 * height_ - ly * px_per_m_};
}

Eigen::Vector2d View::to_world(const Eigen::Vector2d& pixel) const {
  const double lx = (pixel.x() - 0.5 * width_) / px_per_m_;
  const double ly = (0.5 * height_ - pixel.y()) / px_per_m_;
  return center_ + Eigen::Vector2d(cos_ * lx - sin_ * ly, sin_ * lx + cos_ * ly);
}

void View::visible_bounds(Eigen::Vector2d& min, Eigen::Vector2d& max) const {
  min = Eigen::Vector2d::Constant(1e300);
  max = Eigen::Vector2d::Constant(-1e300);
  for (const Eigen::Vector2d& corner :
       {Eigen::Vector2d(0, 0), Eigen::Vector2d(width_, 0), Eigen::Vector2d(0, height_),
        Eigen::Vector2d(width_, height_)}) {
    const Eigen::Vector2d w = to_world(corner);
    min = min.cwiseMin(w);
    max = max.cwiseMax(w);
  }
}

}  // namespace lgt::render
