#include "stress_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace flotsam::stress {

RunEnd run_until(Compiled& c, double end_time, std::int64_t max_steps,
                 const std::function<void(const Compiled&)>& each_step) {
  RunEnd e;
  while (c.state.time < end_time - 1e-12) {
    if (c.state.step >= max_steps) {
      e.hung = true;
      break;
    }
    const StepResult r = step(c.model, c.state, end_time);
    if (!r.ok) {
      e.diverged = true;
      e.reason = r.reason;
      break;
    }
    if (each_step) each_step(c);
  }
  e.steps = c.state.step;
  e.time = c.state.time;
  return e;
}

void expect_clean_end(const RunEnd& e, const std::string& what) {
  EXPECT_FALSE(e.hung) << what << ": " << e.steps << " steps did not reach the end (t = " << e.time << " s)";
  if (!e.diverged) return;
  static const std::regex named(R"(^particle [0-9]+ at \(\S+, \S+\) m, t = \S+ s: .+)");
  EXPECT_TRUE(std::regex_match(e.reason, named)) << what << ": diverged without a clean reason: " << e.reason;
}

void expect_contained(const Compiled& c, double tol, const std::string& what) {
  const Model& m = c.model;
  const ParticleArrays& p = c.state.particles;
  std::size_t bad = 0;
  std::string first;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i], y = p.y[i];
    bool ok = std::isfinite(x) && std::isfinite(y) && std::isfinite(p.vx[i]) && std::isfinite(p.vy[i]) &&
              std::isfinite(p.density[i]);
    if (p.kind[i] == ParticleKind::fluid) {
      // beyond a side wall only above its top (over the wall, not through it)
      ok = ok && (y > m.wall_top || (x >= m.fluid_min[0] && x <= m.fluid_max[0])) && y >= m.fluid_min[1];
    } else if (p.kind[i] == ParticleKind::body) {
      ok = ok && x >= m.fluid_min[0] - tol && x <= m.fluid_max[0] + tol && y >= m.fluid_min[1] - tol;
    }
    if (!ok && bad++ == 0)
      first = "particle " + std::to_string(p.id[i]) + " at (" + std::to_string(x) + ", " + std::to_string(y) + ")";
  }
  EXPECT_EQ(bad, 0u) << what << ": " << bad << " particles outside the tank or not finite, first " << first;
}

Scene still_water(double dx, double width, double height, double depth) {
  Scene s;
  s.case_settings.name = "still-water";
  s.fluid.spacing = dx;
  s.tank.size = {width, height};
  s.tank.water_depth = depth;
  return s;
}

Scene dam_break(double dx, Vec2d size, Vec2d column) {
  Scene s = still_water(dx, size[0], size[1], 0.0);
  s.case_settings.name = "dam-break";
  s.water.push_back({{0.0, 0.0}, xyz(column), {0.0, 0.0}});
  return s;
}

BodySpec cylinder(const std::string& name, double diameter, double density, Vec2d centre) {
  BodySpec b;
  b.name = name;
  b.shape.type = ShapeType::cylinder;
  b.shape.diameter = diameter;
  b.density = density;
  b.position = xyz(centre);
  return b;
}

double tank_energy(const Model& m, const State& s) {
  const ParticleArrays& p = s.particles;
  const double rho0 = m.rest_density, B = m.eos_stiffness, g1 = m.eos_gamma - 1;
  const double pb = m.background_pressure;
  // e(rho) = B/(gamma-1) (rho^(gamma-1)/rho0^gamma - 1/rho0) + (B - pb) (1/rho - 1/rho0)
  // for p = B ((rho/rho0)^gamma - 1) + pb; zero at rho0.
  auto elastic = [&](double rho) {
    return B / g1 * (std::pow(rho / rho0, g1) / rho0 - 1 / rho0) + (B - pb) * (1 / rho - 1 / rho0);
  };
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::wall) e += elastic(p.density[i]);
    if (p.kind[i] != ParticleKind::fluid) continue;
    const double v2 = static_cast<double>(p.vx[i]) * p.vx[i] + static_cast<double>(p.vy[i]) * p.vy[i];
    e += 0.5 * v2 - (m.gravity[0] * p.x[i] + m.gravity[1] * p.y[i]) + elastic(p.density[i]);
  }
  return m.particle_mass * e;
}

double uniform(std::uint32_t bits, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(bits) / 4294967296.0);
}

}  // namespace flotsam::stress
