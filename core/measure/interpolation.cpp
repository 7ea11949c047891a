#include "measure/interpolation.hpp"

#include <cmath>
#include <limits>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/particles.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {
template <class Kernel>
std::vector<double> interpolate(const Snapshot& snap, const std::vector<std::array<double, 3>>& points,
                                const InterpolationOptions& o) {
  const bool three_d = snap.dimension == 3;
  const Kernel kernel(static_cast<Real>(o.smoothing_length), snap.dimension);
  const double support = 2.0 * o.smoothing_length;
  std::vector<double> out(points.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < points.size(); ++k) {
    double sum = 0.0, weight = 0.0;
    for (std::size_t j = 0; j < snap.size(); ++j) {
      if (snap.kind[j] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
      const double dx = points[k][0] - snap.x[j], dy = points[k][1] - snap.y[j];
      const double r = three_d ? std::sqrt(dx * dx + dy * dy + (points[k][2] - snap.z[j]) * (points[k][2] - snap.z[j]))
                               : std::hypot(dx, dy);
      if (r >= support) continue;
      const double w = kernel.value(static_cast<Real>(r)) * o.particle_mass / snap.density[j];
      sum += w * snap.pressure[j];
      weight += w;
    }
    if (weight > 0) out[k] = sum / weight;
  }
  return out;
}
}  // namespace

std::vector<double> interpolate_pressure(const Snapshot& snap, const std::vector<std::array<double, 2>>& points,
                                         const InterpolationOptions& options) {
  std::vector<std::array<double, 3>> at;
  at.reserve(points.size());
  for (const std::array<double, 2>& q : points) at.push_back({q[0], q[1], 0.0});
  return interpolate_pressure_xyz(snap, at, options);
}

std::vector<double> interpolate_pressure_xyz(const Snapshot& snap, const std::vector<std::array<double, 3>>& points,
                                         const InterpolationOptions& options) {
  if (options.kernel == KernelType::cubic) return interpolate<CubicSplineKernel>(snap, points, options);
  return interpolate<WendlandC2Kernel>(snap, points, options);
}

}  // namespace flotsam
