#include "bodies/power_take_off.hpp"

#include <algorithm>
#include <cmath>

namespace flotsam {

namespace {

// The dof's coordinate q - q0 and rate (power_take_off_law.hpp, PtoModel).
void coordinate(const PtoModel& pto, const BodyState& b, int dimension, double& displacement, double& rate) {
  if (dimension == 3) {
    const BodyState3D& t = b.three_d;
    if (pto.dof < 3) {
      displacement = t.position[pto.dof] - pto.rest;
      rate = t.velocity[pto.dof];
      return;
    }
    // The twist about the world axis e of the turn since t = 0, r = q q0*:
    // theta = 2 atan2(r_vec . e, r_w) (exact when that turn is the only one free).
    const int axis = pto.dof - 3;
    const auto& q = t.orientation;
    const auto& q0 = pto.rest_orientation;  // conjugate: (w, -x, -y, -z)
    const double w = q[0] * q0[0] + q[1] * q0[1] + q[2] * q0[2] + q[3] * q0[3];
    const double v[3] = {-q[0] * q0[1] + q[1] * q0[0] - q[2] * q0[3] + q[3] * q0[2],
                         -q[0] * q0[2] + q[1] * q0[3] + q[2] * q0[0] - q[3] * q0[1],
                         -q[0] * q0[3] - q[1] * q0[2] + q[2] * q0[1] + q[3] * q0[0]};
    displacement = 2.0 * std::atan2(v[axis], w);
    rate = t.angular_velocity[axis];
    return;
  }
  if (pto.dof < 2) {
    displacement = b.position[pto.dof] - pto.rest;
    rate = b.velocity[pto.dof];
  } else {
    displacement = b.angle - pto.rest;
    rate = b.angular_velocity;
  }
}

// The dof's rate at the start of the step.
double start_rate(const PtoModel& pto, const BodyState& b, int dimension) {
  if (dimension == 3) {
    const BodyState3D& t = b.three_d;
    return pto.dof < 3 ? t.start_velocity[pto.dof] : t.start_angular_velocity[pto.dof - 3];
  }
  return pto.dof < 2 ? b.start_velocity[pto.dof] : b.start_angular_velocity;
}

}  // namespace

PtoReading pto_reading(const PtoModel& pto, const BodyState& body, int dimension) {
  PtoReading r;
  coordinate(pto, body, dimension, r.displacement, r.rate);
  r.force = pto_force(pto, r.displacement, r.rate);
  r.power = -r.force * r.rate;
  return r;
}

void gather_pto_loads(const std::vector<BodyModel>& models, int dimension, std::vector<BodyState>& bodies) {
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (models[i].pto) bodies[i].pto_force = pto_reading(*models[i].pto, bodies[i], dimension).force;
  }
}

void add_pto_work(const std::vector<BodyModel>& models, int dimension, double time, double dt,
                  std::vector<BodyState>& bodies) {
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (!models[i].pto) continue;
    const PtoModel& pto = *models[i].pto;
    BodyState& b = bodies[i];
    double displacement, rate;
    coordinate(pto, b, dimension, displacement, rate);
    const double work = -b.pto_force * 0.5 * (start_rate(pto, b, dimension) + rate) * dt;
    b.pto_energy += work;
    // The share of [time, time + dt] inside the window
    const double inside = std::min(time + dt, pto.window_to) - std::max(time, pto.window_from);
    if (inside > 0.0 && dt > 0.0) b.pto_window_energy += work * std::min(1.0, inside / dt);
  }
}

double pto_mean_power(const PtoModel& pto, const BodyState& body, double time) {
  const double span = std::min(time, pto.window_to) - pto.window_from;
  return span > 0.0 ? body.pto_window_energy / span : 0.0;
}

}  // namespace flotsam
