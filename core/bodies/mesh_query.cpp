#include "bodies/mesh_query.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotsam {

namespace {

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3d& a) { return std::sqrt(dot(a, a)); }

// Squared distance from p to triangle abc: the closest point by the Voronoi
// regions of its corners, edges and face (Ericson 2005, "Real-Time Collision
// Detection", 5.1.5, ClosestPtPointTriangle).
double squared_distance_to_triangle(const Vec3d& p, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  const Vec3d ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const auto at = [&](double v, double w) {  // a + v ab + w ac
    const Vec3d q{a[0] + v * ab[0] + w * ac[0], a[1] + v * ab[1] + w * ac[1], a[2] + v * ab[2] + w * ac[2]};
    const Vec3d d = sub(p, q);
    return dot(d, d);
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dot(ap, ap);  // corner a
  const Vec3d bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dot(bp, bp);  // corner b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);  // edge ab
  const Vec3d cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dot(cp, cp);  // corner c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {  // edge bc
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = 1 / (va + vb + vc);  // the face
  return at(vb * denom, vc * denom);
}

// Squared distance from p to the box [lo, hi] (0 inside it).
double squared_distance_to_box(const Vec3d& p, const Vec3d& lo, const Vec3d& hi) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    const double g = std::max({lo[d] - p[d], 0.0, p[d] - hi[d]});
    s += g * g;
  }
  return s;
}

}  // namespace

MeshQuery::MeshQuery(TriangleMesh mesh) : mesh_(std::move(mesh)) {
  // Bounds, and each triangle's
  lower_ = upper_ = mesh_.vertices.at(0);
  for (const Vec3d& p : mesh_.vertices) {
    for (int d = 0; d < 3; ++d) lower_[d] = std::min(lower_[d], p[d]), upper_[d] = std::max(upper_[d], p[d]);
  }
  size_ = std::max({upper_[0] - lower_[0], upper_[1] - lower_[1], upper_[2] - lower_[2]});
  box_.reserve(mesh_.triangles.size());
  for (const auto& t : mesh_.triangles) {
    std::array<Vec3d, 2> b{mesh_.vertices[t[0]], mesh_.vertices[t[0]]};
    for (std::uint32_t v : t) {
      for (int d = 0; d < 3; ++d) b[0][d] = std::min(b[0][d], mesh_.vertices[v][d]), b[1][d] = std::max(b[1][d], mesh_.vertices[v][d]);
    }
    box_.push_back(b);
  }

  // Grid: about two cells per triangle (most cells of a hull's box are empty
  // inside or outside it), cubic where the sides allow, at most 256 a side.
  const double target = std::clamp(2.0 * static_cast<double>(mesh_.triangles.size()), 8.0, 4.0e6);
  Vec3d side{};
  for (int d = 0; d < 3; ++d) side[d] = std::max(upper_[d] - lower_[d], 1e-3 * size_);
  const double edge = std::cbrt(side[0] * side[1] * side[2] / target);
  for (int d = 0; d < 3; ++d) {
    cells_[d] = static_cast<int>(std::clamp(std::ceil(side[d] / edge), 1.0, 256.0));
    cell_size_[d] = side[d] / cells_[d];
  }

  // Triangles into every cell their box overlaps (counted, then filled: CSR)
  const std::size_t n_cells = std::size_t(cells_[0]) * cells_[1] * cells_[2];
  first_.assign(n_cells + 1, 0);
  const auto each_cell = [&](const std::array<Vec3d, 2>& b, auto&& visit) {
    for (int k = cell_of(b[0][2], 2); k <= cell_of(b[1][2], 2); ++k)
      for (int j = cell_of(b[0][1], 1); j <= cell_of(b[1][1], 1); ++j)
        for (int i = cell_of(b[0][0], 0); i <= cell_of(b[1][0], 0); ++i) visit(cell_index(i, j, k));
  };
  for (const auto& b : box_) each_cell(b, [&](std::size_t c) { ++first_[c + 1]; });
  for (std::size_t c = 0; c < n_cells; ++c) first_[c + 1] += first_[c];
  items_.resize(first_[n_cells]);
  std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
  for (std::size_t t = 0; t < box_.size(); ++t)
    each_cell(box_[t], [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(t); });

  // Each cell's index (Chebyshev) distance to the nearest cell that holds a
  // triangle: a breadth-first search from those over the 26 neighbours
  empty_rings_.assign(n_cells, -1);
  std::vector<std::size_t> front;
  for (std::size_t c = 0; c < n_cells; ++c)
    if (first_[c + 1] > first_[c]) empty_rings_[c] = 0, front.push_back(c);
  for (int ring = 1; !front.empty(); ++ring) {
    std::vector<std::size_t> next;
    for (const std::size_t c : front) {
      const int i = static_cast<int>(c % cells_[0]), j = static_cast<int>(c / cells_[0] % cells_[1]),
                k = static_cast<int>(c / (std::size_t(cells_[0]) * cells_[1]));
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj, e = k + dk;
            if (a < 0 || b < 0 || e < 0 || a >= cells_[0] || b >= cells_[1] || e >= cells_[2]) continue;
            const std::size_t n = cell_index(a, b, e);
            if (empty_rings_[n] < 0) empty_rings_[n] = ring, next.push_back(n);
          }
    }
    front = std::move(next);
  }
}

