#include "measure/probe_pressure.hpp"

#include <array>

#include "measure/interpolation.hpp"
#include "measure/wall_sensor.hpp"

namespace flotsam {

std::vector<double> probe_pressures(const Model& model, const Snapshot& frame) {
  // Interior probes at their points ((x, y, z): z is 0 and ignored in 2D),
  // sensors on their faces; each measured with its own kind, then put back
  // in the case's order.
  std::vector<std::array<double, 3>> points;
  std::vector<WallSensorSite> sensors;
  for (const ProbeSpec& p : model.probes) {
    if (p.on == ProbeMount::wall) sensors.push_back({p.position, p.normal, p.diameter});
    else points.push_back(p.position);
  }
  const std::vector<double> interior =
      points.empty() ? std::vector<double>{}
                     : interpolate_pressure_xyz(frame, points, {model.kernel, model.smoothing_length, model.particle_mass});
  const std::vector<double> on_walls =
      sensors.empty() ? std::vector<double>{}
                      : wall_sensor_pressures(frame, sensors,
                                              {model.kernel, model.smoothing_length, model.spacing, model.gravity});
  std::vector<double> out;
  std::size_t i = 0, w = 0;
  for (const ProbeSpec& p : model.probes) out.push_back(p.on == ProbeMount::wall ? on_walls[w++] : interior[i++]);
  return out;
}

}  // namespace flotsam
