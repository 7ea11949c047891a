// The body stage in 3D (body_motion.hpp): loads from the body particles'
// accelerations (Monaghan, Kos & Issa 2003; Canelas et al. 2015), contact
// springs as in 2D, mooring lines by the 2D law (mooring_line.hpp), the
// motion by rigid_motion_3d's steps, and the particles placed rigidly. World frame, z up; torques about the centre of mass.
#include <algorithm>
#include <cmath>

#include "bodies/body_motion.hpp"
#include "bodies/orientation_3d.hpp"

namespace flotsam {

namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

Vector3d eigen(const Vec3d& v) { return {v[0], v[1], v[2]}; }
Vec3d plain(const Vector3d& v) { return {v[0], v[1], v[2]}; }
Quaterniond quaternion(const std::array<double, 4>& q) { return Quaterniond(q[0], q[1], q[2], q[3]); }
std::array<double, 4> plain(const Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Whole-body loads (gravity apart): fluid + moorings + contact, and the
// PTO's load on its dof (power_take_off.hpp; bodies without one keep their bits).
RigidLoads3D loads(const BodyModel& m, const BodyState& s) {
  const BodyState3D& b = s.three_d;
  RigidLoads3D l;
  l.force = eigen(b.fluid_force) + eigen(b.mooring_force) + eigen(b.contact_force);
  l.torque = eigen(b.fluid_torque) + eigen(b.mooring_torque) + eigen(b.contact_torque);
  if (m.pto && m.pto->dof < 3) l.force[m.pto->dof] += s.pto_force;
  else if (m.pto) l.torque[m.pto->dof - 3] += s.pto_force;
  return l;
}

// Prescribed constant motion over dt from `from`: X = X0 + V dt, q = exp(omega dt) q0
// (both velocities constant, omega in the world frame).
void move_at_constant_velocity(const RigidState3D& from, double dt, RigidState3D& to) {
  to = from;
  to.position = from.position + dt * from.velocity;
  to.orientation = turn_in_world(from.orientation, dt * from.angular_velocity);
}

void save_start(BodyState3D& b) {
  b.start_position = b.position;
  b.start_orientation = b.orientation;
  b.start_velocity = b.velocity;
  b.start_angular_velocity = b.angular_velocity;
}

}  // namespace

RigidState3D rigid_state(const BodyState3D& b) {
  RigidState3D r;
  r.position = eigen(b.position);
  r.orientation = quaternion(b.orientation);
  r.velocity = eigen(b.velocity);
  r.angular_velocity = eigen(b.angular_velocity);
  return r;
}

RigidState3D rigid_start_state(const BodyState3D& b) {
  RigidState3D r;
  r.position = eigen(b.start_position);
  r.orientation = quaternion(b.start_orientation);
  r.velocity = eigen(b.start_velocity);
  r.angular_velocity = eigen(b.start_angular_velocity);
  return r;
}

void set_rigid_state(const RigidState3D& r, BodyState3D& b) {
  b.position = plain(r.position);
  b.orientation = plain(r.orientation);
  b.velocity = plain(r.velocity);
  b.angular_velocity = plain(r.angular_velocity);
}

namespace {

// The attachment's world arm from the centre of mass, r = q a q*.
Vector3d mooring_arm(const MooringModel& line, const BodyState3D& b) {
  return quaternion(b.orientation) * eigen(line.attachment);
}

}  // namespace

MooringPull<3> mooring_pull_3d(const MooringModel& line, const BodyState3D& b) {
  const Vector3d arm = mooring_arm(line, b);
  const Vector3d point = eigen(b.position) + arm;
  const Vector3d v = eigen(b.velocity) + eigen(b.angular_velocity).cross(arm);
  return mooring_pull<3>(line, line.anchor, plain(point), plain(v));
}

void mooring_load_3d(const MooringModel& line, const BodyState3D& b, Vec3d& force, Vec3d& torque) {
  const MooringPull<3> pull = mooring_pull_3d(line, b);
  force = pull.force;
  torque = plain(mooring_arm(line, b).cross(eigen(force)));
}

void gather_body_loads_3d(const std::vector<BodyModel>& models, const std::vector<MooringModel>& moorings,
                          const BodyConstants& k, const ParticleArrays& p, const FluidRates& rates,
                          const NeighbourGrid& grid, bool contact, std::vector<BodyState>& bodies) {
  for (BodyState& s : bodies) {
    BodyState3D& b = s.three_d;
    b.fluid_force = b.fluid_torque = b.mooring_force = b.mooring_torque = b.contact_force = b.contact_torque =
        Vec3d{0.0, 0.0, 0.0};
  }
  // Contact range: two spacings, within a cell (as in 2D: gather_body_loads).
  const double range = std::min({2.0 * static_cast<double>(k.spacing), static_cast<double>(grid.cell_size[0]),
                                 static_cast<double>(grid.cell_size[1]), static_cast<double>(grid.cell_size[2])});
  const double range2 = range * range;
  const double mp = static_cast<double>(k.particle_mass);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::body) continue;
    const std::size_t bi = body_of_particle(models, p.id[i]);
    BodyState3D& b = bodies[bi].three_d;
    const BodyModel& m = models[bi];
    // Lever arm from the body's own placement, r = q r_b q* (robust to periodic wrapping)
    const Vector3d arm = quaternion(b.orientation) * eigen(m.three_d.offsets[p.id[i] - m.first_id]);
    // The fluid's force on the particle, m a (a from the interaction, fluid neighbours only); torque r x f.
    const Vector3d f{mp * rates.ax[i], mp * rates.ay[i], mp * rates.az[i]};
    const Vector3d t = arm.cross(f);
    for (int d = 0; d < 3; ++d) {
      b.fluid_force[d] += f[d];
      b.fluid_torque[d] += t[d];
    }
    if (!contact) continue;
    // Contact: the 2D penalty spring K (range - r), damped, against wall
    // particles and other bodies' particles closer than the range.
    const ContactSpring spring = contact_spring(m.mass, m.three_d.offsets.size(), k);
    Vector3d c = Vector3d::Zero();
    for_each_neighbour_run<3>(grid, grid.cell_of[i], [&](std::uint32_t s, std::uint32_t e, Real sx, Real sy, Real sz) {
      for (std::uint32_t j = s; j < e; ++j) {
        if (p.kind[j] == ParticleKind::fluid) continue;
        if (p.kind[j] == ParticleKind::body && body_of_particle(models, p.id[j]) == bi) continue;
        const double rx = p.x[i] - (p.x[j] + sx), ry = p.y[i] - (p.y[j] + sy), rz = p.z[i] - (p.z[j] + sz);
        const double r2 = rx * rx + ry * ry + rz * rz;
        if (r2 >= range2 || r2 <= 0) continue;
        const double r = std::sqrt(r2);
        const Vector3d n{rx / r, ry / r, rz / r};
        const double closing = (p.vx[i] - p.vx[j]) * n[0] + (p.vy[i] - p.vy[j]) * n[1] + (p.vz[i] - p.vz[j]) * n[2];
        c += std::max(0.0, spring.stiffness * (range - r) - spring.damping * closing) * n;
      }
    });
    const Vector3d ct = arm.cross(c);
    for (int d = 0; d < 3; ++d) {
      b.contact_force[d] += c[d];
      b.contact_torque[d] += ct[d];
    }
  }
  // Moorings: each line's pull and its torque about the centre of mass, summed per body.
  for (const MooringModel& line : moorings) {
    Vec3d f, t;
    BodyState3D& b = bodies[line.body].three_d;
    mooring_load_3d(line, b, f, t);
    for (int d = 0; d < 3; ++d) {
      b.mooring_force[d] += f[d];
      b.mooring_torque[d] += t[d];
    }
  }
}

