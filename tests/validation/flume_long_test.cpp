// The flume (cases/regular-waves.toml) at dx 0.025 (40 particles over the
// depth, 8 over the wave height) against the criteria: height at g1
// within 5% of 0.2 m after the ramp, period within 1%, reflection below 10%.
// Label long: about 8 times the CI run's cost (25 minutes on one core).
// Session 7 (h = 2 dx, dynamic walls): H = 0.1895 m (-5.2%) at g1, which
// failed the 5%. Session 8 (walls extrapolated from the water, as the case now
// has): H = 0.1930 m (-3.5%), T = 2.0026 s (+0.13%), K_R 0.014; passed
// (docs/waves.md).
#include <gtest/gtest.h>

#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

TEST(FlumeLong, RegularWavesWithinFivePercent) {
  const FlumeResult r = measure_flume({"fluid.spacing=0.025"}, "flume_dx0.025.csv");
  EXPECT_GE(r.waves, 3u);
  EXPECT_NEAR(r.height, 0.2, 0.05 * 0.2);
  EXPECT_NEAR(r.period, 2.0, 0.01 * 2.0);
  EXPECT_LT(r.reflection, 0.10);
}

}  // namespace
}  // namespace flotsam::validation
