#include "bodies/lattice_shell.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flotsam {

std::vector<Vec3d> sample_lattice_shell(const Vec3d& lower, const Vec3d& upper, double spacing, int layers,
                                        const SignedDistance3D& signed_distance, const std::string& what) {
  if (!(spacing > 0) || !std::isfinite(spacing)) throw std::invalid_argument(what + ": spacing must be positive");
  if (layers < 1) throw std::invalid_argument(what + ": layers must be at least 1");
  // Lattice points whose centre lies within the bounds, per axis
  std::array<long long, 3> count{};
  double total = 1;
  for (int d = 0; d < 3; ++d) {
    const double n = std::ceil((upper[d] - lower[d]) / spacing);
    total *= n;
    count[d] = static_cast<long long>(std::min(n, 1e9));
  }
  if (total > 1e9)
    throw std::invalid_argument(what + ": spacing " + std::to_string(spacing) + " m puts " + std::to_string(total) +
                                " lattice points in the bounds (at most 1e9)");

  // Keep a point inside and closer than `layers` spacings to the surface.
  // Slices of constant z in parallel (OpenMP), joined in lattice order.
  const double depth = layers * spacing;
  std::vector<std::vector<Vec3d>> slice(static_cast<std::size_t>(count[2]));
#pragma omp parallel for schedule(dynamic)
  for (long long k = 0; k < count[2]; ++k) {
    for (long long j = 0; j < count[1]; ++j) {
      for (long long i = 0; i < count[0]; ++i) {
        const Vec3d p{lower[0] + (static_cast<double>(i) + 0.5) * spacing,
                      lower[1] + (static_cast<double>(j) + 0.5) * spacing,
                      lower[2] + (static_cast<double>(k) + 0.5) * spacing};
        const double d = signed_distance(p, depth);
        if (d > -depth && d < -1e-9 * spacing) slice[static_cast<std::size_t>(k)].push_back(p);
      }
    }
  }
  std::vector<Vec3d> out;
  for (const auto& s : slice) out.insert(out.end(), s.begin(), s.end());
  return out;
}

}  // namespace flotsam
