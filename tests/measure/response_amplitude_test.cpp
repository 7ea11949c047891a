// The first-harmonic response of a known signal, and the window it uses.
#include <gtest/gtest.h>

#include <cmath>

#include "measure/response_amplitude.hpp"

using namespace flotsam;

namespace {

// 0.3 + a cos(omega t + phi) + a second harmonic and a slow drift, sampled at dt
WaveRecord signal(double a, double period, double phi, double t_end, double dt) {
  WaveRecord r;
  const double w = 2.0 * M_PI / period;
  for (double t = 0.0; t <= t_end + 1e-12; t += dt) {
    r.time.push_back(t);
    r.elevation.push_back(0.3 + a * std::cos(w * t + phi) + 0.2 * a * std::cos(2.0 * w * t + 0.4));
  }
  return r;
}

}  // namespace

TEST(ResponseAmplitude, RecoversAmplitudeAndPhase) {
  const WaveRecord r = signal(0.05, 1.6, 0.7, 20.0, 0.01);
  const ResponseAmplitude ra = response_amplitude(r, 1.6, 10.0, 20.0);
  EXPECT_EQ(ra.periods, 6);  // 10 s hold 6.25 periods: the last 6 are used
  EXPECT_NEAR(ra.to, 20.0, 1e-12);
  EXPECT_NEAR(ra.from, 20.0 - 6 * 1.6, 1e-12);
  EXPECT_NEAR(ra.amplitude, 0.05, 1e-6);
  EXPECT_NEAR(ra.phase, 0.7, 1e-4);
}

TEST(ResponseAmplitude, WindowClippedToTheRecord) {
  const WaveRecord r = signal(0.02, 2.0, -1.0, 9.0, 0.02);
  const ResponseAmplitude ra = response_amplitude(r, 2.0, 4.0, 100.0);
  EXPECT_NEAR(ra.to, 9.0, 1e-9);
  EXPECT_EQ(ra.periods, 2);
  EXPECT_NEAR(ra.amplitude, 0.02, 1e-5);
}

TEST(ResponseAmplitude, TooShortARecordHasNoAmplitude) {
  const WaveRecord r = signal(0.02, 2.0, 0.0, 1.5, 0.01);
  const ResponseAmplitude ra = response_amplitude(r, 2.0, 0.0, 1.5);
  EXPECT_EQ(ra.periods, 0);
  EXPECT_TRUE(std::isnan(ra.amplitude));
  EXPECT_TRUE(std::isnan(response_amplitude(WaveRecord{}, 2.0, 0.0, 1.0).amplitude));
}
