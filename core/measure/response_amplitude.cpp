// First-harmonic response over whole periods (response_amplitude.hpp).
#include "measure/response_amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flotsam {

ResponseAmplitude response_amplitude(const WaveRecord& record, double period, double from, double to) {
  ResponseAmplitude out;
  out.amplitude = std::numeric_limits<double>::quiet_NaN();
  if (record.time.empty() || !(period > 0.0)) return out;
  // The window: ending at `to` (or the record's end), as many whole periods as fit
  out.to = std::min(to, record.time.back());
  const double start = std::max(from, record.time.front());
  const double span = out.to - start;
  out.periods = span > 0.0 ? static_cast<int>(std::floor(span / period + 1e-9)) : 0;
  if (out.periods < 1) {
    out.periods = 0;
    return out;
  }
  out.from = out.to - out.periods * period;
  const double omega = 2.0 * M_PI / period;
  const std::complex<double> c1 = harmonic_amplitudes(record, omega, out.from, out.to, 2).front();
  out.amplitude = std::abs(c1);
  out.phase = std::arg(c1);
  return out;
}

}  // namespace flotsam
