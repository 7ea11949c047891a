#include <algorithm>
#include <numeric>

#include "bodies/body_motion.hpp"
#include "bodies/orientation_3d.hpp"
#include "bodies/power_take_off.hpp"
#include "sim/simulation.hpp"
#include "sph/tait_eos.hpp"

namespace flotsam {

namespace {

// A 3D body's frame: position, orientation (quaternion and angles), velocities, loads.
BodyFrame body_frame_3d(const std::string& name, const BodyState3D& b) {
  BodyFrame f;
  f.name = name;
  f.x = b.position[0];
  f.y = b.position[1];
  f.z = b.position[2];
  f.qw = b.orientation[0];
  f.qx = b.orientation[1];
  f.qy = b.orientation[2];
  f.qz = b.orientation[3];
  const RollPitchYaw angles =
      roll_pitch_yaw_from_quaternion(Eigen::Quaterniond(f.qw, f.qx, f.qy, f.qz).normalized());
  f.roll = angles.roll;
  f.pitch = angles.pitch;
  f.yaw = angles.yaw;
  f.vx = b.velocity[0];
  f.vy = b.velocity[1];
  f.vz = b.velocity[2];
  f.wx = b.angular_velocity[0];
  f.wy = b.angular_velocity[1];
  f.wz = b.angular_velocity[2];
  f.fx = b.fluid_force[0];
  f.fy = b.fluid_force[1];
  f.fz = b.fluid_force[2];
  f.tx = b.fluid_torque[0];
  f.ty = b.fluid_torque[1];
  f.tz = b.fluid_torque[2];
  f.mooring_fx = b.mooring_force[0];
  f.mooring_fy = b.mooring_force[1];
  f.mooring_fz = b.mooring_force[2];
  return f;
}

}  // namespace

Snapshot make_snapshot(const Model& model, const State& s) {
  // Pressure from the current density (the stored one is from the last interaction).
  const TaitEos eos{model.fluid.rest_density, model.fluid.eos_stiffness, model.fluid.eos_gamma,
                   model.fluid.background_pressure};
  const ParticleArrays& p = s.particles;
  const std::size_t n = p.size();
  std::vector<std::size_t> by_id(n);
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });

  Snapshot snap;
  snap.time = s.time;
  snap.step = s.step;
  snap.dt = s.dt;
  snap.dimension = p.dimension;
  const bool three_d = p.dimension == 3;
  for (auto* v : {&snap.x, &snap.y, &snap.vx, &snap.vy, &snap.pressure, &snap.density}) v->resize(n);
  if (three_d) {
    snap.z.resize(n);
    snap.vz.resize(n);
  }
  snap.kind.resize(n);
  snap.id.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = by_id[k];
    snap.x[k] = static_cast<float>(p.x[i]);
    snap.y[k] = static_cast<float>(p.y[i]);
    snap.vx[k] = static_cast<float>(p.vx[i]);
    snap.vy[k] = static_cast<float>(p.vy[i]);
    if (three_d) {
      snap.z[k] = static_cast<float>(p.z[i]);
      snap.vz[k] = static_cast<float>(p.vz[i]);
    }
    // Body particles: the pressure extrapolated for the last interaction (Adami 2012).
    snap.pressure[k] = static_cast<float>(p.kind[i] == ParticleKind::body ? p.pressure[i] : eos.pressure(p.density[i]));
    snap.density[k] = static_cast<float>(p.density[i]);
    snap.kind[k] = static_cast<std::uint8_t>(p.kind[i]);
    snap.id[k] = p.id[i];
  }
  // Bodies.
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const BodyState& st = s.bodies[b];
    if (three_d) {
      snap.bodies.push_back(body_frame_3d(model.bodies[b].name, st.three_d));
      continue;
    }
    snap.bodies.push_back({model.bodies[b].name, st.position[0], st.position[1], st.angle, st.velocity[0],
                           st.velocity[1], st.angular_velocity, st.fluid_force[0], st.fluid_force[1],
                           st.fluid_torque, st.mooring_force[0], st.mooring_force[1]});
  }
  // PTOs: load and power with the bodies where they are now, the window's energy so far.
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!model.bodies[b].pto) continue;
    const PtoModel& pto = *model.bodies[b].pto;
    const PtoReading r = pto_reading(pto, s.bodies[b], p.dimension);
    BodyFrame& f = snap.bodies[b];
    f.has_pto = true;
    f.pto_force = r.force;
    f.pto_power = r.power;
    f.pto_energy = s.bodies[b].pto_window_energy;
    f.pto_mean_power = pto_mean_power(pto, s.bodies[b], s.time);
    f.pto_window_from = pto.window_from;
    f.pto_window_to = pto.window_to;
  }
  // Hinges: the pin's reaction from the bodies' last loads.
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    if (!model.bodies[b].hinge) continue;
    const Vec2d r = hinge_reaction(model.bodies[b], s.bodies[b], model.body_constants.gravity);
    BodyFrame& f = snap.bodies[b];
    f.has_hinge = true;
    f.hinge_fx = r[0];
    f.hinge_fy = r[1];
  }
  // Mooring lines: tension and extension with the bodies where they are now.
  for (const MooringModel& line : model.moorings) {
    const MooringReading r = mooring_reading(line, s.bodies[line.body], p.dimension);
    snap.moorings.push_back({line.body, r.tension, r.extension});
  }
  return snap;
}

}  // namespace flotsam
