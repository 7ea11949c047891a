// The interaction in 3D (sph/fluid_interaction.hpp).
#include "sph/fluid_interaction.hpp"

template void flotsam::interaction::compute<3>(const FluidParameters&, const ParticleArrays&, const NeighbourGrid&,
                                               FluidRates&);
