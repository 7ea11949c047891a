// Welch spectra of wave records (measure/wave_spectrum.hpp) on signals whose
// spectrum is known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "measure/wave_spectrum.hpp"
#include "waves/wave_components.hpp"

namespace flotsam {
namespace {

WaveRecord sampled(double dt, double duration, auto eta) {
  WaveRecord r;
  for (int i = 0; i * dt <= duration; ++i) {
    r.time.push_back(i * dt);
    r.elevation.push_back(eta(i * dt));
  }
  return r;
}

TEST(WaveSpectrum, SinusoidHasItsVarianceAtItsFrequency) {
  const double a = 0.05, f = 0.5;  // m, Hz: on a bin of 20 s segments
  const WaveRecord r = sampled(0.05, 200.0, [&](double t) { return 0.3 + a * std::sin(2 * std::numbers::pi * f * t); });
  const WaveSpectrum s = welch_spectrum(r, 0.0, 20.0);
  EXPECT_EQ(s.segments, 19);
  EXPECT_NEAR(s.df, 0.05, 1e-12);
  EXPECT_NEAR(s.m0, 0.5 * a * a, 1e-3 * 0.5 * a * a);  // the mean is removed
  EXPECT_NEAR(s.hm0, 4 * std::sqrt(0.5 * a * a), 1e-3 * a);
  EXPECT_NEAR(s.peak_period, 1 / f, 1e-9);
  EXPECT_NEAR(s.weighted_peak_period, 1 / f, 1e-3);
}

TEST(WaveSpectrum, RandomSeaGivesBackItsHeightAndPeakPeriod) {
  // 100 peak periods of a JONSWAP sea sampled as a gauge would be
  const double tp = 1.6, hs = 0.1;
  const std::vector<WaveComponent> c = random_sea({.peak_period = tp, .gamma = 3.3}, hs, 11, 1.0, 9.81);
  const WaveRecord r = sampled(0.04, 100 * tp, [&](double t) { return component_elevation(c, 0.0, t); });
  const WaveSpectrum s = welch_spectrum(r, 0.0, 16 * tp);
  std::printf("Hm0 %.4f m (target %.4f), Tp %.3f s weighted, %.3f s raw (target %.3f), %d segments\n", s.hm0, hs,
              s.weighted_peak_period, s.peak_period, tp, s.segments);
  EXPECT_NEAR(s.hm0 / hs, 1.0, 0.03);
  EXPECT_NEAR(s.weighted_peak_period / tp, 1.0, 0.03);
}

TEST(WaveSpectrum, RefusesRecordsItCannotRead) {
  WaveRecord uneven = sampled(0.1, 10.0, [](double t) { return std::sin(t); });
  uneven.time[5] += 0.01;
  EXPECT_THROW(welch_spectrum(uneven, 0.0, 2.0), std::invalid_argument);
  const WaveRecord even = sampled(0.1, 10.0, [](double t) { return std::sin(t); });
  EXPECT_THROW(welch_spectrum(even, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(welch_spectrum(even, 9.9, 2.0), std::invalid_argument);
  EXPECT_NO_THROW(welch_spectrum(even, 0.0, 10.0));
}

}  // namespace
}  // namespace flotsam
