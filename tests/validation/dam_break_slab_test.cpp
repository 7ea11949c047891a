// The 2D dam break extruded into a 3D slab (cases/dam-break-slab.toml;
// issue 18, validation 2): the slab is 8 spacings deep and periodic across,
// so each slice is the 2D flow and the 3D path (3D kernel, grid, pair loop,
// integrators) must give the front of the validated 2D path. Asserted: the
// 3D front within 3% of the 2D front (cases/dam-break.toml) at the same
// spacing, for T = t sqrt(2 g / L) from 0.5 to 3 (the front has moved at
// least 0.15 L; before that a 3% band is under a spacing).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "measure/surge_front.hpp"
#include "validation_support.hpp"

namespace flotsam {
namespace {

// Front distance / L at each time, from one run.
std::vector<double> fronts(Compiled& c, const std::vector<double>& times, double L) {
  std::vector<double> z;
  validation::run_to(c, times, [&](double, const Snapshot& s) { z.push_back(surge_front(s, c.model.spacing) / L); });
  return z;
}

TEST(DamBreakSlab, FrontMatchesTheTwoDimensionalRun) {
  const double L = 1.0, g = 9.81;
  const double t_of_T = 1.0 / std::sqrt(2.0 * g / L);
  std::vector<double> T, t;
  for (int k = 1; k <= 12; ++k) T.push_back(0.25 * k);
  for (double v : T) t.push_back(v * t_of_T);

  Compiled slab = validation::load_case("dam-break-slab");
  ASSERT_EQ(slab.model.dimension, 3);
  const double dx = slab.model.spacing;
  Compiled flat = validation::load_case("dam-break", {"fluid.spacing=" + std::to_string(dx)});
  ASSERT_EQ(flat.model.dimension, 2);
  // The slab holds the 2D column's particles in each of its layers.
  const double layers = static_cast<double>(slab.model.initial_fluid) / static_cast<double>(flat.model.initial_fluid);
  EXPECT_NEAR(layers, 8.0, 1e-9);

  const std::vector<double> z3 = fronts(slab, t, L), z2 = fronts(flat, t, L);
  ASSERT_EQ(z3.size(), T.size());
  ASSERT_EQ(z2.size(), T.size());
  double worst = 0;
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < T.size(); ++k) {
    const double rel = (z3[k] - z2[k]) / z2[k];
    std::printf("T = %.2f: 2D Z = %.3f, 3D slab Z = %.3f, %+.2f%%\n", T[k], z2[k], z3[k], 100 * rel);
    rows.push_back({T[k], z2[k], z3[k], rel});
    if (T[k] >= 0.5) worst = std::max(worst, std::abs(rel));
  }
  validation::write_csv("dam_break_slab_front.csv", "T,front_2d,front_3d,relative", rows);
  std::printf("dam break slab (dx %.3f): largest |3D - 2D| / 2D for T in [0.5, 3]: %.2f%%\n", dx, 100 * worst);
  RecordProperty("slab_worst_relative", std::to_string(worst));
  EXPECT_LT(worst, 0.03);
}

}  // namespace
}  // namespace flotsam
