// Hydrostatic tank (cases/hydrostatic.toml, and in 3D cases/hydrostatic-3d.toml): after settling, the pressure on
// the centre line is within 2% of rho g (H - y) below the top 3 dx, and the
// particles are still: mean speed below 1e-3 sqrt(g H). The error is
// measure/hydrostatic_error.hpp's (flotsam bench reports the same). The
// cases' wall sensors (on = "wall") read rho g (H - y) within 2% too.
//
// H is the level the water actually stands at: its volume sum(m / rho_i)
// over the tank width. The water is weakly compressible (c0 = 44 m/s here),
// so it stands rho0 g H^2 / (2 K) = 2.5 mm lower than the volume at rest
// density would (K = rho0 c0^2), which is 4% of the pressure 3 dx below the
// surface; and rho is the local density, so the exact profile is the Tait
// fluid's (dp/dz = rho(p) g, p(H) = 0):
//   (1 + p/B)^((gamma-1)/gamma) = 1 + (gamma-1)/gamma rho0 g (H - y) / B.
#include <gtest/gtest.h>

#include "hydrostatic_support.hpp"

namespace flotsam {
namespace {

TEST(Hydrostatic, PressureProfileAndStillness) { validation::check_hydrostatic("hydrostatic", 2, 1.0, 1.0, 1.0); }

// 3D (issue 18, validation 1): still water 0.3 m deep in a 0.3 m x 0.3 m tank.
TEST(Hydrostatic3D, PressureProfileAndStillness) { validation::check_hydrostatic("hydrostatic-3d", 3, 0.3, 0.3, 0.3); }

}  // namespace
}  // namespace flotsam
