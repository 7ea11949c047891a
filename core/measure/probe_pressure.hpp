// The reading of each of a model's [[probe]]s in a frame, as probes.csv and
// run.h5 record it and the studio plots it: an interior probe (on = "water")
// by the Shepard kernel sum at its point (measure/interpolation.hpp), a wall
// sensor (on = "wall") by the extrapolation to its face, averaged over its
// diameter (measure/wall_sensor.hpp).
#pragma once

#include <vector>

#include "sim/model.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

// [probes] Pa, in model.probes' order; NaN where a probe has no water
// within a kernel support (a sensor: over its whole face).
std::vector<double> probe_pressures(const Model& model, const Snapshot& frame);

}  // namespace flotsam