void body_predictor_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                       const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  const Vector3d g = eigen(k.gravity_3d);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyState3D& b = bodies[i].three_d;
    save_start(b);
    if (models[i].motion == MotionType::fixed) continue;
    if (follow_paddle_law_3d(models[i], paddles, time + 0.5 * dt, b)) continue;
    RigidState3D state = rigid_state(b), start;
    // To n + 1/2: constant motion, or rigid_predictor_3d with the loads at n
    if (models[i].motion == MotionType::prescribed) move_at_constant_velocity(rigid_start_state(b), 0.5 * dt, state);
    else rigid_predictor_3d(models[i].three_d.rigid, loads(models[i], bodies[i]), g, dt, state, start);
    set_rigid_state(state, b);
  }
}

void body_corrector_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                       const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  const Vector3d g = eigen(k.gravity_3d);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyState3D& b = bodies[i].three_d;
    if (models[i].motion == MotionType::fixed) continue;
    if (follow_paddle_law_3d(models[i], paddles, time + dt, b)) continue;
    const RigidState3D start = rigid_start_state(b);
    RigidState3D state = rigid_state(b);
    // From n to n + 1: constant motion, or rigid_corrector_3d with the loads at n + 1/2
    if (models[i].motion == MotionType::prescribed) move_at_constant_velocity(start, dt, state);
    else rigid_corrector_3d(models[i].three_d.rigid, loads(models[i], bodies[i]), g, dt, start, state);
    set_rigid_state(state, b);
  }
}

