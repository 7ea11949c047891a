// Density diffusion with a hydrostatic correction (Fourtakas, Dominguez,
// Vacondio & Rogers 2019, Comput. Fluids 190:346): the Molteni-Colagrossi term
// acts on the dynamic density only, rho_j - rho_i - rho^H_ji, where rho^H_ji is
// the difference in density between j and i of the fluid at rest.
//
// Fourtakas et al. take it from a hydrostatic pressure rho0 g . r_ji,
//   rho^H_ji = rho0 ((1 + rho0 g . r_ji / B)^(1/gamma) - 1),
// which is the rest state's difference only at the free surface (rho = rho0):
// at depth the water at rest has dp = rho g . dr, and with the Tait EOS
// (dp = c^2 drho, c^2 = c0^2 (rho/rho0)^(gamma-1))
//   d rho = (rho0 / c0^2) (rho/rho0)^(2 - gamma) g . dr,
// so their difference is too large by (rho/rho0)^(gamma-2), 5% where the water
// is 1% compressed. In a column at rest that residual is curved in depth, and
// the diffusion, a Laplacian, moves density from the bulk to the surface and
// wall layers at a steady rate: still water rose and gained energy
// (docs/reliability.md). Here the gradient is the mean of the two particles'
// local ones (trapezoidal rule: exact to O(r^3) for a Tait fluid at rest at
// any depth),
//   rho^H_ji = (k_i + k_j) g . r_ji,  k = (rho0 / c0^2) u^(2 - gamma) / 2,  u = rho / rho0,
// with u^(2 - gamma) = 1 + a1 e + a2 e^2 (e = u - 1, a1 = 2 - gamma,
// a2 = (2 - gamma)(1 - gamma) / 2; relative error 35 e^3 for gamma 7:
// 1e-6 at e = 0.003, 0.1% at e = 0.03). At e = 0 it agrees with Fourtakas et
// al. to first order in g . r_ji / c0^2. k is a particle's own: the pair loop
// takes k_i once per block of particles and k_j once per neighbour. The
// correction costs the dam break about 9% of its speed against the surface
// form (docs/performance.md, session 5).
#pragma once

#include "sph/molteni_colagrossi_2009.hpp"

namespace flotsam {

// Water at rest is compressed by 0 <= e <= g depth / c0^2, about 1% with the
// usual c0 = 10 sqrt(g H). A particle outside [0, 0.03] is not water at rest
// (a splash below rest density, an impact above it): its dynamic density
// difference dwarfs the correction, and a factor far from 1 there (5.9 at
// e = -0.3, 0.27 at +0.3) would only disturb the diffusion of the flow. So e is
// clamped to [0, 0.03] (factor 1 to 0.86).
// rho0_over_c0sq = rho0 / c0^2 = rho0^2 / (gamma B), kg s^2/m^5; excess = e.
// Returns k, kg s^2/m^5 (times g . r_ji, m^2/s^2, a density).
template <class T>
inline T fourtakas_2019_half_gradient(T rho0_over_c0sq, T a1, T a2, T excess) {
  const T e = excess < T(0) ? T(0) : (excess > T(0.03) ? T(0.03) : excess);
  return T(0.5) * rho0_over_c0sq * (T(1) + e * (a1 + a2 * e));  // (rho0 / c0^2) u^(2 - gamma) / 2
}

}  // namespace flotsam
