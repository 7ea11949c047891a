// Divergence detection after each step: NaN or infinity, density outside the
// band around rest, speed above the speed of sound, fluid that went through a
// wall. The first offending particle (lowest index in the current order) is
// named with its id, its position and what went out of bounds.
#include <cmath>
#include <sstream>

#include "sim/simulation.hpp"

namespace flotsam {

namespace {

// What is wrong with particle i, first match in the order below
enum class Breach { none, non_finite, density, speed, wall };

Breach breach_of(const Model& m, const ParticleArrays& p, std::size_t i, double speed2_max) {
  const double x = p.x[i], y = p.y[i], vx = p.vx[i], vy = p.vy[i], rho = p.density[i];
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(vx) && std::isfinite(vy) && std::isfinite(rho)))
    return Breach::non_finite;
  if (p.kind[i] != ParticleKind::fluid) return Breach::none;
  if (rho < m.density_min || rho > m.density_max) return Breach::density;
  if (vx * vx + vy * vy > speed2_max) return Breach::speed;
  const bool beside_walls = y <= m.wall_top;  // above them, beyond x = 0 or width is over a wall
  if (y < m.fluid_min[1] || y > m.fluid_max[1] || (beside_walls && (x < m.fluid_min[0] || x > m.fluid_max[0])))
    return Breach::wall;
  return Breach::none;
}

// Which wall particle i went through (outside fluid_min/fluid_max)
const char* wall_name(const Model& m, double x, double y) {
  if (y < m.fluid_min[1]) return "the bottom";
  return x < m.fluid_min[0] ? "the left wall (x = 0)" : "the right wall";
}

}  // namespace

StepResult check_state(const Model& m, const State& s) {
  const ParticleArrays& p = s.particles;
  const std::size_t n = p.size();
  // A cheap parallel scan for the first bad index, then a message for it.
  std::size_t bad = n;
  const double speed2_max = m.speed_max * m.speed_max;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (breach_of(m, p, i, speed2_max) != Breach::none) bad = std::min(bad, i);
  }
  if (bad == n) return {};
  const Breach what = breach_of(m, p, bad, speed2_max);
  std::ostringstream msg;
  const double x = p.x[bad], y = p.y[bad];
  const double speed = std::hypot(static_cast<double>(p.vx[bad]), static_cast<double>(p.vy[bad]));
  msg << "particle " << p.id[bad] << " at (" << x << ", " << y << ") m, t = " << s.time << " s: ";
  switch (what) {
    case Breach::non_finite:
      msg << "non-finite value (position, velocity or density is NaN or infinite)";
      break;
    case Breach::density:
      msg << "density " << p.density[bad] << " kg/m^3 outside [" << m.density_min << ", " << m.density_max << "]";
      break;
    case Breach::speed:
      msg << "speed " << speed << " m/s above the speed of sound " << m.speed_max << " m/s";
      break;
    case Breach::wall:
      msg << "fluid went through " << wall_name(m, x, y) << " (past its first layer of wall particles)";
      break;
    case Breach::none: break;
  }
  return {false, msg.str(), what != Breach::non_finite};
}

}  // namespace flotsam
