#include "waves_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "measure/wave_gauge.hpp"
#include "validation_support.hpp"
#include "waves/biesel_1951_wavemaker.hpp"

namespace flotsam::validation {

WaveRun run_waves(const std::string& name, const std::vector<std::string>& overrides, const std::string& csv_name,
                  const std::function<void(double, Compiled&)>& after_sample) {
  Compiled c = load_case(name, overrides);
  const Model& m = c.model;
  WaveRun run;
  run.still_water_depth = m.still_water_depth;
  run.still_water_surface = m.still_water_surface;
  run.gauges.resize(m.gauges.size());
  std::size_t bodies = 0;
  for (const BodyModel& b : m.bodies) bodies += !b.paddle;
  run.bodies.resize(bodies);
  const InterpolationOptions o{m.kernel, m.smoothing_length, m.particle_mass};
  std::vector<double> still(m.gauges.size());
  std::vector<double> times;
  const int frames = static_cast<int>(std::lround(m.end_time / m.output_interval));
  for (int k = 0; k <= frames; ++k) times.push_back(k * m.output_interval);
  std::vector<std::vector<double>> rows;
  run_to(c, times, [&](double t, const Snapshot& s) {
    std::vector<double> row{t};
    for (std::size_t g = 0; g < m.gauges.size(); ++g) {
      // 3D: at the gauge's (x, y)
      const double h = m.dimension == 3 ? surface_height_xy(s, m.gauges[g].x, m.gauges[g].y, o, m.spacing)
                                        : surface_height(s, m.gauges[g].x, o, m.spacing);
      if (t == 0) still[g] = h;
      run.gauges[g].time.push_back(t);
      run.gauges[g].elevation.push_back(h - still[g]);
      row.push_back(h - still[g]);
    }
    rows.push_back(row);
    for (std::size_t b = 0, r = 0; b < m.bodies.size(); ++b) {
      if (m.bodies[b].paddle) continue;
      const BodyState& st = c.state.bodies[b];
      BodyRecord& rec = run.bodies[r++];
      rec.time.push_back(t);
      if (m.dimension == 3) {
        // The section's plane x-z as 2D's x-y; whole-body loads (N), pitch as the angle
        const BodyState3D& b3 = st.three_d;
        const std::array<double, 4>& q = b3.orientation;
        rec.x.push_back(b3.position[0]);
        rec.y.push_back(b3.position[2]);
        rec.angle.push_back(-2.0 * std::atan2(q[2], q[0]));  // a pitch alone: 2D's angle is -pitch
        rec.fx.push_back(b3.fluid_force[0]);
        rec.fy.push_back(b3.fluid_force[2]);
        rec.mooring_fx.push_back(b3.mooring_force[0]);
        rec.mooring_fy.push_back(b3.mooring_force[2]);
      } else {
        rec.x.push_back(st.position[0]);
        rec.y.push_back(st.position[1]);
        rec.angle.push_back(st.angle);
        rec.fx.push_back(st.fluid_force[0]);
        rec.fy.push_back(st.fluid_force[1]);
        rec.mooring_fx.push_back(st.mooring_force[0]);
        rec.mooring_fy.push_back(st.mooring_force[1]);
      }
    }
    if (after_sample) after_sample(t, c);
  });
  std::string header = "time";
  for (const GaugeSpec& g : m.gauges) header += "," + g.name;
  write_csv(csv_name, header, rows);
  return run;
}

FlumeResult measure_flume(const std::vector<std::string>& overrides, const std::string& csv_name) {
  return measure_flume_case("regular-waves", overrides, csv_name);
}

FlumeResult measure_flume_case(const std::string& name, const std::vector<std::string>& overrides,
                               const std::string& csv_name) {
  constexpr double kHeight = 0.2, kPeriod = 2.0, kGaugeSpacing = 1.3, kFrom = 6.0;
  const WaveRun run = run_waves(name, overrides, csv_name);
  FlumeResult r;
  EXPECT_EQ(run.gauges.size(), 2u);
  if (run.gauges.size() < 2) return r;
  const UpCrossingWaves w = up_crossing_waves(run.gauges[0], kFrom);
  r.height = w.mean_height;
  r.period = w.mean_period;
  r.waves = w.count;
  const double omega = 2 * std::numbers::pi / kPeriod;
  const double k = wavenumber(omega, run.still_water_depth, 9.81);
  const Reflection refl = reflection_from_gauges(run.gauges[0], run.gauges[1], kGaugeSpacing, omega, k, kFrom,
                                                 run.gauges[0].time.back());
  EXPECT_TRUE(refl.valid) << "gauge spacing " << refl.spacing_over_wavelength << " L is outside Goda & Suzuki's range";
  r.reflection = refl.coefficient;
  r.spacing_over_wavelength = refl.spacing_over_wavelength;
  std::printf("flume %s: H = %.4f m (%+.1f%%), T = %.4f s (%+.2f%%) over %zu waves, K_R = %.3f (dl/L %.3f)\n",
              csv_name.c_str(), r.height, 100 * (r.height / kHeight - 1), r.period, 100 * (r.period / kPeriod - 1),
              r.waves, r.reflection, r.spacing_over_wavelength);
  return r;
}

}  // namespace flotsam::validation
