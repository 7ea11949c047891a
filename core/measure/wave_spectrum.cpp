#include "measure/wave_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

namespace flotsam {

WaveSpectrum welch_spectrum(const WaveRecord& r, double from, double segment) {
  if (r.time.size() != r.elevation.size()) throw std::invalid_argument("wave record: time and elevation differ in length");
  // The samples from `from` on, evenly spaced
  std::size_t first = 0;
  while (first < r.time.size() && r.time[first] < from) ++first;
  const std::size_t n = r.time.size() - first;
  if (n < 4) throw std::invalid_argument("wave record: fewer than 4 samples after t = " + std::to_string(from));
  const double dt = (r.time.back() - r.time[first]) / static_cast<double>(n - 1);
  for (std::size_t i = first + 1; i < r.time.size(); ++i) {
    if (std::abs(r.time[i] - r.time[i - 1] - dt) > 1e-6 * dt)
      throw std::invalid_argument("wave record: not evenly sampled at t = " + std::to_string(r.time[i]));
  }
  const auto length = static_cast<std::size_t>(std::lround(segment / dt));
  if (length < 4 || length > n)
    throw std::invalid_argument("wave record: a segment of " + std::to_string(segment) + " s does not fit in the " +
                                std::to_string(dt * static_cast<double>(n - 1)) + " s after t = " + std::to_string(from));

  // Hann window and its power
  std::vector<double> w(length);
  double w2 = 0.0;
  for (std::size_t i = 0; i < length; ++i) {
    w[i] = 0.5 * (1 - std::cos(2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(length)));
    w2 += w[i] * w[i];
  }
  const double fs = 1.0 / dt;
  const std::size_t bins = (length - 1) / 2;  // 0 < f_k < fs / 2
  WaveSpectrum s;
  s.df = fs / static_cast<double>(length);
  s.density.assign(bins, 0.0);
  Eigen::FFT<double> fft;
  std::vector<double> piece(length);
  std::vector<std::complex<double>> spectrum;
  // Segments overlapping by half
  for (std::size_t start = 0; start + length <= n; start += length / 2) {
    double mean = 0.0;
    for (std::size_t i = 0; i < length; ++i) mean += r.elevation[first + start + i];
    mean /= static_cast<double>(length);
    for (std::size_t i = 0; i < length; ++i) piece[i] = (r.elevation[first + start + i] - mean) * w[i];
    fft.fwd(spectrum, piece);
    for (std::size_t k = 1; k <= bins; ++k) s.density[k - 1] += 2 * std::norm(spectrum[k]) / (fs * w2);
    ++s.segments;
  }
  double sum4 = 0.0, sum4f = 0.0;
  std::size_t top = 0;
  for (std::size_t k = 0; k < bins; ++k) {
    s.density[k] /= s.segments;
    s.frequency.push_back(static_cast<double>(k + 1) * s.df);
    s.m0 += s.density[k] * s.df;
    const double s4 = std::pow(s.density[k], 4);
    sum4 += s4;
    sum4f += s4 * s.frequency[k];
    if (s.density[k] > s.density[top]) top = k;
  }
  s.hm0 = 4 * std::sqrt(s.m0);
  s.peak_period = 1.0 / s.frequency[top];
  s.weighted_peak_period = sum4 > 0 ? sum4 / sum4f : 0.0;
  return s;
}

}  // namespace flotsam
