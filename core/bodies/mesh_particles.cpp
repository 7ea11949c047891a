#include "bodies/mesh_particles.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flotsam {

std::vector<Vec3d> sample_mesh_particles(const MeshQuery& query, double spacing, int layers) {
  if (!(spacing > 0) || !std::isfinite(spacing)) throw std::invalid_argument("mesh particles: spacing must be positive");
  if (layers < 1) throw std::invalid_argument("mesh particles: layers must be at least 1");
  const Vec3d& lower = query.lower();
  const Vec3d& upper = query.upper();
  // Lattice points whose centre lies within the bounds, per axis
  std::array<long long, 3> count{};
  double total = 1;
  for (int d = 0; d < 3; ++d) {
    const double n = std::ceil((upper[d] - lower[d]) / spacing);
    total *= n;
    count[d] = static_cast<long long>(std::min(n, 1e9));
  }
  if (total > 1e9)
    throw std::invalid_argument("mesh particles: spacing " + std::to_string(spacing) + " m puts " +
                                std::to_string(total) + " lattice points in the mesh's bounds (at most 1e9)");

  // Keep a point closer than `layers` spacings to the surface and inside it;
  // one on the surface (within 1e-9 spacing) is not inside. Slices of
  // constant z in parallel (OpenMP), joined in lattice order.
  const double depth = layers * spacing;
  std::vector<std::vector<Vec3d>> slice(static_cast<std::size_t>(count[2]));
#pragma omp parallel for schedule(dynamic)
  for (long long k = 0; k < count[2]; ++k) {
    for (long long j = 0; j < count[1]; ++j) {
      for (long long i = 0; i < count[0]; ++i) {
        const Vec3d p{lower[0] + (static_cast<double>(i) + 0.5) * spacing, lower[1] + (static_cast<double>(j) + 0.5) * spacing,
                      lower[2] + (static_cast<double>(k) + 0.5) * spacing};
        const double d = query.distance(p, depth);
        if (d < depth && d > 1e-9 * spacing && query.inside(p)) slice[static_cast<std::size_t>(k)].push_back(p);
      }
    }
  }
  std::vector<Vec3d> out;
  for (const auto& s : slice) out.insert(out.end(), s.begin(), s.end());
  return out;
}

std::vector<Vec3d> sample_mesh_particles(const TriangleMesh& mesh, double spacing, int layers) {
  return sample_mesh_particles(MeshQuery(mesh), spacing, layers);
}

bool mesh_removes_water(const MeshQuery& query, const Vec3d& point, double spacing) {
  return query.distance(point, 0.5 * spacing) < 0.5 * spacing || query.inside(point);
}

}  // namespace flotsam
