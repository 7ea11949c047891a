// Divergence detection after each step: NaN or infinity, density outside the
// band around rest, speed above the speed of sound, fluid that went through a
// wall. The first offending particle (lowest index in the current order) is
// named with its id, its position and what went out of bounds.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/simulation.hpp"

namespace flotsam {

namespace {

// What is wrong with particle i, first match in the order below
enum class Breach { none, non_finite, density, speed, wall };

// One particle's position and velocity in x, y, z (z = 0 in 2D).
struct Point {
  double r[3] = {0, 0, 0};  // m
  double v[3] = {0, 0, 0};  // m/s
};
template <int D>
Point point_of(const ParticleArrays& p, std::size_t i) {
  Point q;
  q.r[0] = p.x[i]; q.r[1] = p.y[i];
  q.v[0] = p.vx[i]; q.v[1] = p.vy[i];
  if constexpr (D == 3) { q.r[2] = p.z[i]; q.v[2] = p.vz[i]; }
  return q;
}

template <int D>
Breach breach_of(const Model& m, const ParticleArrays& p, std::size_t i, double speed2_max) {
  const Point q = point_of<D>(p, i);
  const double rho = p.density[i];
  bool finite = std::isfinite(rho);
  double speed2 = 0;
  for (int d = 0; d < D; ++d) {
    finite = finite && std::isfinite(q.r[d]) && std::isfinite(q.v[d]);
    speed2 += q.v[d] * q.v[d];
  }
  if (!finite) return Breach::non_finite;
  if (p.kind[i] != ParticleKind::fluid) return Breach::none;
  if (rho < m.density_min || rho > m.density_max) return Breach::density;
  if (speed2 > speed2_max) return Breach::speed;
  // The vertical is the last direction; the side walls end at the tank top,
  // and fluid above them beyond a side went over a wall, not through it.
  constexpr int up = D - 1;
  const double height = q.r[up];
  if (height < m.fluid_min[up] || height > m.fluid_max[up]) return Breach::wall;
  if (height > m.wall_top) return Breach::none;
  for (int d = 0; d < up; ++d) {
    if (q.r[d] < m.fluid_min[d] || q.r[d] > m.fluid_max[d]) return Breach::wall;
  }
  return Breach::none;
}

// The lowest index of a particle in breach, or n.
template <int D>
std::size_t first_breach(const Model& m, const ParticleArrays& p, double speed2_max) {
  const std::size_t n = p.size();
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i) {
    if (breach_of<D>(m, p, i, speed2_max) != Breach::none) bad = std::min(bad, i);
  }
  return bad;
}

// Which wall a particle at q went through (outside fluid_min/fluid_max)
const char* wall_name(const Model& m, const Point& q, int dimension) {
  const int up = dimension - 1;
  if (q.r[up] < m.fluid_min[up]) return "the bottom";
  if (dimension == 3 && (q.r[1] < m.fluid_min[1] || q.r[1] > m.fluid_max[1]))
    return q.r[1] < m.fluid_min[1] ? "the front wall (y = 0)" : "the back wall";
  return q.r[0] < m.fluid_min[0] ? "the left wall (x = 0)" : "the right wall";
}

}  // namespace

StepResult check_state(const Model& m, const State& s) {
  const ParticleArrays& p = s.particles;
  const std::size_t n = p.size();
  // A cheap parallel scan for the first bad index, then a message for it.
  const double speed2_max = m.speed_max * m.speed_max;
  const bool three_d = p.dimension == 3;
  const std::size_t bad = three_d ? first_breach<3>(m, p, speed2_max) : first_breach<2>(m, p, speed2_max);
  if (bad == n) return {};
  const Breach what = three_d ? breach_of<3>(m, p, bad, speed2_max) : breach_of<2>(m, p, bad, speed2_max);
  std::ostringstream msg;
  const Point q = three_d ? point_of<3>(p, bad) : point_of<2>(p, bad);
  const double speed = three_d ? std::sqrt(q.v[0] * q.v[0] + q.v[1] * q.v[1] + q.v[2] * q.v[2])
                               : std::hypot(q.v[0], q.v[1]);
  msg << "particle " << p.id[bad] << " at (" << q.r[0] << ", " << q.r[1];
  if (p.dimension == 3) msg << ", " << q.r[2];
  msg << ") m, t = " << s.time << " s: ";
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
      msg << "fluid went through " << wall_name(m, q, p.dimension) << " (past its first layer of wall particles)";
      break;
    case Breach::none: break;
  }
  return {false, msg.str(), what != Breach::non_finite};
}

}  // namespace flotsam
