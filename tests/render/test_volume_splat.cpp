// splat_volume (render/volume_splat.hpp): in a block of fluid particles on a
// cubic lattice the kernel sum S is 1 within 2% at the centre and the
// Shepard value of f = x is x there within a thousandth of the spacing
// (first-order consistent where the particles are symmetric); S falls below
// 1/2 about where the block ends (within half a spacing) and is 0 beyond the
// kernel's reach; the order of the sources is the order of the sums.
#include <gtest/gtest.h>

#include <cmath>

#include "volume_splat.hpp"

using namespace flotsam::render;

namespace {

constexpr double kDx = 0.02;
constexpr int kN = 12;  // particles a side, block [0, kN dx]^3 (centres at dx/2 + i dx)

// The block's particles, each with the value f = x
VolumeSources block() {
  VolumeSources s;
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        s.position.push_back({kDx * (i + 0.5), kDx * (j + 0.5), kDx * (k + 0.5)});
        s.value.push_back(kDx * (i + 0.5));
      }
  return s;
}

}  // namespace

TEST(VolumeSplat, KernelSumAndShepardValueInAndAroundABlock) {
  const double h = 1.3 * kDx;
  // A line of points along x through the block's centre, a quarter spacing apart
  const VolumeGrid g{{-0.06, 0.12, 0.12}, 0.25 * kDx, {61, 1, 1}};
  const VolumeSplat v = splat_volume(block(), kDx, h, g);
  ASSERT_EQ(v.kernel_sum.size(), g.size());
  const std::size_t centre = 36;  // x = 0.12
  EXPECT_NEAR(g.point(36, 0, 0)[0], 0.12, 1e-12);
  EXPECT_NEAR(v.kernel_sum[centre], 1.0, 0.02);
  EXPECT_NEAR(v.weighted[centre] / v.kernel_sum[centre], 0.12, 1e-3 * kDx);
  // The edge S = 1/2 near the block's face x = 0, nothing past 2h from the last particle
  double edge = -1.0;
  for (int i = 0; i + 1 < g.n[0]; ++i)
    if (v.kernel_sum[static_cast<std::size_t>(i)] < 0.5 && v.kernel_sum[static_cast<std::size_t>(i + 1)] >= 0.5)
      edge = g.point(i, 0, 0)[0];
  EXPECT_NEAR(edge, 0.0, 0.5 * kDx);
  for (int i = 0; i < g.n[0]; ++i) {
    if (g.point(i, 0, 0)[0] < 0.5 * kDx - 2.0 * h - 1e-9) {
      EXPECT_EQ(v.kernel_sum[static_cast<std::size_t>(i)], 0.0);
    }
  }
  // The same sources give the same bits
  const VolumeSplat again = splat_volume(block(), kDx, h, g);
  EXPECT_EQ(again.kernel_sum, v.kernel_sum);
  EXPECT_EQ(again.weighted, v.weighted);
}
