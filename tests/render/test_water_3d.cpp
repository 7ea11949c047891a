// water_picture_3d (render/water_3d.hpp), no GL: the surface of a block of
// water lies where the block ends (within a spacing), flat against the
// tank's walls and floor (the mirror images) and, with a slice, only
// on the plane's far side from the eye; the slice's corners are on its
// plane, its texels hold S about 1 and the field (hydrostatic pressure)
// inside the water; the same frame gives the same numbers; no surface when
// the water is drawn as particles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "marching_tetrahedra.hpp"
#include "water_3d.hpp"

using namespace flotsam;
using namespace flotsam::render;

namespace {

constexpr double kDx = 0.04, kDepth = 0.4, kRhoG = 1000.0 * 9.81;

// Water 1.0 x 0.6 x 0.4 m (particle centres dx/2 from the faces), one wall and one body particle
Snapshot water_frame() {
  Snapshot s;
  s.dimension = 3;
  auto add = [&](double x, double y, double z, std::uint8_t kind) {
    s.x.push_back(static_cast<float>(x)), s.y.push_back(static_cast<float>(y)), s.z.push_back(static_cast<float>(z));
    s.vx.push_back(0.0f), s.vy.push_back(0.0f), s.vz.push_back(0.0f);
    s.pressure.push_back(static_cast<float>(kRhoG * (kDepth - z)));
    s.density.push_back(1000.0f), s.kind.push_back(kind), s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
  };
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 15; ++j)
      for (int k = 0; k < 10; ++k) add(0.02 + kDx * i, 0.02 + kDx * j, 0.02 + kDx * k, 0);
  add(0.5, 0.3, -0.02, 1);
  add(0.5, 0.3, 0.6, 2);
  return s;
}

FrameStyle style() {
  FrameStyle st;
  st.dimension = 3;
  st.field = Field::pressure;
  st.spacing = kDx;
  st.tank_max = {1.0, 0.6, 0.8};
  return st;
}

}  // namespace

TEST(Water3d, SurfaceWhereTheBlockEnds) {
  const Snapshot f = water_frame();
  const FrameStyle st = style();
  const WaterPicture3d w = water_picture_3d(f, st, {-1.0, -2.0, 1.5});
  ASSERT_FALSE(w.surface.empty());
  EXPECT_TRUE(w.slice_texels.empty());
  // Every vertex near one of the block's faces [0, 1] x [0, 0.6] x [0, 0.4]
  for (std::size_t v = 0; v < w.surface.size(); v += kSurfaceVertexFloats) {
    const double p[3] = {w.surface[v], w.surface[v + 1], w.surface[v + 2]};
    const double out = std::max({-p[0], p[0] - 1.0, -p[1], p[1] - 0.6, -p[2], p[2] - 0.4});
    ASSERT_LT(std::abs(out), kDx) << p[0] << "," << p[1] << "," << p[2];
  }
  // Against the walls x = 0 and the floor the surface is flat: every vertex
  // within a quarter spacing of x = 0 with y, z inside the block by more
  // than 2h is on the wall (the lattice is half a step off it: within a tenth of a step)
  std::size_t on_wall = 0;
  for (std::size_t v = 0; v < w.surface.size(); v += kSurfaceVertexFloats) {
    const double x = w.surface[v], y = w.surface[v + 1], z = w.surface[v + 2];
    if (x > 0.25 * kDx || y < 0.12 || y > 0.48 || z < 0.12 || z > 0.28) continue;
    ++on_wall;
    EXPECT_NEAR(x, 0.0, 0.1 * kSurfaceStepPerSpacing * kDx);
    EXPECT_NEAR(w.surface[v + 3], -1.0, 1e-3);  // facing out of the water, into the wall
  }
  EXPECT_GT(on_wall, 50u);
  EXPECT_EQ(water_picture_3d(f, st, {-1.0, -2.0, 1.5}).surface, w.surface);  // the same numbers again
  FrameStyle particles = st;
  particles.water = WaterDraw::particles;
  EXPECT_TRUE(water_picture_3d(f, particles, {-1.0, -2.0, 1.5}).surface.empty());
}

TEST(Water3d, SliceCutsTheSurfaceOnTheEyesSide) {
  const Snapshot f = water_frame();
  FrameStyle st = style();
  st.slice_axis = 1;
  st.slice_at = 0.3;
  for (const double eye_y : {-2.0, 2.6}) {
    SCOPED_TRACE(eye_y);
    const WaterPicture3d w = water_picture_3d(f, st, {-1.0, eye_y, 1.5});
    ASSERT_FALSE(w.surface.empty());
    for (std::size_t v = 0; v < w.surface.size(); v += kSurfaceVertexFloats) {
      const double y = w.surface[v + 1];
      ASSERT_TRUE(eye_y < 0.3 ? y >= 0.3 - 1e-5 : y <= 0.3 + 1e-5) << y;
    }
    // The slice: on y = 0.3, over the water, S about 1 and the hydrostatic pressure inside
    ASSERT_FALSE(w.slice_texels.empty());
    for (const Vec3& c : w.slice_corners) EXPECT_NEAR(c[1], 0.3, 1e-9);
    EXPECT_LT(w.slice_corners[0][0], 0.0);
    EXPECT_GT(w.slice_corners[2][2], 0.4);
    const auto [nu, nv] = w.slice_size;
    ASSERT_EQ(w.slice_texels.size(), 2u * static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv));
    // The texel nearest to (x, z) = (0.5, 0.2): the pressure rho g (0.4 - z) within 2%
    const double step = (w.slice_corners[1][0] - w.slice_corners[0][0]) / (nu - 1);
    const int iu = static_cast<int>(std::lround((0.5 - w.slice_corners[0][0]) / step));
    const int iv = static_cast<int>(std::lround((0.2 - w.slice_corners[0][2]) / step));
    const std::size_t t = 2 * (static_cast<std::size_t>(iv) * static_cast<std::size_t>(nu) + static_cast<std::size_t>(iu));
    EXPECT_NEAR(w.slice_texels[t + 1], 1.0, 0.03);
    const double z = w.slice_corners[0][2] + iv * step;
    EXPECT_NEAR(z, 0.2, 0.5 * step);
    EXPECT_NEAR(w.slice_texels[t], kRhoG * (kDepth - z), 0.02 * kRhoG * (kDepth - z));
    EXPECT_FLOAT_EQ(w.slice_texels[1], 0.0f);  // the lattice's corner is out of the water's reach
  }
  // A slice alone (no surface): one layer
  st.water = WaterDraw::none;
  const WaterPicture3d alone = water_picture_3d(f, st, {-1.0, -2.0, 1.5});
  EXPECT_TRUE(alone.surface.empty());
  EXPECT_FALSE(alone.slice_texels.empty());
  EXPECT_TRUE(cut_by_slice(st, {-1.0, -2.0, 1.5}, {0.5, 0.2, 0.1}));
  EXPECT_FALSE(cut_by_slice(st, {-1.0, -2.0, 1.5}, {0.5, 0.4, 0.1}));
}
