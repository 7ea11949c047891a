#include "waves/hasselmann_1973_spectrum.hpp"

#include <cmath>

namespace flotsam {

double jonswap_shape(double f, double peak_frequency, double gamma) {
  if (!(f > 0)) return 0.0;
  const double fp = peak_frequency;
  // Peak enhancement: sigma 0.07 below the peak, 0.09 above (Hasselmann et al. 1973)
  const double sigma = f <= fp ? 0.07 : 0.09;
  const double d = (f - fp) / (sigma * fp);
  const double r = std::exp(-0.5 * d * d);
  const double q = fp / f;
  return std::pow(f, -5.0) * std::exp(-1.25 * q * q * q * q) * std::pow(gamma, r);
}

}  // namespace flotsam
