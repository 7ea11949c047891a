// SPH interpolation of particle fields at arbitrary points, with the Shepard
// (kernel-sum) correction so points near the free surface are not biased low:
//   f(x) = sum_j f_j W(x - x_j) V_j / sum_j W(x - x_j) V_j   over fluid particles.
#pragma once

#include <array>
#include <vector>

#include "scene/scene.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

struct InterpolationOptions {
  KernelType kernel = KernelType::wendland;
  double smoothing_length = 0.0;  // h, m
  double particle_mass = 0.0;     // kg per metre (2D), kg (3D)
};

// Pressure at each point, Pa; NaN where no fluid particle is within the support.
// Points (x, y, z) in 3D; z is ignored for a 2D snapshot.
std::vector<double> interpolate_pressure_xyz(const Snapshot& snap, const std::vector<std::array<double, 3>>& points,
                                         const InterpolationOptions& options);
// 2D points (x, y).
std::vector<double> interpolate_pressure(const Snapshot& snap, const std::vector<std::array<double, 2>>& points,
                                         const InterpolationOptions& options);

}  // namespace flotsam
