// Scene geometry -> particles: the water on a lattice (hexagonal by default,
// square as an option) with an area of dx^2 per particle and its first row
// half a row from the floor, and the tank walls as square layers of dynamic
// boundary particles behind the wall surfaces.
#pragma once

#include <functional>

#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace flotsam {

// The water lattice: particles at x = (i + offset(j)) column, y = (j + 1/2) row.
struct WaterLattice {
  double column = 0.0;  // spacing along x, m
  double row = 0.0;     // spacing along y, m
  bool hexagonal = false;
  double offset(int j) const { return hexagonal ? (j % 2 ? 0.75 : 0.25) : 0.5; }
  double area() const { return column * row; }  // per particle, m^2
};

// Hexagonal: column = dx sqrt(2/sqrt3), row = dx sqrt(sqrt3/2) (area dx^2,
// equal nearest-neighbour distances), with the column stretched or shrunk to
// fit a whole number n of columns across the tank (by at most 1/(2n)) and,
// between side walls, the row set to keep the area dx^2. Every row then holds
// n particles, a quarter and three quarters of a column from the side walls
// in turn. Without the fit, rows of n and n - 1 particles alternate: the
// short rows carry less of the water's sideways pressure, and still water
// with density diffusion (which lets the lattice flow) sheared by 0.35 dx on
// average in 20 s (0.04 dx with the fit; docs/reliability.md).
// In a periodic direction the spacing is stretched to fit a whole number of
// columns (an even number of rows).
WaterLattice water_lattice(const Scene& scene);

// Number of boundary layers so a fluid particle at the wall has a full
// kernel support of wall particles behind it.
int wall_layers(double spacing, double support_radius);

// Water and wall particles, velocity from the water blocks; densities rho0.
ParticleArrays sample_tank(const Scene& scene, const WaterLattice& lattice, int layers);

// Remove the water particles for which remove(x, y) is true (where a body or
// the beach stands), keeping the others in order with ids renumbered 0..n-1.
void remove_water(ParticleArrays& p, const std::function<bool(double x, double y)>& remove);

}  // namespace flotsam
