// Wall sensors (measure/wall_sensor.hpp) on still water whose particles
// carry the hydrostatic pressure p = rho g (H - y) exactly: every term of
// the extrapolation p_f + rho_f g . (s - r_f) is then rho g (H - y_s), so a
// sensor reads rho g (depth) to float rounding wherever the face is wet,
// with a one-sided support at the wall and near the surface alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "measure/wall_sensor.hpp"

namespace flotsam {
namespace {

constexpr double rho = 1000.0, g = 9.81;

// Still water on a square lattice of spacing dx filling [0, width] x [0, depth]
// (3D: [0, width] x [0, breadth] x [0, depth], z up), hydrostatic pressure.
Snapshot still_water(int dimension, double dx, double width, double breadth, double depth) {
  Snapshot s;
  s.dimension = dimension;
  const int ni = static_cast<int>(std::lround(width / dx)), nj = dimension == 3 ? static_cast<int>(std::lround(breadth / dx)) : 1;
  const int nk = static_cast<int>(std::lround(depth / dx));
  for (int k = 0; k < nk; ++k)
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < ni; ++i) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, v = (k + 0.5) * dx;
        s.x.push_back(float(x));
        if (dimension == 3) {
          s.y.push_back(float(y));
          s.z.push_back(float(v));
        } else {
          s.y.push_back(float(v));
        }
        s.kind.push_back(0);
        s.pressure.push_back(float(rho * g * (depth - v)));
        s.density.push_back(float(rho));
      }
  return s;
}

WallSensorOptions options(int dimension, double dx) {
  WallSensorOptions o{KernelType::wendland, 1.3 * dx, dx, {0.0, -g, 0.0}};
  if (dimension == 3) o.gravity = {0.0, 0.0, -g};
  return o;
}

TEST(WallSensor, ReadsRhoGDepthOnTheWallsOfStillWater2D) {
  const double dx = 0.01, H = 0.5;
  const Snapshot s = still_water(2, dx, 1.0, 0.0, H);
  const std::vector<WallSensorSite> sites = {
      {{1.0, 0.2, 0.0}, {-1.0, 0.0, 0.0}, 0.0},   // far wall, 0.3 m deep
      {{0.0, 0.45, 0.0}, {1.0, 0.0, 0.0}, 0.0},   // near wall, 5 cm below the surface
      {{0.5, 0.0, 0.0}, {0.0, 1.0, 0.0}, 0.0},    // floor
      {{1.0, 0.2, 0.0}, {-1.0, 0.0, 0.0}, 0.1},   // far wall, a 10 cm face (linear field: its centre's value)
      {{0.0, 0.003, 0.0}, {1.0, 0.0, 0.0}, 0.0},  // in the corner with the floor
  };
  const std::vector<double> p = wall_sensor_pressures(s, sites, options(2, dx));
  ASSERT_EQ(p.size(), sites.size());
  const double depth[] = {0.3, 0.05, H, 0.3, H - 0.003};
  for (std::size_t k = 0; k < sites.size(); ++k)
    EXPECT_NEAR(p[k], rho * g * depth[k], 1e-4 * rho * g * H) << "sensor " << k;
}

// A sensor whose face reaches out of the water averages the wet part with 0
// for the dry part; dry all over it reads NaN.
TEST(WallSensor, DryPartOfTheFaceReadsZeroAndADrySensorNaN) {
  const double dx = 0.01, H = 0.5;
  const Snapshot s = still_water(2, dx, 1.0, 0.0, H);
  const WallSensorOptions o = options(2, dx);
  const WallSensorSite across{{1.0, 0.5, 0.0}, {-1.0, 0.0, 0.0}, 0.2};  // from 0.4 to 0.6 m
  const std::vector<Vec3d> points = sensor_face_points(across, 2, dx);
  ASSERT_EQ(points.size(), 80u);  // pieces of dx / 4
  // Wet: a fluid particle within 2h; the top particle is at H - dx / 2.
  double expected = 0.0;
  for (const Vec3d& q : points) {
    const double reach = 2.0 * o.smoothing_length;
    const double dxw = 1.0 - 0.995;  // to the nearest column
    const double dy = std::max(0.0, q[1] - (H - 0.5 * dx));
    if (dxw * dxw + dy * dy < reach * reach) expected += rho * g * (H - q[1]);
  }
  expected /= static_cast<double>(points.size());
  const std::vector<double> p = wall_sensor_pressures(s, {across, {{1.0, 0.9, 0.0}, {-1.0, 0.0, 0.0}, 0.1}}, o);
  EXPECT_NEAR(p[0], expected, 1e-4 * rho * g * H);
  EXPECT_GT(p[0], 0.0);
  EXPECT_TRUE(std::isnan(p[1]));
}

TEST(WallSensor, ReadsRhoGDepthOnTheWallsOfStillWater3D) {
  const double dx = 0.02, H = 0.3;
  const Snapshot s = still_water(3, dx, 0.4, 0.2, H);
  const std::vector<WallSensorSite> sites = {
      {{0.4, 0.1, 0.1}, {-1.0, 0.0, 0.0}, 0.0},   // far end wall, 0.2 m deep
      {{0.2, 0.0, 0.15}, {0.0, 1.0, 0.0}, 0.06},  // side wall, a 6 cm disc
      {{0.2, 0.1, 0.0}, {0.0, 0.0, 1.0}, 0.04},   // floor
  };
  const std::vector<double> p = wall_sensor_pressures(s, sites, options(3, dx));
  const double depth[] = {0.2, 0.15, H};
  for (std::size_t k = 0; k < sites.size(); ++k)
    EXPECT_NEAR(p[k], rho * g * depth[k], 1e-4 * rho * g * H) << "sensor " << k;
  // The disc's points lie in the wall's plane, inside the rim, and cover it
  // (pi/4 of the n x n grid of pieces dx / 4).
  const std::vector<Vec3d> disc = sensor_face_points(sites[1], 3, dx);
  const int n = 12;  // 0.06 / (dx / 4)
  EXPECT_NEAR(static_cast<double>(disc.size()), 0.25 * std::numbers::pi * n * n, 0.1 * n * n);
  for (const Vec3d& q : disc) {
    EXPECT_DOUBLE_EQ(q[1], 0.0);
    EXPECT_LE(std::hypot(q[0] - 0.2, q[2] - 0.15), 0.03 + 1e-12);
  }
}

}  // namespace
}  // namespace flotsam
