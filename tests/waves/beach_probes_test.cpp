// compile() for the wave flume: the beach's wall particles and the water it
// removes, probes moved off the walls (2D and 3D), paddle strokes for the
// water as sampled, and Madsen's second-order paddle term.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/body_motion.hpp"
#include "sim/sampling.hpp"
#include "sim/simulation.hpp"
#include "waves/biesel_1951_wavemaker.hpp"
#include "waves/madsen_1971_second_order.hpp"

namespace flotsam {
namespace {

Scene flume() {
  Scene s;
  s.fluid.spacing = 0.05;
  s.tank.size = {4.0, 1.5};
  s.tank.water_depth = 1.0;
  return s;
}

std::size_t count(const Compiled& c, ParticleKind kind) {
  std::size_t n = 0;
  for (ParticleKind k : c.state.particles.kind) n += k == kind;
  return n;
}

TEST(Beach, WallParticlesUnderItsSurfaceAndNoWaterInside) {
  Scene s = flume();
  const Compiled plain = compile(s);
  s.beach = BeachSpec{2.0, 0.25};
  const Compiled c = compile(s);
  const double dx = 0.05, norm = std::sqrt(1 + 0.25 * 0.25);
  const int layers = wall_layers(dx, c.model.support_radius);
  const ParticleArrays& p = c.state.particles;
  // Signed distance above the surface line y = 0.25 (x - 2).
  auto above = [&](std::size_t i) { return (p.y[i] - 0.25 * (p.x[i] - 2.0)) / norm; };
  std::size_t beach_walls = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], i);
    if (p.x[i] < 2.0) continue;
    if (p.kind[i] == ParticleKind::fluid) {
      EXPECT_GE(above(i), 0.5 * dx - 1e-6) << p.x[i] << " " << p.y[i];
    }
    if (p.kind[i] == ParticleKind::wall && p.y[i] >= 0 && p.x[i] <= 4.0) {
      ++beach_walls;
      EXPECT_LT(above(i), 0.0);
      EXPECT_GT(above(i), -layers * dx);
    }
  }
  // `layers` lines, one particle per spacing along the slope: line k at depth
  // d = (k + 1/2) dx starts where it leaves the floor (d / slope along it) and
  // ends at the far wall (2 norm - d slope along it).
  double along = 0;
  for (int k = 0; k < layers; ++k) along += 2.0 * norm - (k + 0.5) * dx * (1 / 0.25 + 0.25);
  EXPECT_NEAR(static_cast<double>(beach_walls), along / dx, layers);
  // The water removed: the wedge under the surface (2 x 0.5 / 2 m^2) and the
  // half-spacing strip above it, at dx^2 per particle.
  const double removed = static_cast<double>(count(plain, ParticleKind::fluid) - count(c, ParticleKind::fluid));
  EXPECT_NEAR(removed, (0.5 + 0.5 * dx * 2.0 * norm) / (dx * dx), 0.05 * removed);
}

TEST(Probes, MovedAKernelSupportOffWallsWithAWarning) {
  Scene s = flume();
  s.beach = BeachSpec{2.0, 0.25};
  s.probes = {{"mid", {1.0, 0.5}, "case.toml:20:1"}, {"wall", {0.02, 0.5}, ""}, {"floor", {1.0, 0.01}, ""},
              {"beach", {3.0, 0.3}, ""}, {"corner", {3.99, 0.9}, ""}};
  const Compiled c = compile(s);
  const double support = c.model.support_radius;
  ASSERT_EQ(c.model.probes.size(), 5u);
  EXPECT_EQ(c.model.probes[0].position, (Vec3d{1.0, 0.5, 0.0}));
  EXPECT_NEAR(c.model.probes[1].position[0], support, 1e-12);
  EXPECT_NEAR(c.model.probes[2].position[1], support, 1e-12);
  // Off the beach along its normal, to a support's distance from its surface.
  const Vec2d b = xy(c.model.probes[3].position);
  EXPECT_NEAR((b[1] - 0.25 * (b[0] - 2.0)) / std::sqrt(1 + 0.0625), support, 1e-12);
  EXPECT_LT(b[0], 3.0);
  const Vec2d k = xy(c.model.probes[4].position);
  EXPECT_LE(k[0], 4.0 - support + 1e-12);
  EXPECT_GE((k[1] - 0.25 * (k[0] - 2.0)) / std::sqrt(1 + 0.0625), support - 1e-12);
  // One warning per moved probe, naming it; none for "mid".
  std::size_t moved = 0;
  for (const std::string& w : c.model.warnings) {
    if (w.find("probe '") == std::string::npos) continue;
    ++moved;
    EXPECT_EQ(w.find("'mid'"), std::string::npos) << w;
    EXPECT_NE(w.find("kernel support"), std::string::npos) << w;
  }
  EXPECT_EQ(moved, 4u);
}

