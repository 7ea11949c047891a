// Rigid-body mechanics of 3D bodies against closed forms and invariants:
// constant force and torque, the torque-free asymmetric and symmetric tops,
// degrees of freedom, and the 2D body's motion in the x-z plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "bodies/body_motion.hpp"
#include "bodies/orientation_3d.hpp"
#include "bodies/rigid_motion_3d.hpp"

namespace flotsam {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

const Vector3d kGravity(0.0, 0.0, -9.81);  // m/s^2, z up
constexpr Dofs3D kNoDofs{false, false, false, false, false, false};

// Loads as a function of the body's state and the time (s).
using LoadLaw = std::function<RigidLoads3D(const RigidState3D&, double)>;

// One symplectic step as the simulator takes it: loads at n, predictor,
// loads at n + 1/2 where it put the body, corrector.
void symplectic_step(const RigidBody3D& body, const LoadLaw& loads, const Vector3d& g, double t, double dt,
                     RigidState3D& state) {
  RigidState3D start;
  rigid_predictor_3d(body, loads(state, t), g, dt, state, start);
  rigid_corrector_3d(body, loads(state, t + 0.5 * dt), g, dt, start, state);
}

RigidLoads3D no_loads(const RigidState3D&, double) { return {}; }

// The signed angle of a turn about a known axis: 2 atan2(v . axis, w).
double turn_angle(const Quaterniond& q, const Vector3d& axis) { return 2.0 * std::atan2(q.vec().dot(axis), q.w()); }

// An inertia tensor with products of inertia (symmetric positive definite).
Matrix3d skewed_inertia() {
  Matrix3d i;
  i << 2.0, 0.3, -0.2,  //
      0.3, 3.0, 0.4,    //
      -0.2, 0.4, 4.0;
  return i;
}

TEST(RigidMotion3D, ConstantForceIsExact) {
  // x = x0 + v0 t + a t^2 / 2 with a = F/M + g: the translation's scheme is
  // exact for a constant force, symplectic and explicit alike (to 1e-12 m).
  const RigidBody3D body = make_rigid_body_3d(2.0, Matrix3d::Identity());
  const RigidLoads3D f{Vector3d(1.0, -3.0, 4.0), Vector3d::Zero()};
  const LoadLaw law = [&](const RigidState3D&, double) { return f; };
  const Vector3d x0(1.0, 2.0, 3.0), v0(0.5, -0.25, 2.0), a = f.force / 2.0 + kGravity;
  RigidState3D symplectic, explicit_;
  symplectic.position = explicit_.position = x0;
  symplectic.velocity = explicit_.velocity = v0;
  const double dt = 0.01;
  for (int n = 0; n < 300; ++n) {
    symplectic_step(body, law, kGravity, n * dt, dt, symplectic);
    rigid_explicit_step_3d(body, f, kGravity, dt, explicit_);
  }
  const double t = 300 * dt;
  const Vector3d x = x0 + v0 * t + 0.5 * a * t * t, v = v0 + a * t;
  EXPECT_NEAR((symplectic.position - x).norm(), 0.0, 1e-12);
  EXPECT_NEAR((symplectic.velocity - v).norm(), 0.0, 1e-12);
  EXPECT_NEAR((explicit_.position - x).norm(), 0.0, 1e-12);
  EXPECT_NEAR((explicit_.velocity - v).norm(), 0.0, 1e-12);
}

TEST(RigidMotion3D, ConstantTorqueAboutAPrincipalAxis) {
  // From rest, tau about principal axis i: omega = tau/I_i t, angle = tau/(2 I_i) t^2,
  // exact in the scheme (to rounding: 1e-12). The body frame is not the
  // principal frame (products of inertia); the body starts with its principal
  // axes on the world axes, so the world axis i is principal axis i.
  const RigidBody3D body = make_rigid_body_3d(1.0, skewed_inertia());
  const Quaterniond level = body.principal_axes.conjugate();  // principal axes on the world axes
  const double tau = 0.5, dt = 0.01;
  for (int i = 0; i < 3; ++i) {
    const Vector3d axis = Vector3d::Unit(i);
    const LoadLaw law = [&](const RigidState3D&, double) { return RigidLoads3D{Vector3d::Zero(), tau * axis}; };
    RigidState3D s;
    s.orientation = level;
    for (int n = 0; n < 200; ++n) symplectic_step(body, law, Vector3d::Zero(), n * dt, dt, s);
    const double t = 200 * dt, moment = body.principal_moments[i];
    EXPECT_NEAR((s.angular_velocity - tau / moment * t * axis).norm(), 0.0, 1e-12) << i;
    EXPECT_NEAR(turn_angle(s.orientation * level.conjugate(), axis), tau / (2 * moment) * t * t, 1e-12) << i;
  }
}

// Torque-free asymmetric top I = diag(1, 2, 3) kg m^2 spinning at 2 rad/s
// about principal axis `axis`, perturbed by 0.02 rad/s about the other two;
// 1000 symplectic steps of dt = 0.01 s (10 s, omega dt = 0.02 rad).
// Measured: |L| to 3e-13, energy to 7e-7 (intermediate axis; 1e-9 and
// 1e-10 about the others), a quarter of that at dt / 2; |q| - 1 to 2e-16.
struct TopRun {
  double least_spin = 1e9, most_spin = -1e9;  // spin about `axis`, body frame, rad/s
  double momentum_error = 0, energy_error = 0, norm_error = 0;  // relative (|L|, T), absolute |q| - 1
};
TopRun spin_asymmetric_top(int axis) {
  const RigidBody3D body = make_rigid_body_3d(1.0, Vector3d(1.0, 2.0, 3.0).asDiagonal());
  RigidState3D s;
  s.orientation = quaternion_from_roll_pitch_yaw({20.0, -30.0, 45.0});
  Vector3d spin = Vector3d::Constant(0.02);
  spin[axis] = 2.0;
  s.angular_velocity = s.orientation * spin;  // body frame -> world
  const double l0 = angular_momentum(body, s).norm(), e0 = kinetic_energy(body, s);
  TopRun run;
  const double dt = 0.01;
  for (int n = 0; n < 1000; ++n) {
    symplectic_step(body, no_loads, Vector3d::Zero(), n * dt, dt, s);
    const double w = (s.orientation.conjugate() * s.angular_velocity)[axis];
    run.least_spin = std::min(run.least_spin, w);
    run.most_spin = std::max(run.most_spin, w);
    run.momentum_error = std::max(run.momentum_error, std::abs(angular_momentum(body, s).norm() / l0 - 1));
    run.energy_error = std::max(run.energy_error, std::abs(kinetic_energy(body, s) / e0 - 1));
    run.norm_error = std::max(run.norm_error, std::abs(s.orientation.norm() - 1));
  }
  return run;
}

TEST(RigidMotion3D, AsymmetricTopIsStableAboutTheMinorAndMajorAxes) {
  // Landau & Lifshitz, Mechanics, sec. 37: rotation about the axes of least
  // and greatest moment is stable: the spin stays within 1 % of 2 rad/s.
  for (const int axis : {0, 2}) {
    const TopRun run = spin_asymmetric_top(axis);
    EXPECT_GT(run.least_spin, 0.99 * 2.0) << axis;
    EXPECT_LT(run.momentum_error, 1e-6) << axis;
    EXPECT_LT(run.energy_error, 1e-4) << axis;
    EXPECT_LT(run.norm_error, 1e-12) << axis;
  }
}

TEST(RigidMotion3D, AsymmetricTopFlipsAboutTheIntermediateAxis) {
  // Dzhanibekov: about the intermediate axis the perturbation grows (at
  // 2 sqrt((I2-I1)(I3-I2)/(I1 I3)) = 1.15 /s) and the spin reverses within 10 s.
  const TopRun run = spin_asymmetric_top(1);
  EXPECT_LT(run.least_spin, -0.9 * 2.0);
  EXPECT_LT(run.momentum_error, 1e-6);
  EXPECT_LT(run.energy_error, 1e-4);
  EXPECT_LT(run.norm_error, 1e-12);
}

TEST(RigidMotion3D, SymmetricTopPrecessesAtTheClosedFormRates) {
  // Torque-free symmetric top, I1 = I2 = 1, I3 = 2 kg m^2, omega_body = (0.3, 0, 1) rad/s.
  // In the body frame omega's transverse part turns about axis 3 at
  // Omega = (I3 - I1)/I1 omega3 = 1 rad/s (Goldstein, Poole & Safko 2002, sec. 5.6);
  // in the world the symmetry axis turns about L at |L|/I1 = sqrt(4.09) rad/s
  // (Landau & Lifshitz, Mechanics, sec. 33). 1000 steps of dt = 0.005 s
  // (5 s, more than a turn of each); rates to 1e-5 relative (measured: 2e-6
  // in the body, 1e-6 in the world, a quarter of that at dt / 2).
  const RigidBody3D body = make_rigid_body_3d(1.0, Vector3d(1.0, 1.0, 2.0).asDiagonal());
  RigidState3D s;
  s.orientation = quaternion_from_roll_pitch_yaw({10.0, 20.0, 30.0});
  s.angular_velocity = s.orientation * Vector3d(0.3, 0.0, 1.0);
  const Vector3d l = angular_momentum(body, s);
  const Vector3d lhat = l.normalized();
  // Angles in the plane normal to L (world) and in the body's 1-2 plane, unwrapped.
  const auto world_direction = [&](const RigidState3D& x) {
    const Vector3d axis = x.orientation * Vector3d::UnitZ();
    return (axis - axis.dot(lhat) * lhat).eval();
  };
  const Vector3d reference = world_direction(s);
  double world_angle = 0, body_angle = 0, last_world = 0, last_body = 0;
  const auto unwrap = [](double now, double& last, double& total) {
    double step = now - last;
    if (step > std::numbers::pi) step -= 2 * std::numbers::pi;
    if (step < -std::numbers::pi) step += 2 * std::numbers::pi;
    total += step;
    last = now;
  };
  const double dt = 0.005;
  for (int n = 0; n < 1000; ++n) {
    symplectic_step(body, no_loads, Vector3d::Zero(), n * dt, dt, s);
    const Vector3d d = world_direction(s);
    unwrap(std::atan2(reference.cross(d).dot(lhat), reference.dot(d)), last_world, world_angle);
    const Vector3d wb = s.orientation.conjugate() * s.angular_velocity;
    unwrap(std::atan2(wb.y(), wb.x()), last_body, body_angle);
    // omega3 is constant for a symmetric top; the splitting into turns about
    // axes 1 and 2 keeps it to O(dt^2) (3e-10 measured).
    ASSERT_NEAR(wb.z(), 1.0, 1e-9);
  }
  const double t = 1000 * dt;
  EXPECT_NEAR(body_angle / t, 1.0, 1e-5);
  EXPECT_NEAR(world_angle / t / std::sqrt(4.09), 1.0, 1e-5);
}

TEST(RigidMotion3D, EulerEquationsInTheBodyFrame) {
  // rigid_acceleration against Euler's equations written out in the body
  // frame, I dw_b/dt = tau_b - w_b x I w_b, alpha = R dw_b/dt (to 1e-12).
  const RigidBody3D body = make_rigid_body_3d(3.0, skewed_inertia());
  RigidState3D s;
  s.orientation = quaternion_from_roll_pitch_yaw({-40.0, 15.0, 100.0});
  s.angular_velocity = Vector3d(0.7, -1.2, 2.0);
  const RigidLoads3D loads{Vector3d(1.0, 2.0, 3.0), Vector3d(0.5, -0.3, 0.9)};
  const RigidAcceleration3D a = rigid_acceleration(body, s, loads, kGravity);
  const Quaterniond& q = s.orientation;
  const Vector3d wb = q.conjugate() * s.angular_velocity, taub = q.conjugate() * loads.torque;
  const Vector3d dwb = body.inertia.ldlt().solve(taub - wb.cross(body.inertia * wb));
  EXPECT_NEAR((a.angular - q * dwb).norm(), 0.0, 1e-12);
  EXPECT_NEAR((a.linear - (loads.force / 3.0 + kGravity)).norm(), 0.0, 1e-12);
  // A point's acceleration, spinning at w about z alone: -w^2 r towards the axis.
  RigidAcceleration3D spin;
  spin.angular_velocity = Vector3d(0.0, 0.0, 2.0);
  EXPECT_NEAR((spin.at(Vector3d(0.5, 0.0, 7.0)) - Vector3d(-2.0, 0.0, 0.0)).norm(), 0.0, 1e-15);
  // The step's change of omega over a short step is that alpha (to O(dt)).
  const double dt = 1e-6;
  RigidState3D stepped = s;
  symplectic_step(body, [&](const RigidState3D&, double) { return loads; }, kGravity, 0.0, dt, stepped);
  EXPECT_NEAR(((stepped.angular_velocity - s.angular_velocity) / dt - a.angular).norm(), 0.0,
              1e-4 * a.angular.norm());
}

TEST(RigidMotion3D, PitchOnlyTurnsAboutYAlone) {
  // dofs: pitch only, under an arbitrary force and torque in every component,
  // from an arbitrary orientation, a start with omega off the y axis (the
  // step sets it to 0), products of inertia: omega stays (0, w, 0) exactly
  // and the turn from the start stays about world y (to 1e-12), for 2000 steps.
  Dofs3D dofs = kNoDofs;
  dofs[static_cast<int>(Dof3D::pitch)] = true;
  const RigidBody3D body = make_rigid_body_3d(5.0, skewed_inertia(), dofs);
  const LoadLaw law = [](const RigidState3D& x, double t) {
    return RigidLoads3D{Vector3d(3.0 * std::sin(t), 1.0, -2.0),
                        Vector3d(1.3 * std::sin(t), 0.7 + std::cos(2 * t) - 0.5 * x.angular_velocity.y(), -0.4 * t)};
  };
  RigidState3D s;
  s.position = Vector3d(1.0, 2.0, 3.0);
  s.orientation = quaternion_from_roll_pitch_yaw({10.0, 20.0, 30.0});
  s.angular_velocity = Vector3d(0.5, 0.3, -0.2);
  const RigidState3D start = s;
  // I_yy in the world is constant while the body turns about y: w' = tau_y / I_yy.
  const double iyy = world_inertia(body, start.orientation)(1, 1);
  const double dt = 0.005;
  double w = 0.3;  // the same scheme for the one angle, by hand
  for (int n = 0; n < 2000; ++n) {
    const double t = n * dt;
    symplectic_step(body, law, kGravity, t, dt, s);
    ASSERT_EQ(s.angular_velocity.x(), 0.0);
    ASSERT_EQ(s.angular_velocity.z(), 0.0);
    ASSERT_EQ(s.position, start.position);
    const Quaterniond turn = s.orientation * start.orientation.conjugate();
    ASSERT_LT(turn.vec().cross(Vector3d::UnitY()).norm(), 1e-12) << n;
    ASSERT_LT(std::abs(s.orientation.norm() - 1), 1e-12);
    // omega_y^{n+1} = omega_y^n + dt tau_y(t + dt/2, omega_y^{n+1/2}) / I_yy
    RigidState3D at;
    at.angular_velocity.y() = w;
    at.angular_velocity.y() = w + 0.5 * dt * law(at, t).torque.y() / iyy;  // omega_y^{n+1/2}
    w += dt * law(at, t + 0.5 * dt).torque.y() / iyy;
    ASSERT_NEAR(s.angular_velocity.y(), w, 1e-12 * (1 + std::abs(w))) << n;
  }
  EXPECT_GT(std::abs(turn_angle(s.orientation * start.orientation.conjugate(), Vector3d::UnitY())), 0.1);
  // From a level start, "pitch only" is the pitch angle: roll and yaw stay 0.
  RigidState3D level;
  for (int n = 0; n < 2000; ++n) symplectic_step(body, law, kGravity, n * dt, dt, level);
  const RollPitchYaw a = roll_pitch_yaw_from_quaternion(level.orientation);
  EXPECT_EQ(a.roll, 0.0);
  EXPECT_EQ(a.yaw, 0.0);
  EXPECT_GT(std::abs(a.pitch), 5.0);
}

TEST(RigidMotion3D, HeaveOnlyMovesInZAlone) {
  // dofs: z only, under an arbitrary force and torque: x, y, the orientation
  // and omega do not change (exactly); z = z0 + (F_z/M + g) t^2 / 2 (1e-12 m).
  Dofs3D dofs = kNoDofs;
  dofs[static_cast<int>(Dof3D::z)] = true;
  const RigidBody3D body = make_rigid_body_3d(4.0, skewed_inertia(), dofs);
  const RigidLoads3D f{Vector3d(5.0, -7.0, 60.0), Vector3d(1.0, 2.0, 3.0)};
  RigidState3D s;
  s.position = Vector3d(1.0, 2.0, 3.0);
  s.orientation = quaternion_from_roll_pitch_yaw({5.0, -10.0, 15.0});
  const RigidState3D start = s;
  const double dt = 0.01;
  const LoadLaw law = [&](const RigidState3D&, double) { return f; };
  for (int n = 0; n < 100; ++n) symplectic_step(body, law, kGravity, n * dt, dt, s);
  EXPECT_EQ(s.position.x(), start.position.x());
  EXPECT_EQ(s.position.y(), start.position.y());
  EXPECT_EQ(s.orientation.coeffs(), start.orientation.coeffs());
  EXPECT_EQ(s.angular_velocity, Vector3d::Zero());
  EXPECT_EQ(s.velocity.x(), 0.0);
  EXPECT_EQ(s.velocity.y(), 0.0);
  const double t = 100 * dt, az = 60.0 / 4.0 - 9.81;
  EXPECT_NEAR(s.position.z(), 3.0 + 0.5 * az * t * t, 1e-12);
}

TEST(RigidMotion3D, RollAndPitchFreeKeepYawZeroAndTheEnergy) {
  // Two rotations free (yaw fixed), torque-free: omega_z stays 0, the free
  // momentum (L_x, L_y) is kept (to rounding: 1e-12 relative), and the
  // kinetic energy, which the workless constraint torque along z does not
  // change, to 1e-4 over 1000 steps of dt = 0.01 s (|omega| dt = 0.01).
  Dofs3D dofs = kNoDofs;
  dofs[static_cast<int>(Dof3D::roll)] = dofs[static_cast<int>(Dof3D::pitch)] = true;
  const RigidBody3D body = make_rigid_body_3d(1.0, skewed_inertia(), dofs);
  RigidState3D s;
  s.orientation = quaternion_from_roll_pitch_yaw({0.0, 0.0, 40.0});
  s.angular_velocity = Vector3d(0.8, 0.6, 0.0);
  const Vector3d l0 = angular_momentum(body, s);
  const double e0 = kinetic_energy(body, s);
  double energy_error = 0, turn_of_omega = 0;
  const double dt = 0.01;
  for (int n = 0; n < 1000; ++n) {
    symplectic_step(body, no_loads, Vector3d::Zero(), n * dt, dt, s);
    turn_of_omega = std::max(turn_of_omega, (s.angular_velocity.normalized() - Vector3d(0.8, 0.6, 0.0)).norm());
    ASSERT_EQ(s.angular_velocity.z(), 0.0);
    const Vector3d l = angular_momentum(body, s);
    ASSERT_NEAR(l.x(), l0.x(), 1e-12 * l0.norm());
    ASSERT_NEAR(l.y(), l0.y(), 1e-12 * l0.norm());
    energy_error = std::max(energy_error, std::abs(kinetic_energy(body, s) / e0 - 1));
  }
  EXPECT_LT(energy_error, 1e-4);  // measured 1e-7
  // It turned far (2.5 rad) and not about one fixed axis: omega's direction
  // swung by up to 0.31 (as a difference of unit vectors).
  EXPECT_GT(s.orientation.angularDistance(quaternion_from_roll_pitch_yaw({0.0, 0.0, 40.0})), 1.0);
  EXPECT_GT(turn_of_omega, 0.2);
}

TEST(RigidMotion3D, XZAndPitchFreeIsThe2DBodyInTheXZPlane) {
  // The 2D body (body_motion.hpp: x, y up, angle counter-clockwise) in the
  // 3D x-z plane: x2 = x, y2 = z, and since a turn about +y takes x towards
  // -z, angle2 = -pitch turn, omega2 = -omega_y, torque2 = -tau_y. The same
  // loads, functions of each body's own state (springs, a drive in time),
  // through both predictor/correctors, and the explicit steps: the same
  // motion to 1e-10, and particles placed and moving alike.
  const double mass = 3.0, inertia = 0.8;
  BodyModel model;
  model.mass = mass;
  model.inertia = inertia;
  model.offsets = {{0.2, 0.1}};
  const BodyConstants k{1.0, 0.1, 0.0, {0.0, -9.81}};
  Dofs3D dofs = kNoDofs;
  dofs[static_cast<int>(Dof3D::x)] = dofs[static_cast<int>(Dof3D::z)] = dofs[static_cast<int>(Dof3D::pitch)] = true;
  Matrix3d i3 = skewed_inertia();
  i3(1, 1) = inertia;  // I_yy: the 2D inertia (level start: the world's too)
  i3(0, 1) = i3(1, 0) = 0.05;
  i3(1, 2) = i3(2, 1) = -0.05;
  const RigidBody3D body = make_rigid_body_3d(mass, i3, dofs);
  // Loads in 2D words: a spring to (0, 1), a torsion spring, drives in time.
  const auto force2 = [](double x, double y, double t) {
    return Vec2d{-20.0 * x + 2.0 * std::sin(3 * t), -40.0 * (y - 1.0) + 30.0};
  };
  const auto torque2 = [](double angle, double t) { return -6.0 * angle + std::cos(2 * t); };
  const auto load2 = [&](BodyState& b, double t) {
    const Vec2d f = force2(b.position[0], b.position[1], t);
    b.fluid_force = f;
    b.fluid_torque = torque2(b.angle, t);
  };
  const LoadLaw load3 = [&](const RigidState3D& s, double t) {
    const Vec2d f = force2(s.position.x(), s.position.z(), t);
    const double angle = -turn_angle(s.orientation, Vector3d::UnitY());
    return RigidLoads3D{Vector3d(f[0], 5.0, f[1]), Vector3d(0.3, -torque2(angle, t), -0.7)};
  };
  for (const bool verlet : {false, true}) {
    std::vector<BodyModel> models{model};
    std::vector<BodyState> b2(1);
    b2[0].position = {0.1, 1.2};
    b2[0].velocity = {0.5, -0.3};
    b2[0].angular_velocity = 0.4;
    RigidState3D s;
    s.position = Vector3d(0.1, 0.0, 1.2);
    s.velocity = Vector3d(0.5, 0.0, -0.3);
    s.angular_velocity = Vector3d(0.0, -0.4, 0.0);
    const double dt = 0.002;
    for (int n = 0; n < 2000; ++n) {
      const double t = n * dt;
      if (verlet) {
        load2(b2[0], t);
        body_explicit_step(models, k, t, dt, {}, b2);
        rigid_explicit_step_3d(body, load3(s, t), kGravity, dt, s);
      } else {
        load2(b2[0], t);
        body_predictor(models, k, t, dt, {}, b2);
        RigidState3D start;
        rigid_predictor_3d(body, load3(s, t), kGravity, dt, s, start);
        load2(b2[0], t + 0.5 * dt);
        body_corrector(models, k, t, dt, {}, b2);
        rigid_corrector_3d(body, load3(s, t + 0.5 * dt), kGravity, dt, start, s);
      }
      ASSERT_NEAR(s.position.x(), b2[0].position[0], 1e-10) << n;
      ASSERT_NEAR(s.position.z(), b2[0].position[1], 1e-10) << n;
      ASSERT_NEAR(s.velocity.x(), b2[0].velocity[0], 1e-10) << n;
      ASSERT_NEAR(s.velocity.z(), b2[0].velocity[1], 1e-10) << n;
      ASSERT_NEAR(-turn_angle(s.orientation, Vector3d::UnitY()), b2[0].angle, 1e-10) << n;
      ASSERT_NEAR(-s.angular_velocity.y(), b2[0].angular_velocity, 1e-10) << n;
      ASSERT_EQ(s.position.y(), 0.0);
    }
    // It turned, by more than rounding could hide.
    EXPECT_GT(std::abs(b2[0].angle), 0.05) << verlet;
    // A particle at offset (0.2, 0.1) in 2D is at (0.2, 0, 0.1) in 3D: the same
    // place, X + R offset, and the same velocity, V + omega x r.
    const Vec2d arm2 = rotate(model.offsets[0], b2[0].angle);
    const Vector3d at = point_position(s, Vector3d(0.2, 0.0, 0.1));
    EXPECT_NEAR(at.x(), b2[0].position[0] + arm2[0], 1e-10);
    EXPECT_NEAR(at.z(), b2[0].position[1] + arm2[1], 1e-10);
    EXPECT_NEAR(at.y(), 0.0, 1e-15);
    const Vector3d v = point_velocity(s, at - s.position);
    EXPECT_NEAR(v.x(), b2[0].velocity[0] - b2[0].angular_velocity * arm2[1], 1e-10);
    EXPECT_NEAR(v.z(), b2[0].velocity[1] + b2[0].angular_velocity * arm2[0], 1e-10);
  }
}

TEST(RigidMotion3D, NothingFreeNothingMoves) {
  // No free dof: loads change nothing, a velocity given at the start is kept
  // (translation), the rotation is held.
  const RigidBody3D body = make_rigid_body_3d(1.0, skewed_inertia(), kNoDofs);
  RigidState3D s;
  s.velocity = Vector3d(1.0, 0.0, 0.0);
  s.angular_velocity = Vector3d(0.0, 0.0, 1.0);
  const RigidLoads3D f{Vector3d(1e3, 1e3, 1e3), Vector3d(1e3, 1e3, 1e3)};
  const LoadLaw law = [&](const RigidState3D&, double) { return f; };
  for (int n = 0; n < 10; ++n) symplectic_step(body, law, kGravity, 0.1 * n, 0.1, s);
  EXPECT_NEAR((s.position - Vector3d(1.0, 0.0, 0.0)).norm(), 0.0, 1e-14);
  EXPECT_EQ(s.orientation.coeffs(), Quaterniond::Identity().coeffs());
  EXPECT_EQ(s.angular_velocity, Vector3d::Zero());
}

}  // namespace
}  // namespace flotsam
