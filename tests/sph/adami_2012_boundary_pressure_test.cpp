// Boundary pressure extrapolated from the fluid (Adami et al. 2012, eq. 27):
// a lid of boundary particles over still fluid at uniform pressure takes that
// pressure; a lid accelerating away from the fluid takes less, exactly as
// much less as gravity of the same size pulling the fluid from it would give
// (eq. 27 depends on g - a_w only).
#include <gtest/gtest.h>

#include <vector>

#include "sph/adami_2012_boundary_pressure.hpp"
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

}  // namespace
}  // namespace flotsam
