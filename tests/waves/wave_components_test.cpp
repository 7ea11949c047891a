// Irregular seas as components and the paddle motion that makes them
// (waves/wave_components.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "waves/biesel_1951_wavemaker.hpp"
#include "waves/paddle_drive.hpp"
#include "waves/wave_components.hpp"

namespace flotsam {
namespace {

constexpr double kG = 9.81;

TEST(WaveComponents, RandomSeaCarriesTheSignificantHeightsEnergy) {
  for (SpectrumType type : {SpectrumType::jonswap, SpectrumType::pierson_moskowitz}) {
    const SpectrumSampling s{.spectrum = type, .peak_period = 1.6, .gamma = 3.3};
    const std::vector<WaveComponent> c = random_sea(s, 0.1, 7, 1.0, kG);
    ASSERT_EQ(c.size(), 256u);
    double m0 = 0.0;
    for (const WaveComponent& w : c) {
      m0 += 0.5 * w.amplitude * w.amplitude;
      EXPECT_GE(w.phase, 0.0);
      EXPECT_LT(w.phase, 2 * std::numbers::pi);
      EXPECT_NEAR(w.omega * w.omega, kG * w.wavenumber * std::tanh(w.wavenumber * 1.0), 1e-9);  // dispersion
    }
    EXPECT_NEAR(4 * std::sqrt(m0), 0.1, 1e-12);
  }
}

TEST(WaveComponents, PhasesFollowTheSeed) {
  const SpectrumSampling s{.peak_period = 2.0};
  const std::vector<WaveComponent> a = random_sea(s, 0.2, 1, 1.0, kG), b = random_sea(s, 0.2, 1, 1.0, kG),
                                   c = random_sea(s, 0.2, 2, 1.0, kG);
  int same = 0, differ = 0;
  for (std::size_t n = 0; n < a.size(); ++n) {
    EXPECT_EQ(a[n].phase, b[n].phase);
    EXPECT_EQ(a[n].amplitude, c[n].amplitude);  // the seed draws phases only
    (a[n].phase == c[n].phase ? same : differ) += 1;
  }
  EXPECT_EQ(same, 0);
  EXPECT_EQ(differ, 256);
}

TEST(WaveComponents, FocusedGroupMeetsAtItsCrestThere) {
  const SpectrumSampling s{.peak_period = 1.5, .gamma = 3.3};
  const double crest = 0.08, distance = 4.0, when = 20.0;
  const std::vector<WaveComponent> c = focused_group(s, crest, distance, when, 0.8, kG);
  EXPECT_NEAR(component_elevation(c, distance, when), crest, 1e-12);
  // Elsewhere and at other times the group is lower
  EXPECT_LT(std::abs(component_elevation(c, distance, when - 3.0)), 0.5 * crest);
  EXPECT_LT(std::abs(component_elevation(c, distance - 3.0, when)), 0.5 * crest);
}

TEST(WaveComponents, OneComponentsStrokeIsTheRegularPaddles) {
  // A single component of amplitude H/2: the regular paddle's S/2 for H
  const double depth = 0.6, period = 1.2, height = 0.05;
  const double omega = 2 * std::numbers::pi / period;
  const WaveComponent w{omega, 0.5 * height, 0.3, wavenumber(omega, depth, kG)};
  for (bool flap : {false, true}) {
    const PaddleSetting regular = paddle_setting(flap, false, height, period, depth, kG);
    const std::vector<StrokeComponent> s = paddle_strokes({w}, flap, depth);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].half_stroke, 0.5 * regular.stroke, 1e-12 * regular.stroke);
    EXPECT_EQ(s[0].phase, 0.3);
  }
}

TEST(WaveComponents, StrokeRatesAreTheDerivativesOfTheStroke) {
  const std::vector<WaveComponent> c = random_sea({.peak_period = 1.0}, 0.05, 3, 0.5, kG);
  const std::vector<StrokeComponent> s = paddle_strokes(c, false, 0.5);
  const double t = 12.3, e = 1e-5;
  const StrokeValues v = stroke_at(s, t), lo = stroke_at(s, t - e), hi = stroke_at(s, t + e);
  EXPECT_NEAR(v.rate, (hi.x - lo.x) / (2 * e), 1e-6 * std::abs(v.rate) + 1e-9);
  EXPECT_NEAR(v.acceleration, (hi.rate - lo.rate) / (2 * e), 1e-5 * std::abs(v.acceleration) + 1e-8);
}

TEST(WaveComponents, RefusesBadInput) {
  EXPECT_THROW(random_sea({.peak_period = 0.0}, 0.1, 1, 1.0, kG), std::invalid_argument);
  EXPECT_THROW(random_sea({.gamma = 0.5}, 0.1, 1, 1.0, kG), std::invalid_argument);
  EXPECT_THROW(random_sea({.lowest = 2.0, .highest = 1.0}, 0.1, 1, 1.0, kG), std::invalid_argument);
  EXPECT_THROW(random_sea({.count = 0}, 0.1, 1, 1.0, kG), std::invalid_argument);
  EXPECT_THROW(random_sea({}, 0.0, 1, 1.0, kG), std::invalid_argument);
  EXPECT_THROW(focused_group({}, -0.1, 1.0, 1.0, 1.0, kG), std::invalid_argument);
}

}  // namespace
}  // namespace flotsam
