// A progressive wave round a periodic flume (cases/progressive-wave.toml): one
// 5.2 m wavelength of H = 0.2 m on 1 m of water, no paddle, no beach. Over
// five periods at dx 0.05 (h = 2 dx, water's viscosity) each gauge's record
// has linear theory's period, omega^2 = g k tanh(kd), within 1%, and its
// amplitude, the first harmonic over each period, falls by less than 3% per
// period (measured 1.0-1.6% at dx 0.05, under 1% at dx 0.025; 9% at
// h = 1.4 dx: docs/waves.md, session 7). Label long: about 3 minutes on one core.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "measure/energy_decay.hpp"
#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

TEST(ProgressiveWaveLong, KeepsItsPeriodAndItsHeightRoundThePeriodicFlume) {
  const WaveRun run = run_waves("progressive-wave", {"case.end_time=10"}, "progressive_wave.csv");
  ASSERT_EQ(run.gauges.size(), 3u);
  const double k = 2 * std::numbers::pi / 5.2, d = run.still_water_surface;  // the wave's depth (initial_fields.hpp)
  const double theory = 2 * std::numbers::pi / std::sqrt(9.81 * k * std::tanh(k * d));
  for (std::size_t g = 0; g < run.gauges.size(); ++g) {
    const WaveRecord& r = run.gauges[g];
    const double period = dominant_period(r, 0.0, r.time.back(), 1.0, 3.0);
    EXPECT_NEAR(period, theory, 0.01 * theory) << "gauge " << g;
    // Amplitude over each whole period; its decay rate by the least-squares
    // line through log(amplitude) (DecayRateFit, as for an energy).
    const double omega = 2 * std::numbers::pi / period;
    DecayRateFit fit;
    for (double from = 0; from + period <= r.time.back() + 1e-9; from += period) {
      const double a = std::abs(harmonic_amplitudes(r, omega, from, from + period, 1)[0]);
      if (fit.samples() == 0) {
        EXPECT_NEAR(a, 0.1, 0.05 * 0.1) << "gauge " << g << ": first period's amplitude";
      }
      fit.add(from + 0.5 * period, a);
    }
    const double loss = 1 - std::exp(-fit.rate() * period);
    const int n = static_cast<int>(fit.samples());
    std::printf("progressive wave, gauge %zu: period %.4f s (theory %.4f for %.4f m), amplitude loss %.2f%% per period over %d\n",
                g, period, theory, d, 100 * loss, n);
    EXPECT_LT(loss, 0.03) << "gauge " << g;
  }
}

}  // namespace
}  // namespace flotsam::validation
