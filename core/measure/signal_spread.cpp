#include "measure/signal_spread.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace flotsam {

SignalSpread signal_spread(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
  if (x.size() != y.size()) throw std::invalid_argument("signal_spread: x and y differ in size");
  SignalSpread s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Two passes: the mean, then the squared deviations from it (no
  // cancellation of sum y^2 - n mean^2 for a signal far from zero).
  double sum = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] < lo || x[k] > hi) continue;
    sum += y[k];
    ++s.samples;
  }
  if (s.samples == 0) {
    s.mean = s.std_dev = s.relative = nan;
    return s;
  }
  s.mean = sum / s.samples;
  double squares = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] < lo || x[k] > hi) continue;
    squares += (y[k] - s.mean) * (y[k] - s.mean);
  }
  s.std_dev = std::sqrt(squares / s.samples);
  s.relative = s.mean != 0 ? s.std_dev / std::abs(s.mean) : nan;
  return s;
}

}  // namespace flotsam
