// The time steps, in the words of the header:
//
// Translation: the 2D body's scheme (body_motion.cpp), per world component,
//   predictor  X^{n+1/2} = X^n + dt/2 V^n,  V^{n+1/2} = V^n + dt/2 A^n
//   corrector  V^{n+1} = V^n + dt A^{n+1/2},  X^{n+1} = X^n + dt/2 (V^n + V^{n+1})
// (exact for a constant force).
//
// Rotation: the free world components of the angular momentum,
// p = P L = P R I R^T omega (P: the projector on the free rotation axes), obey
// dp/dt = P tau whatever the orientation, since the constraint torque lies
// along the fixed axes (d'Alembert's principle; all free, dL/dt = tau).
// Position Verlet in (orientation, p), the split the fluid's scheme makes
// between positions and velocities:
//   predictor  q^{n+1/2} = Phi_{dt/2}(q^n; p^n),  omega^{n+1/2} = omega(q^{n+1/2}, p^n + dt/2 P tau^n)
//   corrector  p^{n+1} = p^n + dt P tau^{n+1/2},
//              q^{n+1} = Phi_{dt/2}(Phi_{dt/2}(q^n; p^n); p^{n+1}),  omega^{n+1} = omega(q^{n+1}, p^{n+1})
// where Phi_h(q; p) turns the body for a time h torque-free at momentum p,
// and omega(q, p) solves P R I R^T omega = p with omega's fixed components 0.
// For a rotation about one principal axis this is the translation's scheme
// for the angle (exact for a constant torque); torque-free, the world L is
// kept exactly (to rounding) and the scheme is symplectic, so the energy
// error stays bounded.
//
// Phi_h, every turn by the exponential map of a world rotation vector
// (orientation_3d.hpp), never by adding dq/dt to q:
// - all three rotations free: the symmetric splitting of the free rigid body
//   into rotations about its principal axes, H = sum pi_i^2 / (2 I_i), each
//   part's flow exact (Dullweber, Leimkuhler & McLachlan 1997, "Symplectic
//   splitting methods for rigid body molecular dynamics", J. Chem. Phys. 107,
//   5840; Touma & Wisdom 1994, Astron. J. 107, 1189):
//   1 (h/2), 2 (h/2), 3 (h), 2 (h/2), 1 (h/2);
// - one or two free: the implicit midpoint on the rotation group,
//   q -> exp(h w) q with w = omega(exp(h/2 w) q, p), by fixed-point iteration
//   (Hairer, Lubich & Wanner 2006, "Geometric Numerical Integration",
//   2nd ed., ch. IV, Lie group methods);
//   one axis free, w is along it and constant: the turn is exact and about
//   that world axis only;
// - none free: no turn.
#include "bodies/rigid_motion_3d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "bodies/orientation_3d.hpp"

