#include "measure/energy_decay.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace flotsam {

double taylor_green_energy_decay_rate(double nu, double L) {
  return 16.0 * std::numbers::pi * std::numbers::pi * nu / (L * L);
}

std::vector<double> energy_decay_fit_times(double end_time) {
  std::vector<double> times;
  for (int k = 0; k <= 18; ++k) {
    const double t = 0.1 + 0.05 * k;
    if (t <= end_time + 1e-9) times.push_back(t);
  }
  return times;
}

void DecayRateFit::add(double t, double energy) {
  const double l = std::log(energy);
  st_ += t; sl_ += l; stt_ += t * t; stl_ += t * l; ++n_;
}

double DecayRateFit::rate() const {
  if (n_ < 2) return std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(n_);
  return -(n * stl_ - st_ * sl_) / (n * stt_ - st_ * st_);
}

}  // namespace flotsam
