// Group velocity and energy flux against their deep- and shallow-water limits.
#include <gtest/gtest.h>

#include <cmath>

#include "waves/airy_energy_flux.hpp"
#include "waves/biesel_1951_wavemaker.hpp"

using namespace flotsam;

namespace {
constexpr double g = 9.81;
constexpr double pi = 3.14159265358979323846;
}  // namespace

TEST(AiryEnergyFlux, DeepWaterGroupVelocityIsHalfThePhaseSpeed) {
  // kh > 20: c = g / omega, c_g = c / 2
  const double omega = 2.0 * pi / 1.0;
  EXPECT_NEAR(group_velocity(omega, 50.0, g), 0.5 * g / omega, 1e-9);
}

TEST(AiryEnergyFlux, ShallowWaterGroupVelocityIsThePhaseSpeed) {
  // kh -> 0: c_g -> c -> sqrt(g h); at kh ~ 0.03 within 0.02 %
  const double h = 0.1, omega = 2.0 * pi / 60.0;
  EXPECT_LT(wavenumber(omega, h, g) * h, 0.04);
  EXPECT_NEAR(group_velocity(omega, h, g), std::sqrt(g * h), 2e-4 * std::sqrt(g * h));
}

TEST(AiryEnergyFlux, FluxOfAFlumeWave) {
  // H = 0.1 m, T = 1.6 s, h = 0.6 m (Dean & Dalrymple's c_g = n c):
  // J = rho g H^2 / 8 * n c, computed here from the dispersion relation
  const double omega = 2.0 * pi / 1.6, h = 0.6;
  const double k = wavenumber(omega, h, g);
  const double n = 0.5 * (1.0 + 2.0 * k * h / std::sinh(2.0 * k * h));
  const double expected = 1000.0 * g * 0.01 / 8.0 * n * omega / k;
  EXPECT_NEAR(linear_energy_flux(1000.0, g, 0.1, omega, h), expected, 1e-9 * expected);
  // Quadratic in H
  EXPECT_NEAR(linear_energy_flux(1000.0, g, 0.2, omega, h), 4.0 * expected, 1e-9 * expected);
  // A concrete magnitude: between 15 and 30 W/m for this wave
  EXPECT_GT(expected, 15.0);
  EXPECT_LT(expected, 30.0);
}
