// The hydrostatic check of hydrostatic_support.hpp: cases/NAME.toml's still
// water against the Tait fluid's profile (see hydrostatic_test.cpp for the
// criteria and why the profile is the compressed one).
#include "hydrostatic_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "measure/energy.hpp"
#include "measure/hydrostatic_error.hpp"
#include "measure/probe_pressure.hpp"
#include "validation_support.hpp"

namespace flotsam::validation {

// The tank of cases/NAME.toml, `width` (x) by `breadth` (y, 3D; 1 in 2D),
// with still water `depth` deep: the level, the pressure on the vertical
// centre line (y in 2D, z in 3D) and the stillness after settling.
void check_hydrostatic(const std::string& name, int dimension, double width, double breadth, double depth,
                       const std::vector<std::string>& overrides) {
  const double g = 9.81, rho = 1000.0;
  Compiled c = validation::load_case(name, overrides);
  ASSERT_EQ(c.model.dimension, dimension);
  const double dx = c.model.spacing;
  // Still-water level from the water volume (particle count x volume per
  // particle over the tank's area), not the nominal depth: the lattice rows
  // need not end exactly at water_depth.
  const double H0 = static_cast<double>(c.model.initial_fluid) * c.model.particle_mass / rho / (width * breadth);
  EXPECT_NEAR(H0, depth, dx);

  // The centre line from one spacing above the floor to 3 dx below the
  // surface; the pressure averaged over the last 0.5 s, sampled every 0.01 s
  // (measure/hydrostatic_error.hpp).
  HydrostaticProfile profile({.x = 0.5 * width, .y = 0.5 * breadth, .tank_width = width, .tank_breadth = breadth,
                              .spacing = dx, .rest_level = H0,
                              .fluid = {rho, g, c.model.eos_stiffness, c.model.eos_gamma},
                              .interpolation = {c.model.kernel, c.model.smoothing_length, c.model.particle_mass}});
  double last_speed = 0.0;
  // The wall sensors' (on = "wall") readings over the same samples.
  std::vector<double> sensor_sum(c.model.probes.size(), 0.0);
  int sensor_samples = 0;
  validation::run_to(c, hydrostatic_sample_times(c.model.end_time), [&](double, const Snapshot& s) {
    profile.add(s);
    last_speed = fluid_mean_speed(s);
    const std::vector<double> p = probe_pressures(c.model, s);
    for (std::size_t k = 0; k < p.size(); ++k) sensor_sum[k] += p[k];
    ++sensor_samples;
  });
  const HydrostaticResult r = profile.result();
  const double H = r.level;

  // The compressed level lies below the rest-density one by about rho0 g H^2 / (2 K).
  const double K = rho * c.model.sound_speed * c.model.sound_speed;
  EXPECT_NEAR(H0 - H, rho * g * H0 * H0 / (2 * K), 0.25 * rho * g * H0 * H0 / (2 * K));
  std::vector<std::vector<double>> rows;
  for (const HydrostaticRow& row : r.rows) rows.push_back({row.y, row.pressure, row.exact, row.relative_error});
  validation::write_csv(name + "_profile.csv", dimension == 3 ? "z,pressure,exact,relative_error"
                                                              : "y,pressure,exact,relative_error", rows);
  const double limit = 1e-3 * std::sqrt(g * H);
  std::printf("%s: level %.5f m (%.5f m at rest density), worst pressure error %.2f%% over %zu points, "
              "mean speed %.2e m/s (limit %.2e)\n",
              name.c_str(), H, H0, 100 * r.worst, r.rows.size(), last_speed, limit);
  ASSERT_GE(r.rows.size(), 8u);
  EXPECT_LT(r.worst, 0.02);

  // Issue 17: a sensor on a tank wall reads rho g (depth) below the level the
  // water stands at, within the profile's 2% (a sensor on the floor: the
  // whole depth).
  const std::size_t up = static_cast<std::size_t>(dimension - 1);
  std::size_t sensors = 0;
  for (std::size_t k = 0; k < c.model.probes.size(); ++k) {
    const ProbeSpec& p = c.model.probes[k];
    if (p.on != ProbeMount::wall) continue;
    ++sensors;
    const double mean = sensor_sum[k] / sensor_samples, exact = rho * g * (H - p.position[up]);
    std::printf("%s: sensor %s (diameter %.3g m) %.1f Pa, rho g (H - %.3f) = %.1f Pa, error %+.2f%%\n", name.c_str(),
                p.name.c_str(), p.diameter, mean, p.position[up], exact, 100 * (mean - exact) / exact);
    EXPECT_NEAR(mean, exact, 0.02 * exact) << p.name;
  }
  EXPECT_EQ(sensors, 3u);
  EXPECT_LT(last_speed, limit);
}

}  // namespace flotsam::validation
