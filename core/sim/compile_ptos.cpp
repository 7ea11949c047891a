#include "sim/compile_ptos.hpp"

#include <algorithm>

namespace flotsam {

void compile_ptos(const Scene& scene, Model& m, const State& s) {
  for (const PtoSpec& spec : scene.ptos) {
    // scene/validate.cpp checked that the body exists, is free and has the dof free
    const auto it = std::find_if(m.bodies.begin(), m.bodies.end(), [&](const BodyModel& b) { return b.name == spec.body; });
    const std::size_t i = static_cast<std::size_t>(it - m.bodies.begin());
    PtoModel pto;
    pto.damping = spec.damping;
    pto.stiffness = spec.stiffness;
    pto.friction = spec.friction;
    pto.friction_velocity = spec.friction_velocity;
    const BodyState& b = s.bodies[i];
    if (m.dimension == 3) {
      pto.dof = static_cast<int>(spec.dof_3d);
      if (pto.dof < 3) pto.rest = b.three_d.position[static_cast<std::size_t>(pto.dof)];
      pto.rest_orientation = b.three_d.orientation;
    } else {
      pto.dof = static_cast<int>(spec.dof);
      pto.rest = pto.dof < 2 ? b.position[static_cast<std::size_t>(pto.dof)] : b.angle;
    }
    const Vec2d window = spec.window ? *spec.window : Vec2d{0.5 * scene.case_settings.end_time, scene.case_settings.end_time};
    pto.window_from = window[0];
    pto.window_to = window[1];
    it->pto = pto;
    m.ptos = true;
  }
}

}  // namespace flotsam
