// Point queries against a closed triangle mesh: inside or not, distance and
// signed distance to its surface, through a uniform grid of the triangles'
// bounding boxes.
#pragma once

#include <limits>
#include <vector>

#include "bodies/stl_mesh.hpp"

namespace flotsam {

class MeshQuery {
 public:
  // `mesh` closed with outward normals, as read_stl returns it.
  explicit MeshQuery(TriangleMesh mesh);

  const TriangleMesh& mesh() const { return mesh_; }
  // Axis-aligned bounds of the vertices, body frame, m.
  const Vec3d& lower() const { return lower_; }
  const Vec3d& upper() const { return upper_; }

  // Whether `point` lies inside the solid: the parity of the crossings of a
  // ray along +z (then +x, then +y where a ray grazes an edge or a vertex, or
  // the point is on the surface), and the generalised winding number
  // (Jacobson et al. 2013, SIGGRAPH, with Van Oosterom & Strackee's 1983
  // solid angle of a triangle) where all three graze.
  bool inside(const Vec3d& point) const;

  // Distance from `point` to the surface, m; `within` where the surface is
  // farther than `within` (the search stops there).
  double distance(const Vec3d& point, double within = std::numeric_limits<double>::infinity()) const;

  // < 0 inside, m.
  double signed_distance(const Vec3d& point) const { return inside(point) ? -distance(point) : distance(point); }

 private:
  enum class Ray { outside, inside, unsure };
  Ray ray_parity(const Vec3d& point, int axis) const;
  bool winding_number_inside(const Vec3d& point) const;
  int cell_of(double x, int axis) const;
  std::size_t cell_index(int i, int j, int k) const { return (std::size_t(k) * cells_[1] + j) * cells_[0] + i; }

  TriangleMesh mesh_;
  Vec3d lower_{}, upper_{};
  double size_ = 0;                         // the bounds' largest side: the scale of the tolerances
  std::array<int, 3> cells_{};              // grid cells along x, y, z over the bounds
  Vec3d cell_size_{};                       // m
  std::vector<std::array<Vec3d, 2>> box_;   // each triangle's bounds
  std::vector<std::uint32_t> first_;        // cell c holds triangles items_[first_[c] .. first_[c + 1])
  std::vector<std::uint32_t> items_;
  std::vector<int> empty_rings_;            // per cell: the rings of cells round it that hold no triangle
};

}  // namespace flotsam
