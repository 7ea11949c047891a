// Mass, centre of mass and inertia tensor of a 3D body made of particles of
// equal mass (a rigid body's boundary particles, or any sample of its volume).
#pragma once

#include <span>

#include <Eigen/Core>

namespace flotsam {

struct MassProperties3D {
  double mass = 0.0;                                        // kg
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  // in the frame of the points, m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();         // about the centre of mass, same frame, kg m^2
};

// The particles' mass properties: M = n m_p, c = sum r_k / n, and
//   I = m_p sum_k (|d_k|^2 E - d_k d_k^T),  d_k = r_k - c
// (the inertia tensor of point masses, Goldstein, Poole & Safko 2002,
// "Classical Mechanics", 3rd ed., sec. 5.3), summed in two passes (centre
// first) so that a body far from the origin loses no digits.
// Throws std::invalid_argument for no points or a particle mass <= 0.
MassProperties3D mass_properties_of_particles(std::span<const Eigen::Vector3d> positions, double particle_mass);

}  // namespace flotsam
