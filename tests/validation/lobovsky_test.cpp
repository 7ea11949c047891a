// Lobovsky et al. 2014 dam break (issue 17), 2D at the CI resolution dx
// 0.0075 (H / dx = 40): sensor 1, flush in the far wall 3 mm above the floor
// (a [[probe]] with on = "wall"), against the experiment's record: its first
// impact within 2% in time and its mean pressure over the plateau
// T = t sqrt(g/H) in [3.25, 5.5] within 10%; the peak reported. The water
// levels H1-H4 (within 10% of H up to T = 6) are not met at this spacing nor
// at dx 0.005: they are asserted in lobovsky_long_test.cpp (label long), and
// printed here. At dx 0.01 the impact comes 2.3% late. docs/validation.md
// has the measured numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "lobovsky_support.hpp"

namespace flotsam {
namespace {

TEST(Lobovsky, SensorOneImpactAndPlateau) {
  const validation::LobovskyResult r = validation::run_lobovsky(0.0075, "ci");
  ASSERT_FALSE(r.T.empty());
  EXPECT_LE(std::abs(r.impact - r.impact_ref) / r.impact_ref, 0.02) << "impact T " << r.impact;
  EXPECT_LE(std::abs(r.plateau - r.plateau_ref) / r.plateau_ref, 0.10) << "plateau " << r.plateau;
}

}  // namespace
}  // namespace flotsam
