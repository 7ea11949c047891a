// Structure-of-arrays particle data. Index = particle; the order changes when
// particles are sorted by cell, `id` keeps each particle's identity.
// In 2D (x, y; y up) z and vz are empty; in 3D (x, y, z; z up) they hold [n].
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sph/real.hpp"

namespace flotsam {

enum class ParticleKind : std::uint8_t {
  fluid = 0,  // moves with the fluid equations
  wall = 1,   // fixed dynamic boundary particle (Crespo et al. 2007)
  body = 2,   // boundary particle moving with a rigid body or paddle
};

struct ParticleArrays {
  int dimension = 2;               // 2 or 3
  std::vector<Real> x, y, z;       // [n] position, m (z: 3D only)
  std::vector<Real> vx, vy, vz;    // [n] velocity, m/s (vz: 3D only)
  std::vector<Real> density;       // [n] kg/m^3
  std::vector<Real> pressure;      // [n] Pa (from the equation of state)
  std::vector<ParticleKind> kind;  // [n]
  std::vector<std::uint32_t> id;   // [n] index at creation

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n); y.resize(n); vx.resize(n); vy.resize(n);
    if (dimension == 3) { z.resize(n); vz.resize(n); }
    density.resize(n); pressure.resize(n); kind.resize(n); id.resize(n);
  }
  // Append one particle (z and vz are ignored in 2D).
  void push(Real px, Real py, Real pz, Real pvx, Real pvy, Real pvz, Real rho, ParticleKind k, std::uint32_t pid) {
    x.push_back(px); y.push_back(py); vx.push_back(pvx); vy.push_back(pvy);
    if (dimension == 3) { z.push_back(pz); vz.push_back(pvz); }
    density.push_back(rho); pressure.push_back(0); kind.push_back(k); id.push_back(pid);
  }
  // The position / velocity component arrays in use: 2 in 2D, 3 in 3D.
  std::vector<Real>* position(int d) { return d == 0 ? &x : d == 1 ? &y : &z; }
  const std::vector<Real>* position(int d) const { return d == 0 ? &x : d == 1 ? &y : &z; }
  std::vector<Real>* velocity(int d) { return d == 0 ? &vx : d == 1 ? &vy : &vz; }
  const std::vector<Real>* velocity(int d) const { return d == 0 ? &vx : d == 1 ? &vy : &vz; }
};

}  // namespace flotsam
