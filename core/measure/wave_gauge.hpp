// Wave gauge: the free-surface height above a point of the floor, from the
// particles (the kernel-sum method of DualSPHysics' gauges, Crespo et al.
// 2015): going down the vertical line there (at x in 2D, at (x, y) in 3D),
// the surface is where the fluid's kernel sum sum_j V_j W(x - x_j) first
// reaches half its value in full water.
#pragma once

#include "measure/interpolation.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

// Surface height (m) above the floor at x of a 2D snapshot; -inf where there is no water.
double surface_height(const Snapshot& snap, double x, const InterpolationOptions& options, double spacing);

// Surface height (m) above the floor at (x, y) of a 3D snapshot (z up), or at
// x of a 2D one (y ignored); -inf where there is no water.
double surface_height_xy(const Snapshot& snap, double x, double y, const InterpolationOptions& options,
                         double spacing);

}  // namespace flotsam
