// Scene geometry -> particles: the water on a lattice (hexagonal by default,
// square as an option) with an area of dx^2 per particle (2D; dx^3 in 3D)
// and its first row half a row from the floor, and the tank walls as square
// (cubic) layers of dynamic boundary particles behind the wall surfaces.
// 2D: x along the tank, y up. 3D: x along, y across, z up; the 2D lattice
// lies in the x-z plane, repeated in layers along y.
#pragma once

#include <functional>

#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace flotsam {

// The water lattice: particles at x = (i + offset(j)) column, vertical
// (j + 1/2) row, and in 3D y = (k + 1/2) depth.
struct WaterLattice {
  int dimension = 2;    // 2 or 3
  double column = 0.0;  // spacing along x, m
  double row = 0.0;     // spacing along the vertical (y in 2D, z in 3D), m
  double depth = 0.0;   // spacing along y (3D), m
  bool hexagonal = false;
  double offset(int j) const { return hexagonal ? (j % 2 ? 0.75 : 0.25) : 0.5; }
  double area() const { return column * row; }  // of the x-vertical cell, m^2
  // Per particle: m^2 (2D) or m^3 (3D)
  double volume() const { return dimension == 3 ? column * row * depth : column * row; }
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
// columns (an even number of rows). In 3D the layers along y are fitted to a
// whole number across the tank (half a layer from each side
// wall, or wrapping when periodic), and the row keeps the volume dx^3 where
// the 2D rule keeps the area dx^2.
WaterLattice water_lattice(const Scene& scene);

// Number of boundary layers so a fluid particle at the wall has a full
// kernel support of wall particles behind it.
int wall_layers(double spacing, double support_radius);

// Water and wall particles, velocity from the water blocks; densities rho0.
ParticleArrays sample_tank(const Scene& scene, const WaterLattice& lattice, int layers);

// Remove the water particles for which remove(x, y) is true (where a body or
// the beach stands), keeping the others in order with ids renumbered 0..n-1.
// 2D particle sets.
void remove_water(ParticleArrays& p, const std::function<bool(double x, double y)>& remove);
// The same for 3D particle sets, remove(x, y, z).
void remove_water_3d(ParticleArrays& p, const std::function<bool(double x, double y, double z)>& remove);

// The same for particle sets of either dimension: remove(at) with at the
// particle's (x, y, z) (z = 0 in 2D); z and vz are kept in 3D.
void remove_water_at(ParticleArrays& p, const std::function<bool(const Vec3d& at)>& remove);

}  // namespace flotsam
