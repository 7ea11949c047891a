#include "bodies/body_motion.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {

namespace {

// Linear and angular acceleration of a body from its current loads; zero in
// the degrees of freedom it does not have (those keep their velocity).
void acceleration(const BodyModel& m, const BodyState& b, const BodyConstants& k, Vec2d& a, double& alpha) {
  a = {0.0, 0.0};
  alpha = 0.0;
  if (m.motion != MotionType::free) return;
  if (m.hinge) {
    // Turning about its hinge (hinge_joint.hpp): alpha = M_P / I_P, A_G = alpha z x r - omega^2 r
    alpha = hinge_angular_acceleration(m, b, k.gravity);
    const Vec2d r = hinge_arm(*m.hinge, b);
    const double w2 = b.angular_velocity * b.angular_velocity;
    a = {-alpha * r[1] - w2 * r[0], alpha * r[0] - w2 * r[1]};
    return;
  }
  // The PTO's load on its dof (power_take_off.hpp), added last: bodies without one keep their bits
  const int pto = m.pto ? m.pto->dof : -1;
  for (int d = 0; d < 2; ++d) {
    if (!m.dofs[d]) continue;
    double f = b.fluid_force[d] + b.mooring_force[d] + b.contact_force[d];
    if (d == pto) f += b.pto_force;
    a[d] = f / m.mass + k.gravity[d];
  }
  if (m.dofs[2]) {
    double t = b.fluid_torque + b.mooring_torque + b.contact_torque;
    if (pto == 2) t += b.pto_force;
    alpha = t / m.inertia;
  }
}

// Paddles and prescribed laws: the body is where its law puts it at t.
bool follow_law(const BodyModel& m, const std::vector<PaddleDrive>& paddles, double t, BodyState& b) {
  if (m.paddle) {
    if (paddles.empty()) paddle_state(m, t, b);
    else paddle_state(m, paddles.at(m.paddle->drive), t, b);
    return true;
  }
  if (!m.law) return false;
  const RigidPose pose = prescribed_pose(*m.law, t);
  b.position = pose.position;
  b.velocity = pose.velocity;
  b.angle = pose.angle;
  b.angular_velocity = pose.angular_velocity;
  return true;
}

}  // namespace

std::size_t body_of_particle(const std::vector<BodyModel>& models, std::uint32_t id) {
  const auto it = std::upper_bound(models.begin(), models.end(), id,
                                   [](std::uint32_t v, const BodyModel& m) { return v < m.first_id; });
  return static_cast<std::size_t>(it - models.begin()) - 1;
}

namespace {

// A 2D line's pull (mooring_line.hpp) at its attachment, world arm r = R(angle) a,
// moving at v = V + omega z x r.
MooringPull<2> pull_2d(const MooringModel& line, const BodyState& body, Vec2d& arm) {
  arm = rotate(xy(line.attachment), body.angle);
  const Vec2d point{body.position[0] + arm[0], body.position[1] + arm[1]};
  const Vec2d v{body.velocity[0] - body.angular_velocity * arm[1], body.velocity[1] + body.angular_velocity * arm[0]};
  return mooring_pull<2>(line, xy(line.anchor), point, v);
}

}  // namespace

void mooring_load(const MooringModel& line, const BodyState& body, Vec2d& force, double& torque) {
  Vec2d arm;
  const MooringPull<2> pull = pull_2d(line, body, arm);
  force = pull.force;
  torque = arm[0] * force[1] - arm[1] * force[0];
}

MooringReading mooring_reading(const MooringModel& line, const BodyState& body, int dimension) {
  if (dimension == 3) {
    const MooringPull<3> pull = mooring_pull_3d(line, body.three_d);
    return {pull.tension, pull.extension};
  }
  Vec2d arm;
  const MooringPull<2> pull = pull_2d(line, body, arm);
  return {pull.tension, pull.extension};
}

ContactSpring contact_spring(double body_mass, std::size_t particles, const BodyConstants& k) {
  const double share = body_mass / static_cast<double>(particles);
  const double stiffness = static_cast<double>(k.contact_stiffness) *
                           std::max(1.0, share / static_cast<double>(k.particle_mass));
  return {stiffness, 0.6 * std::sqrt(stiffness * share)};
}

