// The JONSWAP / Pierson-Moskowitz shape (waves/hasselmann_1973_spectrum.hpp)
// against its closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "waves/hasselmann_1973_spectrum.hpp"

namespace flotsam {
namespace {

// Midpoint sum of the shape over [a, b] in n steps.
double integral(double fp, double gamma, double a, double b, int n) {
  const double df = (b - a) / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += jonswap_shape(a + (i + 0.5) * df, fp, gamma) * df;
  return sum;
}

TEST(Hasselmann1973Spectrum, PeaksAtThePeakFrequency) {
  for (double gamma : {1.0, 3.3, 7.0}) {
    const double fp = 0.625;
    double best = 0.0, at = 0.0;
    for (int i = 1; i < 20000; ++i) {
      const double f = i * 1e-4;
      if (const double s = jonswap_shape(f, fp, gamma); s > best) best = s, at = f;
    }
    EXPECT_NEAR(at, fp, 2e-4) << "gamma " << gamma;
  }
}

TEST(Hasselmann1973Spectrum, PeakEnhancementIsGammaAtThePeakAndFadesAway) {
  const double fp = 0.5;
  EXPECT_NEAR(jonswap_shape(fp, fp, 3.3) / jonswap_shape(fp, fp, 1.0), 3.3, 1e-12);
  // Two widths sigma fp away the enhancement is gamma^exp(-2)
  EXPECT_NEAR(jonswap_shape(fp * 1.18, fp, 3.3) / jonswap_shape(fp * 1.18, fp, 1.0), std::pow(3.3, std::exp(-2.0)),
              1e-12);
  EXPECT_NEAR(jonswap_shape(fp * 0.86, fp, 3.3) / jonswap_shape(fp * 0.86, fp, 1.0), std::pow(3.3, std::exp(-2.0)),
              1e-12);
  EXPECT_EQ(jonswap_shape(0.0, fp, 3.3), 0.0);
  EXPECT_EQ(jonswap_shape(-1.0, fp, 3.3), 0.0);
}

TEST(Hasselmann1973Spectrum, PiersonMoskowitzShapeIntegratesToItsClosedForm) {
  // int_0^inf f^-5 exp(-5/4 (fp/f)^4) df = fp^-4 / 5 (substitute u = (fp/f)^4)
  const double fp = 0.8;
  EXPECT_NEAR(integral(fp, 1.0, 0.05, 60.0, 600000) / (std::pow(fp, -4) / 5), 1.0, 1e-5);
}

}  // namespace
}  // namespace flotsam
