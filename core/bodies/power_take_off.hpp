// The power take-off stage (power_take_off_law.hpp): each body's PTO load on
// its degree of freedom from the body's state, and the work it absorbs over
// a step. 2D and 3D from one source; bodies without a PTO are not touched.
#pragma once

#include <vector>

#include "bodies/rigid_body.hpp"

namespace flotsam {

// A PTO's coordinate, rate, load and absorbed power with its body where
// `body` has it (dimension 2 or 3): F = pto_force(...), P = -F v.
struct PtoReading {
  double displacement = 0.0;  // q - q0, m or rad
  double rate = 0.0;          // v, m/s or rad/s
  double force = 0.0;         // F, N or N m (2D: per metre of width)
  double power = 0.0;         // P = -F v, W (2D: W/m)
};
PtoReading pto_reading(const PtoModel& pto, const BodyState& body, int dimension);

// Sets BodyState::pto_force of every body with a PTO from its state now (the
// body stage's loads, with the fluid's and the moorings'; acceleration() in
// body_motion.cpp and 3D adds it on the PTO's dof).
void gather_pto_loads(const std::vector<BodyModel>& models, int dimension, std::vector<BodyState>& bodies);

// After a step from `time` over dt (the body integrator has moved every body
// from its start_* state with the load BodyState::pto_force): the work the PTO
// took out, W = -F dt (v_start + v) / 2 (the step's displacement, as the
// integrator's r^{n+1} = r^n + dt (v^n + v^{n+1}) / 2), added to pto_energy,
// and its part inside the window [t0, t1] (by the share of the step that
// falls in it) to pto_window_energy.
void add_pto_work(const std::vector<BodyModel>& models, int dimension, double time, double dt,
                  std::vector<BodyState>& bodies);

// The PTO's mean power over its window as far as the run has gone (time t):
// pto_window_energy / (min(t, t1) - t0); 0 before t0.
double pto_mean_power(const PtoModel& pto, const BodyState& body, double time);

}  // namespace flotsam
