#include "waves/paddle_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "waves/biesel_1951_wavemaker.hpp"
#include "waves/madsen_1971_second_order.hpp"

namespace flotsam {

namespace {

// A cubic Hermite glide over tau = (t - t0) / D in [0, 1] from value v0 with
// rate r0 (per second) to v1 with rate 0: its value, its rate (per second)
// and its integral from t0 (value x seconds).
struct Glide {
  double value, rate, integral;
};
Glide glide(double v0, double r0, double v1, double tau, double duration) {
  const double s = 1.0 - tau;
  const double h00 = (1.0 + 2.0 * tau) * s * s, h10 = tau * s * s, h01 = tau * tau * (3.0 - 2.0 * tau);
  const double t2 = tau * tau, t3 = t2 * tau, t4 = t3 * tau;
  Glide g;
  g.value = h00 * v0 + h10 * duration * r0 + h01 * v1;
  g.rate = (6.0 * t2 - 6.0 * tau) * (v0 - v1) / duration + (3.0 * t2 - 4.0 * tau + 1.0) * r0;
  g.integral = duration * ((tau - t3 + 0.5 * t4) * v0 + duration * (0.5 * t2 - 2.0 * t3 / 3.0 + 0.25 * t4) * r0 +
                           (t3 - 0.5 * t4) * v1);
  return g;
}

}  // namespace

DriveValues drive_at(const PaddleDrive& d, double t) {
  DriveValues v;
  const double u = t - d.start;
  if (!(d.duration > 0.0)) {
    // Steady: phi = phi0 + omega (t - t0) (the unsteered law when phi0 = t0 = 0)
    v.phase = d.phase + d.omega_to * u;
    v.omega = d.omega_to;
    v.amplitude = d.amplitude_to;
    v.second = d.second_to;
    return v;
  }
  if (u >= d.duration) {
    // After the transition: its end values, the phase from where it ended
    const Glide w = glide(d.omega_from, d.omega_rate, d.omega_to, 1.0, d.duration);
    v.phase = d.phase + w.integral + d.omega_to * (u - d.duration);
    v.omega = d.omega_to;
    v.amplitude = d.amplitude_to;
    v.second = d.second_to;
    return v;
  }
  if (u < 0.0) {
    // Before the change (not used by a run): the values at t0 continued at their rates
    v.phase = d.phase + (d.omega_from + 0.5 * d.omega_rate * u) * u;
    v.omega = d.omega_from + d.omega_rate * u;
    v.omega_rate = d.omega_rate;
    v.amplitude = d.amplitude_from + d.amplitude_rate * u;
    v.amplitude_rate = d.amplitude_rate;
    v.second = d.second_from + d.second_rate * u;
    v.second_rate = d.second_rate;
    return v;
  }
  const double tau = u / d.duration;
  const Glide w = glide(d.omega_from, d.omega_rate, d.omega_to, tau, d.duration);
  const Glide a = glide(d.amplitude_from, d.amplitude_rate, d.amplitude_to, tau, d.duration);
  const Glide b = glide(d.second_from, d.second_rate, d.second_to, tau, d.duration);
  v.phase = d.phase + w.integral;
  v.omega = w.value;
  v.omega_rate = w.rate;
  v.amplitude = a.value;
  v.amplitude_rate = a.rate;
  v.second = b.value;
  v.second_rate = b.rate;
  return v;
}

PaddleDrive steady_drive(double omega, double amplitude, double second) {
  PaddleDrive d;
  d.omega_from = d.omega_to = omega;
  d.amplitude_from = d.amplitude_to = amplitude;
  d.second_from = d.second_to = second;
  return d;
}

PaddleDrive steer_drive(const PaddleDrive& d, double t, double omega, double amplitude, double second,
                        double duration) {
  const DriveValues now = drive_at(d, t);
  if (!(duration > 0.0)) {
    // A jump (for completeness; the session always glides)
    PaddleDrive j = steady_drive(omega, amplitude, second);
    j.start = t;
    j.phase = now.phase;
    j.absorber = d.absorber;
    return j;
  }
  PaddleDrive n;
  n.start = t;
  n.duration = duration;
  n.phase = now.phase;
  n.omega_from = now.omega;
  n.omega_rate = now.omega_rate;
  n.omega_to = omega;
  n.amplitude_from = now.amplitude;
  n.amplitude_rate = now.amplitude_rate;
  n.amplitude_to = amplitude;
  n.second_from = now.second;
  n.second_rate = now.second_rate;
  n.second_to = second;
  n.absorber = d.absorber;  // the correction goes on as it was
  return n;
}

double transition_time(const PaddleDrive& d, double t, double omega_new) {
  const double omega_now = drive_at(d, t).omega;
  const double slow = std::min(std::abs(omega_now), std::abs(omega_new));
  return slow > 0.0 ? 2.0 * std::numbers::pi / slow : 0.0;
}

PaddleSetting paddle_setting(bool flap, bool second_order, double wave_height, double period, double depth,
                             double g) {
  PaddleSetting s;
  s.omega = 2 * std::numbers::pi / period;
  s.wavenumber = wavenumber(s.omega, depth, g);
  const double kh = s.wavenumber * depth;
  s.stroke = wave_height / (flap ? flap_height_over_stroke(kh) : piston_height_over_stroke(kh));
  if (second_order && !flap) s.second_order_amplitude = madsen_piston_second_order_amplitude(wave_height, s.wavenumber, depth);
  return s;
}

}  // namespace flotsam
