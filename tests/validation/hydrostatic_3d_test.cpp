// Hydrostatic tank in 3D (cases/hydrostatic-3d.toml; issue 18, validation 1):
// after settling, the pressure on the vertical centre line is within 2% of
// the Tait fluid at rest below the top 3 dx, and the water is still: mean
// speed below 1e-3 sqrt(g H). The same measure as the 2D tank's
// (hydrostatic_test.cpp, measure/hydrostatic_error.hpp), on a line along z
// at the tank's centre (x, y); H is the water's volume over the tank's area.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "measure/energy.hpp"
#include "measure/hydrostatic_error.hpp"
#include "validation_support.hpp"

namespace flotsam {
namespace {

TEST(Hydrostatic3D, PressureProfileAndStillness) {
  const double g = 9.81, rho = 1000.0, width = 0.3, breadth = 0.3;  // cases/hydrostatic-3d.toml
  Compiled c = validation::load_case("hydrostatic-3d");
  ASSERT_EQ(c.model.dimension, 3);
  const double dx = c.model.spacing;
  // Still-water level from the water volume (particle count x volume per particle over the tank's area).
  const double H0 = static_cast<double>(c.model.initial_fluid) * c.model.particle_mass / rho / (width * breadth);
  EXPECT_NEAR(H0, 0.3, dx);

  HydrostaticProfile profile({.x = 0.5 * width, .y = 0.5 * breadth, .tank_width = width, .tank_breadth = breadth,
                              .spacing = dx, .rest_level = H0,
                              .fluid = {rho, g, c.model.eos_stiffness, c.model.eos_gamma},
                              .interpolation = {c.model.kernel, c.model.smoothing_length, c.model.particle_mass}});
  double last_speed = 0.0;
  validation::run_to(c, hydrostatic_sample_times(c.model.end_time), [&](double, const Snapshot& s) {
    ASSERT_EQ(s.dimension, 3);
    profile.add(s);
    last_speed = fluid_mean_speed(s);
  });
  const HydrostaticResult r = profile.result();
  const double H = r.level;
  // The compressed level lies below the rest-density one by about rho0 g H^2 / (2 K).
  const double K = rho * c.model.sound_speed * c.model.sound_speed;
  EXPECT_NEAR(H0 - H, rho * g * H0 * H0 / (2 * K), 0.25 * rho * g * H0 * H0 / (2 * K));
  std::vector<std::vector<double>> rows;
  for (const HydrostaticRow& row : r.rows) rows.push_back({row.y, row.pressure, row.exact, row.relative_error});
  validation::write_csv("hydrostatic_3d_profile.csv", "z,pressure,exact,relative_error", rows);
  const double limit = 1e-3 * std::sqrt(g * H);
  std::printf("hydrostatic 3D: level %.5f m (%.5f m at rest density), worst pressure error %.2f%% over %zu points, "
              "mean speed %.2e m/s (limit %.2e)\n",
              H, H0, 100 * r.worst, r.rows.size(), last_speed, limit);
  ASSERT_GE(r.rows.size(), 8u);
  EXPECT_LT(r.worst, 0.02);
  EXPECT_LT(last_speed, limit);
}

}  // namespace
}  // namespace flotsam
