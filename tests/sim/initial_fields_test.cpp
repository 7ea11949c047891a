// Analytic initial fields: the progressive wave's surface, orbits and pressure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/sampling.hpp"
#include "sim/simulation.hpp"
#include "sph/tait_eos.hpp"

namespace flotsam {
namespace {

// One 2 m wavelength of a 0.02 m wave on 0.5 m of water, dx 0.02.
Scene wave_tank() {
  Scene s;
  s.fluid.spacing = 0.02;
  s.tank.size = {2.0, 1.0};
  s.tank.water_depth = 0.5;
  s.tank.periodic = {true, false};
  s.initial_flow.type = InitialFlowType::progressive_wave;
  s.initial_flow.amplitude = 0.02;
  return s;
}

TEST(InitialFields, ProgressiveWaveStartsOnLinearTheory) {
  const Compiled c = compile(wave_tank());
  const ParticleArrays& p = c.state.particles;
  const double a = 0.02, d = c.model.still_water_surface, k = std::numbers::pi;  // k = 2 pi / 2 m
  const double omega = std::sqrt(9.81 * k * std::tanh(k * d));
  const TaitEos eos{1000, static_cast<Real>(c.model.eos_stiffness), 7, 0};
  // The top particle in each 0.1 m strip rides half a row under the surface
  // a cos(k x), on an orbit sinh(k (d - row/2)) / sinh(kd) as tall (within
  // 15% of a: its own horizontal orbit shifts its phase by k a / tanh(kd)).
  const Scene scene = wave_tank();
  const double row = water_lattice(scene).row, under = d - 0.5 * row;
  const double orbit = a * std::sinh(k * under) / std::sinh(k * d);
  double max_u = 0, sum_u = 0, top_pressure = 0;
  std::size_t fluid = 0;
  for (int strip = 0; strip < 20; ++strip) {
    double top = -1, x_top = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != ParticleKind::fluid || p.x[i] < 0.1 * strip || p.x[i] >= 0.1 * (strip + 1)) continue;
      if (p.y[i] > top) { top = p.y[i]; x_top = p.x[i]; }
    }
    EXPECT_NEAR(top, under + orbit * std::cos(k * x_top), 0.15 * a) << "strip " << strip;
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    ++fluid;
    sum_u += p.vx[i];
    max_u = std::max(max_u, std::hypot(static_cast<double>(p.vx[i]), static_cast<double>(p.vy[i])));
    // Pressure under the moving surface: never above the hydrostatic pressure
    // at the floor under the crest (1% slack).
    top_pressure = std::max(top_pressure, static_cast<double>(eos.pressure(p.density[i])) / (1000 * 9.81 * (d + a)));
  }
  // Orbit speed a omega / tanh(kd) at the surface, none on average over a wavelength.
  EXPECT_NEAR(max_u, a * omega / std::tanh(k * d), 0.05 * a * omega);
  EXPECT_NEAR(sum_u / static_cast<double>(fluid), 0.0, 0.01 * a * omega);
  EXPECT_LT(top_pressure, 1.01);
}

TEST(InitialFields, ProgressiveWaveTravelsInPlusX) {
  // At t = 0 the crest is at x = 0 and the water under it moves with the
  // wave (+x); under the trough at x = L/2 it moves back.
  const Compiled c = compile(wave_tank());
  const ParticleArrays& p = c.state.particles;
  double crest_u = 0, trough_u = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid || p.y[i] < 0.4) continue;
    if (std::abs(p.x[i] - 1.0) < 0.05) trough_u += p.vx[i];
    if (p.x[i] < 0.05 || p.x[i] > 1.95) crest_u += p.vx[i];
  }
  EXPECT_GT(crest_u, 0);
  EXPECT_LT(trough_u, 0);
}

}  // namespace
}  // namespace flotsam
