// Regular waves in the flume (issue 5, case 1; cases/regular-waves.toml):
// h = 1 m, T = 2 s, H = 0.2 m from a piston, absorbed by a beach under a
// damping zone. Measured at g1 (x = 2.5 m, the flat middle of the flume) after
// the ramp (t >= 6 s: ramp 2 s, the front's travel to g1, one period): wave
// height and period by zero up-crossings, reflection by Goda & Suzuki (1976)
// from g1 and g2 (1.3 m apart, 0.25 L).
//
// In CI (label validation) at dx 0.05 (20 particles over the depth, 4 over
// the wave height), h = 2 dx, water's viscosity: H at g1 is 0.188 m (-5.8%),
// just outside the 5%. At h = 1.4 dx with the artificial viscosity
// (the case before session 7) it was 0.1765 m (-11.8%): there the waves lost
// 9% of their height per period whatever the spacing. What is left: the
// paddle makes its wave about 3% low at every spacing tried, and the height
// varies by +-2.5% along the flume (g1 sits in a low part of it); see
// docs/waves.md. This test asserts the period (1%) and the reflection (10%)
// as the issue asks, and the height within [0.90, 1.05] x 0.2 m, which the
// h = 1.4 dx case and a leaking paddle (-30%) fail. The 5% is
// asserted at dx 0.025 under label long.
#include <gtest/gtest.h>

#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

constexpr double kTargetHeight = 0.2, kPeriod = 2.0;

TEST(Flume, RegularWavesAtCiResolution) {
  const FlumeResult r = measure_flume({}, "flume_dx0.05.csv");
  EXPECT_GE(r.waves, 3u);
  // Measured 0.1884 m (-5.8%) at this resolution: not the 5% (see above).
  EXPECT_GT(r.height, 0.90 * kTargetHeight);
  EXPECT_LT(r.height, 1.05 * kTargetHeight);
  EXPECT_NEAR(r.period, kPeriod, 0.01 * kPeriod);
  EXPECT_LT(r.reflection, 0.10);
}

}  // namespace
}  // namespace flotsam::validation
