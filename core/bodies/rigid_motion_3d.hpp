// Rigid-body mechanics of a 3D body: its state, its mass properties, the
// Newton-Euler equations with a mask of free degrees of freedom, and the time
// steps that match the fluid's integrators (symplectic predictor/corrector,
// explicit step for Verlet runs). Standalone: the body stage wires it in.
//
// Frames and conventions (docs/bodies.md, "3D bodies"):
// - world: right-handed, z up; body: the frame of the particle offsets, its
//   origin at the centre of mass;
// - orientation q: unit quaternion body -> world (x_world = X + q r_body q*);
// - angular velocity omega: world frame, rad/s (dq/dt = 1/2 (0, omega) q);
// - loads: force and torque in the world frame, torque about the centre of
//   mass; gravity is added here, not in the loads.
//
// Degrees of freedom (x, y, z, roll, pitch, yaw), all in the world frame:
// - x, y, z: a fixed one has no acceleration, its velocity component keeps
//   its value (as in 2D: body_motion.hpp);
// - roll, pitch, yaw: the components of omega about the world x, y and z axes.
//   A fixed one is 0 at every step (the steps set it to 0): the constraint
//   torque along that axis is whatever keeps it 0. "pitch only" is rotation
//   about the world y axis only, exactly: q(t) = exp(theta(t) e_y) q(0).
//   Not the Euler angles of the same names except when one turn alone is
//   free from a level start (pitch only from rest: pitch = theta).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flotsam {

// Free degrees of freedom: x, y, z (translation), roll, pitch, yaw (rotation
// about the world x, y, z axes).
enum class Dof3D : int { x = 0, y = 1, z = 2, roll = 3, pitch = 4, yaw = 5 };
using Dofs3D = std::array<bool, 6>;
constexpr Dofs3D kAllDofs3D{true, true, true, true, true, true};

// The immutable mechanics of a body: mass, inertia and free dofs, with the
// inertia's principal axes (for the torque-free rotation).
struct RigidBody3D {
  double mass = 1.0;                                      // kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // about the centre of mass, body frame, kg m^2
  Dofs3D dofs = kAllDofs3D;
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Ones();         // I1 <= I2 <= I3, kg m^2
  Eigen::Quaterniond principal_axes = Eigen::Quaterniond::Identity();  // principal frame -> body frame
};

// A body from its mass and inertia tensor (body frame, about the centre of
// mass): diagonalises the tensor. Throws std::invalid_argument for a mass <= 0
// or an inertia that is not symmetric positive definite.
RigidBody3D make_rigid_body_3d(double mass, const Eigen::Matrix3d& inertia, const Dofs3D& dofs = kAllDofs3D);

struct RigidState3D {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();              // centre of mass, world, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world, unit
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();              // of the centre of mass, world, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // world frame, rad/s
};

// Whole-body loads (gravity apart), world frame.
struct RigidLoads3D {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // about the centre of mass, N m
};

// Kinematics and invariants.
// Inertia about the centre of mass in the world frame, R I R^T, kg m^2.
Eigen::Matrix3d world_inertia(const RigidBody3D& body, const Eigen::Quaterniond& orientation);
// Angular momentum about the centre of mass, world frame: L = R I R^T omega, kg m^2/s.
Eigen::Vector3d angular_momentum(const RigidBody3D& body, const RigidState3D& state);
// Kinetic energy, M |V|^2 / 2 + omega . L / 2, J.
double kinetic_energy(const RigidBody3D& body, const RigidState3D& state);
// A body particle: its world position X + R offset (offset: body frame, from the centre of mass, m)...
Eigen::Vector3d point_position(const RigidState3D& state, const Eigen::Vector3d& offset);
// ...and the velocity of the point at the world arm r from the centre of mass, V + omega x r, m/s.
Eigen::Vector3d point_velocity(const RigidState3D& state, const Eigen::Vector3d& arm);

// Accelerations from the equations of motion (fixed dofs: 0).
struct RigidAcceleration3D {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();            // A, of the centre of mass, world, m/s^2
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();           // alpha = d omega/dt, world, rad/s^2
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // omega, world, rad/s
  // Acceleration of the point at the world arm r: A + alpha x r + omega x (omega x r), m/s^2.
  Eigen::Vector3d at(const Eigen::Vector3d& arm) const {
    return linear + angular.cross(arm) + angular_velocity.cross(angular_velocity.cross(arm));
  }
};
// Newton for the centre of mass, M A = F + M g; Euler's equations,
// I dw/dt + w x (I w) = tau in the body frame (Goldstein, Poole & Safko 2002,
// "Classical Mechanics", 3rd ed., sec. 5.5), here in the world form
// I_w alpha + omega x (I_w omega) = tau + tau_c, tau_c along the fixed axes.
RigidAcceleration3D rigid_acceleration(const RigidBody3D& body, const RigidState3D& state, const RigidLoads3D& loads,
                                       const Eigen::Vector3d& gravity);

// Time steps (rigid_motion_3d.cpp says how). The symplectic scheme, as the
// fluid's: the predictor saves the state at n in `start` and moves `state` to
// n + 1/2 with the loads at n; the corrector moves it from `start` to n + 1
// with the loads at n + 1/2 (evaluated where the predictor put the body).
void rigid_predictor_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Eigen::Vector3d& gravity, double dt,
                        RigidState3D& state, RigidState3D& start);
void rigid_corrector_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Eigen::Vector3d& gravity, double dt,
                        const RigidState3D& start, RigidState3D& state);
// Verlet runs: one explicit step from n to n + 1 with the loads at n (the
// corrector from the current state).
void rigid_explicit_step_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Eigen::Vector3d& gravity,
                            double dt, RigidState3D& state);

}  // namespace flotsam
