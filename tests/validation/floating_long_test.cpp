// Floating bodies that do not yet settle within 1% of their size of the
// Archimedes position at CI resolution (label "long", opt-in): the buoyant
// cylinder released 0.5 m below the surface (issue 3, case 1) and a box.
// Measured figures and what is known of the cause: docs/validation.md.
#include <gtest/gtest.h>

#include <numbers>

#include "floating_support.hpp"

namespace flotsam {
namespace {

using namespace validation;

TEST(Floating, BuoyantCylinderRisesAndFloats) {
  // CI resolution: D / dx = 12.5. Released 0.5 m below the surface.
  const Floating f = run_floating("buoyant_cylinder_y.csv", {"fluid.spacing=0.04", "case.end_time=10"}, 4.0);
  const double m = std::numbers::pi * 0.0625 * 250.0;
  check_floating("buoyant cylinder (rho 250, from 0.5 m below)", f, cylinder_centre_above_level(0.25, m / kWaterDensity), 0.5);
}

TEST(Floating, BoxFloatsFlat) {
  // A 0.5 x 0.3 box of density 500, rotation held: draft 0.15 m, centre at the level.
  const Floating f = run_floating("box_rho500_y.csv",
                                  {"fluid.spacing=0.04", "case.end_time=4",
                                   "body.cylinder.shape={type=\"box\", size=[0.5, 0.3]}",
                                   "body.cylinder.density=500", "body.cylinder.position=[1.0, 1.5]",
                                   "body.cylinder.dofs=[\"x\", \"y\"]"},
                                  2.0);
  check_floating("box rho 500", f, box_centre_above_level(0.5, 0.3, 500.0 / kWaterDensity * 0.5 * 0.3), 0.3);
}

}  // namespace
}  // namespace flotsam
