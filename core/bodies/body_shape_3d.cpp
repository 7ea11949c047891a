#include "bodies/body_shape_3d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bodies/lattice_shell.hpp"
#include "bodies/mesh_particles.hpp"
#include "bodies/round_layers.hpp"

namespace flotsam {

namespace {

// Signed distance of the intersection of two slabs' distances: the box-like
// combination min(max(a, b), 0) + |(max(a, 0), max(b, 0))| (Quilez, "distance
// functions", for an extruded 2D shape and a capped cylinder).
double intersect2(double a, double b) {
  return std::min(std::max(a, b), 0.0) + std::hypot(std::max(a, 0.0), std::max(b, 0.0));
}

// A polygon's area moments about the origin, counter-clockwise vertices:
// A = 1/2 sum c_i, int x^2 = 1/12 sum c_i (x_i^2 + x_i x_j + x_j^2), the same
// for y, int xy = 1/24 sum c_i (x_i y_j + 2 x_i y_i + 2 x_j y_j + x_j y_i),
// c_i = x_i y_j - x_j y_i, j = i + 1 (Steger 1996, "On the calculation of
// arbitrary moments of polygons", TU Munich FGBV-96-05).
struct PolygonMoments {
  double area = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0;  // int 1, x, y, x^2, y^2, xy dA
};
PolygonMoments polygon_moments(const std::vector<Vec2d>& poly) {
  PolygonMoments m;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2d& a = poly[i];
    const Vec2d& b = poly[(i + 1) % poly.size()];
    const double c = a[0] * b[1] - b[0] * a[1];
    m.area += c / 2;
    m.x += c * (a[0] + b[0]) / 6;
    m.y += c * (a[1] + b[1]) / 6;
    m.xx += c * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 12;
    m.yy += c * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 12;
    m.xy += c * (a[0] * b[1] + 2 * a[0] * a[1] + 2 * b[0] * b[1] + b[0] * a[1]) / 24;
  }
  return m;
}

Mat3d diagonal(double a, double b, double c) {
  Mat3d m{};
  m[0][0] = a;
  m[1][1] = b;
  m[2][2] = c;
  return m;
}

}  // namespace

BodyShape3D make_body_shape_3d(const ShapeSpec& spec) {
  BodyShape3D s;
  s.type = spec.type;
  switch (spec.type) {
    case ShapeType::box:
      for (int d = 0; d < 3; ++d) {
        if (!(spec.size[d] > 0)) throw std::invalid_argument("shape.size: a 3D box needs three positive sides");
        s.half_size[d] = 0.5 * spec.size[d];
      }
      break;
    case ShapeType::sphere:
      if (!(spec.diameter > 0)) throw std::invalid_argument("shape.diameter must be positive");
      s.radius = 0.5 * spec.diameter;
      break;
    case ShapeType::cylinder: {
      if (!(spec.diameter > 0) || !(spec.length > 0))
        throw std::invalid_argument("shape.diameter and shape.length must be positive");
      const double n = std::sqrt(spec.axis[0] * spec.axis[0] + spec.axis[1] * spec.axis[1] + spec.axis[2] * spec.axis[2]);
      if (!(n > 0) || !std::isfinite(n)) throw std::invalid_argument("shape.axis must be a non-zero vector");
      s.radius = 0.5 * spec.diameter;
      s.length = spec.length;
      s.axis = {spec.axis[0] / n, spec.axis[1] / n, spec.axis[2] / n};
      break;
    }
    case ShapeType::wedge:
      if (!(spec.length > 0)) throw std::invalid_argument("shape.length must be positive");
      s.profile = make_body_shape(spec);  // the 2D outline, its checks and messages
      s.length = spec.length;
      break;
    case ShapeType::mesh:
      try {
        s.mesh = std::make_shared<const MeshQuery>(read_stl(spec.resolved_file.empty() ? spec.file : spec.resolved_file));
      } catch (const StlError& e) {
        throw std::invalid_argument(std::string("shape.file: ") + e.what());
      }
      break;
    case ShapeType::polygon:
      throw std::invalid_argument("shape.type = \"polygon\" is 2D only; a 3D hull is a \"mesh\" (an STL file)");
  }
  return s;
}