// A 3D flume 2 m long, 0.4 m wide (y), 1 m high (z), water 0.5 m deep, and
// its 2D section (x, z as x, y).
Scene flume_3d() {
  Scene s = make_scene(3);
  s.fluid.spacing = 0.05;
  s.tank.size = {2.0, 0.4, 1.0};
  s.tank.water_depth = 0.5;
  return s;
}

TEST(Beach3d, WallParticlesInLayersUnderThePlaneAcrossTheTankAndNoWaterUnderIt) {
  Scene s = flume_3d();
  const Compiled plain = compile(s);
  s.beach = BeachSpec{1.0, 0.25};
  const Compiled c = compile(s);  // compiles in 3D
  const double dx = 0.05, norm = std::sqrt(1 + 0.25 * 0.25);
  const int layers = wall_layers(dx, c.model.support_radius);
  const ParticleArrays& p = c.state.particles;
  ASSERT_EQ(p.dimension, 3);
  // Signed distance above the plane z = 0.25 (x - 1).
  auto above = [&](std::size_t i) { return (p.z[i] - 0.25 * (p.x[i] - 1.0)) / norm; };
  std::size_t beach_walls = 0;
  std::vector<std::size_t> per_layer(static_cast<std::size_t>(layers), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.id[i], i);
    if (p.x[i] < 1.0) continue;
    if (p.kind[i] == ParticleKind::fluid) {
      EXPECT_GE(above(i), 0.5 * dx - 1e-6) << p.x[i] << " " << p.y[i] << " " << p.z[i];
    }
    if (p.kind[i] == ParticleKind::wall && p.z[i] >= 0 && p.x[i] <= 2.0 && p.y[i] >= 0 && p.y[i] <= 0.4) {
      ++beach_walls;
      // On layer k, (k + 1/2) dx under the plane, and on the floor's rows across.
      const double k = -above(i) / dx - 0.5;
      ASSERT_NEAR(k, std::round(k), 1e-9) << p.x[i] << " " << p.z[i];
      ASSERT_GE(std::lround(k), 0);
      ASSERT_LT(std::lround(k), layers);
      ++per_layer[static_cast<std::size_t>(std::lround(k))];
      const double row = p.y[i] / dx - 0.5;
      EXPECT_NEAR(row, std::round(row), 1e-9) << p.y[i];
    }
  }
  for (std::size_t n : per_layer) EXPECT_GT(n, 0u);
  // The 2D beach's section (the same lines in x-z) at each of the 8 rows across.
  Scene section = flume();
  section.tank.size = {2.0, 1.0};
  section.tank.water_depth = 0.5;
  section.beach = BeachSpec{1.0, 0.25};
  const Compiled c2 = compile(section);
  std::size_t section_walls = 0;
  for (std::size_t i = 0; i < c2.state.particles.size(); ++i) {
    const ParticleArrays& q = c2.state.particles;
    section_walls += q.kind[i] == ParticleKind::wall && q.x[i] >= 1.0 && q.y[i] >= 0 && q.x[i] <= 2.0;
  }
  EXPECT_EQ(beach_walls, 8 * section_walls);
  // The water removed: the wedge under the plane (1 x 0.25 / 2 m^2) and the
  // half-spacing strip above it, across 0.4 m, at dx^3 per particle.
  const double removed = static_cast<double>(count(plain, ParticleKind::fluid) - count(c, ParticleKind::fluid));
  EXPECT_NEAR(removed, (0.125 + 0.5 * dx * 1.0 * norm) * 0.4 / (dx * dx * dx), 0.05 * removed);
}