void gather_body_loads(const std::vector<BodyModel>& models, const std::vector<MooringModel>& moorings,
                       const BodyConstants& k, const ParticleArrays& p, const FluidRates& rates,
                       const NeighbourGrid& grid, bool contact, std::vector<BodyState>& bodies) {
  if (k.dimension == 3) return gather_body_loads_3d(models, moorings, k, p, rates, grid, contact, bodies);
  for (BodyState& b : bodies) {
    b.fluid_force = b.mooring_force = b.contact_force = {0.0, 0.0};
    b.fluid_torque = b.mooring_torque = b.contact_torque = 0.0;
  }
  // Contact acts within two spacings (a cell holds that much when h >= dx):
  // a body then stops with one spacing between its surface and the other's,
  // room for the one layer of water SPH cannot squeeze out. Closer, a heavy
  // body landing on the floor pressed that layer through the floor's wall
  // particles (tests/stress, ImpactLong.HeavyBoxDroppedFromHeight).
  const double range = std::min({2.0 * static_cast<double>(k.spacing), static_cast<double>(grid.cell_size[0]),
                                 static_cast<double>(grid.cell_size[1])});
  const double range2 = range * range;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::body) continue;
    const std::size_t bi = body_of_particle(models, p.id[i]);
    BodyState& b = bodies[bi];
    const BodyModel& m = models[bi];
    // Lever arm from the body's own placement (robust to periodic wrapping).
    const Vec2d arm = rotate(m.offsets[p.id[i] - m.first_id], b.angle);
    const double fx = k.particle_mass * rates.ax[i], fy = k.particle_mass * rates.ay[i];
    b.fluid_force[0] += fx;
    b.fluid_force[1] += fy;
    b.fluid_torque += arm[0] * fy - arm[1] * fx;
    if (!contact) continue;
    // Contact: a penalty spring K (range - r) between this particle and any
    // wall particle or particle of another body closer than the range, damped
    // at about 0.3 of critical for the particle's share of the body's mass.
    // The spring is as stiff as the water (B) for a body as dense as water or
    // lighter, and stiffer in proportion to the particle's share of the mass
    // for a denser one, so that its period against that mass, and with it
    // how far a body arriving at a given speed presses in, does not grow with
    // the body's density (a density-5000 cylinder pressed the last water
    // layer through the floor with B alone).
    const ContactSpring spring = contact_spring(m.mass, m.offsets.size(), k);
    const double stiffness = spring.stiffness, damping = spring.damping;
    double cx = 0, cy = 0;
    for_each_neighbour_run(grid, grid.cell_of[i], [&](std::uint32_t s, std::uint32_t e, Real sx, Real sy) {
      for (std::uint32_t j = s; j < e; ++j) {
        if (p.kind[j] == ParticleKind::fluid) continue;
        if (p.kind[j] == ParticleKind::body && body_of_particle(models, p.id[j]) == bi) continue;
        const double rx = p.x[i] - (p.x[j] + sx), ry = p.y[i] - (p.y[j] + sy);
        const double r2 = rx * rx + ry * ry;
        if (r2 >= range2 || r2 <= 0) continue;
        const double r = std::sqrt(r2), nx = rx / r, ny = ry / r;
        const double closing = (p.vx[i] - p.vx[j]) * nx + (p.vy[i] - p.vy[j]) * ny;  // < 0 approaching
        const double f = std::max(0.0, stiffness * (range - r) - damping * closing);
        cx += f * nx;
        cy += f * ny;
      }
    });
    b.contact_force[0] += cx;
    b.contact_force[1] += cy;
    b.contact_torque += arm[0] * cy - arm[1] * cx;
  }
  for (const MooringModel& line : moorings) {
    Vec2d f;
    double t;
    mooring_load(line, bodies[line.body], f, t);
    BodyState& b = bodies[line.body];
    b.mooring_force[0] += f[0];
    b.mooring_force[1] += f[1];
    b.mooring_torque += t;
  }
}

PaddleDrive compiled_drive(const PaddleMotion& p) { return steady_drive(p.omega, 0.5 * p.stroke, p.second_order_amplitude); }

