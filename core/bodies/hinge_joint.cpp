#include "bodies/hinge_joint.hpp"

#include "bodies/rigid_body.hpp"

namespace flotsam {

namespace {

// F: the body's external force, fluid + moorings + contact + m g (N/m).
Vec2d external_force(const BodyModel& m, const BodyState& b, Vec2d gravity) {
  Vec2d f;
  for (int d = 0; d < 2; ++d) f[d] = b.fluid_force[d] + b.mooring_force[d] + b.contact_force[d] + m.mass * gravity[d];
  return f;
}

}  // namespace

Vec2d hinge_arm(const HingeModel& hinge, const BodyState& body) { return rotate(hinge.arm, body.angle); }

void place_on_hinge(const HingeModel& hinge, BodyState& b) {
  const Vec2d r = hinge_arm(hinge, b);
  b.position = {hinge.point[0] + r[0], hinge.point[1] + r[1]};
  b.velocity = {-b.angular_velocity * r[1], b.angular_velocity * r[0]};
}

double hinge_angular_acceleration(const BodyModel& m, const BodyState& b, Vec2d gravity) {
  const HingeModel& hinge = *m.hinge;
  const Vec2d r = hinge_arm(hinge, b), f = external_force(m, b, gravity);
  // M_P = M_G + r x F; a PTO on "rotation" turns the body about the hinge
  double moment = b.fluid_torque + b.mooring_torque + b.contact_torque + (r[0] * f[1] - r[1] * f[0]);
  if (m.pto && m.pto->dof == 2) moment += b.pto_force;
  return moment / hinge.inertia;
}

Vec2d hinge_reaction(const BodyModel& m, const BodyState& b, Vec2d gravity) {
  const Vec2d r = hinge_arm(*m.hinge, b), f = external_force(m, b, gravity);
  const double alpha = hinge_angular_acceleration(m, b, gravity), w2 = b.angular_velocity * b.angular_velocity;
  // A_G = alpha z x r - omega^2 r
  const Vec2d a{-alpha * r[1] - w2 * r[0], alpha * r[0] - w2 * r[1]};
  return {m.mass * a[0] - f[0], m.mass * a[1] - f[1]};
}

}  // namespace flotsam
