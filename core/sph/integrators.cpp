#include "sph/integrators.hpp"

#include <algorithm>

namespace flotsam {

namespace {

inline Real boundary_density(Real rho, Real rest_density) { return std::max(rho, rest_density); }

// The loops below write each direction out (z only in 3D) rather than loop
// over an array of directions: the 2D loops are then exactly the 2D-only
// code's, which the compiler vectorises.
template <int D>
void predictor(ParticleArrays& p, IntegratorMemory& start, const FluidRates& rates, Real dt, Real rest_density) {
  const std::size_t n = p.size();
  start.resize(n, D);
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    start.x[i] = p.x[i]; start.y[i] = p.y[i];
    start.vx[i] = p.vx[i]; start.vy[i] = p.vy[i];
    if constexpr (D == 3) { start.z[i] = p.z[i]; start.vz[i] = p.vz[i]; }
    start.density[i] = p.density[i];
    const Real rho = p.density[i] + half * rates.density_rate[i];
    if (p.kind[i] == ParticleKind::fluid) {
      p.x[i] += half * p.vx[i];
      p.y[i] += half * p.vy[i];
      if constexpr (D == 3) p.z[i] += half * p.vz[i];
      p.vx[i] += half * rates.ax[i];
      p.vy[i] += half * rates.ay[i];
      if constexpr (D == 3) p.vz[i] += half * rates.az[i];
      p.density[i] = rho;
    } else {
      p.density[i] = boundary_density(rho, rest_density);
    }
  }
}

template <int D>
void corrector(ParticleArrays& p, const IntegratorMemory& start, const FluidRates& rates, Real dt,
               Real rest_density) {
  const std::size_t n = p.size();
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Real eps = -(rates.density_rate[i] / p.density[i]) * dt;
    const Real rho = start.density[i] * (Real(2) - eps) / (Real(2) + eps);
    if (p.kind[i] == ParticleKind::fluid) {
      p.vx[i] = start.vx[i] + dt * rates.ax[i];
      p.vy[i] = start.vy[i] + dt * rates.ay[i];
      if constexpr (D == 3) p.vz[i] = start.vz[i] + dt * rates.az[i];
      p.x[i] += half * p.vx[i];
      p.y[i] += half * p.vy[i];
      if constexpr (D == 3) p.z[i] += half * p.vz[i];
      p.density[i] = rho;
    } else {
      p.density[i] = boundary_density(rho, rest_density);
    }
  }
}

template <int D>
void verlet(ParticleArrays& p, IntegratorMemory& previous, const FluidRates& rates, Real dt, bool euler,
            Real rest_density) {
  const std::size_t n = p.size();
  previous.resize(n, D);
  const Real half_dt2 = Real(0.5) * dt * dt;
  const Real two_dt = Real(2) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Real vx = p.vx[i], vy = p.vy[i], rho = p.density[i];
    const Real vz = D == 3 ? p.vz[i] : Real(0);
    const Real rho_new = euler ? rho + dt * rates.density_rate[i]
                               : previous.density[i] + two_dt * rates.density_rate[i];
    if (p.kind[i] == ParticleKind::fluid) {
      p.x[i] += dt * vx + half_dt2 * rates.ax[i];
      p.y[i] += dt * vy + half_dt2 * rates.ay[i];
      if constexpr (D == 3) p.z[i] += dt * vz + half_dt2 * rates.az[i];
      p.vx[i] = (euler ? vx : previous.vx[i]) + (euler ? dt : two_dt) * rates.ax[i];
      p.vy[i] = (euler ? vy : previous.vy[i]) + (euler ? dt : two_dt) * rates.ay[i];
      if constexpr (D == 3) p.vz[i] = (euler ? vz : previous.vz[i]) + (euler ? dt : two_dt) * rates.az[i];
      p.density[i] = rho_new;
    } else {
      p.density[i] = boundary_density(rho_new, rest_density);
    }
    previous.vx[i] = vx; previous.vy[i] = vy; previous.density[i] = rho;
    if constexpr (D == 3) previous.vz[i] = vz;
  }
}

}  // namespace

void symplectic_predictor(ParticleArrays& p, IntegratorMemory& start, const FluidRates& rates, Real dt,
                          Real rest_density) {
  if (p.dimension == 3) return predictor<3>(p, start, rates, dt, rest_density);
  predictor<2>(p, start, rates, dt, rest_density);
}

void symplectic_corrector(ParticleArrays& p, const IntegratorMemory& start, const FluidRates& rates,
                          Real dt, Real rest_density) {
  if (p.dimension == 3) return corrector<3>(p, start, rates, dt, rest_density);
  corrector<2>(p, start, rates, dt, rest_density);
}

void verlet_step(ParticleArrays& p, IntegratorMemory& previous, const FluidRates& rates, Real dt, bool euler,
                 Real rest_density) {
  if (p.dimension == 3) return verlet<3>(p, previous, rates, dt, euler, rest_density);
  verlet<2>(p, previous, rates, dt, euler, rest_density);
}

}  // namespace flotsam