namespace flotsam {

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// Which world rotation axes (x, y, z) are free.
struct RotationFreedom {
  std::array<bool, 3> axis{true, true, true};
  int count = 3;
};

RotationFreedom rotation_freedom(const RigidBody3D& body) {
  RotationFreedom f;
  f.count = 0;
  for (int d = 0; d < 3; ++d) {
    f.axis[d] = body.dofs[3 + d];
    f.count += f.axis[d] ? 1 : 0;
  }
  return f;
}

// P v: the free components of a world vector, the others 0.
Vector3d on_free_axes(const RotationFreedom& f, const Vector3d& v) {
  Vector3d out = v;
  for (int d = 0; d < 3; ++d)
    if (!f.axis[d]) out[d] = 0.0;
  return out;
}

// P I_w P + (E - P): the world inertia on the free axes, identity on the fixed
// ones, so that solving with it gives omega (or alpha) with fixed components 0.
Matrix3d free_block(const RotationFreedom& f, const Matrix3d& world) {
  Matrix3d a = world;
  for (int d = 0; d < 3; ++d) {
    if (f.axis[d]) continue;
    a.row(d).setZero();
    a.col(d).setZero();
    a(d, d) = 1.0;
  }
  return a;
}

// omega(q, p): the angular velocity at orientation q whose free momentum is p.
Vector3d angular_velocity_at(const RigidBody3D& body, const RotationFreedom& f, const Quaterniond& q,
                             const Vector3d& p) {
  if (f.count == 0) return Vector3d::Zero();
  if (f.count == 3) {
    // omega = R_p I_p^{-1} R_p^T L, R_p: principal frame -> world.
    const Quaterniond rp = q * body.principal_axes;
    const Vector3d pi = rp.conjugate() * p;
    return rp * pi.cwiseQuotient(body.principal_moments);
  }
  const Vector3d b = on_free_axes(f, p);
  return on_free_axes(f, free_block(f, world_inertia(body, q)).ldlt().solve(b));
}

// Phi_h, all rotations free: the splitting of Dullweber et al. 1997 with the
// body momentum pi = R_p^T L turned back as the body turns (L stays).
Quaterniond free_rigid_rotation(const RigidBody3D& body, const Quaterniond& q, const Vector3d& l, double h) {
  Quaterniond rp = q * body.principal_axes;  // principal frame -> world
  Vector3d pi = rp.conjugate() * l;          // body (principal) momentum, kg m^2/s
  // The flow of pi_i^2 / (2 I_i) for a time t: the body turns about its
  // principal axis i at pi_i / I_i, and pi turns by the opposite angle.
  const auto turn_about = [&](int i, double t) {
    const double angle = t * pi[i] / body.principal_moments[i];
    Vector3d axis = Vector3d::Zero();
    axis[i] = angle;
    rp = rp * quaternion_exp(axis);  // about the body axis: exp(angle R_p e_i) R_p
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double c = std::cos(angle), s = std::sin(angle);
    const double pj = pi[j], pk = pi[k];
    pi[j] = c * pj + s * pk;
    pi[k] = -s * pj + c * pk;
  };
  turn_about(0, 0.5 * h);
  turn_about(1, 0.5 * h);
  turn_about(2, h);
  turn_about(1, 0.5 * h);
  turn_about(0, 0.5 * h);
  return (rp * body.principal_axes.conjugate()).normalized();
}

// Phi_h(q; p): the torque-free turn for a time h at free momentum p.
Quaterniond torque_free_turn(const RigidBody3D& body, const RotationFreedom& f, const Quaterniond& q,
                             const Vector3d& p, double h) {
  if (f.count == 0) return q;
  if (f.count == 3) return free_rigid_rotation(body, q, p, h);
  // Implicit midpoint on the group: w = omega(exp(h/2 w) q, p). The map
  // contracts by about h |omega|; 50 iterations is far more than a time step
  // the fluid allows needs (it stops at rounding).
  Vector3d w = angular_velocity_at(body, f, q, p);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Vector3d next = angular_velocity_at(body, f, turn_in_world(q, 0.5 * h * w), p);
    const double change = (next - w).norm();
    w = next;
    if (change <= 1e-15 * w.norm()) break;
  }
  return turn_in_world(q, h * w);
}

// A: Newton, M A = F + M g, in the free translations (fixed: 0).
Vector3d linear_acceleration(const RigidBody3D& body, const RigidLoads3D& loads, const Vector3d& gravity) {
  Vector3d a = loads.force / body.mass + gravity;
  for (int d = 0; d < 3; ++d)
    if (!body.dofs[d]) a[d] = 0.0;
  return a;
}

}  // namespace

RigidBody3D make_rigid_body_3d(double mass, const Matrix3d& inertia, const Dofs3D& dofs) {
  if (!(mass > 0) || !std::isfinite(mass)) throw std::invalid_argument("rigid body: the mass must be positive");
  if (!inertia.allFinite() || (inertia - inertia.transpose()).norm() > 1e-12 * inertia.norm())
    throw std::invalid_argument("rigid body: the inertia tensor must be symmetric");
  RigidBody3D body;
  body.mass = mass;
  body.inertia = 0.5 * (inertia + inertia.transpose());
  body.dofs = dofs;
  // Principal axes: I = V diag(I1, I2, I3) V^T, V's columns the axes in the
  // body frame (Goldstein sec. 5.4), made right-handed.
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eigen(body.inertia);
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()[0] > 0))
    throw std::invalid_argument("rigid body: the inertia tensor must be positive definite");
  body.principal_moments = eigen.eigenvalues();
  Matrix3d axes = eigen.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;
  body.principal_axes = Quaterniond(axes).normalized();
  return body;
}

