// The interaction in 2D (sph/fluid_interaction.hpp).
#include "sph/fluid_interaction.hpp"

template void flotsam::interaction::compute<2>(const FluidParameters&, const ParticleArrays&, const NeighbourGrid&,
                                               FluidRates&);
