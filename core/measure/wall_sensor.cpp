#include "measure/wall_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sph/monaghan_lattanzio_1985.hpp"
#include "sph/particles.hpp"
#include "sph/wendland_1995.hpp"

namespace flotsam {

namespace {

Vec3d along(const Vec3d& a, double s, const Vec3d& t) { return {a[0] + s * t[0], a[1] + s * t[1], a[2] + s * t[2]}; }

// Two unit vectors in the face's plane (3D), orthogonal to n and each other.
void face_axes(const Vec3d& n, Vec3d& t1, Vec3d& t2) {
  // Start from the axis least aligned with n.
  const double ax = std::abs(n[0]), ay = std::abs(n[1]), az = std::abs(n[2]);
  const Vec3d e = ax <= ay && ax <= az ? Vec3d{1, 0, 0} : (ay <= az ? Vec3d{0, 1, 0} : Vec3d{0, 0, 1});
  const double en = e[0] * n[0] + e[1] * n[1] + e[2] * n[2];
  t1 = {e[0] - en * n[0], e[1] - en * n[1], e[2] - en * n[2]};
  const double l = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (double& c : t1) c /= l;
  t2 = {n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
}

// Extrapolated pressure at face point s (the class comment's formula), Pa;
// NaN when no fluid particle is within the support.
template <class Kernel>
double face_pressure(const Snapshot& snap, const Kernel& kernel, double support, const Vec3d& s,
                     const std::array<double, 3>& g) {
  const bool three_d = snap.dimension == 3;
  double sum_w = 0.0, sum = 0.0;
  for (std::size_t j = 0; j < snap.size(); ++j) {
    if (snap.kind[j] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
    const double dx = s[0] - snap.x[j], dy = s[1] - snap.y[j], dz = three_d ? s[2] - snap.z[j] : 0.0;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= support * support) continue;
    const double w = kernel.value(static_cast<Real>(std::sqrt(r2)));
    sum_w += w;
    sum += (snap.pressure[j] + snap.density[j] * (g[0] * dx + g[1] * dy + g[2] * dz)) * w;
  }
  return sum_w > 0 ? sum / sum_w : std::numeric_limits<double>::quiet_NaN();
}

template <class Kernel>
std::vector<double> measure(const Snapshot& snap, const std::vector<WallSensorSite>& sites,
                            const WallSensorOptions& o) {
  const Kernel kernel(static_cast<Real>(o.smoothing_length), snap.dimension);
  const double support = 2.0 * o.smoothing_length;
  const std::array<double, 3> g{o.gravity[0], o.gravity[1], snap.dimension == 3 ? o.gravity[2] : 0.0};
  std::vector<double> out;
  for (const WallSensorSite& site : sites) {
    const std::vector<Vec3d> points = sensor_face_points(site, snap.dimension, o.spacing);
    double sum = 0.0;
    bool wet = false;
    for (const Vec3d& s : points) {
      const double p = face_pressure(snap, kernel, support, s, g);
      if (std::isnan(p)) continue;  // dry: the air's 0
      sum += p;
      wet = true;
    }
    out.push_back(wet ? sum / static_cast<double>(points.size()) : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace

std::vector<Vec3d> sensor_face_points(const WallSensorSite& site, int dimension, double spacing) {
  const double d = site.diameter;
  if (!(d > 0) || !(spacing > 0)) return {site.centre};
  const int n = std::max(1, static_cast<int>(std::ceil(d / (0.25 * spacing))));
  const double piece = d / n;
  std::vector<Vec3d> points;
  if (dimension != 3) {
    // 2D: the face is the segment of length d along the wall's tangent.
    const Vec3d t{-site.normal[1], site.normal[0], 0.0};
    for (int k = 0; k < n; ++k) points.push_back(along(site.centre, -0.5 * d + (k + 0.5) * piece, t));
    return points;
  }
  // 3D: cell centres of an n x n grid over the disc's bounding square that
  // lie inside the disc (at least the centre).
  Vec3d t1, t2;
  face_axes(site.normal, t1, t2);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double u = -0.5 * d + (a + 0.5) * piece, v = -0.5 * d + (b + 0.5) * piece;
      if (u * u + v * v > 0.25 * d * d) continue;
      points.push_back(along(along(site.centre, u, t1), v, t2));
    }
  }
  if (points.empty()) points.push_back(site.centre);
  return points;
}

std::vector<double> wall_sensor_pressures(const Snapshot& snap, const std::vector<WallSensorSite>& sites,
                                          const WallSensorOptions& options) {
  if (options.kernel == KernelType::cubic) return measure<CubicSplineKernel>(snap, sites, options);
  return measure<WendlandC2Kernel>(snap, sites, options);
}

}  // namespace flotsam