PaddleRamp paddle_ramp(double ramp, double t) {
  constexpr double kPi = 3.14159265358979323846;
  PaddleRamp r;
  if (ramp > 0 && t < ramp) {
    r.value = 0.5 * (1 - std::cos(kPi * t / ramp));
    r.rate = 0.5 * kPi / ramp * std::sin(kPi * t / ramp);
  }
  return r;
}

void paddle_state(const BodyModel& paddle, double t, BodyState& b) {
  paddle_state(paddle, compiled_drive(*paddle.paddle), t, b);
}

void paddle_state(const BodyModel& paddle, const PaddleDrive& drive, double t, BodyState& b) {
  const PaddleMotion& p = *paddle.paddle;
  const PaddleRamp ramp = paddle_ramp(p.ramp, t);
  const double r = ramp.value, dr = ramp.rate;
  // X = r (S/2 sin phi + A2 sin 2 phi); S/2, A2 and omega = dphi/dt glide after a change
  const DriveValues d = drive_at(drive, t);
  const double half = d.amplitude, a2 = d.second;
  const double wt = d.phase;
  const double law = half * std::sin(wt) + a2 * std::sin(2 * wt);
  double rate = d.omega * (half * std::cos(wt) + 2 * a2 * std::cos(2 * wt));
  if (d.amplitude_rate != 0.0 || d.second_rate != 0.0)
    rate += d.amplitude_rate * std::sin(wt) + d.second_rate * std::sin(2 * wt);
  // An irregular sea's components (none for regular waves: their bits unchanged)
  double law_all = law, rate_all = rate;
  if (!p.components.empty()) {
    const StrokeValues c = stroke_at(p.components, t);
    law_all += c.x;
    rate_all += c.rate;
  }
  double x = r * law_all;
  double dx = dr * law_all + r * rate_all;
  // Active absorption's correction (waves/schaffer_klopman_2000_absorption.hpp; none without it: bits unchanged)
  const AbsorberState& c = drive.absorber;
  if (c.offset != 0.0 || c.velocity != 0.0) {
    x += absorber_offset(c, t);
    dx += c.velocity;
  }
  if (!p.flap) {
    b.position = {p.rest_position[0] + x, p.rest_position[1]};
    b.velocity = {dx, 0.0};
    b.angle = 0.0;
    b.angular_velocity = 0.0;
    return;
  }
  // Flap: the face at the still-water level moves by x, so it turns by
  // -atan(x / lever) (clockwise for x > 0) about the hinge.
  const double u = x / p.lever;
  b.angle = -std::atan(u);
  b.angular_velocity = -(dx / p.lever) / (1 + u * u);
  const Vec2d arm = rotate({p.rest_position[0] - p.hinge[0], p.rest_position[1] - p.hinge[1]}, b.angle);
  b.position = {p.hinge[0] + arm[0], p.hinge[1] + arm[1]};
  b.velocity = {-b.angular_velocity * arm[1], b.angular_velocity * arm[0]};
}

void body_predictor(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                    const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  if (k.dimension == 3) return body_predictor_3d(models, k, time, dt, paddles, bodies);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyState& b = bodies[i];
    b.start_position = b.position;
    b.start_velocity = b.velocity;
    b.start_angle = b.angle;
    b.start_angular_velocity = b.angular_velocity;
    if (models[i].motion == MotionType::fixed) continue;
    if (follow_law(models[i], paddles, time + 0.5 * dt, b)) continue;
    Vec2d a;
    double alpha;
    acceleration(models[i], b, k, a, alpha);
    if (models[i].hinge) {
      // A hinged body: its angle alone, the centre of mass placed on the hinge
      b.angle += 0.5 * dt * b.angular_velocity;
      b.angular_velocity += 0.5 * dt * alpha;
      place_on_hinge(*models[i].hinge, b);
      continue;
    }
    // r^{n+1/2} = r^n + dt/2 v^n,  v^{n+1/2} = v^n + dt/2 a^n
    for (int d = 0; d < 2; ++d) {
      b.position[d] += 0.5 * dt * b.velocity[d];
      b.velocity[d] += 0.5 * dt * a[d];
    }
    b.angle += 0.5 * dt * b.angular_velocity;
    b.angular_velocity += 0.5 * dt * alpha;
  }
}

