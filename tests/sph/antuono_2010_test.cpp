// delta-SPH density diffusion (sph/antuono_2010.hpp): what the renormalised
// gradient is for. On a jittered lattice at rest with a density linear in
// space (the hydrostatic column's), the renormalised gradient is exact and
// the term diffuses nothing, where the Molteni-Colagrossi term does; a pair
// of particles alone (a singular M) falls back to the unrenormalised
// gradient and stays finite. The full pair sums are checked against an
// O(n^2) reference in fluid_forces_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph/antuono_2010.hpp"
#include "sph/fluid_forces.hpp"
#include "sph/wendland_1995.hpp"
#include "support/sort_particles.hpp"

namespace flotsam {
namespace {

constexpr Real kDx = Real(0.01), kRho0 = 1000, kC0 = 20;

FluidParameters parameters(int D, DiffusionModel diffusion) {
  FluidParameters prm;
  prm.dimension = D;
  prm.diffusion = diffusion;
  prm.smoothing_length = Real(1.3) * kDx;
  prm.spacing = kDx;
  prm.particle_mass = D == 3 ? kRho0 * kDx * kDx * kDx : kRho0 * kDx * kDx;
  prm.sound_speed = kC0;
  prm.rest_density = kRho0;
  prm.eos_stiffness = kC0 * kC0 * kRho0 / 7;
  prm.alpha = Real(0.01);
  prm.delta = Real(0.1);
  prm.background_pressure = 100;  // the double pair loop (its bits are the reference's)
  return prm;
}

// A jittered lattice of `sites`^D fluid particles at rest in [0, sites dx]^D,
// density rho0 + a . x (a: kg/m^4), sorted by cell.
struct LinearField {
  ParticleArrays p;
  NeighbourGrid grid;
  Real side = 0;
};

LinearField linear_field(int D, int sites, const Real (&a)[3]) {
  LinearField s;
  s.p.dimension = D;
  s.side = sites * kDx;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jit(-0.15, 0.15);
  std::uint32_t id = 0;
  for (int k = 0; k < (D == 3 ? sites : 1); ++k)
    for (int j = 0; j < sites; ++j)
      for (int i = 0; i < sites; ++i) {
        const int idx[3] = {i, j, k};
        Real r[3] = {0, 0, 0}, rho = kRho0;
        for (int d = 0; d < D; ++d) {
          r[d] = (idx[d] + Real(0.5) + jit(rng)) * kDx;
          rho += a[d] * r[d];
        }
        s.p.push(r[0], r[1], r[2], 0, 0, 0, rho, ParticleKind::fluid, id++);
      }
  EXPECT_TRUE(configure_grid(s.grid, D, {0, 0, 0}, {s.side, s.side, s.side}, Real(2.6) * kDx, {false, false, false}));
  test::sort_particles(s.grid, s.p);
  return s;
}

void linear_density_diffuses_nothing(int D, int sites) {
  const Real a[3] = {300, -900, D == 3 ? Real(500) : Real(0)};  // kg/m^4: 0.9% over 0.1 m at most
  LinearField s = linear_field(D, sites, a);
  FluidParameters prm = parameters(D, DiffusionModel::antuono);
  update_pressure(prm, s.p);
  FluidRates antuono, molteni;
  compute_fluid_forces(prm, s.p, s.grid, antuono);
  prm.diffusion = DiffusionModel::molteni;
  compute_fluid_forces(prm, s.p, s.grid, molteni);
  const std::size_t n = s.p.size();
  ASSERT_EQ(antuono.density_gradient.size(), static_cast<std::size_t>(D) * n);
  // Interior: the particle and all its neighbours more than 2h from the box's
  // faces, so every support is whole and M_i is renormalised.
  const Real margin = Real(4) * prm.smoothing_length;
  int interior = 0;
  double worst_rate = 0, worst_molteni = 0, worst_gradient = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      const Real x = (*s.p.position(d))[i];
      inside = inside && x > margin && x < s.side - margin;
    }
    // The gradient is exact wherever it is renormalised, faces included;
    // away from the faces it always is.
    if (!inside) continue;
    ++interior;
    for (int d = 0; d < D; ++d) {
      const double g = antuono.density_gradient[static_cast<std::size_t>(d) * n + i];
      worst_gradient = std::max(worst_gradient, std::abs(g - a[d]) / 1000.0);
    }
    worst_rate = std::max(worst_rate, std::abs(double(antuono.density_rate[i])));
    worst_molteni = std::max(worst_molteni, std::abs(double(molteni.density_rate[i])));
  }
  ASSERT_GT(interior, 8);
  EXPECT_LT(worst_gradient, 1e-9) << "relative to |a| ~ 1000 kg/m^4";
  // Molteni's term on the same field: kg/m^3/s of order delta h c0 |a| / h.
  EXPECT_GT(worst_molteni, 1e-2);
  EXPECT_LT(worst_rate, 1e-9 * worst_molteni);
  ::testing::Test::RecordProperty("antuono_rate", std::to_string(worst_rate));
  ::testing::Test::RecordProperty("molteni_rate", std::to_string(worst_molteni));
}

