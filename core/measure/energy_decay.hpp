// Decay rate of the kinetic energy, fitted, and the Taylor-Green vortex's
// exact one. Shared by tests/validation/taylor_green_test.cpp and `flotsam bench`.
//
// The rate r of E(t) = E0 exp(-r t) is minus the least-squares slope of
// log E against t (Legendre 1805; Gauss 1809):
//   r = -(n sum t l - sum t sum l) / (n sum t^2 - (sum t)^2),  l = log E.
// The Taylor-Green vortex (Taylor & Green 1937) in a doubly periodic box of
// side L, u = -U cos(k x) sin(k y), v = U sin(k x) cos(k y) with k = 2 pi / L,
// decays as exp(-2 nu k^2 t), its kinetic energy as exp(-4 nu k^2 t):
//   r = 16 pi^2 nu / L^2   (16 pi^2 / Re per unit time with Re = U L / nu, U = L = 1).
#pragma once

#include <cstddef>
#include <vector>

namespace flotsam {

// Exact kinetic-energy decay rate of the Taylor-Green vortex, 1/s.
double taylor_green_energy_decay_rate(double kinematic_viscosity, double box_side);

// The fit window: t in [0.1, 1] s every 0.05 s, cut at the end time (the
// first 0.1 s, while the particles leave their lattice, is left out).
std::vector<double> energy_decay_fit_times(double end_time);

// Least-squares fit of log E against t.
class DecayRateFit {
 public:
  void add(double t, double energy);
  std::size_t samples() const { return n_; }
  double rate() const;  // 1/s; NaN with fewer than 2 samples

 private:
  double st_ = 0, sl_ = 0, stt_ = 0, stl_ = 0;
  std::size_t n_ = 0;
};

}  // namespace flotsam