TEST(Probes3d, MovedAKernelSupportOffTheWallsTheFloorAndTheBeach) {
  Scene s = flume_3d();
  s.beach = BeachSpec{1.0, 0.25};
  s.probes = {{"mid", {0.5, 0.2, 0.3}, "case.toml:30:1"}, {"front", {0.5, 0.01, 0.3}, ""},
              {"back", {0.5, 0.395, 0.3}, ""},         {"floor", {0.5, 0.2, 0.01}, ""},
              {"end", {0.01, 0.2, 0.3}, ""},           {"beach", {1.6, 0.2, 0.16}, ""}};
  const Compiled c = compile(s);
  const double support = c.model.support_radius;
  ASSERT_EQ(c.model.probes.size(), 6u);
  EXPECT_EQ(c.model.probes[0].position, (Vec3d{0.5, 0.2, 0.3}));
  // Along the normals of the side walls (y), the floor (z) and the end wall (x) only.
  EXPECT_EQ(c.model.probes[1].position, (Vec3d{0.5, support, 0.3}));
  EXPECT_EQ(c.model.probes[2].position, (Vec3d{0.5, 0.4 - support, 0.3}));
  EXPECT_EQ(c.model.probes[3].position, (Vec3d{0.5, 0.2, support}));
  EXPECT_EQ(c.model.probes[4].position, (Vec3d{support, 0.2, 0.3}));
  // Off the beach along its normal (in x-z), to a support from the plane; y kept.
  const Vec3d b = c.model.probes[5].position;
  EXPECT_NEAR((b[2] - 0.25 * (b[0] - 1.0)) / std::sqrt(1 + 0.0625), support, 1e-12);
  EXPECT_LT(b[0], 1.6);
  EXPECT_EQ(b[1], 0.2);
  // One warning per moved probe, naming it and the wall, with 3D positions.
  std::size_t moved = 0;
  for (const std::string& w : c.model.warnings) {
    if (w.find("probe '") == std::string::npos) continue;
    ++moved;
    EXPECT_EQ(w.find("'mid'"), std::string::npos) << w;
    EXPECT_NE(w.find("kernel support"), std::string::npos) << w;
    if (w.find("'front'") != std::string::npos) {
      EXPECT_NE(w.find("moved from [0.5, 0.01, 0.3] to [0.5, 0.13, 0.3]"), std::string::npos) << w;
      EXPECT_NE(w.find("the wall at y = 0"), std::string::npos) << w;
    }
    if (w.find("'back'") != std::string::npos) {
      EXPECT_NE(w.find("the wall at y = 0.4"), std::string::npos) << w;
    }
  }
  EXPECT_EQ(moved, 5u);
}

TEST(Probes, MovedOffAPaddleAtItsFurthestStroke) {
  Scene s = flume();
  s.paddles = {PaddleSpec{.wave_height = 0.1, .period = 2.0}};
  s.paddles[0].x = 0.2;
  s.paddles[0].wave_height = 0.1;
  s.probes = {{"front", {0.25, 0.5}, ""}};
  const Compiled c = compile(s);
  const double reach = 0.2 + 0.5 * c.model.bodies.back().paddle->stroke;
  EXPECT_NEAR(c.model.probes[0].position[0], reach + c.model.support_radius, 1e-12);
}