TEST(Antuono2010, LinearDensityDiffusesNothingIn2D) { linear_density_diffuses_nothing(2, 20); }
TEST(Antuono2010, LinearDensityDiffusesNothingIn3D) { linear_density_diffuses_nothing(3, 15); }

// Two fluid particles alone: M_i = (-F V) r r^T has rank 1 (smallest
// eigenvalue 0), so the gradient is the unrenormalised sum
// (rho_j - rho_i) F r_ij V_j, and the diffusion is finite and antisymmetric
// in mass (m d rho_i/dt = -m d rho_j/dt: V_i = V_j here would not hold, so the
// test checks the closed form of each particle instead).
TEST(Antuono2010, PairAloneFallsBackToTheUnrenormalisedGradient) {
  for (int D : {2, 3}) {
    FluidParameters prm = parameters(D, DiffusionModel::antuono);
    ParticleArrays p;
    p.dimension = D;
    const Real rho_a = 1001, rho_b = 1004;
    p.push(Real(0.05), Real(0.05), Real(0.05), 0, 0, 0, rho_a, ParticleKind::fluid, 0);
    p.push(Real(0.05) + Real(0.8) * kDx, Real(0.05) + Real(0.6) * kDx, Real(0.05), 0, 0, 0, rho_b,
           ParticleKind::fluid, 1);
    NeighbourGrid grid;
    ASSERT_TRUE(configure_grid(grid, D, {0, 0, 0}, {0.2, 0.2, 0.2}, Real(2.6) * kDx, {false, false, false}));
    test::sort_particles(grid, p);
    update_pressure(prm, p);
    FluidRates rates;
    compute_fluid_forces(prm, p, grid, rates);
    const WendlandC2Kernel kernel(prm.smoothing_length, D);
    for (std::size_t i = 0; i < 2; ++i) {
      const std::size_t j = 1 - i;
      const double r[3] = {p.x[i] - p.x[j], p.y[i] - p.y[j], D == 3 ? p.z[i] - p.z[j] : 0.0};
      const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
      const double F = kernel.gradient_factor(std::sqrt(r2));
      const double vi = prm.particle_mass / p.density[i], vj = prm.particle_mass / p.density[j];
      const double drho = p.density[j] - p.density[i];
      double g_dot_r = 0;  // (G_i + G_j) . r_ij, G_i = drho F r_ij V_j, G_j = (-drho) F r_ji V_i
      for (int d = 0; d < D; ++d) {
        const double gi = drho * F * r[d] * vj, gj = -drho * F * -r[d] * vi;
        EXPECT_NEAR(rates.density_gradient[static_cast<std::size_t>(d) * 2 + i], gi, 1e-12 * std::abs(gi) + 1e-300);
        g_dot_r += (gi + gj) * r[d];
      }
      const double want = prm.delta * prm.smoothing_length * kC0 * -F * (2 * drho + g_dot_r) * vj;
      EXPECT_TRUE(std::isfinite(rates.density_rate[i]));
      EXPECT_NE(want, 0.0);
      EXPECT_NEAR(rates.density_rate[i], want, 1e-12 * std::abs(want)) << "D " << D << " particle " << i;
    }
  }
}

}  // namespace
}  // namespace flotsam