int MeshQuery::cell_of(double x, int axis) const {
  const double f = std::floor((x - lower_[axis]) / cell_size_[axis]);
  if (!(f > 0)) return 0;  // below the grid, or NaN
  return f >= cells_[axis] - 1 ? cells_[axis] - 1 : static_cast<int>(f);
}

double MeshQuery::distance(const Vec3d& point, double within) const {
  // Rings of cells around the point's (clamped) cell, nearest first, until
  // every cell not yet searched is farther than the best distance so far.
  const std::array<int, 3> c{cell_of(point[0], 0), cell_of(point[1], 1), cell_of(point[2], 2)};
  // Rings nearer than the nearest cell with a triangle are skipped.
  const int empty = empty_rings_[cell_index(c[0], c[1], c[2])];
  double best2 = within * within;
  for (int ring = 0;; ++ring) {
    std::array<int, 3> lo{}, hi{};
    for (int d = 0; d < 3; ++d) lo[d] = std::max(c[d] - ring, 0), hi[d] = std::min(c[d] + ring, cells_[d] - 1);
    for (int k = ring < empty ? hi[2] + 1 : lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != ring) continue;  // searched
          const std::size_t cell = cell_index(i, j, k);
          if (first_[cell] == first_[cell + 1]) continue;
          const Vec3d cell_lo{lower_[0] + i * cell_size_[0], lower_[1] + j * cell_size_[1], lower_[2] + k * cell_size_[2]};
          const Vec3d cell_hi{cell_lo[0] + cell_size_[0], cell_lo[1] + cell_size_[1], cell_lo[2] + cell_size_[2]};
          if (squared_distance_to_box(point, cell_lo, cell_hi) >= best2) continue;  // no nearer triangle part here
          for (std::uint32_t n = first_[cell]; n < first_[cell + 1]; ++n) {
            const std::uint32_t t = items_[n];
            if (squared_distance_to_box(point, box_[t][0], box_[t][1]) >= best2) continue;
            const auto& tri = mesh_.triangles[t];
            best2 = std::min(best2, squared_distance_to_triangle(point, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]],
                                                                 mesh_.vertices[tri[2]]));
          }
        }
      }
    }
    // The cells not yet searched lie beyond a side of this block: the point
    // is at least the gap to the nearest such side away from them.
    double gap = std::numeric_limits<double>::infinity();
    for (int d = 0; d < 3; ++d) {
      if (lo[d] > 0) gap = std::min(gap, std::max(0.0, point[d] - (lower_[d] + lo[d] * cell_size_[d])));
      if (hi[d] < cells_[d] - 1) gap = std::min(gap, std::max(0.0, lower_[d] + (hi[d] + 1) * cell_size_[d] - point[d]));
    }
    if (gap == std::numeric_limits<double>::infinity() || gap * gap >= best2) break;
  }
  return std::sqrt(best2);
}