void body_explicit_step_3d(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                           const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  const Vector3d g = eigen(k.gravity_3d);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyState3D& b = bodies[i].three_d;
    save_start(b);
    if (models[i].motion == MotionType::fixed) continue;
    if (follow_paddle_law_3d(models[i], paddles, time + dt, b)) continue;
    RigidState3D state = rigid_state(b);
    if (models[i].motion == MotionType::prescribed) move_at_constant_velocity(rigid_start_state(b), dt, state);
    else rigid_explicit_step_3d(models[i].three_d.rigid, loads(models[i], bodies[i]), g, dt, state);
    set_rigid_state(state, b);
  }
}

void place_body_particles_3d(const std::vector<BodyModel>& models, const std::vector<BodyState>& bodies,
                             ParticleArrays& p) {
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] != ParticleKind::body) continue;
    const std::size_t bi = body_of_particle(models, p.id[i]);
    const BodyState3D& b = bodies[bi].three_d;
    const Vector3d arm = quaternion(b.orientation) * eigen(models[bi].three_d.offsets[p.id[i] - models[bi].first_id]);
    const Vector3d v = eigen(b.velocity) + eigen(b.angular_velocity).cross(arm);
    p.x[i] = static_cast<Real>(b.position[0] + arm[0]);
    p.y[i] = static_cast<Real>(b.position[1] + arm[1]);
    p.z[i] = static_cast<Real>(b.position[2] + arm[2]);
    p.vx[i] = static_cast<Real>(v[0]);
    p.vy[i] = static_cast<Real>(v[1]);
    p.vz[i] = static_cast<Real>(v[2]);
  }
}

RigidAcceleration3D body_acceleration_3d(const BodyModel& m, const BodyConstants& k,
                                         const std::vector<PaddleDrive>& paddles, const BodyState& s, double t) {
  RigidAcceleration3D a;
  if (m.motion == MotionType::fixed) return a;
  if (m.paddle) return paddle_acceleration_3d(m, paddles, s.three_d, t);
  if (m.motion == MotionType::prescribed) {
    // Constant velocities: only the centripetal part, omega x (omega x r)
    a.angular_velocity = eigen(s.three_d.angular_velocity);
    return a;
  }
  return rigid_acceleration(m.three_d.rigid, rigid_state(s.three_d), loads(m, s), eigen(k.gravity_3d));
}

}  // namespace flotsam
