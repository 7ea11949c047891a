#include "measure/energy.hpp"

#include <cmath>

#include "sph/particles.hpp"

namespace flotsam {

double fluid_kinetic_energy(const Snapshot& snap, double particle_mass) {
  double e = 0.0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.kind[i] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
    double v2 = double(snap.vx[i]) * snap.vx[i] + double(snap.vy[i]) * snap.vy[i];
    if (snap.dimension == 3) v2 += double(snap.vz[i]) * snap.vz[i];
    e += 0.5 * particle_mass * v2;
  }
  return e;
}

double fluid_mean_speed(const Snapshot& snap) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.kind[i] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
    sum += snap.dimension == 3
               ? std::sqrt(double(snap.vx[i]) * snap.vx[i] + double(snap.vy[i]) * snap.vy[i] + double(snap.vz[i]) * snap.vz[i])
               : std::hypot(double(snap.vx[i]), double(snap.vy[i]));
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

double fluid_volume(const Snapshot& snap, double particle_mass) {
  double volume = 0.0;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.kind[i] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
    volume += particle_mass / static_cast<double>(snap.density[i]);
  }
  return volume;
}

}  // namespace flotsam
