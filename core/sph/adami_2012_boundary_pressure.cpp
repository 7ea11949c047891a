#include "sph/adami_2012_boundary_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/tait_eos.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

template <int D, class Kernel>
void extrapolate(const FluidParameters& prm, const NeighbourGrid& grid, ParticleKind which, ParticleArrays& P,
                 const WallAcceleration& wall_acceleration) {
  const Kernel kernel(prm.smoothing_length, D);
  const TaitEos eos{prm.rest_density, prm.eos_stiffness, prm.eos_gamma, prm.background_pressure};
  const Real support2 = Real(4) * prm.smoothing_length * prm.smoothing_length;
  const Real gx = prm.gravity[0], gy = prm.gravity[1], gz = D == 3 ? prm.gravity[2] : Real(0);
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != which) continue;
    const Real xi = P.x[i], yi = P.y[i], zi = D == 3 ? P.z[i] : Real(0);
    Real fx = gx, fy = gy, fz = gz;  // g - a_w
    if (wall_acceleration) {
      const std::array<Real, 3> a = wall_acceleration(i);
      fx -= a[0];
      fy -= a[1];
      if constexpr (D == 3) fz -= a[2];
    }
    Real sum_w = 0, sum_pw = 0, sum_rho_rw = 0;
    for_each_neighbour_run<D>(grid, grid.cell_of[i], [&](std::uint32_t b, std::uint32_t e, Real sx, Real sy, Real sz) {
      for (std::uint32_t j = b; j < e; ++j) {
        if (P.kind[j] != ParticleKind::fluid) continue;
        const Real dx = xi - (P.x[j] + sx), dy = yi - (P.y[j] + sy);  // r_wf
        Real r2 = dx * dx + dy * dy;
        Real f_dot_r = fx * dx + fy * dy;
        if constexpr (D == 3) {
          const Real dz = zi - (P.z[j] + sz);
          r2 += dz * dz;
          f_dot_r += fz * dz;
        }
        if (r2 >= support2) continue;
        const Real w = kernel.value(std::sqrt(r2));
        sum_w += w;
        sum_pw += P.pressure[j] * w;
        sum_rho_rw += P.density[j] * f_dot_r * w;
      }
    });
    const Real p = sum_w > 0 ? std::max(prm.background_pressure, (sum_pw + sum_rho_rw) / sum_w)
                             : prm.background_pressure;
    P.pressure[i] = p;
    P.density[i] = eos.density(p);
  }
}

}  // namespace

void adami_2012_boundary_pressure(const FluidParameters& params, const NeighbourGrid& grid, ParticleKind which,
                                  ParticleArrays& particles, const WallAcceleration& wall_acceleration) {
  const bool wendland = params.kernel == KernelType::wendland;
  if (params.dimension == 3) {
    if (wendland) return extrapolate<3, WendlandC2Kernel>(params, grid, which, particles, wall_acceleration);
    return extrapolate<3, CubicSplineKernel>(params, grid, which, particles, wall_acceleration);
  }
  if (wendland) return extrapolate<2, WendlandC2Kernel>(params, grid, which, particles, wall_acceleration);
  extrapolate<2, CubicSplineKernel>(params, grid, which, particles, wall_acceleration);
}

}  // namespace flotsam
