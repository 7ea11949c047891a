// The renormalised density gradient of delta-SPH (sph/antuono_2010.hpp).
#include "sph/antuono_2010.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

// The smallest eigenvalue of the symmetric 2x2 matrix [[a, b], [b, d]].
Real smallest_eigenvalue(Real a, Real b, Real d) {
  const Real half_diff = Real(0.5) * (a - d);
  return Real(0.5) * (a + d) - std::sqrt(half_diff * half_diff + b * b);
}

// The smallest eigenvalue of the symmetric 3x3 matrix m, by the
// trigonometric solution of its characteristic cubic (Smith 1961, Commun.
// ACM 4:168).
Real smallest_eigenvalue(const Real (&m)[3][3]) {
  const Real off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
  const Real q = (m[0][0] + m[1][1] + m[2][2]) / Real(3);
  const Real d0 = m[0][0] - q, d1 = m[1][1] - q, d2 = m[2][2] - q;
  const Real p2 = d0 * d0 + d1 * d1 + d2 * d2 + Real(2) * off;
  if (p2 <= Real(0)) return q;  // a multiple of the identity
  const Real p = std::sqrt(p2 / Real(6));
  // det((m - q I) / p) / 2, in [-1, 1] up to rounding
  const Real b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
  const Real b01 = m[0][1] / p, b02 = m[0][2] / p, b12 = m[1][2] / p;
  const Real det_b = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const Real r = std::clamp(det_b / Real(2), Real(-1), Real(1));
  const Real phi = std::acos(r) / Real(3);
  return q + Real(2) * p * std::cos(phi + Real(2) * std::numbers::pi_v<Real> / Real(3));
}

// One particle's M_i = sum_j r_ji (x) grad_i W_ij V_j = sum_j (-F V_j) r_ij r_ij^T
// and g_i = sum_j (rho_j - rho_i) grad_i W_ij V_j over its fluid neighbours,
// then <grad rho>^L_i = M_i^-1 g_i (or g_i where M_i is near singular).
template <int D, class Kernel>
void gradient(const FluidParameters& prm, const Kernel& kernel, const ParticleArrays& P, const NeighbourGrid& grid,
              FluidRates& out) {
  const std::size_t n = P.size();
  const Real h = prm.smoothing_length;
  const Real support2 = Real(4) * h * h, min_r2 = Real(1e-12) * h * h;
  const Real mass = prm.particle_mass;
  Real* grad[3] = {out.density_gradient.data(), out.density_gradient.data() + n,
                   D == 3 ? out.density_gradient.data() + 2 * n : nullptr};
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != ParticleKind::fluid) {
      for (int d = 0; d < D; ++d) grad[d][i] = 0;
      continue;
    }
    const Real ri[3] = {P.x[i], P.y[i], D == 3 ? P.z[i] : Real(0)};
    const Real rho_i = P.density[i];
    Real m[3][3] = {}, g[3] = {};
    for_each_neighbour_run<D>(grid, grid.cell_of[i], [&](std::uint32_t b, std::uint32_t e, Real sx, Real sy, Real sz) {
      for (std::uint32_t j = b; j < e; ++j) {
        if (P.kind[j] != ParticleKind::fluid) continue;  // fluid neighbours only (antuono_2010.hpp)
        const Real r[3] = {ri[0] - (P.x[j] + sx), ri[1] - (P.y[j] + sy), D == 3 ? ri[2] - (P.z[j] + sz) : Real(0)};
        Real r2 = 0;
        for (int a = 0; a < D; ++a) r2 += r[a] * r[a];
        if (r2 >= support2 || r2 < min_r2) continue;
        const Real fv = kernel.gradient_factor(std::sqrt(r2)) * mass / P.density[j];  // F V_j
        const Real drho = P.density[j] - rho_i;
        for (int a = 0; a < D; ++a) {
          g[a] += drho * fv * r[a];
          for (int c = 0; c < D; ++c) m[a][c] -= fv * r[a] * r[c];
        }
      }
    });
    if constexpr (D == 2) {
      const Real det = m[0][0] * m[1][1] - m[0][1] * m[0][1];
      if (smallest_eigenvalue(m[0][0], m[0][1], m[1][1]) < kAntuonoMinEigenvalue) {
        grad[0][i] = g[0];
        grad[1][i] = g[1];
      } else {
        grad[0][i] = (m[1][1] * g[0] - m[0][1] * g[1]) / det;
        grad[1][i] = (m[0][0] * g[1] - m[0][1] * g[0]) / det;
      }
    } else {
      if (smallest_eigenvalue(m) < kAntuonoMinEigenvalue) {
        for (int a = 0; a < 3; ++a) grad[a][i] = g[a];
      } else {
        // M^-1 g by cofactors (M symmetric)
        const Real c00 = m[1][1] * m[2][2] - m[1][2] * m[1][2];
        const Real c01 = m[0][2] * m[1][2] - m[0][1] * m[2][2];
        const Real c02 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
        const Real c11 = m[0][0] * m[2][2] - m[0][2] * m[0][2];
        const Real c12 = m[0][1] * m[0][2] - m[0][0] * m[1][2];
        const Real c22 = m[0][0] * m[1][1] - m[0][1] * m[0][1];
        const Real det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
        grad[0][i] = (c00 * g[0] + c01 * g[1] + c02 * g[2]) / det;
        grad[1][i] = (c01 * g[0] + c11 * g[1] + c12 * g[2]) / det;
        grad[2][i] = (c02 * g[0] + c12 * g[1] + c22 * g[2]) / det;
      }
    }
  }
}

}  // namespace

void antuono_2010_density_gradient(const FluidParameters& params, const ParticleArrays& particles,
                                   const NeighbourGrid& grid, FluidRates& rates) {
  const bool three_d = params.dimension == 3;
  rates.density_gradient.resize((three_d ? 3 : 2) * particles.size());
  const bool cubic = params.kernel == KernelType::cubic;
  if (three_d) {
    if (cubic) return gradient<3>(params, CubicSplineKernel(params.smoothing_length, 3), particles, grid, rates);
    return gradient<3>(params, WendlandC2Kernel(params.smoothing_length, 3), particles, grid, rates);
  }
  if (cubic) return gradient<2>(params, CubicSplineKernel(params.smoothing_length, 2), particles, grid, rates);
  gradient<2>(params, WendlandC2Kernel(params.smoothing_length, 2), particles, grid, rates);
}

}  // namespace flotsam
