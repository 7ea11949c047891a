// Rigid-body motion: moorings, loads from particle accelerations, the
// symplectic scheme against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bodies/body_motion.hpp"

namespace flotsam {
namespace {

BodyModel point_body(double mass) {
  BodyModel m;
  m.name = "b";
  m.mass = mass;
  m.inertia = 1.0;
  m.offsets = {{0.1, 0.0}, {-0.1, 0.0}};
  return m;
}

TEST(Mooring, SlackLineCarriesNoForce) {
  MooringModel line;
  line.anchor = {0.0, 0.0};
  line.initial_length = 1.0;
  line.slack = 0.1;
  line.stiffness = 1000.0;
  BodyState b;
  b.position = {0.0, 1.05};  // 0.05 longer than at t = 0: within the slack
  Vec2d f;
  double t;
  mooring_load(line, b, f, t);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[1], 0.0);
  b.position = {0.0, 1.2};  // 0.2 longer: 0.1 beyond the slack
  mooring_load(line, b, f, t);
  EXPECT_NEAR(f[1], -100.0, 1e-9);
  EXPECT_NEAR(f[0], 0.0, 1e-12);
}

TEST(Mooring, OffCentreAttachmentMakesTorque) {
  MooringModel line;
  line.anchor = {0.0, 0.0};
  line.attachment = {0.5, 0.0};
  line.initial_length = 1.0;
  line.stiffness = 10.0;
  BodyState b;
  b.position = {-0.5, 2.0};  // attachment at (0, 2): stretched by 1, pulled down
  Vec2d f;
  double t;
  mooring_load(line, b, f, t);
  EXPECT_NEAR(f[1], -10.0, 1e-12);
  EXPECT_NEAR(t, 0.5 * -10.0, 1e-12);  // r x F = 0.5 * Fy
}

TEST(BodyMotion, FreeFallIsExactUnderTheSymplecticScheme) {
  // Constant acceleration: the scheme integrates it exactly.
  const std::vector<BodyModel> models{point_body(2.0)};
  std::vector<BodyState> bodies(1);
  bodies[0].position = {0.0, 10.0};
  bodies[0].velocity = {1.0, 0.0};
  const BodyConstants k{1.0, 0.1, 0.0, {0.0, -9.81}};
  const double dt = 1e-3;
  for (int n = 0; n < 1000; ++n) {
    body_predictor(models, k, 0.0, dt, {}, bodies);
    body_corrector(models, k, 0.0, dt, {}, bodies);
  }
  EXPECT_NEAR(bodies[0].position[1], 10.0 - 0.5 * 9.81, 1e-9);
  EXPECT_NEAR(bodies[0].position[0], 1.0, 1e-12);
  EXPECT_NEAR(bodies[0].velocity[1], -9.81, 1e-9);
}

TEST(BodyMotion, LockedDegreesOfFreedomKeepTheirVelocity) {
  std::vector<BodyModel> models{point_body(2.0)};
  models[0].dofs = {false, true, false};
  std::vector<BodyState> bodies(1);
  bodies[0].velocity = {0.5, 0.0};
  bodies[0].fluid_force = {100.0, 0.0};
  bodies[0].fluid_torque = 50.0;
  const BodyConstants k{1.0, 0.1, 0.0, {0.0, -9.81}};
  body_predictor(models, k, 0.0, 0.01, {}, bodies);
  body_corrector(models, k, 0.0, 0.01, {}, bodies);
  EXPECT_EQ(bodies[0].velocity[0], 0.5);
  EXPECT_EQ(bodies[0].angular_velocity, 0.0);
  EXPECT_NEAR(bodies[0].velocity[1], -0.0981, 1e-12);
}

TEST(BodyMotion, PrescribedAndFixedBodiesIgnoreLoads) {
  std::vector<BodyModel> models{point_body(1.0), point_body(1.0)};
  models[0].motion = MotionType::prescribed;
  models[1].motion = MotionType::fixed;
  models[1].first_id = 2;
  std::vector<BodyState> bodies(2);
  bodies[0].velocity = {0.0, -2.0};
  for (BodyState& b : bodies) b.fluid_force = {1e6, 1e6};
  const BodyConstants k{1.0, 0.1, 0.0, {0.0, -9.81}};
  for (int n = 0; n < 100; ++n) {
    body_predictor(models, k, 0.0, 1e-3, {}, bodies);
    body_corrector(models, k, 0.0, 1e-3, {}, bodies);
  }
  EXPECT_NEAR(bodies[0].position[1], -0.2, 1e-12);
  EXPECT_EQ(bodies[1].position[1], 0.0);
}

TEST(BodyMotion, LoadsSumParticleForcesAndTorques) {
  // Two particles at +-0.1 m along x, pushed up and down: no net force, a couple.
  const std::vector<BodyModel> models{point_body(1.0)};
  std::vector<BodyState> bodies(1);
  ParticleArrays p;
  p.resize(2);
  p.kind = {ParticleKind::body, ParticleKind::body};
  p.id = {0, 1};
  place_body_particles(models, bodies, p);
  EXPECT_NEAR(p.x[0], 0.1, 1e-12);
  FluidRates r;
  r.ax = {0.0, 0.0};
  r.ay = {10.0, -10.0};
  const BodyConstants k{0.5, 0.1, 0.0, {0.0, -9.81}};
  NeighbourGrid grid;
  gather_body_loads(models, {}, k, p, r, grid, false, bodies);
  EXPECT_NEAR(bodies[0].fluid_force[1], 0.0, 1e-12);
  EXPECT_NEAR(bodies[0].fluid_torque, 2 * 0.1 * 0.5 * 10.0, 1e-12);
}

TEST(BodyMotion, ParticlesFollowRotation) {
  const std::vector<BodyModel> models{point_body(1.0)};
  std::vector<BodyState> bodies(1);
  bodies[0].position = {1.0, 2.0};
  bodies[0].angle = std::acos(-1.0) / 2;  // 90 degrees
  bodies[0].angular_velocity = 3.0;
  ParticleArrays p;
  p.resize(1);
  p.kind = {ParticleKind::body};
  p.id = {0};
  place_body_particles(models, bodies, p);
  EXPECT_NEAR(p.x[0], 1.0, 1e-12);
  EXPECT_NEAR(p.y[0], 2.1, 1e-12);
  EXPECT_NEAR(p.vx[0], -0.3, 1e-12);  // omega x r = 3 * (-0.1, 0)
  EXPECT_NEAR(p.vy[0], 0.0, 1e-12);
}

}  // namespace
}  // namespace flotsam

