// compile() with rigid bodies: particles, water removed, mass properties, refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bodies/body_shape.hpp"
#include "bodies/body_motion.hpp"
#include "sim/sampling.hpp"
#include "sim/steer.hpp"
#include "sim/simulation.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

Scene tank_with_cylinder() {
  Scene s = test::small_tank();  // 1.0 x 0.8 tank, water 0.5 deep, dx 0.05
  BodySpec b;
  b.name = "c";
  b.shape.type = ShapeType::cylinder;
  b.shape.diameter = 0.3;
  b.position = {0.5, 0.25};
  b.density = 500.0;
  b.source_location = "case.toml:12:1";
  s.bodies.push_back(b);
  return s;
}

TEST(CompileBodies, MassPropertiesAndParticles) {
  const Compiled c = compile(tank_with_cylinder());
  ASSERT_EQ(c.model.bodies.size(), 1u);
  const BodyModel& b = c.model.bodies[0];
  const double area = std::numbers::pi * 0.15 * 0.15;
  EXPECT_NEAR(b.mass, 500.0 * area, 1e-9);
  EXPECT_NEAR(b.inertia, 0.5 * b.mass * 0.15 * 0.15, 1e-9);
  EXPECT_EQ(c.model.initial_body, b.offsets.size());
  EXPECT_NEAR(c.state.bodies[0].position[1], 0.25, 1e-12);
  EXPECT_EQ(c.model.stages.back(), Stage::remove_escaped);
  EXPECT_NE(std::find(c.model.stages.begin(), c.model.stages.end(), Stage::body_motion), c.model.stages.end());
}

// A body dropped onto the water with its lowest point at tank.water_depth,
// where the sampled surface is not, is warned about with the height that
// touches; placed at that height, or clearly above, or at rest, it is not.
TEST(CompileBodies, ImpactStartOffTheSampledSurfaceWarns) {
  Scene s = tank_with_cylinder();
  s.fluid.lattice = LatticeType::hexagonal;  // rows 0.0475 m apart: 0.45 m samples 9 rows, 0.4275 m
  s.tank.water_depth = 0.45;
  s.bodies[0].velocity = {0.0, -2.0};
  s.bodies[0].position = {0.5, s.tank.water_depth + 0.15};  // bottom at water_depth
  const Compiled c = compile(s);
  double top = -1e300;
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) top = std::max(top, double(c.state.particles.y[i]));
  }
  const double surface = top + 0.5 * water_lattice(s).row;
  EXPECT_NEAR(c.model.still_water_surface, surface, 1e-12);
  ASSERT_GT(std::abs(surface - s.tank.water_depth), 0.05 * s.fluid.spacing);  
  ASSERT_EQ(c.model.warnings.size(), 1u);
  const std::string& w = c.model.warnings[0];
  EXPECT_NE(w.find("case.toml:12:1: body 'c' moves down"), std::string::npos) << w;
  char expected[32];
  std::snprintf(expected, sizeof expected, "y to %.4f m", s.bodies[0].position[1] + surface - s.tank.water_depth);
  EXPECT_NE(w.find(expected), std::string::npos) << w << " (expected " << expected << ")";
  // At the height it names: no warning
  s.bodies[0].position[1] += surface - s.tank.water_depth;
  EXPECT_TRUE(compile(s).model.warnings.empty());
  // Well above the water, or not moving down: none either
  s.bodies[0].position[1] = 0.64;
  EXPECT_TRUE(compile(s).model.warnings.empty());
  s.bodies[0].position[1] = s.tank.water_depth + 0.15;
  s.bodies[0].velocity = {0.0, 0.0};
  EXPECT_TRUE(compile(s).model.warnings.empty());
}

TEST(CompileBodies, WaterIsRemovedWithinHalfASpacing) {
  const Compiled c = compile(tank_with_cylinder());
  const Compiled water_only = compile(test::small_tank());
  EXPECT_LT(c.model.initial_fluid, water_only.model.initial_fluid);
  const ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    EXPECT_GE(std::hypot(p.x[i] - 0.5, p.y[i] - 0.25) - 0.15, 0.5 * 0.05 - 1e-9);
    EXPECT_EQ(p.id[i], i);  // renumbered after the removal (ids contiguous from 0)
  }
}

TEST(CompileBodies, OverlappingBodiesAreRefused) {
  Scene s = tank_with_cylinder();
  BodySpec other = s.bodies[0];
  other.name = "d";
  other.position = {0.6, 0.3};
  s.bodies.push_back(other);
  try {
    compile(s);
    FAIL() << "overlap accepted";
  } catch (const CompileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("case.toml:12:1"), std::string::npos) << m;
    EXPECT_NE(m.find("overlaps"), std::string::npos) << m;
  }
}

