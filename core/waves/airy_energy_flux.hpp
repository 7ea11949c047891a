// The energy a regular linear (Airy) wave carries, per metre of crest
// (Dean & Dalrymple 1991, "Water Wave Mechanics for Engineers and Scientists",
// sec. 4.8): E = rho g H^2 / 8 (J/m^2) travelling at the group velocity
//   c_g = (omega / k) / 2 * (1 + 2 k h / sinh(2 k h)),
// so the mean energy flux is J = E c_g (W/m). A wave-energy converter's
// capture width is its absorbed power over J.
#pragma once

namespace flotsam {

// Group velocity c_g (m/s) of a wave of angular frequency omega (rad/s) in depth h (m).
double group_velocity(double omega, double depth, double g);

// Mean energy flux J = rho g H^2 c_g / 8 (W per metre of crest) of a wave of height H (m).
double linear_energy_flux(double density, double g, double height, double omega, double depth);

}  // namespace flotsam
