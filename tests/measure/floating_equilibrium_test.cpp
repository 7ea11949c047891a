// measure/floating_equilibrium: Archimedes' heights and the level of a tank.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/floating_equilibrium.hpp"

namespace flotsam {
namespace {

TEST(Archimedes, CylinderOfQuarterDensityFloatsWithCentre101MillimetresUp) {
  // design.md: D = 0.5 m, density 250: draft 0.149 m, centre 0.101 m above the surface.
  const double R = 0.25, area = std::numbers::pi * R * R * 250.0 / 1000.0;
  EXPECT_NEAR(cylinder_centre_above_level(R, area), 0.101, 0.0005);
}

TEST(Archimedes, HalfDensityCylinderFloatsCentreAtTheLevel) {
  const double R = 0.25;
  EXPECT_NEAR(cylinder_centre_above_level(R, 0.5 * std::numbers::pi * R * R), 0.0, 1e-12);
  EXPECT_NEAR(cylinder_centre_above_level(R, 0.0), R, 1e-12);                        // weightless: on top
  // As dense as water: sunk. The segment's area is flat in d at d = 2R
  // (A ~ pi R^2 - c (2R - d)^(3/2)), so rounding in A moves d by ~eps^(2/3).
  EXPECT_NEAR(cylinder_centre_above_level(R, std::numbers::pi * R * R), -R, 1e-10);
}

TEST(Archimedes, UprightBox) {
  // 0.5 x 0.3 box of density 500: draft 0.15 m, centre at the level.
  EXPECT_NEAR(box_centre_above_level(0.5, 0.3, 500.0 / 1000.0 * 0.5 * 0.3), 0.0, 1e-15);
  EXPECT_NEAR(box_centre_above_level(0.5, 0.3, 0.25 * 0.5 * 0.3), 0.15 - 0.075, 1e-15);
}

Snapshot tank(int fluid, double body_y, float density) {
  Snapshot s;
  for (int i = 0; i < fluid + 3; ++i) {
    s.x.push_back(0.f); s.y.push_back(0.f); s.vx.push_back(0.f); s.vy.push_back(0.f); s.pressure.push_back(0.f);
    s.density.push_back(density);
    s.kind.push_back(i < fluid ? 0 : 1);  // three wall particles do not count
  }
  BodyFrame b;
  b.y = body_y;
  s.bodies.push_back(b);
  return s;
}

TEST(FloatingEquilibrium, MeanOverTheWindowAndTheLevelOfTheLastSample) {
  const double dx = 0.1, m = 1000.0 * dx * dx, width = 2.0, body_mass = 49.0;
  FloatingEquilibrium eq({.body = 0, .window_start = 1.0, .particle_mass = m, .rest_density = 1000.0,
                          .body_mass = body_mass, .tank_width = width});
  eq.add(0.5, tank(100, 9.0, 1000.f));  // before the window: ignored
  EXPECT_EQ(eq.samples(), 0u);
  EXPECT_TRUE(std::isnan(eq.mean_y()));
  eq.add(1.0, tank(100, 1.0, 1000.f));
  eq.add(1.5, tank(300, 2.0, 1010.f));
  EXPECT_EQ(eq.samples(), 2u);
  EXPECT_DOUBLE_EQ(eq.mean_y(), 1.5);
  // (count x dx^2 + m / rho0) / width, from the last sample
  EXPECT_NEAR(eq.level(), (300 * dx * dx + body_mass / 1000.0) / width, 1e-12);
  // the compressed water's volume is sum m / rho_i
  EXPECT_NEAR(eq.compressed_level(), (300 * m / 1010.0 + body_mass / 1000.0) / width, 1e-9);
  EXPECT_NEAR(eq.error(0.1), 1.5 - eq.level() - 0.1, 1e-12);
}

TEST(FloatingSampleTimes, EveryFiftiethToTheEnd) {
  const auto t = floating_sample_times(4.0);
  ASSERT_EQ(t.size(), 200u);
  EXPECT_NEAR(t.front(), 0.02, 1e-15);
  EXPECT_NEAR(t.back(), 4.0, 1e-9);
}

}  // namespace
}  // namespace flotsam
