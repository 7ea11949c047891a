// signal_spread (measure/signal_spread.hpp) against synthetic signals whose
// spread is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "measure/signal_spread.hpp"

namespace flotsam {
namespace {

// A constant c plus a sine of amplitude A over whole periods in the window:
// mean c, standard deviation A / sqrt(2); outside the window, a large
// disturbance that must not count.
TEST(SignalSpread, ConstantPlusSineOverWholePeriods) {
  const double c = 7.75, A = 0.9;
  std::vector<double> x, y;
  const int n = 4000;  // samples over [0, 1]; the window [0.2, 0.8] holds 6 periods of 0.1
  for (int k = 0; k <= n; ++k) {
    const double xi = double(k) / n;
    x.push_back(xi);
    const bool inside = xi >= 0.2 && xi <= 0.8;
    y.push_back(inside ? c + A * std::sin(2 * std::numbers::pi * xi / 0.1) : 100.0);
  }
  const SignalSpread s = signal_spread(x, y, 0.2, 0.8);
  EXPECT_EQ(s.samples, 2401);
  EXPECT_NEAR(s.mean, c, 1e-3);
  EXPECT_NEAR(s.std_dev, A / std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(s.relative, A / std::sqrt(2.0) / c, 1e-4);
}

// Two values alternating: std is half their difference, exactly; the order
// of the samples does not matter.
TEST(SignalSpread, AlternatingValuesInAnyOrder) {
  const std::vector<double> x = {0.5, 0.3, 0.4, 0.6, 0.1, 0.9};
  const std::vector<double> y = {4.0, 6.0, 4.0, 6.0, -50.0, 80.0};
  const SignalSpread s = signal_spread(x, y, 0.2, 0.8);
  EXPECT_EQ(s.samples, 4);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.std_dev, 1.0);
  EXPECT_DOUBLE_EQ(s.relative, 0.2);
}

TEST(SignalSpread, EmptyWindowIsNaNAndSizesMustAgree) {
  const SignalSpread s = signal_spread({0.1, 0.9}, {1.0, 2.0}, 0.2, 0.8);
  EXPECT_EQ(s.samples, 0);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.relative));
  EXPECT_THROW(signal_spread({0.1}, {1.0, 2.0}, 0.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace flotsam
