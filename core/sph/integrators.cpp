#include "sph/integrators.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

namespace flotsam {

namespace {

inline Real boundary_density(Real rho, Real rest_density) { return std::max(rho, rest_density); }

// The position, velocity and acceleration arrays of one direction, and the
// integrator's memory of r and v (MemoryReal: const Real where it is only read).
template <class MemoryReal>
struct Axis {
  Real* r;               // position, m
  Real* v;               // velocity, m/s
  const Real* a;         // acceleration, m/s^2
  MemoryReal* r_memory;  // m
  MemoryReal* v_memory;  // m/s
};
template <int D, class Memory>
auto axes(ParticleArrays& p, Memory& m, const FluidRates& rates) {
  using A = Axis<std::conditional_t<std::is_const_v<Memory>, const Real, Real>>;
  if constexpr (D == 3) {
    return std::array<A, 3>{A{p.x.data(), p.vx.data(), rates.ax.data(), m.x.data(), m.vx.data()},
                            A{p.y.data(), p.vy.data(), rates.ay.data(), m.y.data(), m.vy.data()},
                            A{p.z.data(), p.vz.data(), rates.az.data(), m.z.data(), m.vz.data()}};
  } else {
    return std::array<A, 2>{A{p.x.data(), p.vx.data(), rates.ax.data(), m.x.data(), m.vx.data()},
                            A{p.y.data(), p.vy.data(), rates.ay.data(), m.y.data(), m.vy.data()}};
  }
}

template <int D>
void predictor(ParticleArrays& p, IntegratorMemory& start, const FluidRates& rates, Real dt, Real rest_density) {
  const std::size_t n = p.size();
  start.resize(n, D);
  const auto ax = axes<D>(p, start, rates);
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& a : ax) { a.r_memory[i] = a.r[i]; a.v_memory[i] = a.v[i]; }
    start.density[i] = p.density[i];
    const Real rho = p.density[i] + half * rates.density_rate[i];
    if (p.kind[i] == ParticleKind::fluid) {
      for (const auto& a : ax) a.r[i] += half * a.v[i];
      for (const auto& a : ax) a.v[i] += half * a.a[i];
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
  const auto ax = axes<D>(p, start, rates);
  const Real half = Real(0.5) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Real eps = -(rates.density_rate[i] / p.density[i]) * dt;
    const Real rho = start.density[i] * (Real(2) - eps) / (Real(2) + eps);
    if (p.kind[i] == ParticleKind::fluid) {
      for (const auto& a : ax) a.v[i] = a.v_memory[i] + dt * a.a[i];
      for (const auto& a : ax) a.r[i] += half * a.v[i];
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
  const auto ax = axes<D>(p, previous, rates);
  const Real half_dt2 = Real(0.5) * dt * dt;
  const Real two_dt = Real(2) * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    Real v[D];
    for (int d = 0; d < D; ++d) v[d] = ax[d].v[i];
    const Real rho = p.density[i];
    const Real rho_new = euler ? rho + dt * rates.density_rate[i]
                               : previous.density[i] + two_dt * rates.density_rate[i];
    if (p.kind[i] == ParticleKind::fluid) {
      for (int d = 0; d < D; ++d) ax[d].r[i] += dt * v[d] + half_dt2 * ax[d].a[i];
      for (int d = 0; d < D; ++d) ax[d].v[i] = (euler ? v[d] : ax[d].v_memory[i]) + (euler ? dt : two_dt) * ax[d].a[i];
      p.density[i] = rho_new;
    } else {
      p.density[i] = boundary_density(rho_new, rest_density);
    }
    for (int d = 0; d < D; ++d) ax[d].v_memory[i] = v[d];
    previous.density[i] = rho;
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
