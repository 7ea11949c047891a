// Boundary particles of a 3D solid given by its signed distance: the cubic
// lattice points inside it and within `layers` spacings of its surface. One
// sampler for every 3D shape (the analytic shapes of body_shape_3d and the
// triangle meshes of mesh_particles).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bodies/stl_mesh.hpp"

namespace flotsam {

// signed_distance(p, within): the distance from body-frame point p to the
// surface, < 0 inside, m; where the surface is farther than `within` the
// function may return any value of magnitude >= within (the search stops).
using SignedDistance3D = std::function<double(const Vec3d& point, double within)>;

// Body-frame points of the cubic lattice lower + (i + 1/2, j + 1/2, k + 1/2)
// spacing over the bounds [lower, upper] with -layers spacing < d < 0
// (points on the surface, within 1e-9 spacing, are not inside): a solid shell
// `layers` thick. On faces a whole number of spacings from `lower` the
// outermost particles sit exactly half a spacing inside the surface, as the
// 2D shapes' outermost contour does. In lattice order (x fastest).
// Throws std::invalid_argument, its message starting with `what`, for a
// spacing that is not positive, fewer than one layer, or a lattice of more
// than 1e9 points over the bounds.
std::vector<Vec3d> sample_lattice_shell(const Vec3d& lower, const Vec3d& upper, double spacing, int layers,
                                        const SignedDistance3D& signed_distance, const std::string& what);

}  // namespace flotsam