TEST(CompileBodies, BodiesSmallerThanThreeSpacingsAreRefused) {
  Scene s = tank_with_cylinder();
  s.bodies[0].shape.diameter = 0.12;  // 2.4 spacings
  try {
    compile(s);
    FAIL() << "small body accepted";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("3 particle spacings"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("case.toml:12:1: body", 0), 0u) << e.what();
    EXPECT_TRUE(e.located);  // starts with the body's place in its file
  }
}

TEST(CompileBodies, ErrorsOfABodyNotFromAFileAreNotLocated) {
  Scene s = tank_with_cylinder();
  s.bodies[0].source_location.clear();
  s.bodies[0].shape.diameter = 0.12;
  try {
    compile(s);
    FAIL() << "small body accepted";
  } catch (const CompileError& e) {
    EXPECT_FALSE(e.located) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("body '", 0), 0u) << e.what();
  }
}

TEST(CompileBodies, ImpossibleWedgeIsRefusedWithItsKey) {
  Scene s = tank_with_cylinder();
  s.bodies[0].shape.type = ShapeType::wedge;
  s.bodies[0].shape.deadrise_deg = 45;
  s.bodies[0].shape.breadth = 0.4;
  s.bodies[0].shape.height = 0.1;  // knuckles at 0.2 m
  EXPECT_THROW(compile(s), CompileError);
}

TEST(CompileBodies, ABodyInAirFallsFreely) {
  // Far above the water the body feels only gravity: y = y0 - g t^2 / 2.
  Scene s = test::small_tank();
  s.tank.size = {1.0, 2.0};
  s.tank.water_depth = 0.2;
  BodySpec b;
  b.name = "box";
  b.shape.type = ShapeType::box;
  b.shape.size = {0.3, 0.2};
  b.position = {0.5, 1.6};
  b.density = 800.0;
  s.bodies.push_back(b);
  Compiled c = compile(s);
  while (c.state.time < 0.2) ASSERT_TRUE(step(c.model, c.state, 0.2).ok);
  EXPECT_NEAR(c.state.bodies[0].position[1], 1.6 - 0.5 * 9.81 * 0.04, 1e-9);
  EXPECT_NEAR(c.state.bodies[0].velocity[1], -9.81 * 0.2, 1e-9);
}

}  // namespace
}  // namespace flotsam

namespace flotsam {
namespace {

Scene flume_with_paddle() {
  Scene s;
  s.fluid.spacing = 0.05;
  s.tank.size = {6.0, 1.5};
  s.tank.water_depth = 1.0;
  PaddleSpec p;
  p.x = 0.3;
  p.wave_height = 0.2;
  p.period = 2.0;
  s.paddles.push_back(p);
  DampingZoneSpec z;
  z.x = {4.0, 6.0};
  z.strength = 5.0;
  s.damping_zones.push_back(z);
  return s;
}

TEST(CompilePaddles, PistonStrokeFromBieselAndNoWaterBehind) {
  const Compiled c = compile(flume_with_paddle());
  ASSERT_EQ(c.model.bodies.size(), 1u);
  const BodyModel& paddle = c.model.bodies[0];
  ASSERT_TRUE(paddle.paddle.has_value());
  // design.md: S = 0.172 m for h = 1 m; the water sampled at dx 0.05 stands
  // 21 rows = 0.980 m deep (model.still_water_depth; 112 columns over 6 m,
  // rows dx^2 / column = 0.0467 m apart), which needs S = 0.17416 m.
  EXPECT_NEAR(c.model.still_water_depth, 0.98, 1e-9);
  EXPECT_NEAR(paddle.paddle->stroke, 0.17416, 1e-4);
  EXPECT_EQ(paddle.motion, MotionType::prescribed);
  const ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::fluid) {
      EXPECT_GE(p.x[i], 0.3 + 0.025 - 1e-9);
    }
  }
  const auto& st = c.model.stages;
  EXPECT_NE(std::find(st.begin(), st.end(), Stage::body_motion), st.end());
  EXPECT_NE(std::find(st.begin(), st.end(), Stage::damping), st.end());
}

TEST(CompilePaddles, SteepWavesWarnAndUnsupportedOptionsAreRefused) {
  Scene s = flume_with_paddle();
  s.paddles[0].wave_height = 1.0;  // above Miche's limit (0.73 m for L = 5.2 m, h = 1 m)
  const Compiled c = compile(s);
  ASSERT_FALSE(c.model.warnings.empty());
  EXPECT_NE(c.model.warnings[0].find("Miche"), std::string::npos) << c.model.warnings[0];
  s.paddles[0].second_order = true;  // Madsen 1971: a piston takes it, a flap does not
  EXPECT_NO_THROW(compile(s));
  s.paddles[0].type = PaddleType::flap;
  EXPECT_THROW(compile(s), CompileError);
}