TEST(Paddle, StrokeForTheSampledDepth) {
  Scene s = flume();
  s.paddles = {PaddleSpec{.wave_height = 0.1, .period = 2.0}};
  s.paddles[0].wave_height = 0.2;
  s.paddles[0].period = 2.0;
  const Compiled c = compile(s);
  // 74 hexagonal columns across the 4 m tank (dx sqrt(2/sqrt3) = 0.05373 m
  // fitted to 0.05405 m), rows dx^2 / column = 0.04625 m apart: 22 rows below
  // 1 m (the 22nd row's centre at 0.9944 m), 1.0175 m of water.
  const double row = 0.05 * 0.05 / (4.0 / 74);
  const double depth = 22 * row;
  EXPECT_NEAR(c.model.still_water_depth, depth, 1e-12);
  const double k = wavenumber(std::numbers::pi, depth, 9.81);
  EXPECT_NEAR(c.model.bodies.back().paddle->stroke, 0.2 / piston_height_over_stroke(k * depth), 1e-12);
  // 0.1702 m: 1% less than the 0.1720 m for the nominal 1 m (design.md), which would make waves 1% high.
  EXPECT_NEAR(c.model.bodies.back().paddle->stroke, 0.170212, 1e-6);
}

TEST(Paddle, ASolidWallOfParticles) {
  // A piston `layers` spacings thick: every column behind its face in every
  // row, so water cannot get into it (a hollow paddle leaked and made waves
  // 24-30% low at dx 0.05).
  Scene s = flume();
  s.paddles = {PaddleSpec{.wave_height = 0.1, .period = 2.0}};
  const Compiled c = compile(s);
  const int layers = wall_layers(0.05, c.model.support_radius);
  const BodyModel& paddle = c.model.bodies.back();
  const int rows = static_cast<int>(std::lround(1.5 / 0.05));
  ASSERT_EQ(paddle.offsets.size(), static_cast<std::size_t>(rows * layers));
  std::vector<int> per_column(static_cast<std::size_t>(layers), 0);
  const ParticleArrays& p = c.state.particles;
  for (std::size_t i = paddle.first_id; i < paddle.first_id + paddle.offsets.size(); ++i) {
    const double behind = (0.2 - p.x[i]) / 0.05 - 0.5;  // 0, 1, 2 for the columns behind the face
    ASSERT_NEAR(behind, std::round(behind), 1e-5);
    ++per_column[static_cast<std::size_t>(std::lround(behind))];
  }
  for (int n : per_column) EXPECT_EQ(n, rows);
}

TEST(Madsen1971, SecondOrderAmplitude) {
  // h = 1 m, T = 2 s, H = 0.2 m: kh = 1.20474, m1 = H/S = 1.16263,
  // A2 = 0.04/32 (3 cosh kh / sinh^3 kh - 2/m1) = -2.0174e-4 m (0.23% of S/2: nearly nothing in this depth);
  // h = 0.5 m: kh = 0.77447, A2 = +9.321e-3 m (7% of S/2 = 0.130 m).
  EXPECT_NEAR(madsen_piston_second_order_amplitude(0.2, 1.2047432446, 1.0), -2.017423e-4, 1e-9);
  EXPECT_NEAR(madsen_piston_second_order_amplitude(0.2, 1.5489459872, 0.5), 9.321045e-3, 1e-8);
  // Ursell H L^2 / h^3 against 8 pi^2 / 3 = 26.3: 5.44 (1 m) holds, 26.33 (0.5 m) just not.
  EXPECT_TRUE(madsen_valid(0.2, 1.2047432446, 1.0));
  EXPECT_FALSE(madsen_valid(0.2, 1.5489459872, 0.5));
}

TEST(Madsen1971, PaddleMovesWithTheSecondHarmonic) {
  Scene s = flume();
  s.tank.water_depth = 0.5;
  s.paddles = {PaddleSpec{.wave_height = 0.1, .period = 2.0}};
  s.paddles[0].wave_height = 0.1;
  s.paddles[0].second_order = true;
  const Compiled c = compile(s);
  const BodyModel& paddle = c.model.bodies.back();
  const PaddleMotion& m = *paddle.paddle;
  const double depth = c.model.still_water_depth;
  const double k = wavenumber(m.omega, depth, 9.81);
  EXPECT_NEAR(m.second_order_amplitude, madsen_piston_second_order_amplitude(0.1, k, depth), 1e-15);
  EXPECT_GT(m.second_order_amplitude, 0.0);
  for (const double t : {2.3, 3.1, 4.75}) {  // after the ramp
    BodyState b;
    paddle_state(paddle, t, b);
    const double x = 0.5 * m.stroke * std::sin(m.omega * t) + m.second_order_amplitude * std::sin(2 * m.omega * t);
    const double v = m.omega * (0.5 * m.stroke * std::cos(m.omega * t) +
                                2 * m.second_order_amplitude * std::cos(2 * m.omega * t));
    EXPECT_NEAR(b.position[0] - m.rest_position[0], x, 1e-12);
    EXPECT_NEAR(b.velocity[0], v, 1e-12);
  }
  // A flap takes first-order motion only.
  s.paddles[0].type = PaddleType::flap;
  EXPECT_THROW(compile(s), CompileError);
}

}  // namespace
}  // namespace flotsam

