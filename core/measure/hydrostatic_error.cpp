#include "measure/hydrostatic_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "measure/energy.hpp"

namespace flotsam {

double tait_hydrostatic_pressure(const TaitColumn& f, double depth) {
  const double e = (f.gamma - 1) / f.gamma;
  return f.stiffness * (std::pow(1 + e * f.rest_density * f.gravity * depth / f.stiffness, 1 / e) - 1);
}

std::vector<double> hydrostatic_sample_times(double end_time) {
  const double settle = end_time - 0.5;
  std::vector<double> times;
  for (int k = 0; k <= 50; ++k) {
    const double t = settle + 0.01 * k;
    if (t > 0) times.push_back(t);
  }
  return times;
}

HydrostaticProfile::HydrostaticProfile(const HydrostaticOptions& options) : o_(options) {
  for (double y = o_.spacing; y <= o_.rest_level - 3.0 * o_.spacing + 1e-9; y += o_.spacing) points_.push_back({o_.x, y, 0.0});
  pressure_sum_.assign(points_.size(), 0.0);
}

void HydrostaticProfile::add(const Snapshot& s) {
  if (samples_ == 0 && s.dimension == 3) {
    // The line is vertical along z at (x, y).
    for (std::array<double, 3>& q : points_) q = {o_.x, o_.y, q[1]};
  }
  if (samples_ == 0) dimension_ = s.dimension;
  if (s.dimension != dimension_) throw std::invalid_argument("HydrostaticProfile::add: snapshots of two dimensions");
  const double area = s.dimension == 3 ? o_.tank_width * o_.tank_breadth : o_.tank_width;
  level_sum_ += fluid_volume(s, o_.interpolation.particle_mass) / area;
  const std::vector<double> p = interpolate_pressure_xyz(s, points_, o_.interpolation);
  for (std::size_t k = 0; k < p.size(); ++k) pressure_sum_[k] += p[k];
  ++samples_;
}

HydrostaticResult HydrostaticProfile::result() const {
  if (samples_ == 0) throw std::logic_error("HydrostaticProfile::result: no samples");
  const double n = static_cast<double>(samples_);
  HydrostaticResult r;
  r.level = level_sum_ / n;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    HydrostaticRow row;
    row.y = points_[k][dimension_ == 3 ? 2 : 1];
    row.pressure = pressure_sum_[k] / n;
    row.exact = tait_hydrostatic_pressure(o_.fluid, r.level - row.y);
    row.relative_error = std::abs(row.pressure - row.exact) / row.exact;
    // NaN (no fluid around a point) is the worst error there is, not none.
    r.worst = std::isnan(row.relative_error) ? std::numeric_limits<double>::quiet_NaN()
                                             : std::max(r.worst, row.relative_error);
    r.rows.push_back(row);
  }
  return r;
}

}  // namespace flotsam
