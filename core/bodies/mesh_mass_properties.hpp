// Mass properties of the solid a closed triangle mesh bounds, unit density.
#pragma once

#include <array>

#include "bodies/stl_mesh.hpp"

namespace flotsam {

using Mat3d = std::array<std::array<double, 3>, 3>;

struct MeshMassProperties {
  double volume = 0.0;            // m^3 (the mass at unit density)
  Vec3d centroid{0.0, 0.0, 0.0};  // body frame, m
  Mat3d inertia{};                // inertia tensor about the centroid, m^5 (times density: kg m^2)
};

// Volume, centroid and inertia tensor by the divergence theorem: each volume
// integral of 1, x, y, z, x^2, ..., zx becomes a sum over the triangles
// (Eberly 2002, "Polyhedral Mass Properties (Revisited)", Geometric Tools;
// the same integrals as Mirtich 1996, J. Graphics Tools 1(2)). The mesh must
// be closed with outward normals, as read_stl returns it.
MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh);

}  // namespace flotsam
