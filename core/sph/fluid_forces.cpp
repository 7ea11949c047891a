#include "sph/fluid_forces.hpp"

#include <cstddef>

#include "sph/tait_eos.hpp"

namespace flotsam {

// The interaction for one dimension: sph/fluid_interaction.hpp, instantiated
// in fluid_forces_2d.cpp and fluid_forces_3d.cpp.
namespace interaction {
template <int D>
void compute(const FluidParameters& params, const ParticleArrays& particles, const NeighbourGrid& grid,
             FluidRates& rates);
extern template void compute<2>(const FluidParameters&, const ParticleArrays&, const NeighbourGrid&, FluidRates&);
extern template void compute<3>(const FluidParameters&, const ParticleArrays&, const NeighbourGrid&, FluidRates&);
}  // namespace interaction

void update_pressure(const FluidParameters& params, ParticleArrays& particles) {
  const TaitEos eos{params.rest_density, params.eos_stiffness, params.eos_gamma, params.background_pressure};
  const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) particles.pressure[i] = eos.pressure(particles.density[i]);
}

void compute_fluid_forces(const FluidParameters& params, const ParticleArrays& particles,
                          const NeighbourGrid& grid, FluidRates& rates) {
  const std::size_t n = particles.size();
  const bool three_d = params.dimension == 3;
  const bool laminar = params.viscosity == ViscosityModel::laminar_sps;
  rates.ax.resize(n);
  rates.ay.resize(n);
  if (three_d) rates.az.resize(n);
  rates.density_rate.resize(n);
  rates.pressure_term.resize(n);
  rates.volume.resize(n);
  rates.fluid_weight.resize(n);
  if (laminar) {
    rates.sps_over_density.resize((three_d ? 6 : 3) * n);
    rates.txx.resize(n);
    rates.txy.resize(n);
    rates.tyy.resize(n);
    if (three_d) {
      rates.txz.resize(n);
      rates.tyz.resize(n);
      rates.tzz.resize(n);
    }
  }
  if (three_d) return interaction::compute<3>(params, particles, grid, rates);
  return interaction::compute<2>(params, particles, grid, rates);
}

}  // namespace flotsam