namespace flotsam {
namespace {

TEST(PaddleMotion, PistonFollowsItsLawAfterTheRamp) {
  BodyModel m = point_body(1.0);
  m.motion = MotionType::prescribed;
  m.paddle = PaddleMotion{.flap = false, .stroke = 0.172, .omega = 3.0, .ramp = 2.0, .hinge = {0.0, 0.0}, .lever = 1.0,
                          .rest_position = {0.1, 0.8}};
  BodyState b;
  paddle_state(m, 0.0, b);
  EXPECT_EQ(b.position[0], 0.1);  // at rest before the ramp
  EXPECT_EQ(b.velocity[0], 0.0);
  paddle_state(m, 2.5, b);
  EXPECT_NEAR(b.position[0], 0.1 + 0.086 * std::sin(7.5), 1e-12);
  EXPECT_NEAR(b.velocity[0], 0.086 * 3.0 * std::cos(7.5), 1e-12);
  EXPECT_EQ(b.position[1], 0.8);
  // The ramp's derivative matches a finite difference.
  BodyState a, c;
  paddle_state(m, 1.0 - 1e-6, a);
  paddle_state(m, 1.0 + 1e-6, c);
  paddle_state(m, 1.0, b);
  EXPECT_NEAR(b.velocity[0], (c.position[0] - a.position[0]) / 2e-6, 1e-6);
}

TEST(PaddleMotion, FlapFaceAtStillWaterMovesByTheStroke) {
  BodyModel m = point_body(1.0);
  m.motion = MotionType::prescribed;
  m.paddle = PaddleMotion{.flap = true, .stroke = 0.2, .omega = 2.0, .ramp = 0.0, .hinge = {0.5, 0.0}, .lever = 1.0,
                          .rest_position = {0.45, 0.8}};
  BodyState b;
  const double t = 0.7;
  paddle_state(m, t, b);
  const double x = 0.1 * std::sin(2.0 * t);
  // The point of the face 1 m above the hinge moves by x horizontally: lever tan(-angle) = x.
  EXPECT_NEAR(std::tan(-b.angle), x, 1e-12);
  // The centre of mass stays at its distance from the hinge.
  EXPECT_NEAR(std::hypot(b.position[0] - 0.5, b.position[1]), std::hypot(0.05, 0.8), 1e-12);
}

TEST(PaddleMotion, CompiledDriveIsTheCaseLaw) {
  BodyModel m = point_body(1.0);
  m.motion = MotionType::prescribed;
  m.paddle = PaddleMotion{.flap = false, .stroke = 0.172, .omega = 3.0, .ramp = 2.0, .hinge = {0.0, 0.0}, .lever = 1.0,
                          .rest_position = {0.1, 0.8}};
  const PaddleDrive d = compiled_drive(*m.paddle);
  for (const double t : {0.3, 1.7, 2.5, 9.1}) {
    BodyState a, b;
    paddle_state(m, t, a);
    paddle_state(m, d, t, b);
    EXPECT_EQ(a.position[0], b.position[0]);
    EXPECT_EQ(a.velocity[0], b.velocity[0]);
  }
}

// A steered paddle (piston and flap, changed during its start-up ramp and
// after it): no jump in position, angle or velocity at the change, and the
// velocity is the derivative of the position throughout
TEST(PaddleMotion, SteeringLeavesNoJumpInPositionOrVelocity) {
  for (const bool flap : {false, true}) {
    for (const double t0 : {1.1, 4.3}) {
      BodyModel m = point_body(1.0);
      m.motion = MotionType::prescribed;
      m.paddle = PaddleMotion{.flap = flap, .stroke = 0.172, .omega = 3.0, .ramp = 2.0, .hinge = {0.2, 0.0},
                              .lever = 1.0, .rest_position = {0.17, 0.8}};
      const PaddleDrive before = compiled_drive(*m.paddle);
      const double omega = 2 * 3.14159265358979323846 / 1.3;
      const PaddleDrive after = steer_drive(before, t0, omega, 0.05, 0.0, transition_time(before, t0, omega));
      BodyState a, b;
      paddle_state(m, before, t0, a);
      paddle_state(m, after, t0, b);
      const std::string where = std::string(flap ? "flap" : "piston") + " t0 = " + std::to_string(t0);
      for (int d = 0; d < 2; ++d) {
        EXPECT_NEAR(a.position[d], b.position[d], 1e-15) << where;
        EXPECT_NEAR(a.velocity[d], b.velocity[d], 1e-13) << where;
      }
      EXPECT_NEAR(a.angle, b.angle, 1e-15) << where;
      EXPECT_NEAR(a.angular_velocity, b.angular_velocity, 1e-13) << where;
      // The law's velocity matches a central difference of its position
      const double h = 1e-6;
      for (double t = t0 - 0.45; t < t0 + 5.0; t += 0.3) {
        BodyState lo, mid, hi;
        paddle_state(m, after, t - h, lo);
        paddle_state(m, after, t, mid);
        paddle_state(m, after, t + h, hi);
        EXPECT_NEAR(mid.velocity[0], (hi.position[0] - lo.position[0]) / (2 * h), 1e-6) << where << " t = " << t;
        EXPECT_NEAR(mid.angular_velocity, (hi.angle - lo.angle) / (2 * h), 1e-6) << where << " t = " << t;
      }
      // After the transition the face swings by the new S/2 = 0.05 m with the new period
      double reach = 0.0;
      for (double t = t0 + 3.0; t < t0 + 3.0 + 1.3; t += 1e-3) {
        BodyState q;
        paddle_state(m, after, t, q);
        reach = std::max(reach, flap ? std::abs(std::tan(q.angle)) * m.paddle->lever : std::abs(q.position[0] - 0.17));
      }
      EXPECT_NEAR(reach, 0.05, 1e-5) << where;
    }
  }
}

}  // namespace
}  // namespace flotsam