double signed_distance_3d(const BodyShape3D& s, const Vec3d& p, double within) {
  switch (s.type) {
    case ShapeType::box: {
      const double qx = std::abs(p[0]) - s.half_size[0], qy = std::abs(p[1]) - s.half_size[1],
                   qz = std::abs(p[2]) - s.half_size[2];
      const double outside = std::sqrt(std::pow(std::max(qx, 0.0), 2) + std::pow(std::max(qy, 0.0), 2) +
                                       std::pow(std::max(qz, 0.0), 2));
      return outside + std::min(std::max({qx, qy, qz}), 0.0);
    }
    case ShapeType::sphere:
      return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - s.radius;
    case ShapeType::cylinder: {
      // Along the axis and across it
      const double along = p[0] * s.axis[0] + p[1] * s.axis[1] + p[2] * s.axis[2];
      const double rx = p[0] - along * s.axis[0], ry = p[1] - along * s.axis[1], rz = p[2] - along * s.axis[2];
      const double across = std::sqrt(rx * rx + ry * ry + rz * rz);
      return intersect2(across - s.radius, std::abs(along) - 0.5 * s.length);
    }
    case ShapeType::wedge:
      return intersect2(signed_distance(s.profile, {p[0], p[2]}), std::abs(p[1]) - 0.5 * s.length);
    case ShapeType::mesh: {
      const double d = s.mesh->distance(p, within);
      return s.mesh->inside(p) ? -d : d;
    }
    case ShapeType::polygon: break;
  }
  return std::numeric_limits<double>::infinity();
}

void body_bounds_3d(const BodyShape3D& s, Vec3d& lower, Vec3d& upper) {
  switch (s.type) {
    case ShapeType::box:
      for (int d = 0; d < 3; ++d) {
        lower[d] = -s.half_size[d];
        upper[d] = s.half_size[d];
      }
      return;
    case ShapeType::sphere:
      lower = {-s.radius, -s.radius, -s.radius};
      upper = {s.radius, s.radius, s.radius};
      return;
    case ShapeType::cylinder:
      // The end discs' extent along each axis: r sqrt(1 - a_d^2) + |a_d| L / 2
      for (int d = 0; d < 3; ++d) {
        const double e = s.radius * std::sqrt(std::max(0.0, 1 - s.axis[d] * s.axis[d])) +
                         std::abs(s.axis[d]) * 0.5 * s.length;
        lower[d] = -e;
        upper[d] = e;
      }
      return;
    case ShapeType::wedge: {
      Vec2d lo, hi;
      body_bounds(s.profile, lo, hi);
      lower = {lo[0], -0.5 * s.length, lo[1]};
      upper = {hi[0], 0.5 * s.length, hi[1]};
      return;
    }
    case ShapeType::mesh:
      lower = s.mesh->lower();
      upper = s.mesh->upper();
      return;
    case ShapeType::polygon: break;
  }
  lower = upper = {0.0, 0.0, 0.0};
}

double smallest_extent_3d(const BodyShape3D& s) {
  switch (s.type) {
    case ShapeType::sphere: return 2 * s.radius;
    case ShapeType::cylinder: return std::min(2 * s.radius, s.length);
    case ShapeType::wedge: return std::min(smallest_extent(s.profile), s.length);
    default: {
      Vec3d lo, hi;
      body_bounds_3d(s, lo, hi);
      return std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    }
  }
}

MeshMassProperties solid_properties_3d(const BodyShape3D& s) {
  constexpr double pi = std::numbers::pi;
  MeshMassProperties m;
  switch (s.type) {
    case ShapeType::box: {
      // Solid cuboid of sides 2h: I_xx = V (h_y^2 + h_z^2) / 3, ... (= M (b^2 + c^2) / 12)
      const double hx = s.half_size[0], hy = s.half_size[1], hz = s.half_size[2];
      m.volume = 8 * hx * hy * hz;
      m.inertia = diagonal(m.volume * (hy * hy + hz * hz) / 3, m.volume * (hx * hx + hz * hz) / 3,
                           m.volume * (hx * hx + hy * hy) / 3);
      return m;
    }
    case ShapeType::sphere: {
      // Solid sphere: V = 4/3 pi r^3, I = 2/5 V r^2 about every axis
      const double r = s.radius;
      m.volume = 4.0 / 3.0 * pi * r * r * r;
      const double i = 0.4 * m.volume * r * r;
      m.inertia = diagonal(i, i, i);
      return m;
    }
    case ShapeType::cylinder: {
      // Solid cylinder: about its axis V r^2 / 2, across it V (3 r^2 + L^2) / 12;
      // I = I_across E + (I_axis - I_across) a a^T
      const double r = s.radius, l = s.length;
      m.volume = pi * r * r * l;
      const double axis = 0.5 * m.volume * r * r, across = m.volume * (3 * r * r + l * l) / 12;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) m.inertia[a][b] = (a == b ? across : 0.0) + (axis - across) * s.axis[a] * s.axis[b];
      return m;
    }
    case ShapeType::wedge: {
      // A prism: the outline's moments (x, z) times the length L along y, centred on y = 0.
      // About the centroid: J_xx = int x'^2 dA, J_zz = int z'^2 dA, J_xz = int x' z' dA;
      // I_xx = A L^3 / 12 + L J_zz, I_yy = L (J_xx + J_zz), I_zz = A L^3 / 12 + L J_xx, I_xz = -L J_xz.
      const PolygonMoments pm = polygon_moments(s.profile.polygon);
      const double l = s.length, a = pm.area, cx = pm.x / a, cz = pm.y / a;
      const double jxx = pm.xx - a * cx * cx, jzz = pm.yy - a * cz * cz, jxz = pm.xy - a * cx * cz;
      m.volume = a * l;
      m.centroid = {cx, 0.0, cz};
      const double ends = a * l * l * l / 12;
      m.inertia = diagonal(ends + l * jzz, l * (jxx + jzz), ends + l * jxx);
      m.inertia[0][2] = m.inertia[2][0] = -l * jxz;
      return m;
    }
    case ShapeType::mesh: return mesh_mass_properties(s.mesh->mesh());
    case ShapeType::polygon: break;
  }
  return m;
}

