// An irregular sea in the flume (issue 20; cases/irregular-waves.toml): a
// JONSWAP spectrum of Hs = 0.1 m, Tp = 2 s, gamma = 3.3 from the piston. At
// gauge g1 (x = 2.5 m) the record from t = 10 s (the 4 s ramp, then the
// slowest component that carries energy, 1.5 Hz with a group speed of about
// 0.5 m/s, crossing the 2.3 m to the gauge) to the end, 160 s (80 peak
// periods, about 100 zero-crossing waves), gives by Welch's method (16 Tp
// segments, measure/wave_spectrum.hpp) Hm0 within 5% of Hs and the peak
// period (Young's S^4-weighted estimate) within 5% of Tp: the issue's
// criterion. The estimate's own scatter on a record of this length is about
// 3% (WaveSpectrum.RandomSeaGivesBackItsHeightAndPeakPeriod on the
// components themselves: Hm0 +2.6%, Tp -1.5%). Label long: 170 s of
// simulated time at dx 0.05.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "measure/wave_spectrum.hpp"
#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

constexpr double kHs = 0.1, kTp = 2.0, kFrom = 10.0;  // m, s, s

TEST(IrregularWavesLong, GaugeSpectrumHasTheTargetHeightAndPeakPeriod) {
  const WaveRun run = run_waves("irregular-waves", {}, "irregular_waves_gauges.csv");
  ASSERT_EQ(run.gauges.size(), 1u);
  const WaveSpectrum s = welch_spectrum(run.gauges[0], kFrom, 16 * kTp);
  const UpCrossingWaves w = up_crossing_waves(run.gauges[0], kFrom);
  std::printf("irregular sea at g1: Hm0 %.4f m (target %.4f, %+.1f%%), Tp %.3f s weighted, %.3f s raw (target %.3f, "
              "%+.1f%%), %d segments, %zu zero up-crossing waves\n",
              s.hm0, kHs, 100 * (s.hm0 / kHs - 1), s.weighted_peak_period, s.peak_period, kTp,
              100 * (s.weighted_peak_period / kTp - 1), s.segments, w.count);
  RecordProperty("hm0", std::to_string(s.hm0));
  RecordProperty("tp", std::to_string(s.weighted_peak_period));
  EXPECT_GE(w.count, 90u);
  EXPECT_LT(std::abs(s.hm0 / kHs - 1), 0.05);
  EXPECT_LT(std::abs(s.weighted_peak_period / kTp - 1), 0.05);
}

}  // namespace
}  // namespace flotsam::validation
