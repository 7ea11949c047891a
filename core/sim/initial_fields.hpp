// Initial fields on the sampled particles.
#pragma once

#include "scene/scene.hpp"
#include "sim/sampling.hpp"
#include "sph/particles.hpp"
#include "sph/tait_eos.hpp"

namespace flotsam {

// Hydrostatic density: each particle gets the density whose Tait pressure is
// rho0 |g| (H - y), H the top of the water column above it (the highest
// water particle of its lattice column plus half a row; walls take the nearest column), so still water starts at rest.
// Water particles move down as their column compresses (number density matches density).
void set_hydrostatic_density(const Scene& scene, const WaterLattice& lattice, const TaitEos& eos,
                             ParticleArrays& p);

// Taylor-Green vortex over the periodic tank (Taylor & Green 1937), L = size[0]:
//   u = -U cos(k x) sin(k y),  v = U sin(k x) cos(k y),  k = 2 pi / L,
//   p = -(rho0 U^2 / 4) (cos 2kx + cos 2ky);  density from the EOS.
void set_taylor_green(const Scene& scene, const TaitEos& eos, ParticleArrays& p);

// A linear progressive (Airy) wave, one wavelength L = size[0] over the tank
// periodic in x, on water of depth d (the sampled still-water surface over the
// floor at y = 0); k = 2 pi / L, omega^2 = g k tanh(k d) (Dean & Dalrymple
// 1991, ch. 3). Each water particle at its still position (x0, z0 = y0 - d)
// moves by its orbit's displacement at t = 0:
//   xi = -a cosh(k(z0 + d)) / sinh(kd) sin(k x0),  zeta = a sinh(k(z0 + d)) / sinh(kd) cos(k x0),
// takes the orbit's velocity u = a omega cosh(..)/sinh(kd) cos(k x0),
// v = a omega sinh(..)/sinh(kd) sin(k x0), and adds to its hydrostatic
// pressure -rho0 g zeta + rho0 g a cosh(k(z0 + d)) / cosh(kd) cos(k x0) (zero
// at the displaced surface). Wall particles take the dynamic part only.
void set_progressive_wave(const Scene& scene, double still_water_surface, const TaitEos& eos,
                            ParticleArrays& p);

}  // namespace flotsam
