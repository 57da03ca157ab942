// Where the world (SUMO metres, x east, y north) lands in a picture (pixels, x right, y down,
// origin at the top-left corner of the top-left pixel; pixel (i, j) covers [i, i+1) x [j, j+1)).
#pragma once

#include <Eigen/Core>

namespace lgt::render {

class View {
 public:
  View() = default;
  // The point `center` at the middle of the image, the world direction `up_heading_rad`
  // (math convention: 0 = +x, counter-clockwise) pointing to the top of the image, and
  // `extent_m` metres across the shorter image side. Throws lgt::InputError on a bad size
  // or a non-positive / non-finite extent.
  static View centered(const Eigen::Vector2d& center, double up_heading_rad, double extent_m,
                       int width_px, int height_px);
  // North up, the box [min, max] fitted into the image with `margin_frac` of the shorter
  // side left free on each side; a degenerate box gets at least 20 m across.
  static View fit(const Eigen::Vector2d& min, const Eigen::Vector2d& max, int width_px,
                  int height_px, double margin_frac = 0.04);

  Eigen::Vector2d to_pixel(const Eigen::Vector2d& world) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& pixel) const;
  // The image direction (radians, screen convention: 0 = right, counter-clockwise as seen
  // on screen) of a world heading.
  double screen_angle(double world_heading_rad) const { return world_heading_rad - rotation_rad_; }

  double px_per_m() const { return px_per_m_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // World heading that points up in the image minus pi/2 (0 for north-up views).
  double rotation_rad() const { return rotation_rad_; }
  bool north_up() const { return rotation_rad_ == 0.0; }
  // World-frame axis-aligned box that contains everything visible.
  void visible_bounds(Eigen::Vector2d& min, Eigen::Vector2d& max) const;

 private:
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double rotation_rad_ = 0.0, cos_ = 1.0, sin_ = 0.0;
  double px_per_m_ = 1.0;
  int width_ = 1, height_ = 1;
};

}  // namespace lgt::render