namespace {

// A cylinder's particles: slices across its axis, round(L / spacing) of them
// at (j + 1/2) L / n along it, each the 2D circle's rings (body_shape.hpp,
// sample_body_particles: the same particles as a 2D disc of that radius, so
// that a cylinder spanning a flume section's period is the 2D section's
// body in every slice). Slices within `layers` spacings of an end are whole
// discs (every ring to the centre: the end's solid layers); the others
// `layers` rings. 2D's (x, y) go to (e1, e2), e1 the body x (or y, for an
// axis along x) made normal to the axis, e2 = e1 x axis: for an axis along
// y, 2D x and y (up) are 3D x and z.
std::vector<Vec3d> sample_cylinder_particles(const BodyShape3D& s, double spacing, int layers) {
  const Vec3d a = s.axis;
  Vec3d e1 = std::abs(a[0]) < 0.9 ? Vec3d{1.0, 0.0, 0.0} : Vec3d{0.0, 1.0, 0.0};
  const double along = e1[0] * a[0] + e1[1] * a[1] + e1[2] * a[2];
  for (int d = 0; d < 3; ++d) e1[d] -= along * a[d];
  const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& c : e1) c /= n1;
  const Vec3d e2{e1[1] * a[2] - e1[2] * a[1], e1[2] * a[0] - e1[0] * a[2], e1[0] * a[1] - e1[1] * a[0]};
  BodyShape disc;
  disc.circle = true;
  disc.radius = s.radius;
  const int all_rings = static_cast<int>(std::ceil(s.radius / spacing)) + 1;
  const std::vector<Vec2d> rings = sample_body_particles(disc, spacing, layers);
  const std::vector<Vec2d> whole = sample_body_particles(disc, spacing, all_rings);
  const int slices = std::max(1, static_cast<int>(std::lround(s.length / spacing)));
  const double step = s.length / slices;
  std::vector<Vec3d> out;
  for (int j = 0; j < slices; ++j) {
    const double t = -0.5 * s.length + (j + 0.5) * step;                   // along the axis, m
    const double to_end = std::min(j + 0.5, slices - j - 0.5) * step;      // to the nearer end, m
    for (const Vec2d& q : to_end < layers * spacing ? whole : rings) {
      out.push_back({t * a[0] + q[0] * e1[0] + q[1] * e2[0], t * a[1] + q[0] * e1[1] + q[1] * e2[1],
                     t * a[2] + q[0] * e1[2] + q[1] * e2[2]});
    }
  }
  return out;
}

}  // namespace

std::vector<Vec3d> sample_body_particles_3d(const BodyShape3D& s, double spacing, int layers) {
  if (s.type == ShapeType::mesh) return sample_mesh_particles(*s.mesh, spacing, layers);
  if (s.type == ShapeType::cylinder) return sample_cylinder_particles(s, spacing, layers);
  if (s.type == ShapeType::sphere) {
    // Concentric spheres at (k + 1/2) spacing inside, as the 2D circle's rings
    // (round_layers.hpp): the outer layer half a spacing inside the true surface
    // everywhere, where a cut lattice leaves it between 0 and a spacing inside.
    const RoundLayers round = round_layers(s.radius, spacing, layers);
    std::vector<Vec3d> out;
    for (const double r : round.radii) {
      const std::vector<Vec3d> layer = sphere_layer_points(r, spacing);
      out.insert(out.end(), layer.begin(), layer.end());
    }
    if (round.centre) out.push_back({0.0, 0.0, 0.0});
    return out;
  }
  Vec3d lower, upper;
  body_bounds_3d(s, lower, upper);
  return sample_lattice_shell(lower, upper, spacing, layers,
                              [&](const Vec3d& p, double within) { return signed_distance_3d(s, p, within); },
                              "body particles");
}

}  // namespace flotsam
