#include "bodies/mass_properties_3d.hpp"

#include <stdexcept>

namespace flotsam {

MassProperties3D mass_properties_of_particles(std::span<const Eigen::Vector3d> positions, double particle_mass) {
  if (positions.empty()) throw std::invalid_argument("mass properties: a body needs at least one particle");
  if (!(particle_mass > 0)) throw std::invalid_argument("mass properties: the particle mass must be positive");
  MassProperties3D p;
  const double n = static_cast<double>(positions.size());
  p.mass = n * particle_mass;
  // Centre of mass: the mean position (equal masses).
  for (const Eigen::Vector3d& r : positions) p.centre_of_mass += r;
  p.centre_of_mass /= n;
  // Inertia about it: m_p sum (|d|^2 E - d d^T) (Goldstein sec. 5.3).
  for (const Eigen::Vector3d& r : positions) {
    const Eigen::Vector3d d = r - p.centre_of_mass;
    p.inertia += d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
  }
  p.inertia *= particle_mass;
  return p;
}

}  // namespace flotsam
