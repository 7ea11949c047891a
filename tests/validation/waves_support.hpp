// Shared by the wave validations: run a case and keep its gauge records (as
// gauges.csv has them: elevation above each gauge's reading at t = 0) and
// its bodies' loads, at every output interval.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "measure/wave_record.hpp"
#include "sim/simulation.hpp"

namespace flotsam::validation {

struct BodyRecord {
  std::vector<double> time, x, y, angle, fx, fy, mooring_fx, mooring_fy;  // [frames] s, m, rad, N/m (3D: N)
};

struct WaveRun {
  std::vector<WaveRecord> gauges;  // [case gauges]
  std::vector<BodyRecord> bodies;  // [case bodies] (paddles left out)
  double still_water_depth = 0;    // m, as sampled
  double still_water_surface = 0;  // m, as sampled and compressed (Model::still_water_surface)
};

// Run cases/NAME.toml with overrides to its end time; writes the gauge records
// to build/validation/CSV_NAME (time, one column per gauge). 3D cases (flume
// sections, periodic in y): the gauges at their (x, y); the bodies in the
// section's plane, x-z as x-y, the pitch as the angle, loads whole-body (N).
// `after_sample`, if given, is called after each output time's sample with the
// run (to steer it between steps).
WaveRun run_waves(const std::string& name, const std::vector<std::string>& overrides, const std::string& csv_name,
                  const std::function<void(double, Compiled&)>& after_sample = {});

// The flume (cases/regular-waves.toml): at g1 after t = 6 s (the ramp, the
// front's travel to g1, one period), wave height and period by zero
// up-crossings; reflection by Goda & Suzuki (1976) from g1 and g2, 1.3 m
// apart (0.25 L). Prints the figures.
struct FlumeResult {
  double height = 0, period = 0, reflection = 0, spacing_over_wavelength = 0;  // m, s, -, -
  std::size_t waves = 0;
};
FlumeResult measure_flume(const std::vector<std::string>& overrides, const std::string& csv_name);
// The same for another case with the flume's paddle and gauges
// (cases/flume-section-3d.toml: the flume as a 3D section).
FlumeResult measure_flume_case(const std::string& name, const std::vector<std::string>& overrides,
                               const std::string& csv_name);

}  // namespace flotsam::validation
