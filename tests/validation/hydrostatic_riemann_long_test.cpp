// The hydrostatic tank (cases/hydrostatic.toml, hydrostatic_test.cpp's
// criteria: pressure within 2% of the Tait profile below the top 3 dx, wall
// sensors within 2%, mean speed below 1e-3 sqrt(g H)) under the Riemann
// scheme of Zhang, Hu & Adams 2017 (fluid.scheme = "riemann", no density
// diffusion, Adami walls; the case's alpha = 0.03 kept). Label "long": it
// fails. Measured (docs/validation.md, "Quiet pressure"): the interior within
// 0.5%, but the pressure 3-4 dx below the surface 11.9% high and the water
// still moving at 3.4e-3 m/s (limit 3.1e-3); with dynamic walls 11% low at
// the floor and 5.7e-3 m/s. The star velocity's pressure-jump term is a
// density diffusion with no hydrostatic correction (as Molteni's before
// Fourtakas's): where the kernel is truncated (the free surface) it moves
// density along the hydrostatic gradient.
#include <gtest/gtest.h>

#include "hydrostatic_support.hpp"

namespace flotsam {
namespace {

TEST(HydrostaticRiemann, PressureProfileAndStillness) {
  validation::check_hydrostatic("hydrostatic", 2, 1.0, 1.0, 1.0,
                                {"fluid.scheme=riemann", "fluid.density_diffusion.model=none", "fluid.walls=adami_2012"});
}

}  // namespace
}  // namespace flotsam
