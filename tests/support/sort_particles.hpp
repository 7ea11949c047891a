// Sort a hand-made particle set by cell, as the step does (sph/neighbour_grid),
// so that tests of the SPH operators can call them on it. 2D or 3D: the
// particles' dimension (in 3D z and vz are sorted too; the grid must be 3D).
#pragma once

#include <cstdint>
#include <vector>

#include "sph/neighbour_grid.hpp"
#include "sph/particles.hpp"

namespace flotsam::test {

inline void sort_particles(NeighbourGrid& grid, ParticleArrays& p) {
  std::vector<std::uint32_t> order;
  const bool three_d = p.dimension == 3;
  if (three_d) sort_by_cell(grid, p.x, p.y, p.z, order);
  else sort_by_cell(grid, p.x, p.y, order);
  std::vector<Real> sr;
  std::vector<ParticleKind> sk;
  std::vector<std::uint32_t> si;
  for (auto* a : {&p.x, &p.y, &p.vx, &p.vy, &p.density, &p.pressure}) apply_order(*a, order, sr);
  if (three_d) {
    for (auto* a : {&p.z, &p.vz}) apply_order(*a, order, sr);
  }
  apply_order(p.kind, order, sk);
  apply_order(p.id, order, si);
}

}  // namespace flotsam::test