namespace flotsam {
namespace {

// Wall sensors (on = "wall") are not moved off their walls: one placed on a
// wall's face stays exactly there (a corner one too), one placed within a
// spacing of it is put on the face at its foot; each gets the face's normal
// into the water, and none warns. Interior probes are still moved.
ProbeSpec sensor(std::string name, Vec3d at, double diameter = 0.0) {
  ProbeSpec p{std::move(name), at, ""};
  p.on = ProbeMount::wall;
  p.diameter = diameter;
  return p;
}

TEST(WallSensors, StayWhereTheyWerePlacedOnTheirWall) {
  Scene s = flume();
  s.probes = {sensor("far", {4.0, 0.003}), sensor("near", {0.0, 0.6}, 0.02), sensor("floor", {2.0, 0.0}),
              sensor("close", {3.99, 0.3}), {"interior", {0.02, 0.5}, ""}};
  const Compiled c = compile(s);
  ASSERT_EQ(c.model.probes.size(), 5u);
  EXPECT_EQ(c.model.probes[0].position, (Vec3d{4.0, 0.003, 0.0}));
  EXPECT_EQ(c.model.probes[0].normal, (Vec3d{-1.0, 0.0, 0.0}));
  EXPECT_EQ(c.model.probes[1].position, (Vec3d{0.0, 0.6, 0.0}));
  EXPECT_EQ(c.model.probes[1].normal, (Vec3d{1.0, 0.0, 0.0}));
  EXPECT_EQ(c.model.probes[1].diameter, 0.02);
  EXPECT_EQ(c.model.probes[2].position, (Vec3d{2.0, 0.0, 0.0}));
  EXPECT_EQ(c.model.probes[2].normal, (Vec3d{0.0, 1.0, 0.0}));
  EXPECT_EQ(c.model.probes[3].position, (Vec3d{4.0, 0.3, 0.0}));
  EXPECT_NEAR(c.model.probes[4].position[0], c.model.support_radius, 1e-12);
  std::size_t warned = 0;
  for (const std::string& w : c.model.warnings) warned += w.find("probe '") != std::string::npos;
  EXPECT_EQ(warned, 1u);  // the interior probe only
}

TEST(WallSensors3d, StayWhereTheyWerePlacedOnTheirWall) {
  Scene s = flume_3d();
  s.probes = {sensor("side", {0.5, 0.4, 0.2}), sensor("end", {2.0, 0.1, 0.003}), sensor("floor", {1.0, 0.2, 0.0})};
  const Compiled c = compile(s);
  ASSERT_EQ(c.model.probes.size(), 3u);
  EXPECT_EQ(c.model.probes[0].position, (Vec3d{0.5, 0.4, 0.2}));
  EXPECT_EQ(c.model.probes[0].normal, (Vec3d{0.0, -1.0, 0.0}));
  EXPECT_EQ(c.model.probes[1].position, (Vec3d{2.0, 0.1, 0.003}));
  EXPECT_EQ(c.model.probes[1].normal, (Vec3d{-1.0, 0.0, 0.0}));
  EXPECT_EQ(c.model.probes[2].position, (Vec3d{1.0, 0.2, 0.0}));
  EXPECT_EQ(c.model.probes[2].normal, (Vec3d{0.0, 0.0, 1.0}));
}

}  // namespace
}  // namespace flotsam
