// Hand-written comparison of every Scene field.
#include "scene_compare.hpp"

namespace flotsam::test {
namespace {

// Collects the names of differing fields.
struct Diff {
  std::vector<std::string> out;
  template <class T>
  void field(const std::string& name, const T& a, const T& b) {
    if (!(a == b)) out.push_back(name);
  }
  template <class T, class F>
  void list(const std::string& name, const std::vector<T>& a, const std::vector<T>& b, F each) {
    if (a.size() != b.size()) {
      out.push_back(name + ".size");
      return;
    }
    for (std::size_t i = 0; i < a.size(); ++i) each(name + "[" + std::to_string(i) + "]", a[i], b[i]);
  }
};

}  // namespace

std::vector<std::string> scene_differences(const Scene& a, const Scene& b) {
  Diff d;
  d.field("case.name", a.case_settings.name, b.case_settings.name);
  d.field("case.end_time", a.case_settings.end_time, b.case_settings.end_time);
  d.field("case.output_interval", a.case_settings.output_interval, b.case_settings.output_interval);
  d.field("case.dimension", a.case_settings.dimension, b.case_settings.dimension);

  const FluidSettings& fa = a.fluid;
  const FluidSettings& fb = b.fluid;
  d.field("fluid.spacing", fa.spacing, fb.spacing);
  d.field("fluid.density", fa.density, fb.density);
  d.field("fluid.gravity", fa.gravity, fb.gravity);
  d.field("fluid.kernel", fa.kernel, fb.kernel);
  d.field("fluid.lattice", fa.lattice, fb.lattice);
  d.field("fluid.shifting.model", fa.shifting.model, fb.shifting.model);
  d.field("fluid.shifting.coefficient", fa.shifting.coefficient, fb.shifting.coefficient);
  d.field("fluid.smoothing", fa.smoothing, fb.smoothing);
  d.field("fluid.sound_speed", fa.sound_speed, fb.sound_speed);
  d.field("fluid.background_pressure", fa.background_pressure, fb.background_pressure);
  d.field("fluid.scheme", fa.scheme, fb.scheme);
  d.field("fluid.viscosity.model", fa.viscosity.model, fb.viscosity.model);
  d.field("fluid.viscosity.alpha", fa.viscosity.alpha, fb.viscosity.alpha);
  d.field("fluid.viscosity.nu", fa.viscosity.nu, fb.viscosity.nu);
  d.field("fluid.density_diffusion.model", fa.density_diffusion.model, fb.density_diffusion.model);
  d.field("fluid.density_diffusion.delta", fa.density_diffusion.delta, fb.density_diffusion.delta);
  d.field("fluid.walls", fa.walls, fb.walls);
  d.field("fluid.integrator", fa.integrator, fb.integrator);
  d.field("fluid.verlet_euler_interval", fa.verlet_euler_interval, fb.verlet_euler_interval);
  d.field("fluid.cfl", fa.cfl, fb.cfl);

  d.field("tank.size", a.tank.size, b.tank.size);
  d.field("tank.water_depth", a.tank.water_depth, b.tank.water_depth);
  d.field("tank.periodic", a.tank.periodic, b.tank.periodic);

  d.list("water", a.water, b.water, [&](const std::string& n, const WaterBlock& x, const WaterBlock& y) {
    d.field(n + ".min", x.min, y.min);
    d.field(n + ".max", x.max, y.max);
    d.field(n + ".velocity", x.velocity, y.velocity);
  });

  d.field("initial_flow.type", a.initial_flow.type, b.initial_flow.type);
  d.field("initial_flow.speed", a.initial_flow.speed, b.initial_flow.speed);

  d.list("bodies", a.bodies, b.bodies, [&](const std::string& n, const BodySpec& x, const BodySpec& y) {
    d.field(n + ".name", x.name, y.name);
    d.field(n + ".shape.type", x.shape.type, y.shape.type);
    d.field(n + ".shape.diameter", x.shape.diameter, y.shape.diameter);
    d.field(n + ".shape.deadrise_deg", x.shape.deadrise_deg, y.shape.deadrise_deg);
    d.field(n + ".shape.breadth", x.shape.breadth, y.shape.breadth);
    d.field(n + ".shape.height", x.shape.height, y.shape.height);
    d.field(n + ".shape.size", x.shape.size, y.shape.size);
    d.field(n + ".shape.points", x.shape.points, y.shape.points);
    d.field(n + ".shape.length", x.shape.length, y.shape.length);
    d.field(n + ".shape.axis", x.shape.axis, y.shape.axis);
    d.field(n + ".shape.file", x.shape.file, y.shape.file);
    d.field(n + ".orientation", x.orientation, y.orientation);
    d.field(n + ".angular_velocity_3d", x.angular_velocity_3d, y.angular_velocity_3d);
    d.field(n + ".dofs_3d", x.dofs_3d, y.dofs_3d);
    d.field(n + ".prescribed.amplitude", x.prescribed.amplitude, y.prescribed.amplitude);
    d.field(n + ".position", x.position, y.position);
    d.field(n + ".angle_deg", x.angle_deg, y.angle_deg);
    d.field(n + ".density", x.density, y.density);
    d.field(n + ".mass", x.mass, y.mass);
    d.field(n + ".motion", x.motion, y.motion);
    d.field(n + ".velocity", x.velocity, y.velocity);
    d.field(n + ".angular_velocity", x.angular_velocity, y.angular_velocity);
    d.field(n + ".dofs", x.dofs, y.dofs);
    d.field(n + ".centre_of_mass", x.centre_of_mass, y.centre_of_mass);
    d.field(n + ".moment_of_inertia", x.moment_of_inertia, y.moment_of_inertia);
    d.field(n + ".outline_pressure", x.outline_pressure, y.outline_pressure);
  });

  d.list("moorings", a.moorings, b.moorings, [&](const std::string& n, const MooringSpec& x, const MooringSpec& y) {
    d.field(n + ".body", x.body, y.body);
    d.field(n + ".anchor", x.anchor, y.anchor);
    d.field(n + ".attachment", x.attachment, y.attachment);
    d.field(n + ".slack", x.slack, y.slack);
    d.field(n + ".stiffness", x.stiffness, y.stiffness);
    d.field(n + ".damping", x.damping, y.damping);
  });

  d.list("ptos", a.ptos, b.ptos, [&](const std::string& n, const PtoSpec& x, const PtoSpec& y) {
    d.field(n + ".body", x.body, y.body);
    d.field(n + ".dof", x.dof, y.dof);
    d.field(n + ".dof_3d", x.dof_3d, y.dof_3d);
    d.field(n + ".damping", x.damping, y.damping);
    d.field(n + ".stiffness", x.stiffness, y.stiffness);
    d.field(n + ".friction", x.friction, y.friction);
    d.field(n + ".friction_velocity", x.friction_velocity, y.friction_velocity);
    d.field(n + ".window", x.window, y.window);
  });

  d.list("hinges", a.hinges, b.hinges, [&](const std::string& n, const HingeSpec& x, const HingeSpec& y) {
    d.field(n + ".body", x.body, y.body);
    d.field(n + ".point", x.point, y.point);
    d.field(n + ".to", x.to, y.to);
  });

  d.list("paddles", a.paddles, b.paddles, [&](const std::string& n, const PaddleSpec& x, const PaddleSpec& y) {
    d.field(n + ".type", x.type, y.type);
    d.field(n + ".x", x.x, y.x);
    d.field(n + ".wave_height", x.wave_height, y.wave_height);
    d.field(n + ".period", x.period, y.period);
    d.field(n + ".ramp", x.ramp, y.ramp);
    d.field(n + ".hinge_y", x.hinge_y, y.hinge_y);
    d.field(n + ".second_order", x.second_order, y.second_order);
    d.field(n + ".waves.spectrum", x.waves.spectrum, y.waves.spectrum);
    d.field(n + ".waves.hs", x.waves.hs, y.waves.hs);
    d.field(n + ".waves.tp", x.waves.tp, y.waves.tp);
    d.field(n + ".waves.gamma", x.waves.gamma, y.waves.gamma);
    d.field(n + ".waves.seed", x.waves.seed, y.waves.seed);
    d.field(n + ".waves.focused", x.waves.focused, y.waves.focused);
    d.field(n + ".waves.amplitude", x.waves.amplitude, y.waves.amplitude);
    d.field(n + ".waves.focus_x", x.waves.focus_x, y.waves.focus_x);
    d.field(n + ".waves.focus_time", x.waves.focus_time, y.waves.focus_time);
    d.field(n + ".waves.components", x.waves.components, y.waves.components);
    d.field(n + ".absorption", x.absorption, y.absorption);
  });

  d.list("damping_zones", a.damping_zones, b.damping_zones,
         [&](const std::string& n, const DampingZoneSpec& x, const DampingZoneSpec& y) {
           d.field(n + ".x", x.x, y.x);
           d.field(n + ".strength", x.strength, y.strength);
         });

  d.field("reference.present", a.reference.has_value(), b.reference.has_value());
  if (a.reference && b.reference) d.field("reference.kind", a.reference->kind, b.reference->kind);
  d.field("beach.present", a.beach.has_value(), b.beach.has_value());
  if (a.beach && b.beach) {
    d.field("beach.toe_x", a.beach->toe_x, b.beach->toe_x);
    d.field("beach.slope", a.beach->slope, b.beach->slope);
  }

  d.list("gauges", a.gauges, b.gauges, [&](const std::string& n, const GaugeSpec& x, const GaugeSpec& y) {
    d.field(n + ".name", x.name, y.name);
    d.field(n + ".x", x.x, y.x);
    d.field(n + ".y", x.y, y.y);
  });
  d.list("probes", a.probes, b.probes, [&](const std::string& n, const ProbeSpec& x, const ProbeSpec& y) {
    d.field(n + ".name", x.name, y.name);
    d.field(n + ".position", x.position, y.position);
    d.field(n + ".on", static_cast<int>(x.on), static_cast<int>(y.on));
    d.field(n + ".diameter", x.diameter, y.diameter);
  });
  return d.out;
}

::testing::AssertionResult same_scene(const Scene& a, const Scene& b) {
  const std::vector<std::string> diffs = scene_differences(a, b);
  if (diffs.empty()) return ::testing::AssertionSuccess();
  std::string list;
  for (const std::string& s : diffs) list += " " + s;
  return ::testing::AssertionFailure() << "scenes differ in:" << list;
}

}  // namespace flotsam::test
