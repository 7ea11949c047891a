// measure/hydrostatic_error: the closed form, and a column of particles that
// carry the Tait fluid's exact pressure gives no error away from the floor.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/hydrostatic_error.hpp"

namespace flotsam {
namespace {

constexpr double rho0 = 1000.0, g = 9.81, gamma7 = 7.0;

TEST(TaitHydrostatic, IsTheIncompressibleProfileForAStiffFluid) {
  const TaitColumn stiff{rho0, g, 1e12, gamma7};
  EXPECT_NEAR(tait_hydrostatic_pressure(stiff, 1.0), rho0 * g * 1.0, 1e-6 * rho0 * g);
  EXPECT_EQ(tait_hydrostatic_pressure(stiff, 0.0), 0.0);
}

TEST(TaitHydrostatic, BalancesGravityWithTheLocalDensity) {
  // dp/dz = rho(p) g with rho = rho0 (1 + p/B)^(1/gamma) (sph/tait_eos.hpp), by central differences.
  const double c0 = 44.0, B = c0 * c0 * rho0 / gamma7;
  const TaitColumn f{rho0, g, B, gamma7};
  for (double z : {0.1, 0.5, 1.0, 5.0}) {
    const double dz = 1e-4;
    const double dpdz = (tait_hydrostatic_pressure(f, z + dz) - tait_hydrostatic_pressure(f, z - dz)) / (2 * dz);
    const double rho = rho0 * std::pow(1 + tait_hydrostatic_pressure(f, z) / B, 1 / gamma7);
    EXPECT_NEAR(dpdz, rho * g, 1e-6 * rho * g) << "depth " << z;
    EXPECT_GT(rho, rho0);
  }
}

TEST(HydrostaticSampleTimes, LastHalfSecondEveryHundredth) {
  const auto t = hydrostatic_sample_times(4.0);
  ASSERT_EQ(t.size(), 51u);
  EXPECT_DOUBLE_EQ(t.front(), 3.5);
  EXPECT_NEAR(t.back(), 4.0, 1e-12);
  EXPECT_EQ(hydrostatic_sample_times(0.2).size(), 20u);  // none at or before t = 0
}

// A square lattice of water dx apart, `columns` wide, up to `level`, at rest
// density, each particle carrying the exact Tait pressure times `factor`.
Snapshot column(int columns, double dx, double level, const TaitColumn& f, double factor) {
  Snapshot s;
  const int rows = static_cast<int>(std::lround(level / dx));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      const double y = (j + 0.5) * dx;
      s.x.push_back(static_cast<float>((i + 0.5) * dx));
      s.y.push_back(static_cast<float>(y));
      s.kind.push_back(0);
      s.pressure.push_back(static_cast<float>(factor * tait_hydrostatic_pressure(f, level - y)));
      s.density.push_back(static_cast<float>(f.rest_density));
      s.vx.push_back(0.f);
      s.vy.push_back(0.f);
    }
  return s;
}

HydrostaticOptions options(int columns, double dx, double level, const TaitColumn& f) {
  return {.x = 0.5 * columns * dx, .tank_width = columns * dx, .spacing = dx, .rest_level = level, .fluid = f,
          .interpolation = {KernelType::wendland, 1.3 * dx, f.rest_density * dx * dx}};
}

TEST(HydrostaticProfile, ExactColumnHasNoErrorAwayFromTheFloor) {
  const double dx = 0.01, H = 1.0, c0 = 44.0;
  const TaitColumn f{rho0, g, c0 * c0 * rho0 / gamma7, gamma7};
  const Snapshot s = column(12, dx, H, f, 1.0);
  HydrostaticProfile profile(options(12, dx, H, f));
  profile.add(s);
  profile.add(s);
  const HydrostaticResult r = profile.result();
  EXPECT_NEAR(r.level, H, 1e-6);  // the volume at rest density over the width
  ASSERT_EQ(r.rows.size(), 97u);  // y = dx ... H - 3 dx
  EXPECT_NEAR(r.rows.front().y, dx, 1e-12);
  EXPECT_NEAR(r.rows.back().y, H - 3 * dx, 1e-9);
  for (const HydrostaticRow& row : r.rows) {
    // Beyond the kernel's support (2h = 2.6 dx) from the floor the
    // interpolation sees a symmetric lattice: the exact pressure comes back.
    if (row.y > 2.6 * dx) {
      EXPECT_LT(row.relative_error, 1e-4) << "y " << row.y;
    }
  }
  // At the floor the support is cut: the Shepard mean leans upwards, by
  // about rho g dx / 2 of the ~rho g H there.
  EXPECT_LT(r.worst, 0.5 * dx / H);
}

TEST(HydrostaticProfile, PressureFivePercentHighIsFivePercentError) {
  const double dx = 0.01, H = 1.0, c0 = 44.0;
  const TaitColumn f{rho0, g, c0 * c0 * rho0 / gamma7, gamma7};
  HydrostaticProfile profile(options(12, dx, H, f));
  profile.add(column(12, dx, H, f, 1.05));
  const HydrostaticResult r = profile.result();
  EXPECT_GT(r.worst, 0.05 - 1e-4);
  EXPECT_LT(r.worst, 0.05 + 0.5 * dx / H);
  EXPECT_NEAR(r.rows[50].relative_error, 0.05, 1e-4);
}

TEST(HydrostaticProfile, NoSamplesIsAnError) {
  const TaitColumn f{rho0, g, 1e5, gamma7};
  const HydrostaticProfile profile(options(12, 0.01, 1.0, f));
  EXPECT_THROW((void)profile.result(), std::logic_error);
}

}  // namespace
}  // namespace flotsam
