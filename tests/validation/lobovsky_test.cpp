// Lobovsky et al. 2014 dam break (issue 17), 2D at the CI resolution dx 0.01
// (H / dx = 30): sensor 1, flush in the far wall 3 mm above the floor (a
// [[probe]] with on = "wall"), against the experiment's record: its first
// impact within 2% in time, its mean pressure over the plateau T = t sqrt(g/H)
// in [3.25, 5.5] within 10%; the water levels H1-H4 within 10% of H up to
// T = 6; the peak reported. docs/validation.md has the measured numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "lobovsky_support.hpp"

namespace flotsam {
namespace {

TEST(Lobovsky, SensorOneAndWaterLevels) {
  const validation::LobovskyResult r = validation::run_lobovsky(0.01, "ci");
  ASSERT_FALSE(r.T.empty());
  EXPECT_LE(std::abs(r.impact - r.impact_ref) / r.impact_ref, 0.02) << "impact T " << r.impact;
  EXPECT_LE(std::abs(r.plateau - r.plateau_ref) / r.plateau_ref, 0.10) << "plateau " << r.plateau;
  for (int k = 0; k < 4; ++k) EXPECT_LE(r.level_error[k], 0.10) << "H" << k + 1 << " at T = " << r.level_error_at[k];
}

}  // namespace
}  // namespace flotsam
