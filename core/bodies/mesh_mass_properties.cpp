#include "bodies/mesh_mass_properties.hpp"

namespace flotsam {

namespace {

// Eberly 2002, "Subexpressions": for one coordinate w of the three corners,
// the sums f1, f2, f3 and the g's that the integrals over a triangle reduce to.
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  const double t0 = w0 + w1, t1 = w0 * w0, t2 = t1 + w1 * t0;
  Sub s{};
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

}  // namespace

MeshMassProperties mesh_mass_properties(const TriangleMesh& mesh) {
  // The integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the solid.
  // Integrated about the first vertex o (a hull far from its origin would
  // lose digits in x^2 - cx^2), then shifted back.
  const Vec3d o = mesh.vertices.empty() ? Vec3d{0.0, 0.0, 0.0} : mesh.vertices[0];
  const auto from_o = [&](std::uint32_t n) {
    const Vec3d& p = mesh.vertices[n];
    return Vec3d{p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  };
  std::array<double, 10> in{};
  for (const auto& [i, j, k] : mesh.triangles) {
    const Vec3d p0 = from_o(i), p1 = from_o(j), p2 = from_o(k);
    // d = (p1 - p0) x (p2 - p0): the triangle's outward normal times twice its area
    const double a1 = p1[0] - p0[0], b1 = p1[1] - p0[1], c1 = p1[2] - p0[2];
    const double a2 = p2[0] - p0[0], b2 = p2[1] - p0[1], c2 = p2[2] - p0[2];
    const double d0 = b1 * c2 - b2 * c1, d1 = a2 * c1 - a1 * c2, d2 = a1 * b2 - a2 * b1;
    const Sub x = subexpressions(p0[0], p1[0], p2[0]);
    const Sub y = subexpressions(p0[1], p1[1], p2[1]);
    const Sub z = subexpressions(p0[2], p1[2], p2[2]);
    in[0] += d0 * x.f1;
    in[1] += d0 * x.f2;
    in[2] += d1 * y.f2;
    in[3] += d2 * z.f2;
    in[4] += d0 * x.f3;
    in[5] += d1 * y.f3;
    in[6] += d2 * z.f3;
    in[7] += d0 * (p0[1] * x.g0 + p1[1] * x.g1 + p2[1] * x.g2);
    in[8] += d1 * (p0[2] * y.g0 + p1[2] * y.g1 + p2[2] * y.g2);
    in[9] += d2 * (p0[0] * z.g0 + p1[0] * z.g1 + p2[0] * z.g2);
  }
  // Eberly's constant factors: 1/6, 1/24 (first moments), 1/60 (squares), 1/120 (products)
  in[0] /= 6.0;
  for (int n = 1; n <= 3; ++n) in[n] /= 24.0;
  for (int n = 4; n <= 6; ++n) in[n] /= 60.0;
  for (int n = 7; n <= 9; ++n) in[n] /= 120.0;

  MeshMassProperties m;
  m.volume = in[0];
  const double cx = in[1] / in[0], cy = in[2] / in[0], cz = in[3] / in[0];  // from o
  m.centroid = {o[0] + cx, o[1] + cy, o[2] + cz};
  const double v = m.volume;
  // About the origin, then moved to the centroid (parallel axis theorem)
  m.inertia[0][0] = in[5] + in[6] - v * (cy * cy + cz * cz);
  m.inertia[1][1] = in[4] + in[6] - v * (cz * cz + cx * cx);
  m.inertia[2][2] = in[4] + in[5] - v * (cx * cx + cy * cy);
  m.inertia[0][1] = m.inertia[1][0] = -(in[7] - v * cx * cy);
  m.inertia[1][2] = m.inertia[2][1] = -(in[8] - v * cy * cz);
  m.inertia[0][2] = m.inertia[2][0] = -(in[9] - v * cz * cx);
  return m;
}

}  // namespace flotsam
