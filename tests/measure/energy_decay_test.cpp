// measure/energy_decay: the fit returns the rate of an exact exponential, and
// the Taylor-Green rate is 16 pi^2 / Re.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/energy_decay.hpp"

namespace flotsam {
namespace {

TEST(EnergyDecay, TaylorGreenRateIsSixteenPiSquaredOverRe) {
  // cases/taylor-green.toml: U = 1 m/s, L = 1 m, nu = 0.01: Re = 100.
  EXPECT_NEAR(taylor_green_energy_decay_rate(0.01, 1.0), 16 * std::numbers::pi * std::numbers::pi / 100, 1e-14);
  // Twice the box, a quarter of the rate (k = 2 pi / L).
  EXPECT_NEAR(taylor_green_energy_decay_rate(0.01, 2.0), 0.25 * taylor_green_energy_decay_rate(0.01, 1.0), 1e-14);
}

TEST(EnergyDecay, FitOfAnExactExponential) {
  DecayRateFit fit;
  const double rate = 1.5791367;
  for (double t : energy_decay_fit_times(1.0)) fit.add(t, 0.37 * std::exp(-rate * t));
  EXPECT_EQ(fit.samples(), 19u);
  EXPECT_NEAR(fit.rate(), rate, 1e-12);
}

TEST(EnergyDecay, LeastSquaresThroughNoise) {
  // Alternating +-1% about the exponential: the slope is still close.
  DecayRateFit fit;
  int k = 0;
  for (double t : energy_decay_fit_times(1.0)) fit.add(t, 2.0 * std::exp(-0.8 * t) * (k++ % 2 ? 1.01 : 0.99));
  EXPECT_NEAR(fit.rate(), 0.8, 0.01);
}

TEST(EnergyDecay, FitWindowIsCutAtTheEndTime) {
  const auto full = energy_decay_fit_times(1.0);
  ASSERT_EQ(full.size(), 19u);
  EXPECT_NEAR(full.front(), 0.1, 1e-15);
  EXPECT_NEAR(full.back(), 1.0, 1e-12);
  EXPECT_EQ(energy_decay_fit_times(5.0).size(), 19u);  // [0.1, 1] s at most
  EXPECT_EQ(energy_decay_fit_times(0.3).size(), 5u);
  DecayRateFit one;
  one.add(0.1, 1.0);
  EXPECT_TRUE(std::isnan(one.rate()));  // a slope needs two points
}

}  // namespace
}  // namespace flotsam
