// Floating equilibrium: how far a floating body's centre settles from where
// Archimedes puts it. Shared by tests/validation/floating_support.cpp and
// `flotsam bench`.
//
// A body at rest displaces its own mass of water (Archimedes, On Floating
// Bodies, book I, prop. 5), so it floats with a submerged area m / rho0 per
// metre of width. In a finite tank the still-water level is not the initial
// depth: water was removed where the body started, so the level is
//   (fluid particle count x area per particle + m / rho0) / tank width
// (the level of the water at rest density; the compressed water stands
// rho0 g H^2 / (2 K) lower, which is reported alongside). In 3D the same with
// volumes over the tank's area and the body's volume m / rho0.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/snapshot.hpp"

namespace flotsam {

// Height of a floating cylinder's centre above the water level: the draft d
// solves R^2 acos((R - d)/R) - (R - d) sqrt(2 R d - d^2) = A, the area of the
// circular segment of depth d (bisection).
double cylinder_centre_above_level(double radius, double submerged_area);

// Height of an upright box's centre above the level (rotation held): half its
// height less its draft A / breadth.
double box_centre_above_level(double breadth, double height, double submerged_area);

// Height of a floating sphere's centre above the water level: the draft d
// solves pi d^2 (3 R - d) / 3 = V, the volume of the spherical cap of depth
// d (bisection).
double sphere_centre_above_level(double radius, double submerged_volume);

// Sample times every 0.02 s from 0.02 s up to the end (inclusive).
std::vector<double> floating_sample_times(double end_time);

struct FloatingOptions {
  std::size_t body = 0;        // index of the body in the snapshot
  double window_start = 0.0;   // s: the centre height is averaged over t >= this
  double particle_mass = 0.0;  // kg per metre
  double rest_density = 0.0;   // rho0, kg/m^3
  double body_mass = 0.0;      // kg per metre
  double tank_width = 0.0;     // m
  // 3D (z up): the level is the volume over the tank's area width x breadth,
  // the centre height the body's z; body_mass then in kg.
  int dimension = 2;
  double tank_breadth = 0.0;   // m, along y (3D)
};

// Accumulates snapshots: the mean centre height over the window, and the
// still-water level from the latest snapshot in it.
class FloatingEquilibrium {
 public:
  explicit FloatingEquilibrium(const FloatingOptions& options) : o_(options) {}
  void add(double t, const Snapshot& snap);
  std::size_t samples() const { return n_; }
  double mean_y() const;  // m (NaN without samples)
  double level() const { return level_; }                        // m, at rest density
  double compressed_level() const { return compressed_level_; }  // m, from sum m / rho_i
  // Signed error of the mean centre height against level + above_level, m.
  double error(double above_level) const { return mean_y() - (level_ + above_level); }

 private:
  FloatingOptions o_;
  double sum_ = 0.0;
  std::size_t n_ = 0;
  double level_ = 0.0, compressed_level_ = 0.0;
};

}  // namespace flotsam
