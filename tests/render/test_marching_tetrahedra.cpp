// marching_tetrahedra (render/marching_tetrahedra.hpp): a plane field gives
// the plane exactly, with the normal out of the region above iso; a sphere
// field gives a closed surface (every edge in exactly two triangles) on the
// sphere, its area within 3% of 4 pi R^2.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include "marching_tetrahedra.hpp"

using namespace flotsam::render;

namespace {

// A lattice of n^3 points step apart from origin, S(x) = field(x), F = 2 S
template <class F>
VolumeSplat sample(const VolumeGrid& g, F&& field) {
  VolumeSplat v;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double s = field(g.point(i, j, k));
        v.kernel_sum.push_back(s);
        v.weighted.push_back(2.0 * s);
      }
  return v;
}

}  // namespace

TEST(MarchingTetrahedra, PlaneFieldGivesThePlaneWithTheOutwardNormal) {
  const VolumeGrid g{{0.0, 0.0, 0.0}, 0.1, {6, 5, 7}};
  // S = 0.97 - z: the region S >= 1/2 below z = 0.47 (between lattice planes)
  const VolumeSplat v = sample(g, [](const std::array<double, 3>& x) { return 1.0 - x[2] - 0.03; });
  const std::vector<float> tri = marching_tetrahedra(g, v, 0.5);
  ASSERT_FALSE(tri.empty());
  ASSERT_EQ(tri.size() % (3 * kSurfaceVertexFloats), 0u);
  double area = 0.0;
  for (std::size_t t = 0; t < tri.size(); t += 3 * kSurfaceVertexFloats) {
    for (int c = 0; c < 3; ++c) {
      const float* p = &tri[t + static_cast<std::size_t>(c) * kSurfaceVertexFloats];
      EXPECT_NEAR(p[2], 0.47, 1e-6);                                    // on the plane
      EXPECT_NEAR(p[3], 0.0, 1e-6);  // up: out of the water
      EXPECT_NEAR(p[4], 0.0, 1e-6);
      EXPECT_NEAR(p[5], 1.0, 1e-6);
      EXPECT_NEAR(p[6], 2.0, 1e-5);                                     // F / S
    }
    const float* a = &tri[t];
    const float* b = a + kSurfaceVertexFloats;
    const float* c = b + kSurfaceVertexFloats;
    const double ux = b[0] - a[0], uy = b[1] - a[1], wx = c[0] - a[0], wy = c[1] - a[1];
    area += 0.5 * std::abs(ux * wy - uy * wx);
  }
  EXPECT_NEAR(area, 0.5 * 0.4, 1e-5);  // the lattice's 0.5 x 0.4 m cross-section, once
}

TEST(MarchingTetrahedra, SphereIsClosedAndOnTheSphere) {
  constexpr double R = 0.3, step = 0.04;
  const VolumeGrid g{{-0.5, -0.5, -0.5}, step, {26, 26, 26}};
  // S = 1 - r / (2R): S = 1/2 on the sphere of radius R
  const VolumeSplat v = sample(g, [](const std::array<double, 3>& x) {
    return 1.0 - std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) / (2.0 * R);
  });
  const std::vector<float> tri = marching_tetrahedra(g, v, 0.5);
  ASSERT_GT(tri.size(), 100u * 3 * kSurfaceVertexFloats);
  using Point = std::tuple<float, float, float>;
  std::map<std::pair<Point, Point>, int> edges;
  double area = 0.0;
  std::size_t degenerate = 0;
  for (std::size_t t = 0; t < tri.size(); t += 3 * kSurfaceVertexFloats) {
    std::array<Point, 3> p;
    for (int c = 0; c < 3; ++c) {
      const float* q = &tri[t + static_cast<std::size_t>(c) * kSurfaceVertexFloats];
      p[static_cast<std::size_t>(c)] = {q[0], q[1], q[2]};
      const double r = std::sqrt(1.0 * q[0] * q[0] + 1.0 * q[1] * q[1] + 1.0 * q[2] * q[2]);
      EXPECT_NEAR(r, R, 0.1 * step);  // linear interpolation of a cone: within a tenth of a step
      // The normal points outwards (along +x / r)
      EXPECT_GT((q[0] * q[3] + q[1] * q[4] + q[2] * q[5]) / r, 0.99);
    }
    const std::array<double, 3> u{std::get<0>(p[1]) - std::get<0>(p[0]), std::get<1>(p[1]) - std::get<1>(p[0]),
                                  std::get<2>(p[1]) - std::get<2>(p[0])};
    const std::array<double, 3> w{std::get<0>(p[2]) - std::get<0>(p[0]), std::get<1>(p[2]) - std::get<1>(p[0]),
                                  std::get<2>(p[2]) - std::get<2>(p[0])};
    const std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double a = 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    area += a;
    if (a == 0.0) ++degenerate;
    for (int e = 0; e < 3; ++e) {
      Point x = p[static_cast<std::size_t>(e)], y = p[static_cast<std::size_t>((e + 1) % 3)];
      if (y < x) std::swap(x, y);
      ++edges[{x, y}];
    }
  }
  std::size_t open = 0;
  for (const auto& [edge, count] : edges)
    if (count != 2) ++open;
  EXPECT_EQ(open, 0u) << "of " << edges.size() << " edges (" << degenerate << " degenerate triangles)";
  EXPECT_NEAR(area, 4.0 * std::numbers::pi * R * R, 0.03 * 4.0 * std::numbers::pi * R * R);
}