// ---- body_acceleration(...).at(arm): the a_w of Adami et al.'s boundary pressure ----

namespace flotsam {
namespace {

TEST(BodyPointAcceleration, SinusoidLawGivesItsSecondDerivative) {
  BodyModel m;
  m.motion = MotionType::prescribed;
  PrescribedMotion law;
  law.type = PrescribedType::sinusoid;
  law.amplitude = {0.1, 0.0};
  law.omega = 3.0;
  law.phase = 0.4;
  m.law = law;
  const BodyConstants k;
  const double t = 0.7;
  BodyState b;
  const Vec2d a = body_acceleration(m, k, {}, b, t).at({0.0, 0.0});
  // x(t) = A (sin(w t + phi) - sin phi): x'' = -A w^2 sin(w t + phi)
  EXPECT_NEAR(a[0], -0.1 * 9.0 * std::sin(3.0 * t + 0.4), 1e-6);
  EXPECT_NEAR(a[1], 0.0, 1e-9);
}

TEST(BodyPointAcceleration, FreeBodyFromItsLoadsPlusCentripetalAndTangentialTerms) {
  BodyModel m;
  m.motion = MotionType::free;
  m.mass = 2.0;
  m.inertia = 0.5;
  BodyConstants k;
  k.gravity = {0.0, -9.81};
  BodyState b;
  b.fluid_force = {4.0, 30.0};
  b.mooring_force = {-2.0, 0.0};
  b.fluid_torque = 1.0;  // alpha = 2 rad/s^2
  b.angular_velocity = 3.0;
  const Vec2d arm{0.1, 0.0};
  const Vec2d a = body_acceleration(m, k, {}, b, 0.0).at(arm);
  // A = (2/2, 30/2 - 9.81); alpha z x arm = (0, 0.2); -omega^2 arm = (-0.9, 0)
  EXPECT_NEAR(a[0], 1.0 - 0.9, 1e-12);
  EXPECT_NEAR(a[1], 15.0 - 9.81 + 0.2, 1e-12);
  // A degree of freedom held: no acceleration in it.
  m.dofs = {true, false, false};
  b.angular_velocity = 0;
  const Vec2d held = body_acceleration(m, k, {}, b, 0.0).at(arm);
  EXPECT_NEAR(held[0], 1.0, 1e-12);
  EXPECT_EQ(held[1], 0.0);
}

TEST(BodyPointAcceleration, ASteeredPaddleTakesItsDrivesAcceleration) {
  BodyModel m = point_body(1.0);
  m.motion = MotionType::prescribed;
  m.paddle = PaddleMotion{.flap = false, .stroke = 0.172, .omega = 3.0, .ramp = 0.0, .hinge = {0.0, 0.0}, .lever = 1.0,
                          .rest_position = {0.1, 0.8}};
  const PaddleDrive compiled = compiled_drive(*m.paddle);
  // Steered at t = 1 to omega = 5 rad/s, S/2 = 0.04 m: past the transition X'' = -S/2 omega^2 sin(phi)
  const std::vector<PaddleDrive> drives = {steer_drive(compiled, 1.0, 5.0, 0.04, 0.0, transition_time(compiled, 1.0, 5.0))};
  const double t = 4.0;
  const double phase = drive_at(drives[0], t).phase;
  BodyState b;
  const Vec2d a = body_acceleration(m, BodyConstants{}, drives, b, t).at({0.0, 0.0});
  EXPECT_NEAR(a[0], -0.04 * 25.0 * std::sin(phase), 1e-5);
  // Without the drives: the compiled law's
  const Vec2d c = body_acceleration(m, BodyConstants{}, {}, b, t).at({0.0, 0.0});
  EXPECT_NEAR(c[0], -0.086 * 9.0 * std::sin(3.0 * t), 1e-5);
  EXPECT_GT(std::abs(a[0] - c[0]), 0.1);
}

TEST(BodyPointAcceleration, FixedBodyHasNone) {
  BodyModel m;
  m.motion = MotionType::fixed;
  BodyState b;
  b.fluid_force = {100.0, 100.0};
  const Vec2d a = body_acceleration(m, BodyConstants{}, {}, b, 1.0).at({1.0, 1.0});
  EXPECT_EQ(a[0], 0.0);
  EXPECT_EQ(a[1], 0.0);
}

}  // namespace
}  // namespace flotsam
