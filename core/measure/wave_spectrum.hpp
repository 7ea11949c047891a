// The spectrum of a wave record and the sea-state figures read from it.
//
// Welch (1967): the record (from a start time on) is cut into segments of
// the given length overlapping by half, each has its mean removed and a Hann
// window applied, and the one-sided periodograms are averaged:
//   S(f_k) = 2 |X_k|^2 / (fs sum w^2)       (0 < f_k < fs / 2; m^2/Hz)
// From it: m0 = sum S df and Hm0 = 4 sqrt(m0) (IAHR/PIANC 1986), and the peak
// period two ways: 1 / f at the largest S (the raw peak, resolved to df), and
// 1 / Fp with Fp = sum f S^4 / sum S^4 (Young 1995, "The determination of
// confidence limits associated with estimates of the spectral peak
// frequency", Ocean Eng. 22: less scattered than the raw peak for short records).
#pragma once

#include <vector>

#include "measure/wave_record.hpp"

namespace flotsam {

struct WaveSpectrum {
  std::vector<double> frequency;  // [k] Hz (0 < f < fs / 2)
  std::vector<double> density;    // [k] m^2/Hz
  double df = 0.0;                // Hz
  int segments = 0;               // averaged
  double m0 = 0.0;                // m^2
  double hm0 = 0.0;               // 4 sqrt(m0), m
  double peak_period = 0.0;       // 1 / f at the largest density, s
  double weighted_peak_period = 0.0;  // 1 / (sum f S^4 / sum S^4), s
};

// The spectrum of r's samples with t >= from, in segments of `segment` s.
// The record must be evenly sampled (within 1e-6 of its mean step) and hold
// at least one segment. Throws std::invalid_argument.
WaveSpectrum welch_spectrum(const WaveRecord& r, double from, double segment);

}  // namespace flotsam
