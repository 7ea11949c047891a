// Wavemaker paddles in 3D (issue 18) through compile() and step(): a piston
// or flap across the tank's width (periodic y), the 2D stroke, and its
// motion against the PaddleMotion law X(t) = r(t) S/2 sin(omega t),
// r(t) = (1 - cos(pi t / ramp)) / 2 during the ramp (bodies/rigid_body.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "bodies/orientation_3d.hpp"
#include "sim/simulation.hpp"
#include "sim/steer.hpp"

namespace flotsam {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRamp = 2.0, kPeriod = 2.0, kPaddleX = 0.3;

// A 3 m flume section 0.4 m wide (periodic in y: 8 layers, over 3 kernel
// supports of 0.13 m), 1 m of water at dx 0.05, a paddle at x = 0.3 m.
Scene flume_section(PaddleType type) {
  Scene s = make_scene(3);
  s.fluid.spacing = 0.05;
  s.tank.size = {3.0, 0.4, 1.5};
  s.tank.periodic = {false, true, false};
  s.tank.water_depth = 1.0;
  PaddleSpec p;
  p.type = type;
  p.x = kPaddleX;
  p.wave_height = 0.2;
  p.period = kPeriod;
  p.ramp = kRamp;
  s.paddles.push_back(p);
  return s;
}

// The same section in 2D (x-y), for the stroke and the particle columns.
Scene flume_2d() {
  Scene s;
  s.fluid.spacing = 0.05;
  s.tank.size = {3.0, 1.5};
  s.tank.water_depth = 1.0;
  PaddleSpec p;
  p.x = kPaddleX;
  p.wave_height = 0.2;
  p.period = kPeriod;
  p.ramp = kRamp;
  s.paddles.push_back(p);
  return s;
}

// The law's X(t) and dX/dt for stroke S (first order).
struct Law {
  double x = 0, rate = 0;
};
Law law(double stroke, double t) {
  const double omega = 2 * kPi / kPeriod;
  double r = 1, dr = 0;
  if (t < kRamp) {
    r = 0.5 * (1 - std::cos(kPi * t / kRamp));
    dr = 0.5 * kPi / kRamp * std::sin(kPi * t / kRamp);
  }
  const double half = 0.5 * stroke;
  return {r * half * std::sin(omega * t), dr * half * std::sin(omega * t) + r * half * omega * std::cos(omega * t)};
}

TEST(Paddles3D, PistonSpansThePeriodWithTheTwoDimensionalStroke) {
  const Compiled c = compile(flume_section(PaddleType::piston));
  const Compiled flat = compile(flume_2d());
  ASSERT_EQ(c.model.bodies.size(), 1u);
  const BodyModel& b = c.model.bodies[0];
  ASSERT_TRUE(b.paddle.has_value());
  EXPECT_EQ(b.name, "paddle1");
  EXPECT_EQ(b.motion, MotionType::prescribed);
  // One source: the same sampled depth, the same Biesel stroke as the 2D section
  EXPECT_EQ(c.model.still_water_depth, flat.model.still_water_depth);
  EXPECT_EQ(b.paddle->stroke, flat.model.bodies[0].paddle->stroke);
  EXPECT_EQ(b.paddle->omega, flat.model.bodies[0].paddle->omega);
  ASSERT_EQ(c.state.paddles.size(), 1u);
  // The 2D paddle's columns in each of the 8 layers across, at y = (i + 1/2) dx
  EXPECT_EQ(b.three_d.offsets.size(), 8 * flat.model.bodies[0].offsets.size());
  const ParticleArrays& p = c.state.particles;
  std::set<long> layers;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::body) {
      layers.insert(std::lround(p.y[i] / 0.05 - 0.5));
      EXPECT_NEAR(std::fmod(p.y[i], 0.05), 0.025, 1e-6);
      EXPECT_LT(p.x[i], kPaddleX);  // behind its face
    }
    if (p.kind[i] == ParticleKind::fluid) {
      EXPECT_GE(p.x[i], kPaddleX + 0.025 - 1e-6);  // no water behind it
    }
  }
  EXPECT_EQ(layers, (std::set<long>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(Paddles3D, PistonFollowsItsLaw) {
  Compiled c = compile(flume_section(PaddleType::piston));
  const BodyModel& b = c.model.bodies[0];
  const double stroke = b.paddle->stroke, x0 = c.state.bodies[0].three_d.position[0];
  const BodyState3D rest = c.state.bodies[0].three_d;
  for (const double t : {0.0, 0.4, 1.3, 2.0, 2.7, 3.55}) {
    BodyState3D s = rest;
    ASSERT_TRUE(follow_paddle_law_3d(b, c.state.paddles, t, s));
    const Law l = law(stroke, t);
    EXPECT_NEAR(s.position[0], x0 + l.x, 1e-12) << t;
    EXPECT_NEAR(s.velocity[0], l.rate, 1e-12) << t;
    EXPECT_EQ(s.position[1], rest.position[1]);
    EXPECT_EQ(s.position[2], rest.position[2]);
    EXPECT_EQ(s.velocity[1], 0.0);
    EXPECT_EQ(s.velocity[2], 0.0);
    EXPECT_EQ(s.orientation, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}));
  }
  // The law's acceleration after the ramp: -omega^2 X
  const double t = 3.3, omega = 2 * kPi / kPeriod;
  const RigidAcceleration3D a = paddle_acceleration_3d(b, c.state.paddles, rest, t);
  EXPECT_NEAR(a.linear[0], -omega * omega * law(stroke, t).x, 1e-4 * omega * omega * stroke);
  EXPECT_EQ(a.linear[2], 0.0);
  // Through step(): the paddle is where its law puts it at the step's end, its particles with it
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
  const BodyState3D& now = c.state.bodies[0].three_d;
  EXPECT_NEAR(now.position[0], x0 + law(stroke, c.state.time).x, 1e-12);
  EXPECT_NEAR(now.velocity[0], law(stroke, c.state.time).rate, 1e-12);
  const ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::body) continue;
    const Vec3d& off = b.three_d.offsets[p.id[i] - b.first_id];
    EXPECT_NEAR(p.x[i], now.position[0] + off[0], 1e-5);
    EXPECT_NEAR(p.vx[i], now.velocity[0], 1e-6);
  }
}

