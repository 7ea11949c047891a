// `flotsam validate hydrostatic`: cases/hydrostatic.toml as committed (4 s,
// dx 0.02), the time-mean pressure on the centre line over the last 0.5 s
// against the Tait fluid at rest (measure/hydrostatic_error.hpp, as
// tests/validation/hydrostatic_test.cpp and `flotsam bench` measure it):
// within 2% everywhere below the top 3 dx; the particles still, mean speed
// below 1e-3 sqrt(g H).
#include <cmath>

#include "measure/energy.hpp"
#include "measure/hydrostatic_error.hpp"
#include "validation_case.hpp"

namespace flotsam::cli {

CaseResult validate_hydrostatic(const ValidationCase& vc, const ValidationContext& ctx) {
  const Scene scene = validation_scene(vc, ctx);
  Compiled c = compile(scene);
  const Model& m = c.model;
  const double g = std::abs(m.gravity[1]), rho = m.rest_density, width = scene.tank.size[0];
  // The level at rest density: the water's volume over the tank's width
  const double H0 = static_cast<double>(m.initial_fluid) * m.particle_mass / rho / width;
  HydrostaticProfile profile({.x = 0.5 * width, .tank_width = width, .spacing = m.spacing,
                              .rest_level = H0, .fluid = {rho, g, m.eos_stiffness, m.eos_gamma},
                              .interpolation = {m.kernel, m.smoothing_length, m.particle_mass}});
  double speed = 0.0;
  run_to_times(c, hydrostatic_sample_times(m.end_time), [&](double, const Snapshot& s) {
    profile.add(s);
    speed = fluid_mean_speed(s);
  });
  const HydrostaticResult r = profile.result();
  CaseResult out;
  out.criteria.push_back({"centre-line pressure, largest |p - p_Tait| / p_Tait below the top 3 dx", 100 * r.worst, 2.0, "%"});
  out.criteria.push_back({"mean particle speed at the end / sqrt(g H)", speed / std::sqrt(g * r.level), 1e-3, ""});
  Comparison plot{"hydrostatic_pressure", "Hydrostatic tank: time-mean pressure on the centre line", "y (m)",
                  "pressure (Pa)", {{"Flotsam (mean of the last 0.5 s)", {}, false}, {"Tait fluid at rest", {}, true}}};
  plot.legend_right = true;
  for (const HydrostaticRow& row : r.rows) {
    plot.curves[0].points.emplace_back(row.y, row.pressure);
    plot.curves[1].points.emplace_back(row.y, row.exact);
  }
  out.plots.push_back(std::move(plot));
  return out;
}

}  // namespace flotsam::cli