MeshQuery::Ray MeshQuery::ray_parity(const Vec3d& p, int a) const {
  const int u = (a + 1) % 3, v = (a + 2) % 3;
  const double tol_area = 1e-12 * size_ * size_, tol_length = 1e-12 * size_;
  if (p[u] < lower_[u] || p[u] > upper_[u] || p[v] < lower_[v] || p[v] > upper_[v] || p[a] > upper_[a])
    return Ray::outside;  // the ray misses the bounds
  std::array<int, 3> c{};
  c[u] = cell_of(p[u], u);
  c[v] = cell_of(p[v], v);
  bool odd = false;
  for (c[a] = cell_of(p[a], a); c[a] < cells_[a]; ++c[a]) {
    const std::size_t cell = cell_index(c[0], c[1], c[2]);
    for (std::uint32_t n = first_[cell]; n < first_[cell + 1]; ++n) {
      const std::uint32_t t = items_[n];
      if (box_[t][1][a] < p[a] - tol_length) continue;  // behind the point
      const auto& tri = mesh_.triangles[t];
      const Vec3d &A = mesh_.vertices[tri[0]], &B = mesh_.vertices[tri[1]], &C = mesh_.vertices[tri[2]];
      // Twice the signed areas of the point's projection with each edge, in the (u, v) plane
      const auto edge = [&](const Vec3d& s, const Vec3d& e) {
        return (e[u] - s[u]) * (p[v] - s[v]) - (e[v] - s[v]) * (p[u] - s[u]);
      };
      const double ea = edge(B, C), eb = edge(C, A), ec = edge(A, B);  // opposite A, B, C
      const double hi = std::max({ea, eb, ec}), lo = std::min({ea, eb, ec});
      if (hi > tol_area && lo < -tol_area) continue;  // the ray passes clear of the triangle
      if (!(lo > tol_area || hi < -tol_area)) return Ray::unsure;  // grazes an edge or a corner, or edge-on
      // Where the ray crosses: barycentric weights are the areas over their sum
      const double s = ea + eb + ec;
      const double x = (ea * A[a] + eb * B[a] + ec * C[a]) / s;
      if (cell_of(x, a) != c[a]) continue;  // counted in its own cell
      if (std::abs(x - p[a]) <= tol_length) return Ray::unsure;  // on the surface
      if (x > p[a]) odd = !odd;
    }
  }
  return odd ? Ray::inside : Ray::outside;
}

bool MeshQuery::winding_number_inside(const Vec3d& p) const {
  // Sum of the solid angles the triangles subtend at p, over 4 pi: 1 inside a
  // closed outward mesh, 0 outside (Jacobson, Kavan & Sorkine-Hornung 2013);
  // each solid angle from tan(omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c|
  // + (b.c)|a| + (c.a)|b|) (Van Oosterom & Strackee 1983, IEEE Trans. Biomed. Eng. 30).
  double omega = 0;
  for (const auto& tri : mesh_.triangles) {
    const Vec3d a = sub(mesh_.vertices[tri[0]], p), b = sub(mesh_.vertices[tri[1]], p), c = sub(mesh_.vertices[tri[2]], p);
    const double la = norm(a), lb = norm(b), lc = norm(c);
    const double num = dot(a, cross(b, c));
    const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
    omega += 2 * std::atan2(num, den);
  }
  return omega / (4 * std::numbers::pi) > 0.5;
}

bool MeshQuery::inside(const Vec3d& p) const {
  for (int d = 0; d < 3; ++d)
    if (p[d] < lower_[d] || p[d] > upper_[d]) return false;
  for (const int axis : {2, 0, 1}) {
    const Ray r = ray_parity(p, axis);
    if (r != Ray::unsure) return r == Ray::inside;
  }
  return winding_number_inside(p);
}

}  // namespace flotsam
