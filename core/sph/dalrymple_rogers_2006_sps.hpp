// Sub-particle-scale (SPS) turbulence stress (Dalrymple & Rogers 2006, Coastal
// Eng. 53:141), Smagorinsky eddy viscosity with Favre averaging:
//   tau_ab / rho = 2 nu_t S_ab - (2/3) nu_t S_kk delta_ab - (2/3) C_I dx^2 |S|^2 delta_ab,
//   nu_t = (C_s dx)^2 |S|,  |S| = sqrt(2 S_ab S_ab),  C_s = 0.12, C_I = 0.0066.
// Enters the momentum equation as  dv_i/dt += sum_j m_j (T_i/rho_i + T_j/rho_j) . grad_i W_ij,
// where T = tau / rho is stored per particle.
#pragma once

#include <cmath>

#include "sph/real.hpp"

namespace flotsam {

inline constexpr Real kSmagorinsky = Real(0.12);
inline constexpr Real kSpsBlin = Real(0.0066);

// Velocity gradient G_ab = du_a/dx_b at a particle -> the stress T = tau / rho.
inline void dalrymple_rogers_2006_stress(Real dudx, Real dudy, Real dvdx, Real dvdy, Real spacing,
                                         Real& txx, Real& txy, Real& tyy) {
  const Real sxx = dudx, syy = dvdy, sxy = Real(0.5) * (dudy + dvdx);
  const Real s2 = Real(2) * (sxx * sxx + syy * syy + Real(2) * sxy * sxy);  // |S|^2
  const Real smag = std::sqrt(s2);
  const Real nu_t = kSmagorinsky * kSmagorinsky * spacing * spacing * smag;
  const Real trace = sxx + syy;
  const Real iso = Real(2) / Real(3) * (nu_t * trace + kSpsBlin * spacing * spacing * s2);
  txx = Real(2) * nu_t * sxx - iso;
  tyy = Real(2) * nu_t * syy - iso;
  txy = Real(2) * nu_t * sxy;
}

}  // namespace flotsam

namespace flotsam {

// The same in 3D: G[a][b] = du_a/dx_b -> T = tau / rho as (xx, xy, xz, yy, yz, zz).
inline void dalrymple_rogers_2006_stress(const Real (&G)[3][3], Real spacing, Real (&t)[6]) {
  const Real sxx = G[0][0], syy = G[1][1], szz = G[2][2];
  const Real sxy = Real(0.5) * (G[0][1] + G[1][0]);
  const Real sxz = Real(0.5) * (G[0][2] + G[2][0]);
  const Real syz = Real(0.5) * (G[1][2] + G[2][1]);
  const Real s2 = Real(2) * (sxx * sxx + syy * syy + szz * szz) +
                  Real(4) * (sxy * sxy + sxz * sxz + syz * syz);  // |S|^2 = 2 S_ab S_ab
  const Real smag = std::sqrt(s2);
  const Real nu_t = kSmagorinsky * kSmagorinsky * spacing * spacing * smag;
  const Real trace = sxx + syy + szz;
  const Real iso = Real(2) / Real(3) * (nu_t * trace + kSpsBlin * spacing * spacing * s2);
  t[0] = Real(2) * nu_t * sxx - iso;
  t[1] = Real(2) * nu_t * sxy;
  t[2] = Real(2) * nu_t * sxz;
  t[3] = Real(2) * nu_t * syy - iso;
  t[4] = Real(2) * nu_t * syz;
  t[5] = Real(2) * nu_t * szz - iso;
}

}  // namespace flotsam
