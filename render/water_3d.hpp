// The water of a 3D frame as geometry to draw, from the fluid particles and
// their mirror images in the tank's walls and floor (volume_splat.hpp on a
// lattice half a particle spacing apart over the water plus the kernel's
// reach, half a step off the walls and one point past them, where S = 0): its free surface S = 1/2,
// flat against the walls, as triangles
// (marching_tetrahedra.hpp), and the slice, the field and S on the lattice
// layer in the slice's plane. With a slice, the lattice stops at the plane on
// the eye's side, so the surface is cut open there and the slice closes it
// with exactly the water's cross-section. Serial, no GL: the same frame and
// style give the same numbers.
#pragma once

#include <array>
#include <vector>

#include "frame_style.hpp"
#include "sim/snapshot.hpp"

namespace flotsam::render {

inline constexpr double kSurfaceKernelSum = 0.5;     // S on the free surface (as the 2D smooth field's edge)
inline constexpr double kSurfaceStepPerSpacing = 0.5;  // lattice step / particle spacing
inline constexpr std::size_t kMaxSurfacePoints = std::size_t{12} << 20;  // coarser lattice beyond this

struct WaterPicture3d {
  std::vector<float> surface;  // marching_tetrahedra vertices (pos, normal, value); empty: none
  // The slice (empty texels: none): texel (iu, iv) at corner[0] + iu du + iv dv
  // with u, v the plane's axes in order; two floats each: the field (0 where
  // S = 0) and S
  std::array<int, 2> slice_size{0, 0};
  std::array<Vec3, 4> slice_corners{};  // lattice points (0,0), (nu-1,0), (nu-1,nv-1), (0,nv-1)
  std::vector<float> slice_texels;
};

// The field value a frame shows of fluid particle p (|v| of all three components for velocity)
double field_value_3d(const Snapshot& frame, Field field, std::size_t p);

// Whether a particle at p is cut away by the slice (on the eye's side of its plane)
bool cut_by_slice(const FrameStyle& style, const Vec3& eye, const Vec3& p);

// What of it the style draws: the surface when style.water is surface, the
// slice when style.slice_axis >= 0
WaterPicture3d water_picture_3d(const Snapshot& frame, const FrameStyle& style, const Vec3& eye);

}  // namespace flotsam::render
