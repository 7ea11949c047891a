// Shared by the stress tests: small scenes built in code, a bounded run loop
// that tells a clean end (ok, or diverged with a reason) from a hang, and the
// checks every stressed run must pass (finite, nothing through a wall).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "sim/simulation.hpp"

namespace flotsam::stress {

// How a run ended.
struct RunEnd {
  bool diverged = false;
  std::string reason;      // StepResult::reason when diverged
  bool hung = false;       // the step cap came before the end time
  std::int64_t steps = 0;
  double time = 0.0;       // s
};

// Step to `end_time`, at most `max_steps` steps; `each_step` (if set) sees the
// state after every good step.
RunEnd run_until(Compiled& c, double end_time, std::int64_t max_steps,
                 const std::function<void(const Compiled&)>& each_step = {});

// A clean end: it finished, or it diverged with a reason that names the
// particle and where it was ("particle N at (x, y) m, t = ... s: what").
void expect_clean_end(const RunEnd& e, const std::string& what);

// Every value finite; no fluid behind a wall's first particle layer (the
// divergence bound); every body particle inside the walls to within `tol` m.
void expect_contained(const Compiled& c, double tol, const std::string& what);

// Still water `depth` deep in a tank `width` wide (and `height` high) at `dx`.
Scene still_water(double dx, double width, double height, double depth);

// A dam break: a `column` (width, height) of water at the left wall of a tank
// `size` wide and high, nothing else.
Scene dam_break(double dx, Vec2d size, Vec2d column);

// A cylinder of `diameter` and `density`, free, centred at `centre`.
BodySpec cylinder(const std::string& name, double diameter, double density, Vec2d centre);

// Total energy of the water and the tank walls, J per metre of width: the
// fluid's kinetic + gravitational (above y = 0) + elastic energy (the Tait
// fluid's compression work from rest density, e(rho) = integral of p / rho^2
// drho, Monaghan 1992 eq. 3.9), and the elastic energy of the wall particles.
// Walls are dynamic boundary particles: their densities follow the continuity
// equation over the same pairs, so the work the walls' pressure does on the
// fluid, -sum m^2 (p_w / rho_w^2) v_f . grad W_fw, is what their elastic energy
// loses; without it the fluid alone may gain what the walls give up.
// (The walls' density is kept at or above rest density, which can only take
// elastic energy away.) Body particles are not counted.
double tank_energy(const Model& m, const State& s);

// Bits of a seed (mt19937: the same numbers on every standard library) as a
// uniform number in [lo, hi).
double uniform(std::uint32_t bits, double lo, double hi);

}  // namespace flotsam::stress
