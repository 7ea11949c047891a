#include "measure/wave_gauge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

template <class Kernel>
double height(const Snapshot& s, double x, double y, const InterpolationOptions& o, double spacing) {
  const bool three_d = s.dimension == 3;
  const Kernel kernel(static_cast<Real>(o.smoothing_length), s.dimension);
  const double support = 2 * o.smoothing_length;
  // The vertical (y in 2D, z in 3D) of each particle.
  const std::vector<float>& up = three_d ? s.z : s.y;
  // The water within a support of the line: its height, its distance from
  // the line across (2D: signed along x; 3D: in the x-y plane), its volume.
  std::vector<std::array<double, 3>> near;  // height, across, volume
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != 0 || std::abs(s.x[i] - x) >= support) continue;
    const double across = three_d ? std::hypot(s.x[i] - x, s.y[i] - y) : s.x[i] - x;
    if (three_d && across >= support) continue;
    near.push_back({up[i], across, o.particle_mass / s.density[i]});
    top = std::max(top, static_cast<double>(up[i]));
  }
  if (near.empty()) return -std::numeric_limits<double>::infinity();
  // The kernel sum at height `level` on the line.
  auto kernel_sum = [&](double level) {
    double sum = 0;
    for (const auto& q : near) {
      const double r = std::hypot(q[1], q[0] - level);
      if (r < support) sum += q[2] * kernel.value(static_cast<Real>(r));
    }
    return sum;
  };
  // "Full water": the sum two supports below the highest particle (the
  // discrete sum in a lattice is not exactly 1); half of it marks the surface.
  const double half = 0.5 * kernel_sum(top - 2 * support);
  // March down from above the highest particle in quarter spacings to the
  // first point at half the full sum, then bisect.
  double above = top + support, below = above;
  while (below > top - 10 * support) {
    below -= 0.25 * spacing;
    if (kernel_sum(below) >= half) break;
    above = below;
  }
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (above + below);
    (kernel_sum(mid) >= half ? below : above) = mid;
  }
  return 0.5 * (above + below);
}

}  // namespace

double surface_height(const Snapshot& snap, double x, const InterpolationOptions& options, double spacing) {
  return surface_height_xy(snap, x, 0.0, options, spacing);
}

double surface_height_xy(const Snapshot& snap, double x, double y, const InterpolationOptions& options,
                         double spacing) {
  if (options.kernel == KernelType::wendland) return height<WendlandC2Kernel>(snap, x, y, options, spacing);
  return height<CubicSplineKernel>(snap, x, y, options, spacing);
}

}  // namespace flotsam
