// delta-SPH density diffusion (Antuono, Colagrossi, Marrone & Molteni 2010,
// Comput. Phys. Commun. 181:532, eq. 6-7; Marrone, Antuono, Colagrossi,
// Colicchio, Le Touze & Graziani 2011, Comput. Methods Appl. Mech. Eng.
// 200:1526, eq. 4-5):
//   d rho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//   psi_ij = 2 (rho_j - rho_i) r_ji / |r_ji|^2 - (<grad rho>^L_i + <grad rho>^L_j),
// with the renormalised density gradient (Randles & Libersky 1996; Marrone
// et al. 2011 eq. 5)
//   <grad rho>^L_i = sum_j (rho_j - rho_i) L_i grad_i W_ij V_j,
//   L_i = [sum_j r_ji (x) grad_i W_ij V_j]^-1.
// The gradient term removes the first-order part of rho_j - rho_i, so a
// density that is linear in space (the hydrostatic column) diffuses nothing:
// unlike Molteni & Colagrossi 2009 the term does not need a hydrostatic
// correction (Fourtakas et al. 2019) to keep still water still.
//
// With grad_i W_ij = F r_ij (r_ij = x_i - x_j) and r_ji . r_ij = -|r|^2,
//   psi_ij . grad_i W_ij = -2 F [(rho_j - rho_i) + (<grad rho>_i + <grad rho>_j) . r_ij / 2],
// exactly: the 1/|r|^2 cancels, so no eta is needed (Molteni's eta only
// regularises a denominator that is not there).
//
// Which particles enter (a choice; the papers use ghost fluid at walls):
// the term acts between fluid particles only, as the other diffusion terms
// here do, and the gradient pre-pass sums fluid neighbours only. Wall and
// body particles carry a density set by the boundary model (dynamic walls:
// integrated by continuity, held at or above rho0; Adami: extrapolated), not
// the water's, so their rho_j - rho_i would diffuse the boundary model's
// error into the water. The renormalisation L_i corrects the fluid-only
// support that a wall truncates, so the gradient stays first-order next to a
// wall.
//
// Where L_i is singular or nearly so (a splash, a thin jet, a particle with
// few neighbours), the inverse would amplify noise: as Marrone et al. 2011
// do, the gradient is then not renormalised (L_i = I). The test is the
// smallest eigenvalue of the (symmetric, positive semi-definite) matrix
// M_i = sum_j r_ji (x) grad_i W_ij V_j (dimensionless): M = I in a full
// support, about I / 2 at a flat free surface and I / 4 in a corner of
// water, where renormalising is still well posed. Below
// kAntuonoMinEigenvalue (0.2: a support that holds under a fifth of a full
// one's second moment in some direction) L_i = I.
#pragma once

#include "sph/fluid_forces.hpp"

namespace flotsam {

// The smallest eigenvalue of M_i below which the gradient of particle i is
// not renormalised.
inline constexpr Real kAntuonoMinEigenvalue = Real(0.2);

// The renormalised density gradient of every fluid particle (0 for wall and
// body particles), from fluid neighbours only, into
// rates.density_gradient: [D n], rows d/dx, d/dy (, d/dz), kg/m^4, in the
// particles' current (sorted) order. Particles must be sorted by `grid`.
void antuono_2010_density_gradient(const FluidParameters& params, const ParticleArrays& particles,
                                   const NeighbourGrid& grid, FluidRates& rates);

// The pair's term of d rho_i/dt: delta h c0 psi_ij . grad_i W_ij V_j.
// two_delta_h_c0 = 2 delta h c0 (m^2/s); drho_ji = rho_j - rho_i (kg/m^3);
// grad_sum_dot_r = (<grad rho>_i + <grad rho>_j) . r_ij (kg/m^3);
// F: grad_i W_ij = F r_ij (1/m^(D+2)); volume_j = m / rho_j.
template <class T>
inline T antuono_2010_term(T two_delta_h_c0, T drho_ji, T grad_sum_dot_r, T F, T volume_j) {
  return -two_delta_h_c0 * F * volume_j * (drho_ji + T(0.5) * grad_sum_dot_r);
}

}  // namespace flotsam
