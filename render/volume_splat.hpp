// SPH interpolation of a fluid field onto a regular 3D lattice of points
// (the free surface and the slice of a 3D frame), as the 2D smooth field
// (field_splat.hpp) one dimension up, Shepard-normalised (Shepard 1968):
//   S(x) = sum_j W(|x - x_j|, h) V_j,   f(x) = sum_j f_j W(|x - x_j|, h) V_j / S(x),
// V_j = dx^3, over fluid particles, W the Wendland C2 kernel in 3D (Wendland
// 1995). S is about 1 inside the water and falls to 0 across the free
// surface: S = 1/2 is the surface, as in 2D. Serial, in particle order: the
// same frame gives the same numbers. No GL.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "sim/snapshot.hpp"

namespace flotsam::render {

// Points origin + (i, j, k) step, i < n[0], j < n[1], k < n[2]; index i + n0 (j + n1 k)
struct VolumeGrid {
  std::array<double, 3> origin{0.0, 0.0, 0.0};  // m
  double step = 1.0;                             // m
  std::array<int, 3> n{0, 0, 0};
  std::size_t size() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(k));
  }
  std::array<double, 3> point(int i, int j, int k) const {
    return {origin[0] + i * step, origin[1] + j * step, origin[2] + k * step};
  }
};

// Per point: the kernel sum S and the weighted field sum F = sum_j f_j W V_j
// (not divided: f = F / S where S > 0; along an edge both interpolate linearly)
struct VolumeSplat {
  std::vector<double> kernel_sum;
  std::vector<double> weighted;
};

// `field(p)`: particle p's value; particles that are not fluid, or whose
// position or value is not finite, are left out. h: smoothing length, m.
VolumeSplat splat_volume(const Snapshot& frame, double spacing, double h, const VolumeGrid& grid,
                         const std::function<double(std::size_t)>& field);

}  // namespace flotsam::render
