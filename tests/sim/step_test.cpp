// step(): time-step control, removal of escaped particles, divergence detection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/simulation.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

using test::small_tank;

TEST(Step, TimeStepFollowsAcousticCondition) {
  Compiled c = compile(small_tank());
  ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  // Still water: the acoustic condition dominates, dt = CFL h / (c0 + small).
  const double dt_cv = 0.2 * c.model.smoothing_length / c.model.sound_speed;
  EXPECT_LE(c.state.dt, dt_cv * (1 + 1e-12));
  EXPECT_GT(c.state.dt, 0.9 * dt_cv);
  EXPECT_EQ(c.state.step, 1);
  EXPECT_DOUBLE_EQ(c.state.time, c.state.dt);
}

TEST(Step, DoesNotPassStopTime) {
  Compiled c = compile(small_tank());
  const double stop = 0.0031;
  while (c.state.time < stop) ASSERT_TRUE(step(c.model, c.state, stop).ok);
  EXPECT_DOUBLE_EQ(c.state.time, stop);
}

TEST(Step, EscapedParticlesAreRemovedAndCounted) {
  Compiled c = compile(small_tank());
  const std::size_t n = c.state.particles.size();
  // Throw one fluid particle far outside the domain.
  for (std::size_t i = 0; i < n; ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) { c.state.particles.y[i] = 50.0; break; }
  }
  ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  EXPECT_EQ(c.state.removed, 1u);
  EXPECT_EQ(c.state.particles.size(), n - 1);
}

TEST(Step, NaNIsReportedAsDivergence) {
  Compiled c = compile(small_tank());
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) { c.state.particles.vx[i] = std::nan(""); break; }
  }
  const StepResult r = step(c.model, c.state, 1.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
}

TEST(Step, DensityOutOfBandIsReported) {
  Compiled c = compile(small_tank());
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) { c.state.particles.density[i] = 2000.0; break; }
  }
  const StepResult r = check_state(c.model, c.state);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("density"), std::string::npos) << r.reason;
}

// A piston sliding on the floor, 4 strokes: the floor particles under and in
// front of its foot are covered and uncovered by the water each stroke.
// Highest pressure (Pa) on the floor's top row within reach of the stroke, after 4 s.
double highest_floor_pressure_under_a_piston(WallModel walls) {
  Scene s;
  s.fluid.spacing = 0.04;
  s.fluid.smoothing = 2.0;
  s.fluid.walls = walls;
  s.tank.size = {2.0, 0.8};
  s.tank.water_depth = 0.4;
  PaddleSpec piston;
  piston.x = 0.2;
  piston.wave_height = 0.06;
  piston.period = 1.0;
  piston.ramp = 0.5;
  s.paddles.push_back(piston);
  Compiled c = compile(s);
  while (c.state.time < 4.0) {
    const StepResult r = step(c.model, c.state, 4.0);
    if (!r.ok) {
      ADD_FAILURE() << r.reason;
      return 0.0;
    }
  }
  const ParticleArrays& p = c.state.particles;
  double highest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::wall || std::abs(p.y[i] + 0.5 * s.fluid.spacing) > 1e-6) continue;
    if (p.x[i] > 0.0 && p.x[i] < 0.6) highest = std::max(highest, static_cast<double>(p.pressure[i]));
  }
  return highest;
}

// fluid.walls = "adami_2012": the floor under the piston keeps about the
// hydrostatic pressure of the water over it (3.9 kPa). Dynamic walls, whose
// density is kept at or above the rest density, ratchet it up there (to about
// twice hydrostatic after these 4 strokes; 60-90 kPa against 10 kPa in the
// flume): that made the flume's waves 5-6% low (docs/waves.md, session 8).
TEST(Step, AdamiWallsKeepTheFloorUnderAPistonHydrostatic) {
  const double hydrostatic = 1000.0 * 9.81 * 0.4;
  const double adami = highest_floor_pressure_under_a_piston(WallModel::adami_2012);
  EXPECT_LT(adami, 1.3 * hydrostatic);
  EXPECT_GT(adami, 0.8 * hydrostatic);
  const double dynamic = highest_floor_pressure_under_a_piston(WallModel::dynamic);
  std::printf("floor under the piston: highest %.0f Pa (adami_2012), %.0f Pa (dynamic); hydrostatic %.0f Pa\n",
              adami, dynamic, hydrostatic);
  EXPECT_GT(dynamic, 1.5 * hydrostatic) << "dynamic walls no longer ratchet under the piston: "
                                           "docs/waves.md and the wave cases' comments say they do";
}

TEST(Step, SnapshotIsOrderedById) {
  Compiled c = compile(small_tank());
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  const Snapshot s = make_snapshot(c.model, c.state);
  ASSERT_EQ(s.size(), c.state.particles.size());
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_LT(s.id[i - 1], s.id[i]);
}

}  // namespace
}  // namespace flotsam
