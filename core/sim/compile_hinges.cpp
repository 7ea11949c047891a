#include "sim/compile_hinges.hpp"

#include <algorithm>

#include "bodies/body_motion.hpp"

namespace flotsam {

void compile_hinges(const Scene& scene, Model& m, State& s) {
  for (const HingeSpec& spec : scene.hinges) {
    // scene/validate.cpp checked: a 2D case, the body exists and is free, one hinge per body
    const auto it = std::find_if(m.bodies.begin(), m.bodies.end(), [&](const BodyModel& b) { return b.name == spec.body; });
    BodyState& b = s.bodies[static_cast<std::size_t>(it - m.bodies.begin())];
    HingeModel hinge;
    hinge.point = xy(spec.point);
    hinge.arm = rotate({b.position[0] - hinge.point[0], b.position[1] - hinge.point[1]}, -b.angle);
    // Parallel-axis theorem: I_P = I_G + m |G - P|^2
    hinge.inertia = it->inertia + it->mass * (hinge.arm[0] * hinge.arm[0] + hinge.arm[1] * hinge.arm[1]);
    it->hinge = hinge;
    place_on_hinge(hinge, b);
    m.hinges = true;
  }
  if (m.hinges) place_body_particles(m.bodies, s.bodies, s.particles);
}

}  // namespace flotsam
