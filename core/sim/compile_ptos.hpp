// compile() for [[pto]] (bodies/power_take_off_law.hpp): each PTO onto its
// body's model, its coordinate at t = 0 as the spring's rest, its window.
#pragma once

#include "scene/scene.hpp"
#include "sim/model.hpp"
#include "sim/state.hpp"

namespace flotsam {

// After compile_bodies (m.bodies and s.bodies at t = 0). The window is the
// PTO's `window`, or the second half of the run [end_time / 2, end_time].
// Sets m.ptos when there is one.
void compile_ptos(const Scene& scene, Model& m, const State& s);

}  // namespace flotsam