// An irregular sea: the paddle's law is the sum of its components' strokes
// (waves/wave_components.hpp) for the sampled depth, under the ramp; a
// focused group likewise; neither is steered.
TEST(CompilePaddles, IrregularSeaMovesThePaddleByItsComponents) {
  for (bool focused : {false, true}) {
    Scene s = flume_with_paddle();
    PaddleSpec& p = s.paddles[0];
    p.wave_height.reset();
    p.period.reset();
    p.ramp = 1.0;
    p.waves.spectrum = SeaSpectrum::jonswap;
    p.waves.tp = 1.5;
    p.waves.components = 64;
    if (focused) {
      p.waves.focused = true;
      p.waves.amplitude = 0.05;
      p.waves.focus_x = 3.0;
      p.waves.focus_time = 10.0;
    } else {
      p.waves.hs = 0.08;
    }
    const Compiled c = compile(s);
    const BodyModel& paddle = c.model.bodies[0];
    ASSERT_TRUE(paddle.paddle.has_value());
    ASSERT_EQ(paddle.paddle->components.size(), 64u);
    EXPECT_EQ(paddle.paddle->stroke, 0.0);
    // The components as the waves module makes them for this depth
    const SpectrumSampling sampling{.peak_period = 1.5, .gamma = 3.3, .count = 64};
    const double depth = c.model.still_water_depth, g = 9.81;
    const std::vector<WaveComponent> sea = focused ? focused_group(sampling, 0.05, 3.0 - 0.3, 10.0, depth, g)
                                                   : random_sea(sampling, 0.08, 1, depth, g);
    const std::vector<StrokeComponent> strokes = paddle_strokes(sea, false, depth);
    for (double t : {0.5, 2.0, 7.3}) {
      BodyState b;
      paddle_state(paddle, t, b);
      const double r = t < 1.0 ? 0.5 * (1 - std::cos(std::numbers::pi * t)) : 1.0;
      EXPECT_NEAR(b.position[0] - paddle.paddle->rest_position[0], r * stroke_at(strokes, t).x, 1e-12) << t;
      if (t > 1.0) {
        EXPECT_NEAR(b.velocity[0], stroke_at(strokes, t).rate, 1e-12) << t;
      }
    }
    State st = c.state;
    EXPECT_THROW(steer_paddle(c.model, st, 0, 0.1, 2.0), std::invalid_argument);
  }
}

TEST(CompilePaddles, DampingZoneStillsTheWaterInIt) {
  Scene s = flume_with_paddle();
  s.paddles.clear();
  s.tank.size = {6.0, 0.6};
  s.tank.water_depth = 0.3;
  s.fluid.spacing = 0.06;
  Compiled c = compile(s);
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] == ParticleKind::fluid) c.state.particles.vx[i] = 0.1;
  }
  while (c.state.time < 0.1) ASSERT_TRUE(step(c.model, c.state, 0.1).ok);
  double inside = 0, outside = 0;
  int ni = 0, no = 0;
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] != ParticleKind::fluid) continue;
    const double x = c.state.particles.x[i];
    if (x > 5.5) { inside += std::abs(c.state.particles.vx[i]); ++ni; }
    if (x > 1.5 && x < 3.5) { outside += std::abs(c.state.particles.vx[i]); ++no; }
  }
  EXPECT_LT(inside / ni, 0.6 * outside / no);
}

}  // namespace
}  // namespace flotsam

namespace flotsam {
namespace {

TEST(CompileBodies, PrescribedSinusoidStartsWithItsVelocity) {
  Scene s = tank_with_cylinder();
  s.bodies[0].motion = MotionType::prescribed;
  s.bodies[0].prescribed.type = PrescribedType::sinusoid;
  s.bodies[0].prescribed.amplitude = {0.0, 0.05};
  s.bodies[0].prescribed.period = 0.5;
  const Compiled c = compile(s);
  ASSERT_TRUE(c.model.bodies[0].law.has_value());
  EXPECT_NEAR(c.state.bodies[0].velocity[1], 0.05 * 2 * std::numbers::pi / 0.5, 1e-12);
  EXPECT_NEAR(c.state.bodies[0].position[1], 0.25, 1e-12);
}

TEST(CompileBodies, TableTimesMustIncrease) {
  Scene s = tank_with_cylinder();
  s.bodies[0].motion = MotionType::prescribed;
  s.bodies[0].prescribed.type = PrescribedType::table;
  s.bodies[0].prescribed.y = {{0.0, 0.0}, {0.2, 0.1}, {0.2, 0.3}};
  try {
    compile(s);
    FAIL() << "a table with repeated times accepted";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("case.toml:12:1: body 'c': prescribed.y: times must"), std::string::npos)
        << e.what();
  }
  s.bodies[0].prescribed.y.clear();
  EXPECT_THROW(compile(s), CompileError);  // a table with no column
}

}  // namespace
}  // namespace flotsam
