// The time integrators (sph/integrators.hpp) in 2D and 3D: under a constant
// acceleration a fluid particle moves exactly as the closed form says,
// r = r0 + v0 t + a t^2 / 2, v = v0 + a t, in every component (z in 3D),
// with the symplectic predictor/corrector and with Verlet (both are exact
// for a constant acceleration); densities follow the headers' formulas;
// boundary particles keep their positions and velocities and their
// densities are floored at rho0.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "sph/integrators.hpp"

namespace flotsam {
namespace {

constexpr Real kRho0 = 1000;
constexpr Real kDt = Real(1e-3);
constexpr int kSteps = 7;

// Particle 0 fluid, 1 wall, 2 body; constant rates: the fluid accelerates by
// a (every component non-zero), its density rises at `fluid_rate`, the
// boundary particles' densities fall at 2e4 kg/m^3/s (so a step takes them
// below rho0, and the floor must hold them there).
struct Motion {
  ParticleArrays p;
  FluidRates rates;
  std::array<Real, 3> r0{0.1, -0.2, 0.3}, v0{0.5, -1.5, 2.5}, a{3.0, -4.0, -9.81};
  Real fluid_rate = 50;
};

Motion motion(int dimension) {
  Motion s;
  s.p.dimension = dimension;
  s.p.push(s.r0[0], s.r0[1], s.r0[2], s.v0[0], s.v0[1], s.v0[2], 1010, ParticleKind::fluid, 0);
  s.p.push(0.4, 0.5, 0.6, 0, 0, 0, kRho0 + 1, ParticleKind::wall, 1);
  s.p.push(0.7, 0.8, 0.9, 0.1, 0.2, 0.3, kRho0 + 1, ParticleKind::body, 2);
  const std::size_t n = s.p.size();
  s.rates.ax.assign(n, s.a[0]);
  s.rates.ay.assign(n, s.a[1]);
  if (dimension == 3) s.rates.az.assign(n, s.a[2]);
  s.rates.density_rate = {s.fluid_rate, -2e4, -2e4};
  return s;
}

// The fluid particle on the closed form at time t, to rounding; the boundary
// particles where they started, with their velocities.
void expect_closed_form(const Motion& s, Real t) {
  const int D = s.p.dimension;
  for (int d = 0; d < D; ++d) {
    const Real r = s.r0[d] + s.v0[d] * t + Real(0.5) * s.a[d] * t * t, v = s.v0[d] + s.a[d] * t;
    EXPECT_NEAR((*s.p.position(d))[0], r, 1e-13) << "axis " << d;
    EXPECT_NEAR((*s.p.velocity(d))[0], v, 1e-12) << "axis " << d;
  }
  const Real boundary_r[2][3] = {{0.4, 0.5, 0.6}, {0.7, 0.8, 0.9}}, boundary_v[2][3] = {{0, 0, 0}, {0.1, 0.2, 0.3}};
  for (int k = 0; k < 2; ++k)
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ((*s.p.position(d))[1 + k], boundary_r[k][d]) << "particle " << 1 + k << ", axis " << d;
      EXPECT_EQ((*s.p.velocity(d))[1 + k], boundary_v[k][d]) << "particle " << 1 + k << ", axis " << d;
    }
}

class Integrators : public ::testing::TestWithParam<int> {};

// Symplectic: predictor then corrector with the same constant rates give
// r^{n+1} = r^n + dt v^n + dt^2 a / 2 and v^{n+1} = v^n + dt a, exactly the
// closed form; fails if an axis (z) is not moved, or moved with another
// axis's rates. The fluid density of one step is
// rho^n (2 - eps) / (2 + eps), eps = -(D / rho^{n+1/2}) dt with
// rho^{n+1/2} = rho^n + dt/2 D (sph/integrators.hpp); boundary densities stay
// at rho0 (a falling rate would take them below it).
TEST_P(Integrators, SymplecticFollowsTheClosedForm) {
  Motion s = motion(GetParam());
  IntegratorMemory start;
  for (int step = 1; step <= kSteps; ++step) {
    const Real rho_n = s.p.density[0];
    symplectic_predictor(s.p, start, s.rates, kDt, kRho0);
    const Real rho_half = rho_n + Real(0.5) * kDt * s.fluid_rate;
    EXPECT_DOUBLE_EQ(s.p.density[0], rho_half);
    EXPECT_EQ(s.p.density[1], kRho0);
    EXPECT_EQ(s.p.density[2], kRho0);
    symplectic_corrector(s.p, start, s.rates, kDt, kRho0);
    const Real eps = -(s.fluid_rate / rho_half) * kDt;
    EXPECT_NEAR(s.p.density[0], rho_n * (2 - eps) / (2 + eps), 1e-12 * kRho0);
    EXPECT_EQ(s.p.density[1], kRho0);
    EXPECT_EQ(s.p.density[2], kRho0);
    expect_closed_form(s, step * kDt);
  }
}

// Verlet, an Euler step first and then the leapfrog form
// (r^{n+1} = r^n + dt v^n + dt^2/2 a, v^{n+1} = v^{n-1} + 2 dt a,
// rho^{n+1} = rho^{n-1} + 2 dt D): exact for constant rates, so the fluid is
// on the closed form and its density on rho + D t after every step,
// including a second Euler step midway; boundary densities floored at rho0.
TEST_P(Integrators, VerletFollowsTheClosedForm) {
  Motion s = motion(GetParam());
  IntegratorMemory previous;
  const Real rho_start = s.p.density[0];
  for (int step = 1; step <= kSteps; ++step) {
    verlet_step(s.p, previous, s.rates, kDt, /*euler=*/step == 1 || step == 4, kRho0);
    EXPECT_NEAR(s.p.density[0], rho_start + s.fluid_rate * step * kDt, 1e-12 * kRho0);
    EXPECT_EQ(s.p.density[1], kRho0);
    EXPECT_EQ(s.p.density[2], kRho0);
    expect_closed_form(s, step * kDt);
  }
}

INSTANTIATE_TEST_SUITE_P(Dimension, Integrators, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& p) { return std::to_string(p.param) + "D"; });

}  // namespace
}  // namespace flotsam
