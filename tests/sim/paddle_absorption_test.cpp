// The absorption stage (sim/paddle_absorption.hpp): only a scene that asks
// for it has it; the column's water depth in still water is the water's;
// and live steering keeps the correction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/paddle_absorption.hpp"
#include "sim/simulation.hpp"
#include "sim/steer.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

// test::paddle_tank's piston, absorbing or not
Scene absorbing_tank(bool absorption) {
  Scene s = test::paddle_tank();
  s.paddles[0].absorption = absorption;
  return s;
}

bool has_stage(const Model& m, Stage s) { return std::find(m.stages.begin(), m.stages.end(), s) != m.stages.end(); }

TEST(PaddleAbsorption, OnlyASceneThatAsksHasTheStage) {
  const Compiled off = compile(absorbing_tank(false));
  EXPECT_TRUE(off.model.absorbers.empty());
  EXPECT_FALSE(has_stage(off.model, Stage::absorption));
  const Compiled on = compile(absorbing_tank(true));
  ASSERT_EQ(on.model.absorbers.size(), 1u);
  EXPECT_TRUE(has_stage(on.model, Stage::absorption));
  EXPECT_EQ(on.model.absorbers[0].body, 0u);  // the paddle's body (no other bodies)
}

TEST(PaddleAbsorption, ColumnDepthIsTheStillWaterDepth) {
  const Compiled c = compile(absorbing_tank(true));
  const Model::PaddleAbsorber& a = c.model.absorbers[0];
  // The lattice's rest volume m / rho0 per particle: the sampled depth, wherever the
  // column stands on the lattice (the raised cosine of half width 2 dx sums to 1 on a
  // uniform row of spacing dx; the lattice fitted to the tank and its staggered rows
  // leave up to 0.12% here: 0.5 mm in 0.41 m)
  for (const double x : {0.9, 0.913, 1.27})
    EXPECT_NEAR(column_depth(c.model, c.state, x, a.half_width, a.width), c.model.still_water_depth,
                0.002 * c.model.still_water_depth) << x;
  // At the paddle's face (its first water a little off the lattice there): within half a percent
  EXPECT_NEAR(a.still_depth, c.model.still_water_depth, 0.005 * c.model.still_water_depth);
}

TEST(PaddleAbsorption, SteeringKeepsTheCorrection) {
  Compiled c = compile(absorbing_tank(true));
  ASSERT_TRUE(step(c.model, c.state, 1e9).ok);
  c.state.paddles[0].absorber = {.time = c.state.time, .offset = 0.003, .velocity = -0.01, .elevation = 0.002};
  const AbsorberState before = c.state.paddles[0].absorber;
  steer_paddle(c.model, c.state, 0, 0.02, 1.2);
  const AbsorberState after = c.state.paddles[0].absorber;
  EXPECT_EQ(after.offset, before.offset);
  EXPECT_EQ(after.velocity, before.velocity);
  EXPECT_EQ(after.elevation, before.elevation);
  EXPECT_EQ(after.time, before.time);
}

}  // namespace
}  // namespace flotsam
