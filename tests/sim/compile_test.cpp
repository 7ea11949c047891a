// compile(): particle sampling, constants and the errors it raises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "sim/simulation.hpp"
#include "test_scenes.hpp"
#include "sim/sampling.hpp"
#include "sph/tait_eos.hpp"

namespace flotsam {
namespace {

using test::small_tank;

TEST(Compile, CountsAndLayers) {
  const Compiled c = compile(small_tank());
  // 20 x 10 fluid particles; 3 wall layers (2h = 2.6 dx) on both sides and the bottom.
  EXPECT_EQ(c.model.initial_fluid, 200u);
  const std::size_t columns = 20 + 2 * 3, rows_side = 16;  // side walls up to the tank top
  EXPECT_EQ(c.model.initial_wall, columns * 3 + 2 * 3 * rows_side);
  EXPECT_DOUBLE_EQ(c.model.particle_mass, 1000.0 * 0.05 * 0.05);
  EXPECT_DOUBLE_EQ(c.model.smoothing_length, 1.3 * 0.05);
}

TEST(Compile, FluidStartsHalfASpacingFromWalls) {
  const Compiled c = compile(small_tank());
  const ParticleArrays& p = c.state.particles;
  double xmin = 1e9, ymin = 1e9, xmax = -1e9, ymax = -1e9;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    xmin = std::min(xmin, p.x[i]); xmax = std::max(xmax, p.x[i]);
    ymin = std::min(ymin, p.y[i]); ymax = std::max(ymax, p.y[i]);
  }
  EXPECT_NEAR(xmin, 0.025, 1e-12);
  EXPECT_NEAR(xmax, 0.975, 1e-12);
  // Vertically the column is compressed to its hydrostatic density (at most
  // rho0 g H / K = 0.5% at the floor, K = rho0 c0^2): a little lower than the lattice.
  EXPECT_LT(ymin, 0.025);
  EXPECT_GT(ymin, 0.025 * (1 - 5e-3));
  EXPECT_LT(ymax, 0.475);
  EXPECT_GT(ymax, 0.475 - 0.5 * 5e-3 * 0.5);
}

TEST(Compile, WaterColumnIsCompressedToItsDensity) {
  // Each particle fills m / rho: the gap between vertical neighbours is the
  // lattice row times rho0 over their mean density.
  const Compiled c = compile(small_tank());
  const ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.kind[j] != ParticleKind::fluid || std::abs(p.x[j] - p.x[i]) > 1e-9) continue;
      const double gap = p.y[j] - p.y[i];
      if (gap <= 0 || gap > 0.075) continue;  // j: the neighbour above i
      const double mean_density = 0.5 * (p.density[i] + p.density[j]);
      EXPECT_NEAR(gap, 0.05 * 1000.0 / mean_density, 1e-6);
    }
  }
}

TEST(Compile, AutomaticSoundSpeedAndHydrostaticDensity) {
  const Compiled c = compile(small_tank());
  EXPECT_NEAR(c.model.sound_speed, 10.0 * std::sqrt(2.0 * 9.81 * 0.5), 1e-9);
  // Each fluid particle carries the weight of the water above it: rho0 g dx
  // per particle above in its column plus half its own.
  const ParticleArrays& p = c.state.particles;
  const TaitEos eos{1000.0, c.model.eos_stiffness, 7.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    int above = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
      above += p.kind[j] == ParticleKind::fluid && std::abs(p.x[j] - p.x[i]) < 1e-9 && p.y[j] > p.y[i];
    EXPECT_NEAR(eos.pressure(p.density[i]), 1000.0 * 9.81 * 0.05 * (above + 0.5), 1e-6);
  }
}

TEST(Compile, PeriodicLatticeFitsThePeriod) {
  Scene s = small_tank();
  s.tank.periodic = {true, false};
  s.tank.size = {1.01, 0.8};
  s.fluid.spacing = 0.02;
  const Compiled c = compile(s);
  // 1.01 / 0.02 = 50.5 -> 50 (round half to even is not used: round() gives 51) columns stretched to fit.
  const double column = 1.01 / 51.0;
  EXPECT_NEAR(c.model.particle_mass, 1000.0 * column * 0.02, 1e-12);
  EXPECT_EQ(c.model.initial_fluid, 51u * 25u);
  // No side walls in a periodic x direction: walls are the bottom layers only.
  EXPECT_EQ(c.model.initial_wall, 50u * 3u);
}

// A periodic direction needs two kernel supports (2 x 2h = 0.26 m here):
// 0.2 m is refused with a message that names the least length, 0.3 m (two
// neighbour cells) compiles.
TEST(Compile, PeriodicDirectionNeedsTwoKernelSupports) {
  Scene s = small_tank();
  s.tank.periodic = {true, false};
  s.tank.size = {0.2, 0.8};
  try {
    compile(s);
    ADD_FAILURE() << "a periodic tank 0.2 m long compiled";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 kernel supports (0.26"), std::string::npos) << e.what();
  }
  s.tank.size = {0.3, 0.8};
  const Compiled c = compile(s);
  EXPECT_EQ(c.state.grid.cells[0], 2);
}

TEST(Compile, HexagonalLatticeKeepsAreaPerParticle) {
  Scene s = small_tank();
  s.fluid.lattice = LatticeType::hexagonal;
  s.fluid.spacing = 0.01;
  const Compiled c = compile(s);
  EXPECT_NEAR(c.model.particle_mass, 1000.0 * 0.01 * 0.01, 1e-12);
  // The water volume is the particle count times dx^2, within a row of the 1.0 x 0.5 block.
  const double volume = static_cast<double>(c.model.initial_fluid) * 1e-4;
  EXPECT_NEAR(volume, 0.5, 0.01 * 1.0);
  // Nearest neighbours at nearly the same distance a = dx sqrt(2/sqrt3): the
  // column is fitted to a whole number n across the tank (stretched by at
  // most 1/(2n)), and the row keeps the area dx^2.
  const WaterLattice l = water_lattice(s);
  const double a = 0.01 * std::sqrt(2.0 / std::sqrt(3.0));
  const double n = s.tank.size[0] / l.column;
  EXPECT_NEAR(n, std::round(n), 1e-9);
  EXPECT_LE(std::abs(l.column / a - 1.0), 0.5 / n + 1e-12);
  EXPECT_NEAR(l.column * l.row, 1e-4, 1e-16);
  EXPECT_NEAR(std::hypot(0.5 * l.column, l.row) / l.column, 1.0, 1.5 / n);
  // Every row holds the same number of particles (n)
  std::map<double, int> rows;
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) ++rows[c.state.particles.y[i]];
  }
  for (const auto& [y, count] : rows) EXPECT_EQ(count, static_cast<int>(std::round(n))) << "row at y = " << y;
}

TEST(Compile, NoWaterIsAnError) {
  Scene s = small_tank();
  s.tank.water_depth = 0.0;
  EXPECT_THROW(compile(s), CompileError);
}

TEST(Compile, StageListForFluidOnly) {
  const Compiled c = compile(small_tank());
  ASSERT_EQ(c.model.stages.size(), 4u);
  EXPECT_STREQ(stage_name(c.model.stages[0]), "neighbour_grid");
  EXPECT_STREQ(stage_name(c.model.stages[3]), "remove_escaped");
}

}  // namespace
}  // namespace flotsam
