// compile() for [[hinge]] (bodies/hinge_joint.hpp): each hinge onto its
// body's model, with the body's arm from the hinge and its inertia about it.
#pragma once

#include "scene/scene.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace flotsam {

// After compile_bodies (m.bodies and s.bodies at t = 0): the arm a = R(-theta0)
// (G0 - P), I_P = I_G + m |a|^2, and the body's initial velocity omega z x r
// (its particles' with it). Sets m.hinges when there is one.
void compile_hinges(const Scene& scene, Model& m, State& s);

}  // namespace flotsam
