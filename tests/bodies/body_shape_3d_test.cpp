// 3D body shapes: signed distance, exact mass properties in closed form
// (against a mesh of the same solid by Eberly's integrals for the wedge),
// and the boundary particles on the cubic lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "bodies/body_shape_3d.hpp"
#include "bodies/mass_properties_3d.hpp"
#include "bodies/mesh_mass_properties.hpp"

namespace flotsam {
namespace {

ShapeSpec box_spec(double a, double b, double c) {
  ShapeSpec s;
  s.type = ShapeType::box;
  s.size = {a, b, c};
  return s;
}

TEST(BodyShape3D, BoxParticlesAreLayeredShellsHalfASpacingInside) {
  // 0.4 x 0.3 x 0.2 at dx 0.02, 3 layers: 20 x 15 x 10 cells less the 14 x 9 x 4 core
  const BodyShape3D box = make_body_shape_3d(box_spec(0.4, 0.3, 0.2));
  const double dx = 0.02;
  const std::vector<Vec3d> p = sample_body_particles_3d(box, dx, 3);
  EXPECT_EQ(p.size(), 20u * 15u * 10u - 14u * 9u * 4u);
  Vec3d lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const Vec3d& q : p) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], q[d]);
      hi[d] = std::max(hi[d], q[d]);
    }
    // Every particle within three spacings of the surface, inside it
    const double sd = signed_distance_3d(box, q);
    EXPECT_LT(sd, 0.0);
    EXPECT_GT(sd, -3 * dx);
  }
  const Vec3d half{0.2, 0.15, 0.1};
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(lo[d], -half[d] + 0.5 * dx, 1e-12) << d;
    EXPECT_NEAR(hi[d], half[d] - 0.5 * dx, 1e-12) << d;
  }
  // The particles' centre is the box's centre (a symmetric shell)
  std::vector<Eigen::Vector3d> points;
  for (const Vec3d& q : p) points.emplace_back(q[0], q[1], q[2]);
  const MassProperties3D mp = mass_properties_of_particles(points, 1.0);
  EXPECT_LT(mp.centre_of_mass.norm(), 1e-12);
}

TEST(BodyShape3D, BoxMassPropertiesInClosedForm) {
  const MeshMassProperties m = solid_properties_3d(make_body_shape_3d(box_spec(0.4, 0.3, 0.2)));
  EXPECT_NEAR(m.volume, 0.024, 1e-15);
  // I_xx = V (b^2 + c^2) / 12 at unit density
  EXPECT_NEAR(m.inertia[0][0], 0.024 * (0.09 + 0.04) / 12, 1e-15);
  EXPECT_NEAR(m.inertia[1][1], 0.024 * (0.16 + 0.04) / 12, 1e-15);
  EXPECT_NEAR(m.inertia[2][2], 0.024 * (0.16 + 0.09) / 12, 1e-15);
  EXPECT_EQ(m.inertia[0][1], 0.0);
}

TEST(BodyShape3D, SphereAndCylinderOnAnAxis) {
  ShapeSpec s;
  s.type = ShapeType::sphere;
  s.diameter = 0.2;
  const BodyShape3D sphere = make_body_shape_3d(s);
  const MeshMassProperties ms = solid_properties_3d(sphere);
  const double v = 4.0 / 3.0 * std::numbers::pi * 1e-3;
  EXPECT_NEAR(ms.volume, v, 1e-15);
  EXPECT_NEAR(ms.inertia[1][1], 0.4 * v * 0.01, 1e-16);
  EXPECT_NEAR(signed_distance_3d(sphere, {0.0, 0.0, 0.0}), -0.1, 1e-15);
  EXPECT_NEAR(signed_distance_3d(sphere, {0.3, 0.0, 0.4}), 0.4, 1e-15);

  // A cylinder along (1, 1, 0): about its axis V r^2 / 2, across it V (3 r^2 + L^2) / 12
  ShapeSpec c;
  c.type = ShapeType::cylinder;
  c.diameter = 0.2;
  c.length = 0.5;
  c.axis = {1.0, 1.0, 0.0};
  const BodyShape3D cyl = make_body_shape_3d(c);
  const MeshMassProperties mc = solid_properties_3d(cyl);
  const double vc = std::numbers::pi * 0.01 * 0.5;
  EXPECT_NEAR(mc.volume, vc, 1e-15);
  const double a = std::sqrt(0.5);
  const double along = a * a * (mc.inertia[0][0] + mc.inertia[0][1] + mc.inertia[1][0] + mc.inertia[1][1]);
  EXPECT_NEAR(along, 0.5 * vc * 0.01, 1e-15);
  EXPECT_NEAR(mc.inertia[2][2], vc * (3 * 0.01 + 0.25) / 12, 1e-15);
  // On the axis beyond the end: the distance to the end disc
  EXPECT_NEAR(signed_distance_3d(cyl, {0.3 * a, 0.3 * a, 0.0}), 0.05, 1e-12);
  // Beside the middle: the distance to the curved side
  EXPECT_NEAR(signed_distance_3d(cyl, {0.0, 0.0, 0.35}), 0.25, 1e-12);
  Vec3d lo, hi;
  body_bounds_3d(cyl, lo, hi);
  EXPECT_NEAR(hi[0], 0.1 * a + 0.25 * a, 1e-12);
  EXPECT_NEAR(hi[2], 0.1, 1e-12);
  EXPECT_THROW(make_body_shape_3d([] {
                 ShapeSpec z;
                 z.type = ShapeType::cylinder;
                 z.axis = {0.0, 0.0, 0.0};
                 return z;
               }()),
               std::invalid_argument);
}

