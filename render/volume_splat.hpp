// SPH interpolation of a fluid field onto a regular 3D lattice of points
// (the free surface and the slice of a 3D frame), as the 2D smooth field
// (field_splat.hpp) one dimension up, Shepard-normalised (Shepard 1968):
//   S(x) = sum_j W(|x - x_j|, h) V_j,   f(x) = sum_j f_j W(|x - x_j|, h) V_j / S(x),
// V_j = dx^3, over the fluid particles (and their mirror images in the
// tank's walls, water_3d.hpp), W the Wendland C2 kernel in 3D (Wendland
// 1995). S is about 1 inside the water and falls to 0 across the free
// surface: S = 1/2 is the surface, as in 2D. Serial, in particle order: the
// same frame gives the same numbers. No GL.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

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

// The sources: positions (m) and values, one each; V_j = spacing^3.
// h: smoothing length, m.
struct VolumeSources {
  std::vector<std::array<double, 3>> position;
  std::vector<double> value;
};
VolumeSplat splat_volume(const VolumeSources& sources, double spacing, double h, const VolumeGrid& grid);

}  // namespace flotsam::render
