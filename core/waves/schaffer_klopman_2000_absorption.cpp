#include "waves/schaffer_klopman_2000_absorption.hpp"

#include <cmath>

#include "waves/biesel_1951_wavemaker.hpp"

namespace flotsam {

double piston_absorption_gain(double omega, double depth, double g) {
  const double kh = wavenumber(omega, depth, g) * depth;
  return omega / piston_height_over_stroke(kh);
}

double piston_absorption_velocity(double reflected_elevation, double gain) { return -gain * reflected_elevation; }

double piston_wave_elevation(double half_stroke, double phase, double wavenumber, double depth, double distance) {
  return piston_height_over_stroke(wavenumber * depth) * half_stroke * std::cos(phase - wavenumber * distance);
}

AbsorberState update_absorber(const AbsorberState& state, const AbsorberSettings& settings, double reflected_elevation,
                              double t) {
  AbsorberState next;
  const double dt = t - state.time;
  next.time = t;
  next.offset = absorber_offset(state, t);
  // First-order low-pass: e' = (eta_R - e) / delay over the interval
  const double follow = settings.delay > 0.0 ? -std::expm1(-dt / settings.delay) : 1.0;
  next.elevation = state.elevation + follow * (reflected_elevation - state.elevation);
  next.velocity = piston_absorption_velocity(next.elevation, settings.gain);
  if (settings.drift_time > 0.0) next.velocity -= next.offset / settings.drift_time;
  return next;
}

}  // namespace flotsam
