// A power take-off's law (design.md issue 20, docs/wave-energy.md), in 2D and
// 3D alike: a linear damper, a linear spring and a Coulomb friction on one
// degree of freedom q of a body, relative to the fixed frame,
//   F = -c v - k (q - q0) - f_c tanh(v / v_f),   v = dq/dt,
// the generalised force on q (a force along an axis, or a torque about one).
// The friction's sign function is smoothed by tanh over the speed v_f (the
// regularised Coulomb law of Andersson, Soederberg & Bjoerklund 2007,
// "Friction models for sliding dry, boundary and fluid lubricated contacts",
// Tribology International 40, 580-587, eq. 3): continuous in v, so a step
// stays deterministic and the explicit body integrator does not chatter
// about v = 0 (for |v| >> v_f it is f_c sign(v)).
// The PTO absorbs the power P = -F v (positive for the damper and the
// friction; the spring's part averages to 0 over a cycle).
#pragma once

#include <array>
#include <cmath>

namespace flotsam {

struct PtoLaw {
  double damping = 0.0;              // c: N s/m or N m s/rad (2D: per metre of width)
  double stiffness = 0.0;            // k: N/m or N m/rad (2D: per metre of width)
  double friction = 0.0;             // f_c: N or N m (2D: per metre of width)
  double friction_velocity = 1.0e-3; // v_f: m/s or rad/s
};

// F at displacement q - q0 and rate v (units of the law).
inline double pto_force(const PtoLaw& law, double displacement, double rate) {
  double f = -law.damping * rate - law.stiffness * displacement;
  if (law.friction > 0.0) f -= law.friction * std::tanh(rate / law.friction_velocity);
  return f;
}

// A body's PTO as compiled (BodyModel::pto). The coordinate q of `dof`:
// 2D 0 x, 1 y (the centre of mass, m), 2 rotation (the angle, rad); 3D 0-2
// x, y, z (the centre of mass, m), 3-5 roll, pitch, yaw (the turn about the
// world x, y or z axis since t = 0, rad: the twist of q q0* about it).
struct PtoModel : PtoLaw {
  int dof = 1;
  double rest = 0.0;                                    // q0 of a translation, m (2D rotation: the angle at t = 0, rad)
  std::array<double, 4> rest_orientation{1.0, 0.0, 0.0, 0.0};  // 3D: the orientation q0 at t = 0 (w, x, y, z)
  double window_from = 0.0, window_to = 0.0;            // [t0, t1] of the mean power and energy, s
};

}  // namespace flotsam
