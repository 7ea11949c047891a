// The flume as a 3D section (cases/flume-section-3d.toml; issue 18): the 2D
// flume (cases/regular-waves.toml) with the tank periodic in y, the piston
// spanning the period. Each slice across should carry the 2D flume's waves,
// so the 3D path with a moving paddle (the 3D kernel, grid, the paddle's law
// and its Adami wall pressure) must give the validated 2D wave.
//
// Both runs keep what the paddle does and cut the rest: the flume shortened
// to 3 m (beach from 2.5 m under a damping zone from 2 m), the piston started
// without a ramp, to t = 1.2 s (the first crest and most of the first trough
// at the gauges, x = 0.7 and 1.2 m); the 3D tank 2 neighbour cells of 2 h
// wide (the least the periodic grid takes, sph/neighbour_grid.hpp), 8
// particles across. Asserted, up front: at each gauge the height crest to
// trough over the run in 3D within 3% of the 2D height, and the 3D elevation
// within 10% of that height of the 2D elevation at every frame (0.05 s apart).
//
// Measured (docs/validation.md; label long, both):
// - dx 0.1 (10 particles over the depth), 0.8 m wide: at g1, 0.5 m in front
//   of the piston, the first trough comes out deeper in 3D after t = 1.05 s
//   (-0.0957 against -0.0882 m), the height +5.9% (3% asked), the largest
//   difference 9.8% (10%); at g2 -0.7% and 0.8%. Not met. The 1.2 m wide
//   section (3 cells) gave the same figures to the digits printed.
// - dx 0.05 (20 over the depth), 0.4 m wide: +0.18% and 0.4% at g1, -0.20%
//   and 0.3% at g2. Met: the gap at dx 0.1 is the discretisation at 10
//   particles per depth (the water by the retreating piston, where the
//   surface is steep), not a defect of the 3D path.
// The dx 0.1 pair is about 1.2e7 particle-steps of 3D (4,968 particles, 1,403
// steps), the dx 0.05 pair 3.8e7 (13,944, 2,692): 7 and 20+ min on 2 loaded
// threads; CI has no room for either beside the moored buoy's section
// (moored_buoy_3d_test.cpp). The whole flume in 3D is
// flume_section_3d_long_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "validation_support.hpp"
#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

// Both runs at `spacing`, the 3D section `width` wide; the assertions above.
void compare_piston_waves(const std::string& spacing, const std::string& width, const std::string& tag) {
  const std::vector<std::string> common{
      "fluid.spacing=" + spacing, "case.end_time=1.2", "paddle.0.ramp=0.0", "beach.toe_x=2.5",
      "damping_zone.0.x=[2.0, 3.0]", "gauge.0.x=0.7", "gauge.1.x=1.2"};
  std::vector<std::string> flat_set = common, section_set = common;
  flat_set.push_back("tank.size=[3.0, 1.6]");
  section_set.push_back("tank.size=[3.0, " + width + ", 1.6]");
  const WaveRun flat = run_waves("regular-waves", flat_set, "flume_section_2d_short" + tag + ".csv");
  const WaveRun slab = run_waves("flume-section-3d", section_set, "flume_section_3d_short" + tag + ".csv");
  ASSERT_EQ(flat.gauges.size(), 2u);
  ASSERT_EQ(slab.gauges.size(), 2u);
  EXPECT_NEAR(slab.still_water_depth, flat.still_water_depth, 1e-12);  // one lattice: one stroke

  for (std::size_t g = 0; g < 2; ++g) {
    const WaveRecord& e2 = flat.gauges[g];
    const WaveRecord& e3 = slab.gauges[g];
    ASSERT_EQ(e2.time.size(), e3.time.size());
    const auto [lo2, hi2] = std::minmax_element(e2.elevation.begin(), e2.elevation.end());
    const auto [lo3, hi3] = std::minmax_element(e3.elevation.begin(), e3.elevation.end());
    const double height2 = *hi2 - *lo2, height3 = *hi3 - *lo3;
    double worst = 0;  // largest |eta_3D - eta_2D|, m
    for (std::size_t k = 0; k < e2.time.size(); ++k)
      worst = std::max(worst, std::abs(e3.elevation[k] - e2.elevation[k]));
    const double rel = height3 / height2 - 1;
    std::printf("flume section at dx %s, gauge %zu: 2D height %.4f m, 3D height %.4f m (%+.2f%%); largest "
                "|eta_3D - eta_2D| %.4f m (%.1f%% of the 2D height)\n",
                spacing.c_str(), g + 1, height2, height3, 100 * rel, worst, 100 * worst / height2);
    ::testing::Test::RecordProperty("height_2d_" + std::to_string(g + 1), std::to_string(height2));
    ::testing::Test::RecordProperty("height_3d_" + std::to_string(g + 1), std::to_string(height3));
    EXPECT_GT(height2, 0.05) << g;  // the paddle's wave is there in 2D
    EXPECT_LT(std::abs(rel), 0.03) << g;
    EXPECT_LT(worst, 0.10 * height2) << g;
  }
}

// dx 0.1: not met (+5.9% at g1).
TEST(FlumeSection3D, PistonWaveMatchesTheTwoDimensionalFlume) { compare_piston_waves("0.1", "0.8", ""); }

// dx 0.05: met (+0.18% at g1).
TEST(FlumeSection3D, PistonWaveMatchesTheTwoDimensionalFlumeAtTwiceTheResolution) {
  compare_piston_waves("0.05", "0.4", "_dx005");
}

}  // namespace
}  // namespace flotsam::validation
