// Regular waves in the flume (issue 5, case 1; cases/regular-waves.toml):
// h = 1 m, T = 2 s, H = 0.2 m from a piston, absorbed by a beach under a
// damping zone. Measured at g1 (x = 2.5 m, the flat middle of the flume) after
// the ramp (t >= 6 s: ramp 2 s, the front's travel to g1, one period): wave
// height and period by zero up-crossings, reflection by Goda & Suzuki (1976)
// from g1 and g2 (1.3 m apart, 0.25 L).
//
// In CI (label validation) at dx 0.05 (20 particles over the depth, 4 over
// the wave height), h = 2 dx, water's viscosity, walls extrapolated from the
// water (fluid.walls = "adami_2012"): H at g1 is 0.194 m (-3.1%). Over
// dynamic walls it was 0.188 m (-5.8%): the floor under the piston's foot,
// covered and uncovered every stroke, ratcheted its pressure up (to 60-90 kPa
// against 10 kPa hydrostatic) and the water at the foot lagged the paddle
// (docs/waves.md, session 8). At h = 1.4 dx with the artificial viscosity
// (before session 7) it was 0.1765 m (-11.8%). This test asserts the issue's
// criteria: height within 5% of 0.2 m, period within 1%, reflection below 10%.
#include <gtest/gtest.h>

#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

constexpr double kTargetHeight = 0.2, kPeriod = 2.0;

TEST(Flume, RegularWavesAtCiResolution) {
  const FlumeResult r = measure_flume({}, "flume_dx0.05.csv");
  EXPECT_GE(r.waves, 3u);
  EXPECT_NEAR(r.height, kTargetHeight, 0.05 * kTargetHeight);
  EXPECT_NEAR(r.period, kPeriod, 0.01 * kPeriod);
  EXPECT_LT(r.reflection, 0.10);
}

}  // namespace
}  // namespace flotsam::validation
