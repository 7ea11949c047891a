// What the particle-shifting laws share (lind_2012_shifting, sun_2017_shifting):
// move each fluid particle down the gradient of particle concentration,
//   dr_i = -d sum_j B(W_ij) V_j grad_i W_ij,
// with a law-specific distance scale d and pair weight B (1 for Lind et al.
// 2012; Monaghan's anti-clumping bracket for Sun et al. 2017). Particles whose
// kernel sum C_i = sum_j V_j W_ij is below 0.95 (a truncated support: near a
// free surface) are not shifted; shifts are capped at 0.1 h.
#pragma once

#include <algorithm>
#include <cmath>

#include "sph/fluid_forces.hpp"

namespace flotsam {

// The largest fluid speed, m/s (the shifting laws' velocity scale).
inline Real max_fluid_speed(const ParticleArrays& P) {
  const std::size_t n = P.size();
  const bool three_d = P.dimension == 3;
  Real speed2 = 0;
#pragma omp parallel for schedule(static) reduction(max : speed2)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::fluid) continue;
    Real v2 = P.vx[i] * P.vx[i] + P.vy[i] * P.vy[i];
    if (three_d) v2 += P.vz[i] * P.vz[i];
    speed2 = std::max(speed2, v2);
  }
  return std::sqrt(speed2);
}

// Shifts into out.shift_x/y(/z), [n] m, then applied to the positions.
// pair_weight(W_ij) -> B, dimensionless. D: the particles' dimension.
template <int D, class Kernel, class PairWeight>
void shift_down_concentration_gradient(const FluidParameters& prm, const Kernel& kernel, Real d,
                                       PairWeight pair_weight, ParticleArrays& P, const NeighbourGrid& grid,
                                       FluidRates& out) {
  const std::size_t n = P.size();
  const Real h = prm.smoothing_length;
  const Real support2 = Real(4) * h * h, min_r2 = Real(1e-12) * h * h;
  const Real mass = prm.particle_mass, cap = Real(0.1) * h;
  out.shift_x.assign(n, 0);
  out.shift_y.assign(n, 0);
  if constexpr (D == 3) out.shift_z.assign(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::fluid) continue;
    const Real xi = P.x[i], yi = P.y[i], zi = D == 3 ? P.z[i] : Real(0);
    Real concentration = kernel.value(0) * mass / P.density[i], gx = 0, gy = 0, gz = 0;
    for_each_neighbour_run<D>(grid, grid.cell_of[i], [&](std::uint32_t b, std::uint32_t e, Real sx, Real sy, Real sz) {
      for (std::uint32_t j = b; j < e; ++j) {
        const Real dx = xi - (P.x[j] + sx), dy = yi - (P.y[j] + sy);
        Real r2 = dx * dx + dy * dy, dz = 0;
        if constexpr (D == 3) {
          dz = zi - (P.z[j] + sz);
          r2 += dz * dz;
        }
        if (r2 >= support2 || r2 < min_r2) continue;
        const Real r = std::sqrt(r2), volume = mass / P.density[j], w = kernel.value(r);
        concentration += w * volume;
        const Real F = pair_weight(w) * kernel.gradient_factor(r) * volume;
        gx += F * dx;
        gy += F * dy;
        if constexpr (D == 3) gz += F * dz;
      }
    });
    if (concentration < Real(0.95)) continue;
    Real sx = -d * gx, sy = -d * gy, sz = -d * gz;
    const Real len = D == 3 ? std::sqrt(sx * sx + sy * sy + sz * sz) : std::hypot(sx, sy);
    if (len > cap) { sx *= cap / len; sy *= cap / len; sz *= cap / len; }
    out.shift_x[i] = sx;
    out.shift_y[i] = sy;
    if constexpr (D == 3) out.shift_z[i] = sz;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    P.x[i] += out.shift_x[i];
    P.y[i] += out.shift_y[i];
    if constexpr (D == 3) P.z[i] += out.shift_z[i];
  }
}

}  // namespace flotsam
