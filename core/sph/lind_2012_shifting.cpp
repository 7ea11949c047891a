#include "sph/lind_2012_shifting.hpp"

#include "sph/concentration_shift.hpp"
#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

template <int D, class Kernel>
void shift(const FluidParameters& prm, Real coefficient, Real dt, ParticleArrays& P, const NeighbourGrid& grid,
           FluidRates& out) {
  const Kernel kernel(prm.smoothing_length, D);
  // Velocity scale: the largest fluid speed, so stagnation points (where the
  // strain orders particles into lines) are shifted too.
  const Real d = coefficient * prm.smoothing_length * max_fluid_speed(P) * dt;
  shift_down_concentration_gradient<D>(prm, kernel, d, [](Real) { return Real(1); }, P, grid, out);
}

}  // namespace

void lind_2012_shift(const FluidParameters& params, Real coefficient, Real dt, ParticleArrays& particles,
                     const NeighbourGrid& grid, FluidRates& scratch) {
  const bool cubic = params.kernel == KernelType::cubic;
  if (params.dimension == 3) {
    if (cubic) return shift<3, CubicSplineKernel>(params, coefficient, dt, particles, grid, scratch);
    return shift<3, WendlandC2Kernel>(params, coefficient, dt, particles, grid, scratch);
  }
  if (cubic) return shift<2, CubicSplineKernel>(params, coefficient, dt, particles, grid, scratch);
  shift<2, WendlandC2Kernel>(params, coefficient, dt, particles, grid, scratch);
}

}  // namespace flotsam
