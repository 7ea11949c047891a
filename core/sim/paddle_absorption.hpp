// Active absorption at piston paddles (`absorption = true`; the law:
// waves/schaffer_klopman_2000_absorption.hpp). Each step, before the fluid
// forces, the elevation eta_m is measured in a thin column of water just in
// front of the paddle's face (a smooth weighted sum of the fluid particles'
// rest volumes over the column, per metre of tank width), the paddle's own
// linear wave and evanescent modes there are taken off, and the remainder,
// the wave coming back, sets the
// paddle's correction velocity for the step (State::paddles[i].absorber).
#pragma once

#include "scene/scene.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace flotsam {

// The absorbers of the scene's paddles with `absorption = true` (m.absorbers)
// and the still-water level in their columns from the particles at t = 0.
// Call after the bodies are compiled and the densities set.
void compile_absorbers(const Scene& scene, Model& m, const State& s);

// The water depth (m) in the column centred at x of half width w: sum over
// the fluid of (m / rho0) phi(x_i - x) / width, phi(u) = (1 + cos(pi u / w)) / (2 w)
// for |u| < w (its integral is 1), width the tank's across (1 in 2D).
double column_depth(const Model& m, const State& s, double x, double half_width, double width);

// Stage absorption: update each absorbing paddle's correction at s.time.
void absorb_waves(const Model& m, State& s);

}  // namespace flotsam
