// The 3D viewport's camera as the mouse moves it: a target, the eye's
// direction from it (azimuth round from the front, -y, towards -x;
// elevation above the horizon) and its distance. Orbit turns the direction,
// pan moves the target across the picture, zoom scales the distance; front,
// side and top look along y, x and down z. It hands render/ a Camera with
// the eye and target set (render/camera.hpp frames the rest). Plain data, no GL.
#pragma once

#include "camera.hpp"

namespace flotsam::studio {

enum class ViewAxis { front, side, top };  // looking along +y, along +x, down -z

class OrbitCamera {
 public:
  // The home view of the tank's box [lo, hi]: render/'s default framing
  // (from the front left above, the whole box in a picture of `aspect`).
  void frame(const render::Vec3& lo, const render::Vec3& hi, double aspect);
  bool framed() const { return framed_; }
  void reset();  // back to the home view

  // A drag of (dx, dy) pixels: orbit turns by kDegreesPerPixel a pixel
  // (elevation within +-89 deg); pan moves the target with the picture in a
  // viewport `height_px` high; zoom by `factor` (> 1: closer).
  void orbit(double dx, double dy);
  void pan(double dx, double dy, int height_px);
  void zoom(double factor);
  // Along an axis at the home view's distance, the target the box's centre
  void look_along(ViewAxis axis);

  render::Camera camera() const;  // perspective, eye and target set, z up
  double azimuth_deg() const { return azimuth_deg_; }
  double elevation_deg() const { return elevation_deg_; }
  double distance() const { return distance_; }
  const render::Vec3& target() const { return target_; }

  static constexpr double kDegreesPerPixel = 0.4;
  static constexpr double kFovDeg = 30.0;

 private:
  render::Vec3 eye_direction() const;  // unit, from the target towards the eye

  render::Vec3 home_target_{0.5, 0.5, 0.5}, centre_{0.5, 0.5, 0.5};
  double home_azimuth_ = 0.0, home_elevation_ = 0.0, home_distance_ = 1.0;
  render::Vec3 target_{0.5, 0.5, 0.5};
  double azimuth_deg_ = 0.0, elevation_deg_ = 0.0, distance_ = 1.0;
  bool framed_ = false;
};

}  // namespace flotsam::studio
