// The particle interaction: for every particle, the sums over its neighbours
// that give the density rate (continuity + density diffusion) and, for fluid
// particles, the acceleration (pressure, viscosity, gravity). Gather only:
// each particle sums its own neighbours in a fixed order, so the result does
// not depend on the thread count. Specialised at compile time over kernel,
// viscosity model and diffusion model, so the loop has no branch for a method
// the scene does not use, and over the pressure scheme (classic or the
// Riemann solver of Zhang, Hu & Adams 2017).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "scene/scene.hpp"
#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace flotsam {

struct FluidParameters {
  KernelType kernel = KernelType::wendland;
  ViscosityModel viscosity = ViscosityModel::artificial;
  DiffusionModel diffusion = DiffusionModel::fourtakas;
  Real smoothing_length = 0;   // h, m
  Real spacing = 0;            // dx, m
  Real particle_mass = 0;      // kg per metre (2D), kg (3D)
  Real sound_speed = 0;        // c0, m/s
  Real rest_density = 0;       // rho0, kg/m^3
  Real eos_stiffness = 0;      // B, Pa
  Real eos_gamma = 7;          // -
  Real background_pressure = 0;  // p_b, Pa
  Real alpha = 0;              // artificial viscosity, -
  Real nu = 0;                 // kinematic viscosity, m^2/s
  Real delta = 0;              // density diffusion, -
  std::array<Real, 3> gravity{0, 0, 0};  // m/s^2 (the third component 3D only)
  int dimension = 2;           // 2 (x, y; y up) or 3 (x, y, z; z up)
  PressureScheme scheme = PressureScheme::classic;  // riemann: sph/zhang_hu_adams_2017.hpp
};

// Outputs and scratch of the interaction, [n] in the particles' current order.
struct FluidRates {
  std::vector<Real> ax, ay, az;      // [n] m/s^2: fluid: acceleration; body: the fluid's force / particle mass (no gravity); wall: 0 (az: 3D only)
  std::vector<Real> density_rate;    // kg/m^3/s
  std::vector<Real> txx, txy, tyy;   // SPS stress / rho, m^2/s^2 (laminar_sps only)
  std::vector<Real> txz, tyz, tzz;   // the same, 3D only
  std::vector<Real> shift_x, shift_y, shift_z;  // particle shifting displacement, m (shifting only; shift_z 3D only)
  // Scratch of the interaction, per particle: p / rho^2 and m / rho (computed
  // once per particle instead of once per pair; kept here so a step allocates nothing).
  std::vector<Real> pressure_term, volume;
  std::vector<Real> fluid_weight;    // [n] 1 for a fluid particle, 0 for a boundary one
  std::vector<std::uint32_t> blocks; // start of each block of particles sharing one neighbour set, then n
  std::vector<Real> sps_over_density;  // [3 n] txx, txy, tyy over rho (2D), [6 n] txx, txy, txz, tyy, tyz, tzz (3D); laminar_sps only
  std::vector<Real> density_gradient;  // [D n] renormalised grad rho, rows x, y (, z), kg/m^4 (antuono only; sph/antuono_2010.hpp)
  std::vector<float> pair_copies;      // [fields x n] float copies of the pair loop's fields (float pairs only)
  Real max_acceleration = 0;         // max |a| over fluid particles, m/s^2
  Real max_viscous_rate = 0;         // max |h v_ij . r_ij / (r^2 + eta^2)|, m/s
};

// Pressure of every particle from its density (Tait EOS).
void update_pressure(const FluidParameters& params, ParticleArrays& particles);

// The interaction; particles must be sorted by `grid` and pressure current.
void compute_fluid_forces(const FluidParameters& params, const ParticleArrays& particles,
                          const NeighbourGrid& grid, FluidRates& rates);

}  // namespace flotsam
