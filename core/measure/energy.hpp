// Energy and mass budgets of the fluid.
#pragma once

#include "sim/snapshot.hpp"

namespace flotsam {

// Kinetic energy of the fluid particles, sum 1/2 m |v|^2, J per metre of width.
double fluid_kinetic_energy(const Snapshot& snap, double particle_mass);

// Mean speed of the fluid particles, m/s.
double fluid_mean_speed(const Snapshot& snap);

// Volume of the fluid at its densities, sum m / rho_i, m^2 per metre of width.
double fluid_volume(const Snapshot& snap, double particle_mass);

}  // namespace flotsam
