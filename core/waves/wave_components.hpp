// An irregular sea as a sum of linear wave components, and what a paddle does
// to make it.
//
// The elevation a paddle at rest at x_p makes is, in linear theory,
//   eta(x, t) = sum_n a_n cos(k_n (x - x_p) - omega_n t - theta_n),
// by the paddle motion X(t) = sum_n (S_n / 2) sin(omega_n t + theta_n) with
// S_n = 2 a_n / (H/S)(k_n h) (Biesel & Suquet 1951: biesel_1951_wavemaker.hpp;
// each component as the regular paddle makes its wave, which is in phase with
// the paddle's velocity; Dean & Dalrymple 1991, sec. 6.3).
//
// Two kinds of sea:
// - random: equally spaced frequencies f_n = f_min + (n + 1/2) df, amplitudes
//   a_n = sqrt(2 S(f_n) df) (deterministic amplitudes, random phases theta_n
//   uniform on [0, 2 pi) from a seed; Tucker, Challenor & Carter 1984 call
//   this the "deterministic spectral amplitude" method), scaled so that
//   sum a_n^2 / 2 = Hs^2 / 16 exactly. The record repeats after 1 / df.
// - focused (NewWave, Tromans, Anaturk & Hagemeijer 1991): the linear wave
//   group whose crests meet at x_f at time t_f, with a_n = A S(f_n) df / sum S df
//   (so the crest there is A) and theta_n = k_n (x_f - x_p) - omega_n t_f.
#pragma once

#include <cstdint>
#include <vector>

namespace flotsam {

enum class SpectrumType { jonswap, pierson_moskowitz };

struct WaveComponent {
  double omega = 0.0;      // angular frequency, rad/s
  double amplitude = 0.0;  // a_n, m
  double phase = 0.0;      // theta_n, rad
  double wavenumber = 0.0; // k_n, 1/m (in the depth it was made for)
};

// The frequencies and the spectrum they sample.
struct SpectrumSampling {
  SpectrumType spectrum = SpectrumType::jonswap;
  double peak_period = 1.0;        // Tp, s
  double gamma = 3.3;              // JONSWAP peak enhancement (Pierson-Moskowitz: 1)
  double lowest = 0.5;             // f_min / fp
  double highest = 3.0;            // f_max / fp
  int count = 256;                 // components between them
};

// Random-phase components of a sea of significant wave height hs (m) in
// water of the given depth (m), the phases drawn from `seed`.
std::vector<WaveComponent> random_sea(const SpectrumSampling& s, double hs, std::uint64_t seed, double depth,
                                      double g);

// A focused group of crest amplitude A (m) at distance `focus_distance` (m)
// from the paddle (x_f - x_p) at time `focus_time` (s).
std::vector<WaveComponent> focused_group(const SpectrumSampling& s, double crest, double focus_distance,
                                         double focus_time, double depth, double g);

// The elevation of the components at distance `distance` from the paddle at
// time t (linear superposition; m).
double component_elevation(const std::vector<WaveComponent>& c, double distance, double t);

// A paddle component: X_n(t) = half_stroke sin(omega t + phase).
struct StrokeComponent {
  double omega = 0.0;        // rad/s
  double half_stroke = 0.0;  // S_n / 2, m
  double phase = 0.0;        // rad
};

// The paddle motion that makes the components (piston or bottom-hinged flap).
std::vector<StrokeComponent> paddle_strokes(const std::vector<WaveComponent>& c, bool flap, double depth);

// X(t), dX/dt, d2X/dt2 of a sum of stroke components (m, m/s, m/s^2).
struct StrokeValues {
  double x = 0.0, rate = 0.0, acceleration = 0.0;
};
StrokeValues stroke_at(const std::vector<StrokeComponent>& c, double t);

}  // namespace flotsam