// A cylinder along y is sampled in slices across y, each the 2D disc's
// particles (x, z) = 2D (x, y): a cylinder spanning a flume section's
// period is the 2D section's body in every slice. D = 0.5 at dx 0.1 (the
// moored buoy's CI size), 4 layers: 0.8 m long, all 8 slices within 4
// spacings of an end, so whole discs, as the 2D disc (its 4 rings reach the
// centre); 2 m long with 2 layers: the 2 end slices at each end whole, the
// 16 between 2 rings. Fails if the cylinder is cut from a lattice again (the
// 3D buoy then had 21 particles per slice against the 2D disc's 20).
TEST(BodyShape3D, CylinderSlicesAreTheTwoDimensionalDisc) {
  ShapeSpec c;
  c.type = ShapeType::cylinder;
  c.diameter = 0.5;
  c.length = 0.8;
  c.axis = {0.0, 1.0, 0.0};
  BodyShape disc;
  disc.circle = true;
  disc.radius = 0.25;
  auto slices = [](const std::vector<Vec3d>& p) {
    std::map<long, std::vector<std::pair<double, double>>> by_y;  // slice (y in mm) -> sorted (x, z)
    for (const Vec3d& q : p) by_y[std::lround(q[1] * 1000)].emplace_back(q[0], q[2]);
    for (auto& [y, pts] : by_y) std::sort(pts.begin(), pts.end());
    return by_y;
  };
  auto as_pairs = [](const std::vector<Vec2d>& p) {
    std::vector<std::pair<double, double>> out;
    for (const Vec2d& q : p) out.emplace_back(q[0], q[1]);
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto whole = as_pairs(sample_body_particles(disc, 0.1, 4));
  ASSERT_EQ(whole.size(), 20u);  // rings of 13 and 6, the centre
  const auto short_slices = slices(sample_body_particles_3d(make_body_shape_3d(c), 0.1, 4));
  ASSERT_EQ(short_slices.size(), 8u);
  for (const auto& [y, pts] : short_slices) {
    EXPECT_EQ(std::abs(y) % 100, 50) << y;  // at (j + 1/2) dx - L/2
    EXPECT_EQ(pts, whole) << "slice at y = " << y << " mm";
  }

  c.length = 2.0;
  const auto rings = as_pairs(sample_body_particles(disc, 0.1, 2));
  const auto full = as_pairs(sample_body_particles(disc, 0.1, 10));
  ASSERT_LT(rings.size(), full.size());
  const auto long_slices = slices(sample_body_particles_3d(make_body_shape_3d(c), 0.1, 2));
  ASSERT_EQ(long_slices.size(), 20u);
  for (const auto& [y, pts] : long_slices) EXPECT_EQ(pts, std::abs(y) > 800 ? full : rings) << y;
}

// The wedge as a closed triangle mesh (its outline extruded along y), for Eberly's integrals.
TriangleMesh prism_mesh(const std::vector<Vec2d>& outline, double length) {
  TriangleMesh m;
  const auto n = static_cast<std::uint32_t>(outline.size());
  for (double y : {-0.5 * length, 0.5 * length})
    for (const Vec2d& q : outline) m.vertices.push_back({q[0], y, q[1]});
  // The outline runs counter-clockwise in (x, z), whose normal is -y: the y = -L/2
  // cap keeps its order, the other is reversed, the sides run each edge back.
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, i, i + 1});
    m.triangles.push_back({n, n + i + 1, n + i});
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({j, i, n + i});
    m.triangles.push_back({j, n + i, n + j});
  }
  return m;
}

TEST(BodyShape3D, WedgePrismAgreesWithEberlysIntegrals) {
  ShapeSpec w;
  w.type = ShapeType::wedge;
  w.deadrise_deg = 25.0;
  w.breadth = 0.5;
  w.height = 0.3;
  w.length = 0.8;
  const BodyShape3D wedge = make_body_shape_3d(w);
  const MeshMassProperties a = solid_properties_3d(wedge);
  const MeshMassProperties b = mesh_mass_properties(prism_mesh(wedge.profile.polygon, w.length));
  ASSERT_GT(b.volume, 0.0);
  EXPECT_NEAR(a.volume, b.volume, 1e-14);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.centroid[d], b.centroid[d], 1e-14) << d;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.inertia[r][c], b.inertia[r][c], 1e-14) << r << c;
  // 2D area times the length; the keel apex at the origin, inside the solid just above it
  EXPECT_NEAR(a.volume, area_moments(wedge.profile).area * 0.8, 1e-14);
  EXPECT_LT(signed_distance_3d(wedge, {0.0, 0.0, 0.01}), 0.0);
  EXPECT_NEAR(signed_distance_3d(wedge, {0.0, 0.5, 0.2}), 0.1, 1e-12);
}

TEST(BodyShape3D, PolygonIsTwoDimensionalOnly) {
  ShapeSpec p;
  p.type = ShapeType::polygon;
  EXPECT_THROW(make_body_shape_3d(p), std::invalid_argument);
}

}  // namespace
}  // namespace flotsam
