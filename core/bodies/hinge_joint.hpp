// A hinge (design.md issue 20, docs/bodies.md "Hinges"): a 2D body pinned to
// the fixed frame at a point P, so that it only turns about P. One degree of
// freedom, the body's angle theta; the centre of mass G follows rigidly,
//   G = P + R(theta) a,   V_G = omega z x r,   A_G = alpha z x r - omega^2 r,
// r = G - P (a: r in the body frame, at angle 0). The equation of motion is
// Euler's about the fixed point (e.g. Meriam & Kraige, "Engineering
// Mechanics: Dynamics", fixed-axis rotation, sum M_O = I_O alpha),
//   I_P alpha = M_P = M_G + r x F,
// with F the body's external force (fluid, moorings, contact, gravity m g),
// M_G their torque about G plus a rotational PTO's torque, and
// I_P = I_G + m |r|^2 (the parallel-axis theorem). The pin's reaction on the
// body is what Newton's second law leaves over,
//   R = m A_G - F.
// Per metre of width (N/m, N, kg/m, kg m^2/m).
#pragma once

#include "bodies/body_shape.hpp"

namespace flotsam {

struct BodyModel;
struct BodyState;

// A hinge as compiled (BodyModel::hinge).
struct HingeModel {
  Vec2d point{0.0, 0.0};  // P, world frame, m
  Vec2d arm{0.0, 0.0};    // a: G - P in the body frame, m
  double inertia = 0.0;   // I_P = I_G + m |a|^2, kg m^2 per metre
};

// r = G - P, world frame, at the body's angle.
Vec2d hinge_arm(const HingeModel& hinge, const BodyState& body);

// Puts the centre of mass where the hinge holds it at the body's angle, and
// its velocity omega z x r.
void place_on_hinge(const HingeModel& hinge, BodyState& body);

// alpha = M_P / I_P from the body's last loads (fluid, moorings, contact, its
// PTO when on "rotation") and gravity (m/s^2).
double hinge_angular_acceleration(const BodyModel& model, const BodyState& body, Vec2d gravity);

// The pin's force on the body, R = m A_G - F (N/m), from the body's last loads.
Vec2d hinge_reaction(const BodyModel& model, const BodyState& body, Vec2d gravity);

}  // namespace flotsam
