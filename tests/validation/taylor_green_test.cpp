// Taylor-Green vortex at Re = 100 (cases/taylor-green.toml): the kinetic
// energy decays as exp(-16 pi^2 t / Re). The decay rate is fitted over
// t in [0.1, 1] s.
//
// Asserted: the criterion, the rate within 5% of the exact one at the
// CI spacing (dx 0.02), and the error falling as the spacing shrinks (dx
// 0.04 -> 0.02). With Sun et al.'s (2017) shifting at h = 2 dx: +5.5% at dx
// 0.04, -0.1% at 0.02 (as this test fits them), -1.6% at 0.01 (by hand; see
// docs/validation.md). Fickian shifting without the anti-clumping term gave
// +44%, +29%, +22%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "measure/energy.hpp"
#include "measure/energy_decay.hpp"
#include "validation_support.hpp"

namespace flotsam {
namespace {

// Least-squares slope of log KE against t over [0.1, 1] s: the decay rate, 1/s
// (measure/energy_decay.hpp; flotsam bench reports the same).
double decay_rate(const std::string& spacing) {
  Compiled c = validation::load_case("taylor-green", {"fluid.spacing=" + spacing});
  DecayRateFit fit;
  validation::run_to(c, energy_decay_fit_times(c.model.end_time),
                     [&](double t, const Snapshot& s) { fit.add(t, fluid_kinetic_energy(s, c.model.particle_mass)); });
  return fit.rate();
}

// The case writes sound_speed = 10; left automatic (a case with no numerical
// [fluid] key, tests/scene/test_numerics.cpp) it is the same, 10 x the flow's
// speed, so the validation below is the defaults' too.
TEST(TaylorGreen, AutomaticSoundSpeedIsTheCases) {
  const Compiled written = validation::load_case("taylor-green");
  const Compiled automatic = validation::load_case("taylor-green", {"fluid.sound_speed=0"});
  EXPECT_EQ(automatic.model.sound_speed, written.model.sound_speed);
  EXPECT_DOUBLE_EQ(written.model.sound_speed, 10.0);
}

TEST(TaylorGreen, DecayRateConverges) {
  const double exact = taylor_green_energy_decay_rate(0.01, 1.0);  // cases/taylor-green.toml: nu, box side
  const double coarse = decay_rate("0.04"), ci = decay_rate("0.02");
  const double e_coarse = std::abs(coarse - exact) / exact, e_ci = std::abs(ci - exact) / exact;
  std::printf("Taylor-Green decay rate: exact %.4f; dx 0.04: %.4f (%.1f%%); dx 0.02: %.4f (%.1f%%)\n", exact,
              coarse, 100 * e_coarse, ci, 100 * e_ci);
  validation::write_csv("taylor_green_decay.csv", "spacing,rate,exact,relative_error",
                        {{0.04, coarse, exact, e_coarse}, {0.02, ci, exact, e_ci}});
  EXPECT_LT(e_ci, 0.05);
  EXPECT_LT(e_ci, e_coarse);
  RecordProperty("decay_rate_error_dx_0_02", std::to_string(e_ci));
}

}  // namespace
}  // namespace flotsam