// Without a ramp the law's velocity at t = 0 is S omega / 2, not zero; the
// paddle still starts at rest, in 3D as in 2D (the 2D state starts at the
// spec's zero velocity, its particles with it), and moves at the law's
// velocity from the first step on. Fails if the 3D paddle starts at the
// law's velocity: a 3D section's first force evaluation then saw the piston
// moving where the 2D flume's saw it at rest.
TEST(Paddles3D, PistonWithoutARampStartsAtRestAsInTwoDimensions) {
  Scene section = flume_section(PaddleType::piston), flat = flume_2d();
  section.paddles[0].ramp = 0.0;
  flat.paddles[0].ramp = 0.0;
  const Compiled c = compile(section), f = compile(flat);
  EXPECT_EQ(f.state.bodies[0].velocity, (Vec2d{0.0, 0.0}));
  EXPECT_EQ(c.state.bodies[0].three_d.velocity, (Vec3d{0.0, 0.0, 0.0}));
  const double x0 = c.state.bodies[0].three_d.position[0];
  EXPECT_NEAR(x0, f.state.bodies[0].position[0], 1e-12);  // the same pose
  for (std::size_t i = 0; i < c.state.particles.size(); ++i) {
    if (c.state.particles.kind[i] != ParticleKind::body) continue;
    EXPECT_EQ(c.state.particles.vx[i], 0.0) << i;
  }
  BodyState3D at_zero = c.state.bodies[0].three_d;
  ASSERT_TRUE(follow_paddle_law_3d(c.model.bodies[0], c.state.paddles, 0.0, at_zero));
  EXPECT_GT(at_zero.velocity[0], 0.1);  // the law's S omega / 2 (about 0.27 m/s)
}

TEST(Paddles3D, FlapPitchesAboutItsHingeOnTheFloor) {
  Compiled c = compile(flume_section(PaddleType::flap));
  const BodyModel& b = c.model.bodies[0];
  ASSERT_TRUE(b.paddle && b.paddle->flap);
  const double stroke = b.paddle->stroke, lever = b.paddle->lever;
  EXPECT_EQ(lever, c.model.still_water_depth);  // hinged on the floor
  const BodyState3D rest = c.state.bodies[0].three_d;
  const Eigen::Vector3d hinge(kPaddleX, 0.0, 0.0);
  const Eigen::Vector3d arm0 = Eigen::Vector3d(rest.position[0], 0.0, rest.position[2]) - hinge;
  for (const double t : {0.5, 1.7, 2.5, 3.2}) {
    BodyState3D s = rest;
    ASSERT_TRUE(follow_paddle_law_3d(b, c.state.paddles, t, s));
    const Law l = law(stroke, t);
    // The face at the still-water level moves by X: pitch = atan(X / lever), its top towards +x
    const Eigen::Quaterniond q(s.orientation[0], s.orientation[1], s.orientation[2], s.orientation[3]);
    const RollPitchYaw angles = roll_pitch_yaw_from_quaternion(q);
    EXPECT_NEAR(angles.pitch, std::atan(l.x / lever) * 180 / kPi, 1e-9) << t;
    EXPECT_NEAR(angles.roll, 0.0, 1e-12);
    EXPECT_NEAR(angles.yaw, 0.0, 1e-12);
    const Eigen::Vector3d face = q * Eigen::Vector3d(0.0, 0.0, lever);  // hinge -> face at still water
    EXPECT_NEAR(face[0], l.x * std::cos(std::atan(l.x / lever)), 1e-12);
    // Turning about the hinge line: the centre of mass keeps its distance and y
    const Eigen::Vector3d arm = Eigen::Vector3d(s.position[0], 0.0, s.position[2]) - hinge;
    EXPECT_NEAR(arm.norm(), arm0.norm(), 1e-12);
    EXPECT_NEAR((q * arm0 - arm).norm(), 0.0, 1e-12);
    EXPECT_EQ(s.position[1], rest.position[1]);
    // omega_y = d/dt atan(X / lever); v = omega x arm
    const double rate = (l.rate / lever) / (1 + (l.x / lever) * (l.x / lever));
    EXPECT_NEAR(s.angular_velocity[1], rate, 1e-12);
    EXPECT_NEAR(s.velocity[0], rate * arm[2], 1e-12);
    EXPECT_NEAR(s.velocity[2], -rate * arm[0], 1e-12);
  }
}

TEST(Paddles3D, SteeringTakesTheStrokeOfTheNewWaves) {
  Compiled c = compile(flume_section(PaddleType::piston));
  Scene lower = flume_section(PaddleType::piston);
  lower.paddles[0].wave_height = 0.1;
  const Compiled expected = compile(lower);
  steer_paddle(c.model, c.state, 0, 0.1, kPeriod);
  // After the transition the drive runs at the stroke compile gives for H = 0.1 m (gravity along z)
  const DriveValues d = drive_at(c.state.paddles[0], 100.0);
  EXPECT_NEAR(d.amplitude, 0.5 * expected.model.bodies[0].paddle->stroke, 1e-12);
  EXPECT_GT(d.amplitude, 0.01);
}

}  // namespace
}  // namespace flotsam