void body_corrector(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                    const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  if (k.dimension == 3) return body_corrector_3d(models, k, time, dt, paddles, bodies);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodyState& b = bodies[i];
    if (models[i].motion == MotionType::fixed) continue;
    if (follow_law(models[i], paddles, time + dt, b)) continue;
    Vec2d a;
    double alpha;
    acceleration(models[i], b, k, a, alpha);
    if (models[i].hinge) {
      b.angular_velocity = b.start_angular_velocity + dt * alpha;
      b.angle = b.start_angle + 0.5 * dt * (b.start_angular_velocity + b.angular_velocity);
      place_on_hinge(*models[i].hinge, b);
      continue;
    }
    // v^{n+1} = v^n + dt a^{n+1/2},  r^{n+1} = r^n + dt (v^n + v^{n+1}) / 2
    for (int d = 0; d < 2; ++d) {
      b.velocity[d] = b.start_velocity[d] + dt * a[d];
      b.position[d] = b.start_position[d] + 0.5 * dt * (b.start_velocity[d] + b.velocity[d]);
    }
    b.angular_velocity = b.start_angular_velocity + dt * alpha;
    b.angle = b.start_angle + 0.5 * dt * (b.start_angular_velocity + b.angular_velocity);
  }
}

void body_explicit_step(const std::vector<BodyModel>& models, const BodyConstants& k, double time, double dt,
                        const std::vector<PaddleDrive>& paddles, std::vector<BodyState>& bodies) {
  if (k.dimension == 3) return body_explicit_step_3d(models, k, time, dt, paddles, bodies);
  // The corrector from the current state: v += dt a, x += dt (v_old + v_new) / 2.
  for (BodyState& b : bodies) {
    b.start_position = b.position;
    b.start_velocity = b.velocity;
    b.start_angle = b.angle;
    b.start_angular_velocity = b.angular_velocity;
  }
  body_corrector(models, k, time, dt, paddles, bodies);
}

void place_body_particles(const std::vector<BodyModel>& models, const std::vector<BodyState>& bodies,
                          ParticleArrays& p) {
  if (models.empty()) return;
  if (p.dimension == 3) return place_body_particles_3d(models, bodies, p);
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] != ParticleKind::body) continue;
    const std::size_t bi = body_of_particle(models, p.id[i]);
    const BodyState& b = bodies[bi];
    const Vec2d arm = rotate(models[bi].offsets[p.id[i] - models[bi].first_id], b.angle);
    p.x[i] = static_cast<Real>(b.position[0] + arm[0]);
    p.y[i] = static_cast<Real>(b.position[1] + arm[1]);
    p.vx[i] = static_cast<Real>(b.velocity[0] - b.angular_velocity * arm[1]);
    p.vy[i] = static_cast<Real>(b.velocity[1] + b.angular_velocity * arm[0]);
  }
}

RigidAcceleration body_acceleration(const BodyModel& m, const BodyConstants& k, const std::vector<PaddleDrive>& paddles,
                                    const BodyState& b, double t) {
  RigidAcceleration r;
  if (m.motion == MotionType::fixed) return r;
  r.angular_velocity = b.angular_velocity;
  if (m.paddle || m.law) {
    // The law's acceleration: central difference of its velocity (one-sided at t = 0).
    constexpr double eps = 1e-5;  // s; the laws vary over tenths of a second and more
    const double t0 = std::max(0.0, t - eps), t1 = t0 + 2 * eps;
    BodyState s0 = b, s1 = b;
    follow_law(m, paddles, t0, s0);
    follow_law(m, paddles, t1, s1);
    for (int d = 0; d < 2; ++d) r.linear[d] = (s1.velocity[d] - s0.velocity[d]) / (t1 - t0);
    r.angular = (s1.angular_velocity - s0.angular_velocity) / (t1 - t0);
  } else {
    acceleration(m, b, k, r.linear, r.angular);
  }
  return r;
}

}  // namespace flotsam