Matrix3d world_inertia(const RigidBody3D& body, const Quaterniond& orientation) {
  const Matrix3d r = orientation.normalized().toRotationMatrix();
  return r * body.inertia * r.transpose();
}

Vector3d angular_momentum(const RigidBody3D& body, const RigidState3D& state) {
  return world_inertia(body, state.orientation) * state.angular_velocity;
}

double kinetic_energy(const RigidBody3D& body, const RigidState3D& state) {
  return 0.5 * body.mass * state.velocity.squaredNorm() +
         0.5 * state.angular_velocity.dot(angular_momentum(body, state));
}

Vector3d point_position(const RigidState3D& state, const Vector3d& offset) {
  return state.position + state.orientation * offset;
}

Vector3d point_velocity(const RigidState3D& state, const Vector3d& arm) {
  return state.velocity + state.angular_velocity.cross(arm);
}

RigidAcceleration3D rigid_acceleration(const RigidBody3D& body, const RigidState3D& state, const RigidLoads3D& loads,
                                       const Vector3d& gravity) {
  RigidAcceleration3D a;
  a.linear = linear_acceleration(body, loads, gravity);
  const RotationFreedom f = rotation_freedom(body);
  if (f.count == 0) return a;
  // P (I_w alpha + omega x I_w omega) = P tau, alpha on the free axes
  // (Euler's equations in the world frame: alpha = R dw_b/dt as dR/dt = [omega]x R).
  const Matrix3d world = world_inertia(body, state.orientation);
  a.angular_velocity = on_free_axes(f, state.angular_velocity);
  const Vector3d gyroscopic = a.angular_velocity.cross(world * a.angular_velocity);
  const Vector3d b = on_free_axes(f, loads.torque - gyroscopic);
  a.angular = on_free_axes(f, free_block(f, world).ldlt().solve(b));
  return a;
}

void rigid_predictor_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Vector3d& gravity, double dt,
                        RigidState3D& state, RigidState3D& start) {
  start = state;
  // Translation to n + 1/2: X += dt/2 V^n, V += dt/2 A^n.
  const Vector3d a = linear_acceleration(body, loads, gravity);
  state.position = start.position + 0.5 * dt * start.velocity;
  state.velocity = start.velocity + 0.5 * dt * a;
  // Rotation to n + 1/2: turn at p^n, then omega from p^n + dt/2 P tau^n.
  const RotationFreedom f = rotation_freedom(body);
  const Vector3d p = on_free_axes(f, world_inertia(body, start.orientation) * on_free_axes(f, start.angular_velocity));
  state.orientation = torque_free_turn(body, f, start.orientation, p, 0.5 * dt);
  const Vector3d p_half = p + 0.5 * dt * on_free_axes(f, loads.torque);
  state.angular_velocity = angular_velocity_at(body, f, state.orientation, p_half);
}

void rigid_corrector_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Vector3d& gravity, double dt,
                        const RigidState3D& start, RigidState3D& state) {
  // Translation to n + 1: V = V^n + dt A^{n+1/2}, X = X^n + dt/2 (V^n + V^{n+1}).
  const Vector3d a = linear_acceleration(body, loads, gravity);
  state.velocity = start.velocity + dt * a;
  state.position = start.position + 0.5 * dt * (start.velocity + state.velocity);
  // Rotation to n + 1: half a turn at p^n (as the predictor), the kick
  // p^{n+1} = p^n + dt P tau^{n+1/2}, half a turn at p^{n+1}.
  const RotationFreedom f = rotation_freedom(body);
  const Vector3d p = on_free_axes(f, world_inertia(body, start.orientation) * on_free_axes(f, start.angular_velocity));
  const Quaterniond half = torque_free_turn(body, f, start.orientation, p, 0.5 * dt);
  const Vector3d p_end = p + dt * on_free_axes(f, loads.torque);
  state.orientation = torque_free_turn(body, f, half, p_end, 0.5 * dt);
  state.angular_velocity = angular_velocity_at(body, f, state.orientation, p_end);
}

void rigid_explicit_step_3d(const RigidBody3D& body, const RigidLoads3D& loads, const Vector3d& gravity, double dt,
                            RigidState3D& state) {
  const RigidState3D start = state;
  rigid_corrector_3d(body, loads, gravity, dt, start, state);
}

}  // namespace flotsam
