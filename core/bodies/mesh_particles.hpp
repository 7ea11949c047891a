// Boundary particles of a 3D body given by a closed triangle mesh, and the
// water the body displaces.
#pragma once

#include <vector>

#include "bodies/mesh_query.hpp"

namespace flotsam {

// Body-frame points of the cubic lattice lower + (i + 1/2, j + 1/2, k + 1/2)
// spacing (lower: the mesh's bounds) that lie inside the mesh and closer than
// `layers` spacings to its surface: a solid shell `layers` thick. Each point
// is the centre of a lattice cell, so on faces at a whole number of spacings
// from the bounds' lower corner (a box's faces, when its sides are whole
// numbers of spacings) the outermost particles sit exactly half a spacing
// inside the surface, as the 2D shapes' outermost contour does; on other
// surfaces between 0 and one spacing inside. In lattice order (x fastest).
// Throws std::invalid_argument for a spacing that is not positive, fewer than
// one layer, or a lattice of more than 1e9 points over the bounds.
std::vector<Vec3d> sample_mesh_particles(const MeshQuery& query, double spacing, int layers);
std::vector<Vec3d> sample_mesh_particles(const TriangleMesh& mesh, double spacing, int layers);

// Whether a water particle at `point` (body frame) must be removed: inside the
// mesh, or closer than half a spacing to its surface, so that the water meets
// the true surface.
bool mesh_removes_water(const MeshQuery& query, const Vec3d& point, double spacing);

}  // namespace flotsam
