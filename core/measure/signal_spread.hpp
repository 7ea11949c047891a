// How noisy a signal that theory holds constant is: its mean and standard
// deviation over a window of its abscissa. Issue 17's measure of a slamming
// coefficient Cs = F / (0.5 rho V^2 2 V t cot(beta)) over V t / z_k in
// [0.2, 0.8] (raw samples, no filtering): quiet when std / mean < 10% at CI
// resolution. Used by tests/validation/wedge_quiet_pressure_test.cpp and
// docs/validation.md's comparison of the density-diffusion schemes.
#pragma once

#include <vector>

namespace flotsam {

struct SignalSpread {
  double mean = 0;      // mean of the samples in the window (the signal's unit)
  double std_dev = 0;   // population standard deviation (divided by the count), same unit
  double relative = 0;  // std_dev / |mean|, a fraction; NaN where mean = 0
  int samples = 0;      // samples in the window; mean, std_dev and relative are NaN with none
};

// The spread of y over the samples with lo <= x <= hi. x and y: [n], paired
// samples (any order). Throws std::invalid_argument if their sizes differ.
SignalSpread signal_spread(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi);

}  // namespace flotsam
