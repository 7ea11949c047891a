#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotsam::studio {

namespace {
double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

void OrbitCamera::frame(const render::Vec3& lo, const render::Vec3& hi, double aspect) {
  render::Camera c;
  c.fov_deg = kFovDeg;
  const render::CameraPose pose = render::frame_camera(c, lo, hi, aspect);
  // The framed eye as a direction and distance from the framed target
  const render::Vec3 d{pose.eye[0] - pose.target[0], pose.eye[1] - pose.target[1], pose.eye[2] - pose.target[2]};
  home_distance_ = std::max(1e-6, std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  home_elevation_ = std::asin(std::clamp(d[2] / home_distance_, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  home_azimuth_ = std::atan2(-d[0], -d[1]) * 180.0 / std::numbers::pi;
  home_target_ = pose.target;
  centre_ = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  framed_ = true;
  reset();
}

void OrbitCamera::reset() {
  target_ = home_target_;
  azimuth_deg_ = home_azimuth_;
  elevation_deg_ = home_elevation_;
  distance_ = home_distance_;
}

void OrbitCamera::orbit(double dx, double dy) {
  // Dragging right turns the scene to the right: the eye goes round the other way
  azimuth_deg_ = std::remainder(azimuth_deg_ - kDegreesPerPixel * dx, 360.0);
  elevation_deg_ = std::clamp(elevation_deg_ + kDegreesPerPixel * dy, -89.0, 89.0);
}

void OrbitCamera::pan(double dx, double dy, int height_px) {
  // Metres a pixel at the target's depth: the picture's height there over its pixels
  const double m_per_px = 2.0 * distance_ * std::tan(0.5 * radians(kFovDeg)) / std::max(1, height_px);
  const render::Vec3 e = eye_direction();
  // Right = forward x z (forward = -e), up = right x forward
  render::Vec3 r{e[1], -e[0], 0.0};
  const double rn = std::hypot(r[0], r[1]);
  if (rn < 1e-9) {
    const double a = radians(azimuth_deg_);  // looking straight down: right as the azimuth says
    r = {std::cos(a), -std::sin(a), 0.0};
  } else {
    r = {r[0] / rn, r[1] / rn, 0.0};
  }
  const render::Vec3 u{-e[1] * r[2] + e[2] * r[1], -e[2] * r[0] + e[0] * r[2], -e[0] * r[1] + e[1] * r[0]};
  // The picture follows the pointer: the target moves against the drag
  for (int k = 0; k < 3; ++k) target_[static_cast<std::size_t>(k)] += m_per_px * (-dx * r[static_cast<std::size_t>(k)] + dy * u[static_cast<std::size_t>(k)]);
}

void OrbitCamera::zoom(double factor) {
  if (factor > 0.0) distance_ = std::max(1e-4, distance_ / factor);
}

void OrbitCamera::look_along(ViewAxis axis) {
  target_ = centre_;
  distance_ = home_distance_;
  switch (axis) {
    case ViewAxis::front: azimuth_deg_ = 0.0, elevation_deg_ = 0.0; break;
    case ViewAxis::side: azimuth_deg_ = 90.0, elevation_deg_ = 0.0; break;
    case ViewAxis::top: azimuth_deg_ = 0.0, elevation_deg_ = 90.0; break;
  }
}

render::Vec3 OrbitCamera::eye_direction() const {
  // As render/camera.hpp's default direction: round from -y towards -x, up from the horizon
  const double az = radians(azimuth_deg_), el = radians(elevation_deg_);
  return {-std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
}

render::Camera OrbitCamera::camera() const {
  render::Camera c;
  c.fov_deg = kFovDeg;
  const render::Vec3 e = eye_direction();
  c.target = target_;
  c.position = render::Vec3{target_[0] + distance_ * e[0], target_[1] + distance_ * e[1], target_[2] + distance_ * e[2]};
  // Straight down: z is along the sight line, so up is the far side (+y turned by the azimuth)
  if (elevation_deg_ > 89.5) {
    const double az = radians(azimuth_deg_);
    c.up = {std::sin(az), std::cos(az), 0.0};
  }
  return c;
}

}  // namespace flotsam::studio
