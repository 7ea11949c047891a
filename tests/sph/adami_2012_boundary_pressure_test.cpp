// Boundary pressure extrapolated from the fluid (Adami et al. 2012, eq. 27):
// a lid of boundary particles over still fluid at uniform pressure takes that
// pressure; a lid accelerating away from the fluid takes less, exactly as
// much less as gravity of the same size pulling the fluid from it would give
// (eq. 27 depends on g - a_w only). The same in 3D, and in 3D eq. 27
// against a brute-force evaluation for a jittered set with every component
// of g and a_w non-zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "sph/adami_2012_boundary_pressure.hpp"
#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"
#include "sph/tait_eos.hpp"
#include "support/sort_particles.hpp"

namespace flotsam {
namespace {

constexpr Real kDx = Real(0.02);
constexpr Real kP0 = 10000;  // Pa: well above the background pressure (0), which clamps p_w

struct Tank {
  FluidParameters prm;
  ParticleArrays p;
  NeighbourGrid grid;
};

// Periodic in x, 1 m wide: 10 rows of fluid (y < 0.2 m) under a row of body
// particles at y = 0.2 + dx/2. Fluid at kP0 and rest density. Sorted by cell.
Tank lidded_fluid(std::array<Real, 2> gravity) {
  Tank t;
  t.prm.smoothing_length = Real(1.3) * kDx;
  t.prm.spacing = kDx;
  t.prm.rest_density = 1000;
  t.prm.particle_mass = 1000 * kDx * kDx;
  t.prm.sound_speed = 20;
  t.prm.eos_stiffness = 20 * 20 * 1000 / Real(7);
  t.prm.gravity = {gravity[0], gravity[1], 0};
  auto add = [&](Real x, Real y, ParticleKind k) {
    t.p.x.push_back(x);
    t.p.y.push_back(y);
    t.p.vx.push_back(0);
    t.p.vy.push_back(0);
    t.p.density.push_back(1000);
    t.p.pressure.push_back(k == ParticleKind::fluid ? kP0 : 0);
    t.p.kind.push_back(k);
    t.p.id.push_back(static_cast<std::uint32_t>(t.p.id.size()));
  };
  for (int i = 0; i < 50; ++i) {
    const Real x = (Real(i) + Real(0.5)) * kDx;
    for (int j = 0; j < 10; ++j) add(x, (Real(j) + Real(0.5)) * kDx, ParticleKind::fluid);
    add(x, Real(0.2) + kDx / 2, ParticleKind::body);
  }
  EXPECT_TRUE(configure_grid(t.grid, {0, 0}, {1, Real(0.3)}, 2 * t.prm.smoothing_length, {true, false}));
  test::sort_particles(t.grid, t.p);
  return t;
}

// The lid's pressures, after the extrapolation.
std::vector<Real> lid_pressures(Tank& t, const WallAcceleration& a) {
  adami_2012_boundary_pressure(t.prm, t.grid, ParticleKind::body, t.p, a);
  std::vector<Real> out;
  for (std::size_t i = 0; i < t.p.size(); ++i)
    if (t.p.kind[i] == ParticleKind::body) out.push_back(t.p.pressure[i]);
  return out;
}

TEST(Adami2012BoundaryPressure, StillLidTakesTheFluidsPressure) {
  Tank t = lidded_fluid({0, 0});
  for (Real p : lid_pressures(t, {})) EXPECT_NEAR(p, kP0, 1e-9 * kP0);
}

TEST(Adami2012BoundaryPressure, LidAcceleratingAwayTakesLessLikeGravity) {
  const Real a = 50;  // m/s^2, upwards: away from the fluid
  Tank accelerated = lidded_fluid({0, 0});
  const auto up = [&](std::size_t) { return std::array<Real, 3>{0, a, 0}; };
  const std::vector<Real> p_accelerated = lid_pressures(accelerated, up);
  Tank pulled = lidded_fluid({0, -a});
  const std::vector<Real> p_gravity = lid_pressures(pulled, {});
  ASSERT_EQ(p_accelerated.size(), 50u);
  for (std::size_t k = 0; k < p_accelerated.size(); ++k) {
    EXPECT_NEAR(p_accelerated[k], p_gravity[k], 1e-9 * kP0);
    // The fluid it sees lies between dx and 2h below it: rho a dx <= p0 - p_w <= rho a 2h.
    EXPECT_GE(kP0 - p_accelerated[k], 1000 * a * kDx * Real(0.999));
    EXPECT_LE(kP0 - p_accelerated[k], 1000 * a * 2 * accelerated.prm.smoothing_length);
  }
  // Accelerating into the fluid: more.
  Tank pushed = lidded_fluid({0, 0});
  const auto down = [&](std::size_t) { return std::array<Real, 3>{0, -a, 0}; };
  for (Real p : lid_pressures(pushed, down)) EXPECT_GT(p, kP0 + 1000 * a * kDx * Real(0.999));
}

// 3D: a lid of body particles at z = 0.2 + dx/2 over 10 layers of fluid,
// periodic in x and y (16 x 16 particles per layer, 6 x 6 cells), fluid at
// kP0 and rest density. Sorted by cell.
Tank lidded_fluid_3d(Real gravity_z) {
  Tank t;
  t.prm.dimension = 3;
  t.prm.smoothing_length = Real(1.3) * kDx;
  t.prm.spacing = kDx;
  t.prm.rest_density = 1000;
  t.prm.particle_mass = 1000 * kDx * kDx * kDx;
  t.prm.sound_speed = 20;
  t.prm.eos_stiffness = 20 * 20 * 1000 / Real(7);
  t.prm.gravity = {0, 0, gravity_z};
  t.p.dimension = 3;
  std::uint32_t id = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const Real x = (Real(i) + Real(0.5)) * kDx, y = (Real(j) + Real(0.5)) * kDx;
      for (int k = 0; k < 10; ++k) t.p.push(x, y, (Real(k) + Real(0.5)) * kDx, 0, 0, 0, 1000, ParticleKind::fluid, id++);
      t.p.push(x, y, Real(0.2) + kDx / 2, 0, 0, 0, 1000, ParticleKind::body, id++);
    }
  for (std::size_t i = 0; i < t.p.size(); ++i) t.p.pressure[i] = t.p.kind[i] == ParticleKind::fluid ? kP0 : 0;
  EXPECT_TRUE(configure_grid(t.grid, 3, {0, 0, 0}, {16 * kDx, 16 * kDx, Real(0.3)}, 2 * t.prm.smoothing_length,
                             {true, true, false}));
  test::sort_particles(t.grid, t.p);
  return t;
}

// 3D, still: the lid takes the fluid's pressure (and the EOS density of it).
// Fails if the 3D kernel sum is not the one the pressure sum is weighted by.
TEST(Adami2012BoundaryPressure, StillLidTakesTheFluidsPressure3D) {
  Tank t = lidded_fluid_3d(0);
  const std::vector<Real> p = lid_pressures(t, {});
  ASSERT_EQ(p.size(), 256u);
  for (Real pw : p) EXPECT_NEAR(pw, kP0, 1e-9 * kP0);
  const TaitEos eos{1000, t.prm.eos_stiffness, 7, 0};
  for (std::size_t i = 0; i < t.p.size(); ++i)
    if (t.p.kind[i] == ParticleKind::body) {
      EXPECT_NEAR(t.p.density[i], eos.density(kP0), 1e-9);
    }
}

// 3D: a lid accelerating upwards (+z, away from the fluid) takes what
// gravity of the same size along -z gives, less than kP0 by between
// rho a dx and rho a 2h; accelerating into the fluid, more. Fails if the z
// components of g or a_w are dropped or have the wrong sign.
TEST(Adami2012BoundaryPressure, LidAcceleratingAwayTakesLessLikeGravity3D) {
  const Real a = 50;
  Tank accelerated = lidded_fluid_3d(0);
  const auto up = [&](std::size_t) { return std::array<Real, 3>{0, 0, a}; };
  const std::vector<Real> p_accelerated = lid_pressures(accelerated, up);
  Tank pulled = lidded_fluid_3d(-a);
  const std::vector<Real> p_gravity = lid_pressures(pulled, {});
  ASSERT_EQ(p_accelerated.size(), 256u);
  for (std::size_t k = 0; k < p_accelerated.size(); ++k) {
    EXPECT_NEAR(p_accelerated[k], p_gravity[k], 1e-9 * kP0);
    EXPECT_GE(kP0 - p_accelerated[k], 1000 * a * kDx * Real(0.999));
    EXPECT_LE(kP0 - p_accelerated[k], 1000 * a * 2 * accelerated.prm.smoothing_length);
  }
  Tank pushed = lidded_fluid_3d(0);
  const auto down = [&](std::size_t) { return std::array<Real, 3>{0, 0, -a}; };
  for (Real p : lid_pressures(pushed, down)) EXPECT_GT(p, kP0 + 1000 * a * kDx * Real(0.999));
}

// 3D eq. 27 against a brute-force sum over all fluid particles (minimum image
// in the periodic x and y) for a jittered lattice (10 x 10 x 8 sites, the
// lowest two layers walls, jitter 0.2 dx) with random fluid pressures and
// densities, g = (1, -2, -9.81) and a random a_w per wall particle, for both
// kernels: p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf.
// Relative tolerance 1e-12 (the same double terms summed in another order).
// Fails on a wrong component of g - a_w or r_wf, a wrong z shift at a wrap,
// or a missed neighbour.
TEST(Adami2012BoundaryPressure, MatchesEquation27In3D) {
  for (KernelType kernel : {KernelType::wendland, KernelType::cubic}) {
    FluidParameters prm;
    prm.dimension = 3;
    prm.kernel = kernel;
    prm.smoothing_length = Real(1.3) * kDx;
    prm.spacing = kDx;
    prm.rest_density = 1000;
    prm.particle_mass = 1000 * kDx * kDx * kDx;
    prm.sound_speed = 20;
    prm.eos_stiffness = 20 * 20 * 1000 / Real(7);
    prm.gravity = {1, -2, -9.81};
    ParticleArrays p;
    p.dimension = 3;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2), pressure(5000, 15000), density(1000, 1020),
        accel(-30, 30);
    const int side = 10, layers = 8;
    std::uint32_t id = 0;
    for (int k = 0; k < layers; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          const Real x = (i + 0.5 + jitter(rng)) * kDx, y = (j + 0.5 + jitter(rng)) * kDx;
          const Real z = (k + 0.5 + jitter(rng)) * kDx;
          const ParticleKind kind = k < 2 ? ParticleKind::wall : ParticleKind::fluid;
          p.push(x, y, z, 0, 0, 0, kind == ParticleKind::fluid ? density(rng) : 1000, kind, id++);
          p.pressure.back() = kind == ParticleKind::fluid ? pressure(rng) : 0;
        }
    std::vector<std::array<Real, 3>> a_w(p.size());
    for (auto& a : a_w) a = {accel(rng), accel(rng), accel(rng)};
    const Real period = side * kDx;
    NeighbourGrid grid;
    ASSERT_TRUE(configure_grid(grid, 3, {0, 0, 0}, {period, period, layers * kDx}, 2 * prm.smoothing_length,
                               {true, true, false}));
    test::sort_particles(grid, p);
    // a_w by identity (the sort permutes the particles).
    const auto wall_acceleration = [&](std::size_t i) { return a_w[p.id[i]]; };
    ParticleArrays before = p;
    adami_2012_boundary_pressure(prm, grid, ParticleKind::wall, p, wall_acceleration);
    const WendlandC2Kernel wendland(prm.smoothing_length, 3);
    const CubicSplineKernel cubic(prm.smoothing_length, 3);
    int walls = 0;
    for (std::size_t w = 0; w < p.size(); ++w) {
      if (p.kind[w] != ParticleKind::wall) {
        EXPECT_EQ(p.pressure[w], before.pressure[w]);  // fluid untouched
        continue;
      }
      const std::array<Real, 3> a = a_w[p.id[w]];
      double sum_w = 0, sum_pw = 0, sum_rw[3] = {0, 0, 0};
      for (std::size_t f = 0; f < p.size(); ++f) {
        if (p.kind[f] != ParticleKind::fluid) continue;
        double r[3] = {before.x[w] - before.x[f], before.y[w] - before.y[f], before.z[w] - before.z[f]};
        for (int d = 0; d < 2; ++d) r[d] -= period * std::round(r[d] / period);
        const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (dist >= 2 * prm.smoothing_length) continue;
        const double W = kernel == KernelType::wendland ? wendland.value(dist) : cubic.value(dist);
        sum_w += W;
        sum_pw += before.pressure[f] * W;
        for (int d = 0; d < 3; ++d) sum_rw[d] += before.density[f] * r[d] * W;
      }
      ASSERT_GT(sum_w, 0);
      double g_dot = 0;
      for (int d = 0; d < 3; ++d) g_dot += (prm.gravity[d] - a[d]) * sum_rw[d];
      const double want = std::max(0.0, (sum_pw + g_dot) / sum_w);
      EXPECT_NEAR(p.pressure[w], want, 1e-12 * 15000) << "wall id " << p.id[w];
      ++walls;
    }
    EXPECT_EQ(walls, 200);
  }
}

}  // namespace
}  // namespace flotsam
