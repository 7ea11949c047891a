#include "sph/sun_2017_shifting.hpp"

#include "sph/concentration_shift.hpp"
#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

constexpr Real kClumpingR = Real(0.2);  // R, Sun et al. 2017
// n = 4: the bracket's power is written out as q^4 below.

template <int D, class Kernel>
void shift(const FluidParameters& prm, Real dt, ParticleArrays& P, const NeighbourGrid& grid, FluidRates& out) {
  const Kernel kernel(prm.smoothing_length, D);
  const Real inv_w_dx = Real(1) / kernel.value(prm.spacing);
  const Real d = Real(4) * prm.smoothing_length * max_fluid_speed(P) * dt;  // CFL Ma (2h)^2
  // Anti-clumping bracket 1 + R (W_ij / W(dx))^4.
  auto bracket = [inv_w_dx](Real w) {
    const Real q = w * inv_w_dx, q2 = q * q;
    return Real(1) + kClumpingR * q2 * q2;
  };
  shift_down_concentration_gradient<D>(prm, kernel, d, bracket, P, grid, out);
}

}  // namespace

void sun_2017_shift(const FluidParameters& params, Real dt, ParticleArrays& particles, const NeighbourGrid& grid,
                    FluidRates& scratch) {
  const bool cubic = params.kernel == KernelType::cubic;
  if (params.dimension == 3) {
    if (cubic) return shift<3, CubicSplineKernel>(params, dt, particles, grid, scratch);
    return shift<3, WendlandC2Kernel>(params, dt, particles, grid, scratch);
  }
  if (cubic) return shift<2, CubicSplineKernel>(params, dt, particles, grid, scratch);
  shift<2, WendlandC2Kernel>(params, dt, particles, grid, scratch);
}

}  // namespace flotsam
