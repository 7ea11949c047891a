// Time integrators of the fluid (2D and 3D: the particles' dimension) and of the dynamic boundary particles'
// densities. Only fluid particles move here; boundary particles keep their
// positions (walls) or are moved by their body. Boundary densities are kept
// at or above rho0 so walls never pull fluid in (Crespo et al. 2007, as in
// DualSPHysics).
#pragma once

#include <array>
#include <vector>

#include "sph/fluid_forces.hpp"
#include "sph/particles.hpp"

namespace flotsam {

// Start-of-step (symplectic) or previous-step (Verlet) values, [n], in the
// particles' current order.
struct IntegratorMemory {
  std::vector<Real> x, y, z;      // m (z: 3D only)
  std::vector<Real> vx, vy, vz;   // m/s (vz: 3D only)
  std::vector<Real> density;      // kg/m^3
  void resize(std::size_t n, int dimension) {
    x.resize(n); y.resize(n); vx.resize(n); vy.resize(n); density.resize(n);
    if (dimension == 3) { z.resize(n); vz.resize(n); }
  }
  // Every array in use (z, vz empty in 2D), for reordering and removal.
  std::array<std::vector<Real>*, 7> arrays() { return {&x, &y, &z, &vx, &vy, &vz, &density}; }
};

// Symplectic position Verlet (Leimkuhler et al. 1996; as in DualSPHysics, Monaghan 2005):
// predictor to n+1/2 from rates at n, then corrector to n+1 from rates at n+1/2:
//   v^{n+1} = v^n + dt a^{n+1/2},  r^{n+1} = r^{n+1/2} + dt/2 v^{n+1},
//   rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(D^{n+1/2} / rho^{n+1/2}) dt.
void symplectic_predictor(ParticleArrays& p, IntegratorMemory& start, const FluidRates& rates, Real dt,
                          Real rest_density);
void symplectic_corrector(ParticleArrays& p, const IntegratorMemory& start, const FluidRates& rates,
                          Real dt, Real rest_density);

// Verlet (Verlet 1967; Monaghan 1989 form, as in DualSPHysics):
//   r^{n+1} = r^n + dt v^n + dt^2/2 a^n,  v^{n+1} = v^{n-1} + 2 dt a^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n,
// with an Euler step (v^{n+1} = v^n + dt a^n, rho^{n+1} = rho^n + dt D^n) when `euler`
// (the first step and every N-th) to decouple the odd and even sequences.
void verlet_step(ParticleArrays& p, IntegratorMemory& previous, const FluidRates& rates, Real dt, bool euler,
                 Real rest_density);

}  // namespace flotsam
