#include "measure/floating_equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "measure/energy.hpp"
#include "sph/particles.hpp"

namespace flotsam {

double cylinder_centre_above_level(double radius, double submerged_area) {
  double lo = 0.0, hi = 2 * radius;
  for (int k = 0; k < 200; ++k) {
    const double d = 0.5 * (lo + hi), a = radius - d;
    const double area = radius * radius * std::acos(a / radius) - a * std::sqrt(2 * radius * d - d * d);
    (area < submerged_area ? lo : hi) = d;
  }
  return radius - 0.5 * (lo + hi);
}

double box_centre_above_level(double breadth, double height, double submerged_area) {
  return 0.5 * height - submerged_area / breadth;
}

double sphere_centre_above_level(double radius, double submerged_volume) {
  constexpr double pi = 3.14159265358979323846;
  double lo = 0.0, hi = 2 * radius;
  for (int k = 0; k < 200; ++k) {
    const double d = 0.5 * (lo + hi);
    const double volume = pi * d * d * (3 * radius - d) / 3;
    (volume < submerged_volume ? lo : hi) = d;
  }
  return radius - 0.5 * (lo + hi);
}

std::vector<double> floating_sample_times(double end_time) {
  std::vector<double> times;
  for (double t = 0.02; t <= end_time + 1e-9; t += 0.02) times.push_back(t);
  return times;
}

void FloatingEquilibrium::add(double t, const Snapshot& s) {
  if (t < o_.window_start - 1e-9) return;
  const bool three_d = o_.dimension == 3;
  sum_ += three_d ? s.bodies.at(o_.body).z : s.bodies.at(o_.body).y;
  ++n_;
  const auto count = static_cast<double>(
      std::count(s.kind.begin(), s.kind.end(), static_cast<std::uint8_t>(ParticleKind::fluid)));
  const double body = o_.body_mass / o_.rest_density;
  const double area = three_d ? o_.tank_width * o_.tank_breadth : o_.tank_width;  // m^2 (3D) or m
  level_ = (count * o_.particle_mass / o_.rest_density + body) / area;
  compressed_level_ = (fluid_volume(s, o_.particle_mass) + body) / area;
}

double FloatingEquilibrium::mean_y() const {
  return n_ > 0 ? sum_ / static_cast<double>(n_) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace flotsam
