// 3D rigid-body shapes in their body frame (design.md "3D"): signed
// distance, bounds, the solid's exact mass properties and the boundary
// particles that represent it.
//
// Body frame: origin at the case's `position`; a box, sphere or cylinder is
// centred on it, a wedge has its keel apex there (its 2D outline, body_shape.hpp,
// in the x-z plane with z up, extruded along y over [-length/2, length/2]),
// a mesh keeps its file's coordinates.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "bodies/body_shape.hpp"
#include "bodies/mesh_mass_properties.hpp"
#include "bodies/mesh_query.hpp"
#include "scene/scene.hpp"

namespace flotsam {

struct BodyShape3D {
  ShapeType type = ShapeType::box;
  Vec3d half_size{0.0, 0.0, 0.0};      // box, m
  double radius = 0.0;                 // sphere, cylinder, m
  double length = 0.0;                 // cylinder (along `axis`), wedge (along y), m
  Vec3d axis{0.0, 1.0, 0.0};           // cylinder, unit
  BodyShape profile;                   // wedge: outline in (x, z)
  std::shared_ptr<const MeshQuery> mesh;  // mesh
};

// The shape of a 3D body spec; throws std::invalid_argument with a message
// naming the key when it is impossible (a cylinder axis of zero length, a
// mesh file that is not a closed STL solid, a 2D-only polygon, ...).
BodyShape3D make_body_shape_3d(const ShapeSpec& spec);

// Signed distance from a body-frame point to the surface, < 0 inside, m:
// exact where it is below `within` in magnitude, elsewhere a value of the
// right sign and magnitude at least `within` (meshes stop searching there).
double signed_distance_3d(const BodyShape3D& shape, const Vec3d& point,
                          double within = std::numeric_limits<double>::infinity());

// Axis-aligned bounds in the body frame, m.
void body_bounds_3d(const BodyShape3D& shape, Vec3d& lower, Vec3d& upper);

// Smallest extent (a box's or the bounds' smallest side, a sphere's or
// cylinder's diameter or length, a wedge's breadth, height or length), m.
double smallest_extent_3d(const BodyShape3D& shape);

// The solid's volume (m^3), centroid (body frame, m) and inertia tensor
// about the centroid at unit density (m^5; times the density: kg m^2), in
// closed form for the analytic shapes and by Eberly 2002 for meshes
// (mesh_mass_properties.hpp).
MeshMassProperties solid_properties_3d(const BodyShape3D& shape);

// Boundary particles, body frame: a sphere's on `layers` concentric spheres
// at (k + 1/2) spacing inside its surface, about a spacing apart on each
// (round_layers.hpp, the 2D circle's rule); a cylinder's in slices across
// its axis, each the 2D circle's rings (whole discs within `layers` spacings
// of an end), so that a cylinder along y spanning a periodic section has in
// every slice the 2D disc's particles; every other shape's the cubic
// lattice over the bounds in `layers` shells inside the surface, the
// outermost within a spacing of it (half a spacing on faces a whole number of
// spacings from the bounds' lower corner): lattice_shell.hpp, mesh_particles.hpp.
std::vector<Vec3d> sample_body_particles_3d(const BodyShape3D& shape, double spacing, int layers);

}  // namespace flotsam
