#include "bodies/mesh_particles.hpp"

#include "bodies/lattice_shell.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flotsam {

std::vector<Vec3d> sample_mesh_particles(const MeshQuery& query, double spacing, int layers) {
  // The lattice over the mesh's bounds; the distance search stops at the
  // shell's depth, and only a point nearer than that asks whether it is inside.
  const auto signed_distance = [&](const Vec3d& p, double within) {
    const double d = query.distance(p, within);
    if (d >= within) return within;
    return query.inside(p) ? -d : d;
  };
  return sample_lattice_shell(query.lower(), query.upper(), spacing, layers, signed_distance, "mesh particles");
}

std::vector<Vec3d> sample_mesh_particles(const TriangleMesh& mesh, double spacing, int layers) {
  return sample_mesh_particles(MeshQuery(mesh), spacing, layers);
}

bool mesh_removes_water(const MeshQuery& query, const Vec3d& point, double spacing) {
  return query.distance(point, 0.5 * spacing) < 0.5 * spacing || query.inside(point);
}

}  // namespace flotsam
