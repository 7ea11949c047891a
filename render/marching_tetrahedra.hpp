// The surface S = iso of a scalar field sampled on a regular lattice, as
// triangles: marching tetrahedra (Doi & Koide 1991, "An efficient method of
// triangulating equi-valued surfaces by using tetrahedral cells", IEICE
// Trans. E74(1):214). Each lattice cell is split into six tetrahedra round
// its main diagonal (Kuhn's triangulation, the same split in every cell, so
// neighbouring cells share their faces' triangles and the surface has no
// cracks); in each tetrahedron the surface crosses the edges whose ends lie
// on either side of iso, at the linearly interpolated point, giving one
// triangle (one corner apart) or two (two apart). No lookup table, no GL.
#pragma once

#include <vector>

#include "volume_splat.hpp"

namespace flotsam::render {

// Triangle vertices, 7 floats each: position (m), unit normal pointing
// out of the region S >= iso (-grad S, by central differences on the
// lattice, interpolated like the position), and the field F / S there
// (F interpolated like S). Three vertices per triangle, in lattice order.
inline constexpr int kSurfaceVertexFloats = 7;
std::vector<float> marching_tetrahedra(const VolumeGrid& grid, const VolumeSplat& field, double iso);

}  // namespace flotsam::render
