// Still water for a long time (issue 8): no explosion; particles stay within
// 0.1 spacing of where they started on average; the free surface stays flat
// within half a spacing; no particle is lost (the mass is exact); the total
// energy (kinetic + gravitational + elastic, of the water and of the
// dynamic-boundary walls: stress::tank_energy) does not grow.
// CI: at least 2000 steps. Long (label long): 100 s simulated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "stress_support.hpp"

namespace flotsam {
namespace {

// Highest fluid particle in each 2 dx wide column away from the walls: max - min
double surface_spread(const Compiled& c) {
  const ParticleArrays& p = c.state.particles;
  // the tank width: the wall bounds sit dx/2 behind x = 0 and x = width
  const double dx = c.model.spacing, width = c.model.fluid_max[0] + c.model.fluid_min[0];
  std::map<int, double> top;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid || p.x[i] < 2 * dx || p.x[i] > width - 2 * dx) continue;
    const int bin = static_cast<int>(p.x[i] / (2 * dx));
    auto [it, fresh] = top.emplace(bin, p.y[i]);
    if (!fresh) it->second = std::max(it->second, static_cast<double>(p.y[i]));
  }
  double lo = 1e30, hi = -1e30;
  for (const auto& [bin, y] : top) lo = std::min(lo, y), hi = std::max(hi, y);
  return hi - lo;
}

// Still water 0.2 m deep in a 0.4 m tank at `dx` to `end_time`; at least
// `min_steps` steps.
void still_water(double dx, double end_time, std::int64_t min_steps, DiffusionModel diffusion) {
  Scene scene = stress::still_water(dx, 0.4, 0.3, 0.2);
  scene.fluid.density_diffusion.model = diffusion;
  Compiled c = compile(scene);
  const std::size_t fluid0 = c.model.initial_fluid;
  const double mass0 = static_cast<double>(fluid0) * c.model.particle_mass;
  // Where each fluid particle started, by id
  std::vector<double> x0(c.state.particles.size()), y0(c.state.particles.size());
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    x0[c.state.particles.id[i]] = c.state.particles.x[i];
    y0[c.state.particles.id[i]] = c.state.particles.y[i];
  }
  const double e0 = stress::tank_energy(c.model, c.state);
  const double spread0 = surface_spread(c);
  double e_max = e0, spread_max = spread0, mean_shift = 0.0, worst_mean_shift = 0.0;
  auto mean_displacement = [&](const Compiled& s) {
    const ParticleArrays& p = s.state.particles;
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid) continue;
      sum += std::hypot(p.x[i] - x0[p.id[i]], p.y[i] - y0[p.id[i]]);
      ++n;
    }
    return sum / static_cast<double>(n);
  };
  // Sample 200 times over the run
  const double every = end_time / 200;
  double next = every;
  const stress::RunEnd end = stress::run_until(c, end_time, 100'000'000, [&](const Compiled& s) {
    if (s.state.time < next) return;
    next += every;
    e_max = std::max(e_max, stress::tank_energy(s.model, s.state));
    spread_max = std::max(spread_max, surface_spread(s));
    mean_shift = mean_displacement(s);
    worst_mean_shift = std::max(worst_mean_shift, mean_shift);
  });
  const double e_end = stress::tank_energy(c.model, c.state);
  std::printf("still water dx %.3g: %lld steps to t = %.3g s; mean displacement %.4f dx (worst %.4f dx); "
              "surface spread %.3f dx (at t = 0: %.3f dx); energy %.6f J/m at t = 0, max %+.3e, end %+.3e\n",
              dx, static_cast<long long>(end.steps), end.time, mean_shift / dx, worst_mean_shift / dx,
              spread_max / dx, spread0 / dx, e0, e_max - e0, e_end - e0);
  ASSERT_FALSE(end.diverged) << end.reason;
  ASSERT_FALSE(end.hung);
  EXPECT_GE(end.steps, min_steps);
  stress::expect_contained(c, 0.0, "still water");
  // At rest on average, surface flat, nothing lost
  EXPECT_LT(worst_mean_shift, 0.1 * dx);
  EXPECT_LT(spread_max, 0.5 * dx);
  EXPECT_EQ(c.state.removed, 0u);
  EXPECT_EQ(count_particles(c.state).fluid, fluid0);
  EXPECT_EQ(static_cast<double>(count_particles(c.state).fluid) * c.model.particle_mass, mass0);
  // Energy does not grow: never above its start by more than a part in 10^6
  // (the step's own round-off; it falls as viscosity dissipates), and lower at the end.
  EXPECT_LT(e_max - e0, 1e-6 * std::abs(e0));
  EXPECT_LE(e_end, e0);
}

// Both the default density diffusion (Fourtakas et al. 2019, with the local
// hydrostatic gradient) and none keep the water at rest: 0.034 and 0.023 dx
// at dx 0.01 after 2000 steps, 0.080 and 0.051 dx at worst over 100 s at dx
// 0.02 (docs/reliability.md, "Still water at rest").
#ifndef FLOTSAM_STRESS_LONG
TEST(StillWater, TwoThousandStepsWithoutDiffusionStayAtRest) {
  still_water(0.01, 0.3, 2000, DiffusionModel::none);
}
TEST(StillWater, TwoThousandStepsDefaultMethodStayAtRest) {
  still_water(0.01, 0.3, 2000, DiffusionModel::fourtakas);
}
#else
TEST(StillWaterLong, HundredSecondsDefaultMethodStayAtRest) {
  still_water(0.02, 100.0, 300'000, DiffusionModel::fourtakas);
}
TEST(StillWaterLong, HundredSecondsWithoutDiffusionStayAtRest) {
  still_water(0.02, 100.0, 300'000, DiffusionModel::none);
}
#endif

}  // namespace
}  // namespace flotsam
