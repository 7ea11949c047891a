// The hydrostatic density difference of the Fourtakas term against the Tait
// fluid at rest (dp = rho g dz): u^(gamma-1) = 1 + (gamma-1) g d / c0^2 at depth d.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/fourtakas_2019.hpp"

namespace flotsam {
namespace {

constexpr double kRho0 = 1000.0, kGamma = 7.0, kC0 = 20.0, kG = 9.81;

// Density of the Tait fluid at rest at depth d (m)
double rest_density_at(double depth) {
  return kRho0 * std::pow(1.0 + (kGamma - 1.0) * kG * depth / (kC0 * kC0), 1.0 / (kGamma - 1.0));
}

double half_gradient(double rho) {
  return fourtakas_2019_half_gradient(kRho0 / (kC0 * kC0), 2.0 - kGamma, (2.0 - kGamma) * (1.0 - kGamma) / 2.0,
                                      rho / kRho0 - 1.0);
}

TEST(Fourtakas2019, HydrostaticDifferenceIsThatOfTheFluidAtRestAtAnyDepth) {
  // A pair one spacing apart vertically (j above i), at the surface and at
  // depths where the water is compressed by up to 2.75% (1.2 m at c0 = 20 m/s)
  const double dz = 0.01;
  for (const double depth : {0.01, 0.3, 0.6, 1.2}) {
    const double rho_i = rest_density_at(depth), rho_j = rest_density_at(depth - dz);
    const double exact = rho_j - rho_i;                                   // < 0: j is higher
    const double g_dot_rji = -kG * dz;                                    // g = (0, -9.81), r_ji = (0, dz)
    const double ours = (half_gradient(rho_i) + half_gradient(rho_j)) * g_dot_rji;
    // The surface form (Fourtakas et al. 2019): rho0 ((1 + rho0 g . r_ji / B)^(1/gamma) - 1)
    const double b = kRho0 * kC0 * kC0 / kGamma;
    const double surface_form = kRho0 * (std::pow(1.0 + kRho0 * g_dot_rji / b, 1.0 / kGamma) - 1.0);
    EXPECT_NEAR(ours / exact, 1.0, 2e-3) << "depth " << depth;
    if (depth >= 0.6) {
      // 1.4% compressed at 0.6 m: the surface form is 7% too large there
      EXPECT_GT(surface_form / exact, 1.03) << "depth " << depth;
    }
  }
}

TEST(Fourtakas2019, FactorOnlyForWaterNearRest) {
  // Below rest density (a splash) the surface value; above 3% the value at 3%
  const double k0 = half_gradient(kRho0);
  EXPECT_DOUBLE_EQ(half_gradient(0.7 * kRho0), k0);
  EXPECT_DOUBLE_EQ(half_gradient(1.3 * kRho0), half_gradient(1.03 * kRho0));
  EXPECT_NEAR(half_gradient(1.03 * kRho0) / k0, std::pow(1.03, 2.0 - kGamma), 2e-3);
}

}  // namespace
}  // namespace flotsam
