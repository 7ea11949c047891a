// Active wave absorption at a piston paddle (Schaffer & Klopman 2000,
// "Review of multidirectional active wave absorption methods", J. Waterway
// Port Coastal Ocean Eng. 126(2), 88-97; their 2D frequency-domain form taken
// at one frequency).
//
// A wave travelling towards a piston (away from the water, -x) is not sent
// back if the piston moves with the water it would have there without the
// paddle. For a linear wave of frequency omega the piston velocity that makes
// (or swallows) a progressive wave of elevation eta at its face is
//   U = (omega / F(kh)) eta,   F = H / S (Biesel 1951, piston),
// so the correction for the reflected part eta_R (travelling to -x) is
//   U_c = -(omega / F(kh)) eta_R,   eta_R = eta_m - eta_target,          (1)
// with eta_m the elevation measured at the face and eta_target the one the
// paddle's own (target) motion makes there. In shallow water F -> kh and (1)
// is the well-known U_c = -sqrt(g / h) eta_R.
//
// In a run eta_m is measured a short distance d in front of the face (the
// column must hold water only); the reflected wave passes there d / c before
// it reaches the face, so eta_R is delayed by a first-order low-pass of time
// constant d / c (the phase lag omega d / c = k d the column leads by, to
// first order; the gain makes up its attenuation at omega), and the paddle's
// own evanescent modes at the column are taken off with its own wave.
// The correction velocity, held over each step, is integrated
// to a displacement X_c; a drift limiter pulls X_c back to 0 over a time
// tau_drift (dX_c/dt = U_c - X_c / tau_drift), so a bias in eta_m (the water
// level as sampled, a slow set-down) cannot walk the paddle away.
#pragma once

namespace flotsam {

// omega / F(kh) (1/s): the velocity (m/s) per metre of wave elevation at a
// piston's face, for waves of angular frequency omega in water of depth h.
double piston_absorption_gain(double omega, double depth, double g);

// U_c = -gain eta_R (m/s), eq. (1).
double piston_absorption_velocity(double reflected_elevation, double gain);

// The elevation (m) of the progressive wave a piston makes a distance `distance`
// (m) in front of its mean face when it moves X = half_stroke sin(phase): in
// phase with its velocity, eta = F(kh) half_stroke cos(phase - k distance)
// (Dean & Dalrymple 1991, sec. 6.3; the evanescent modes left out).
double piston_wave_elevation(double half_stroke, double phase, double wavenumber, double depth, double distance);

// The elevation (m) of a piston's evanescent (standing) modes at `distance`
// (m) from its face when it is displaced by X (m) at frequency omega (the
// wavemaker solution's modes n >= 1, Dean & Dalrymple 1991, sec. 6.3): in
// phase with the displacement,
//   eta = X sum_n 4 sin^2(k_n h) / (2 k_n h + sin 2 k_n h) exp(-k_n distance),
// k_n the roots of omega^2 = -g k_n tan(k_n h), k_n h in ((n - 1/2) pi, n pi);
// the first `modes` of them.
double piston_evanescent_elevation(double displacement, double omega, double depth, double g, double distance,
                                   int modes = 8);

// The absorber's memory between updates (all in PaddleDrive, checkpointed).
struct AbsorberState {
  double time = 0.0;       // t of the last update, s
  double offset = 0.0;     // X_c there, m
  double velocity = 0.0;   // dX_c/dt held since, m/s
  double elevation = 0.0;  // eta_R there, delayed by the low-pass, m
};

// The absorber's settings for one paddle.
struct AbsorberSettings {
  double gain = 0.0;         // omega / F(kh), 1/s
  double delay = 0.0;        // d / c: the low-pass's time constant, s (0: none)
  double drift_time = 0.0;   // tau_drift, s (0: no limiter)
};

// One update at time t from the reflected elevation measured now: X_c
// integrated over [state.time, t] at the velocity held, eta_R low-passed
// (exactly, for a step input over the interval), then the new velocity
// U = -gain eta_R - X_c / tau_drift, held until the next update.
AbsorberState update_absorber(const AbsorberState& state, const AbsorberSettings& settings, double reflected_elevation,
                              double t);

// X_c at time t >= state.time (m).
inline double absorber_offset(const AbsorberState& state, double t) {
  return state.offset + state.velocity * (t - state.time);
}

}  // namespace flotsam
