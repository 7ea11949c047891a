// Group velocity and energy flux of a linear wave (airy_energy_flux.hpp).
#include "waves/airy_energy_flux.hpp"

#include <cmath>

#include "waves/biesel_1951_wavemaker.hpp"

namespace flotsam {

double group_velocity(double omega, double depth, double g) {
  const double k = wavenumber(omega, depth, g);
  const double kh2 = 2.0 * k * depth;
  // 2kh / sinh 2kh -> 1 in shallow water; below 1e-8 sinh is kh2 to rounding
  const double shoaling = kh2 < 1e-8 ? 1.0 : (kh2 > 700.0 ? 0.0 : kh2 / std::sinh(kh2));
  return 0.5 * (omega / k) * (1.0 + shoaling);
}

double linear_energy_flux(double density, double g, double height, double omega, double depth) {
  return density * g * height * height / 8.0 * group_velocity(omega, depth, g);
}

}  // namespace flotsam
