#include "sim/initial_fields.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace flotsam {

void set_hydrostatic_density(const Scene& scene, const WaterLattice& lattice, const TaitEos& eos,
                             ParticleArrays& p) {
  // The vertical is the last direction: y in 2D, z in 3D.
  const int up = p.dimension - 1;
  const double g = -scene.fluid.gravity[up];
  if (g <= 0) return;  // no downward gravity: uniform rest density
  std::vector<Real>& height = *p.position(up);
  // Bins one lattice column wide along x (and one layer deep along y in 3D).
  const double dx = lattice.column, dy = lattice.depth;
  const int columns = std::max(1, static_cast<int>(std::ceil(scene.tank.size[0] / dx)));
  const int layers = p.dimension == 3 ? std::max(1, static_cast<int>(std::ceil(scene.tank.size[1] / dy))) : 1;
  auto column_of = [&](std::size_t i) {
    const int cx = std::clamp(static_cast<int>(std::floor(p.x[i] / dx)), 0, columns - 1);
    if (p.dimension != 3) return static_cast<std::size_t>(cx);
    const int cy = std::clamp(static_cast<int>(std::floor(p.y[i] / dy)), 0, layers - 1);
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(cx);
  };
  const std::size_t bins = static_cast<std::size_t>(columns) * static_cast<std::size_t>(layers);

  // Top of the water in each lattice column (-inf where there is none).
  std::vector<double> top(bins, -1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    double& t = top[column_of(i)];
    t = std::max(t, static_cast<double>(height[i]) + 0.5 * lattice.row);
  }
  // Bottom of the water in each lattice column (the lowest water particle less half a row).
  std::vector<double> bottom(bins, 1e300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    double& b = bottom[column_of(i)];
    b = std::min(b, static_cast<double>(height[i]) - 0.5 * lattice.row);
  }
  // Columns without water (e.g. beside a dam-break column) keep -inf.
  const double rho0 = eos.rest_density;
  auto density_at_depth = [&](double depth) {
    return static_cast<double>(eos.density(eos.background + static_cast<Real>(rho0 * g * depth)));
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t column = column_of(i);
    const double y = height[i], depth = top[column] - y;
    if (depth <= 0) continue;
    p.density[i] = static_cast<Real>(density_at_depth(depth));
    if (p.kind[i] != ParticleKind::fluid) continue;
    // Compress the column as the water is compressed: a particle of mass
    // rho0 dx^2 (dx^3) at density rho fills dx^2 rho0 / rho, so the water
    // below it is shorter by int_bottom^y (1 - rho0 / rho) ds (Simpson's
    // rule; depth measured on the uncompressed lattice, which keeps the mass
    // above each particle, hence its hydrostatic pressure, exact). Without
    // this the column starts rho0 g H / (2 K) too tall, falls, and its
    // acoustic ringing disorders the lattice.
    const double a = bottom[column], b = y;
    if (!(b > a)) continue;
    auto shrink = [&](double s) { return 1.0 - rho0 / density_at_depth(top[column] - s); };
    constexpr int kIntervals = 16;
    const double step = (b - a) / kIntervals;
    double sum = shrink(a) + shrink(b);
    for (int k = 1; k < kIntervals; ++k) sum += (k % 2 ? 4.0 : 2.0) * shrink(a + k * step);
    height[i] = static_cast<Real>(y - sum * step / 3.0);
  }
}

void set_taylor_green(const Scene& scene, const TaitEos& eos, ParticleArrays& p) {
  const double U = scene.initial_flow.speed;
  const double k = 2.0 * std::numbers::pi / scene.tank.size[0];
  const double rho0 = eos.rest_density;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    const double x = p.x[i], y = p.y[i];
    p.vx[i] = static_cast<Real>(-U * std::cos(k * x) * std::sin(k * y));
    p.vy[i] = static_cast<Real>(U * std::sin(k * x) * std::cos(k * y));
    const double pressure = -0.25 * rho0 * U * U * (std::cos(2 * k * x) + std::cos(2 * k * y));
    p.density[i] = eos.density(eos.background + static_cast<Real>(pressure));
  }
}

void set_progressive_wave(const Scene& scene, double still_water_surface, const TaitEos& eos,
                          ParticleArrays& p) {
  const double a = scene.initial_flow.amplitude, d = still_water_surface;
  const double L = scene.tank.size[0], k = 2.0 * std::numbers::pi / L;
  const double g = -scene.fluid.gravity[1];
  const double omega = std::sqrt(g * k * std::tanh(k * d));
  const double rho0 = eos.rest_density;
  const double orbit = a / std::sinh(k * d), head = rho0 * g * a / std::cosh(k * d);  // m, Pa
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::body) continue;
    const double x0 = p.x[i], y0 = p.y[i];
    const double c = std::cosh(k * y0), s = std::sinh(k * y0);  // k (z0 + d) = k y0
    const double dynamic = head * c * std::cos(k * x0);
    double pressure = static_cast<double>(eos.pressure(p.density[i])) + dynamic;
    if (p.kind[i] == ParticleKind::fluid) {
      const double xi = -orbit * c * std::sin(k * x0);
      const double zeta = orbit * s * std::cos(k * x0);
      double x = x0 + xi;
      if (x < 0) x += L;
      else if (x >= L) x -= L;
      p.x[i] = static_cast<Real>(x);
      p.y[i] = static_cast<Real>(y0 + zeta);
      p.vx[i] = static_cast<Real>(omega * orbit * c * std::cos(k * x0));
      p.vy[i] = static_cast<Real>(omega * orbit * s * std::sin(k * x0));
      pressure -= rho0 * g * zeta;
    }
    p.density[i] = eos.density(static_cast<Real>(pressure));
  }
}

}  // namespace flotsam
