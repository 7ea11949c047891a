// Boundary pressure extrapolated from the fluid (Adami, Hu & Adams 2012,
// J. Comput. Phys. 231:7057, eq. 27):
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,   r_wf = r_w - r_f,
// the fluid's pressure carried to the boundary particle through the pressure
// gradient the wall's acceleration a_w needs (rho (g - a_w) at the wall).
// Used for rigid-body particles, and for the fixed walls with
// fluid.walls = "adami_2012": unlike densities integrated by continuity
// (dynamic boundary particles), the pressure follows the water as a body
// rises out of it, so a floating body carries exactly the weight of the
// water it displaces, and the floor a piston's foot slides over keeps the
// pressure of the water above it.
#pragma once

#include <array>
#include <cstddef>
#include <functional>

#include "sph/fluid_forces.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace flotsam {

// Sets pressure and density (from the EOS) of every particle of kind `which`;
// with no fluid neighbour, the background pressure and rest density. The
// pressure is kept at or above the background pressure (no suction that the
// tensile instability would turn into sticking). Particles sorted by `grid`.
// `wall_acceleration(i)`, when given, is a_w of particle i (m/s^2); without
// it the walls are taken as unaccelerated (2D: the third component is unused).
using WallAcceleration = std::function<std::array<Real, 3>(std::size_t)>;
void adami_2012_boundary_pressure(const FluidParameters& params, const NeighbourGrid& grid, ParticleKind which,
                                  ParticleArrays& particles, const WallAcceleration& wall_acceleration = {});

}  // namespace flotsam
