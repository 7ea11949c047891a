#include "bodies/body_shape.hpp"

#include "bodies/round_layers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace flotsam {

namespace {

double cross(Vec2d a, Vec2d b) { return a[0] * b[1] - a[1] * b[0]; }
Vec2d sub(Vec2d a, Vec2d b) { return {a[0] - b[0], a[1] - b[1]}; }
double norm(Vec2d a) { return std::hypot(a[0], a[1]); }

double signed_area(const std::vector<Vec2d>& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

// Proper intersection of segments ab and cd (touching counts).
bool segments_cross(Vec2d a, Vec2d b, Vec2d c, Vec2d d) {
  const double d1 = cross(sub(b, a), sub(c, a)), d2 = cross(sub(b, a), sub(d, a));
  const double d3 = cross(sub(d, c), sub(a, c)), d4 = cross(sub(d, c), sub(b, c));
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         !(d1 == 0 && d2 == 0);  // collinear segments: only adjacent edges are, and those are skipped
}

bool is_simple(const std::vector<Vec2d>& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (segments_cross(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n])) return false;
    }
  }
  return true;
}

double distance_to_segment(Vec2d p, Vec2d a, Vec2d b) {
  const Vec2d ab = sub(b, a), ap = sub(p, a);
  const double len2 = ab[0] * ab[0] + ab[1] * ab[1];
  const double t = len2 > 0 ? std::clamp((ap[0] * ab[0] + ap[1] * ab[1]) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ap[0] - t * ab[0], ap[1] - t * ab[1]);
}

bool inside_polygon(const std::vector<Vec2d>& poly, Vec2d p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2d a = poly[i], b = poly[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

// Inward miter offset of a counter-clockwise polygon by d; empty when an edge
// would reverse (the offset shape has vanished there).
std::vector<Vec2d> offset_inward(const std::vector<Vec2d>& poly, double d) {
  const std::size_t n = poly.size();
  std::vector<Vec2d> normal(n);  // inward unit normal of edge i (poly[i] -> poly[i+1])
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2d t = sub(poly[(i + 1) % n], poly[i]);
    const double l = norm(t);
    normal[i] = {-t[1] / l, t[0] / l};
  }
  std::vector<Vec2d> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2d a = normal[(i + n - 1) % n], b = normal[i];
    const double s = d / (1.0 + a[0] * b[0] + a[1] * b[1]);
    out[i] = {poly[i][0] + s * (a[0] + b[0]), poly[i][1] + s * (a[1] + b[1])};
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2d before = sub(poly[(i + 1) % n], poly[i]), after = sub(out[(i + 1) % n], out[i]);
    if (before[0] * after[0] + before[1] * after[1] <= 1e-12 * norm(before) * norm(before)) return {};
  }
  if (signed_area(out) <= 0 || !is_simple(out)) return {};
  return out;
}

}  // namespace

BodyShape make_body_shape(const ShapeSpec& spec) {
  BodyShape s;
  switch (spec.type) {
    case ShapeType::cylinder:
      if (!(spec.diameter > 0)) throw std::invalid_argument("shape.diameter: must be positive");
      s.circle = true;
      s.radius = 0.5 * spec.diameter;
      return s;
    case ShapeType::box:
      if (!(spec.size[0] > 0 && spec.size[1] > 0)) throw std::invalid_argument("shape.size: both sides must be positive");
      s.polygon = {{-0.5 * spec.size[0], -0.5 * spec.size[1]}, {0.5 * spec.size[0], -0.5 * spec.size[1]},
                   {0.5 * spec.size[0], 0.5 * spec.size[1]}, {-0.5 * spec.size[0], 0.5 * spec.size[1]}};
      return s;
    case ShapeType::wedge: {
      if (!(spec.deadrise_deg > 0 && spec.deadrise_deg < 90))
        throw std::invalid_argument("shape.deadrise_deg: must lie between 0 and 90 degrees");
      if (!(spec.breadth > 0)) throw std::invalid_argument("shape.breadth: must be positive");
      const double half = 0.5 * spec.breadth;
      const double knuckle = half * std::tan(spec.deadrise_deg * std::numbers::pi / 180.0);
      if (spec.height < knuckle * (1 - 1e-9))
        throw std::invalid_argument("shape.height: must be at least the knuckle height breadth/2 tan(deadrise) = " +
                                    std::to_string(knuckle) + " m");
      s.polygon = {{0.0, 0.0}, {half, knuckle}};
      if (spec.height > knuckle * (1 + 1e-9)) {
        s.polygon.push_back({half, spec.height});
        s.polygon.push_back({-half, spec.height});
      }
      s.polygon.push_back({-half, knuckle});
      return s;
    }
    case ShapeType::polygon: {
      if (spec.points.size() < 3) throw std::invalid_argument("shape.points: a polygon needs at least 3 points");
      s.polygon = spec.points;
      const double a = signed_area(s.polygon);
      if (std::abs(a) <= 0) throw std::invalid_argument("shape.points: the polygon has no area");
      if (a < 0) std::reverse(s.polygon.begin(), s.polygon.end());
      if (!is_simple(s.polygon)) throw std::invalid_argument("shape.points: the polygon's edges cross");
      return s;
    }
    case ShapeType::sphere:
    case ShapeType::mesh: throw std::invalid_argument("shape.type: 3D shapes have no 2D section");
  }
  throw std::invalid_argument("shape.type: unknown");
}

AreaMoments area_moments(const BodyShape& shape) {
  AreaMoments m;
  if (shape.circle) {
    m.area = std::numbers::pi * shape.radius * shape.radius;
    m.polar_moment = 0.5 * m.area * shape.radius * shape.radius;
    return m;
  }
  const auto& p = shape.polygon;
  double a = 0, cx = 0, cy = 0, j = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2d u = p[i], v = p[(i + 1) % p.size()];
    const double c = cross(u, v);
    a += c;
    cx += (u[0] + v[0]) * c;
    cy += (u[1] + v[1]) * c;
    j += c * (u[0] * u[0] + u[0] * v[0] + v[0] * v[0] + u[1] * u[1] + u[1] * v[1] + v[1] * v[1]);
  }
  m.area = 0.5 * a;
  m.centroid = {cx / (3 * a), cy / (3 * a)};
  // About the origin, then moved to the centroid (parallel axis theorem).
  m.polar_moment = j / 12.0 - m.area * (m.centroid[0] * m.centroid[0] + m.centroid[1] * m.centroid[1]);
  return m;
}

double smallest_extent(const BodyShape& shape) {
  if (shape.circle) return 2 * shape.radius;
  const auto& p = shape.polygon;
  double smallest = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2d t = sub(p[(i + 1) % p.size()], p[i]);
    const double l = norm(t);
    double widest = 0;
    for (const Vec2d& q : p) widest = std::max(widest, std::abs(cross(t, sub(q, p[i]))) / l);
    smallest = std::min(smallest, widest);
  }
  return smallest;
}

void body_bounds(const BodyShape& shape, Vec2d& min, Vec2d& max) {
  if (shape.circle) {
    min = {-shape.radius, -shape.radius};
    max = {shape.radius, shape.radius};
    return;
  }
  min = {1e300, 1e300};
  max = {-1e300, -1e300};
  for (const Vec2d& q : shape.polygon) {
    for (int d = 0; d < 2; ++d) {
      min[d] = std::min(min[d], q[d]);
      max[d] = std::max(max[d], q[d]);
    }
  }
}

double signed_distance(const BodyShape& shape, Vec2d point) {
  if (shape.circle) return norm(point) - shape.radius;
  const auto& p = shape.polygon;
  double d = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i) d = std::min(d, distance_to_segment(point, p[i], p[(i + 1) % p.size()]));
  return inside_polygon(p, point) ? -d : d;
}

double outline_length(const BodyShape& shape) {
  if (shape.circle) return 2 * std::numbers::pi * shape.radius;
  double length = 0.0;
  for (std::size_t i = 0; i < shape.polygon.size(); ++i)
    length += norm(sub(shape.polygon[(i + 1) % shape.polygon.size()], shape.polygon[i]));
  return length;
}

double arc_length_at(const BodyShape& shape, Vec2d point) {
  if (shape.circle) {
    // Angle counter-clockwise from the lowest point, in [0, 2 pi)
    double a = std::atan2(point[1], point[0]) + 0.5 * std::numbers::pi;
    if (a < 0) a += 2 * std::numbers::pi;
    if (a >= 2 * std::numbers::pi) a -= 2 * std::numbers::pi;
    return a * shape.radius;
  }
  // The nearest edge, and the foot of the perpendicular on it
  const auto& p = shape.polygon;
  double best = 1e300, s = 0.0, along = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2d a = p[i], e = sub(p[(i + 1) % p.size()], a);
    const double len = norm(e);
    if (len > 0) {
      const double t = std::clamp(((point[0] - a[0]) * e[0] + (point[1] - a[1]) * e[1]) / (len * len), 0.0, 1.0);
      const double d = norm(sub(point, {a[0] + t * e[0], a[1] + t * e[1]}));
      if (d < best) {
        best = d;
        s = along + t * len;
      }
    }
    along += len;
  }
  return s;
}

std::vector<Vec2d> sample_body_particles(const BodyShape& shape, double spacing, int layers) {
  std::vector<Vec2d> out;
  if (shape.circle) {
    // Rings at (k + 1/2) spacing inside (round_layers.hpp, shared with the 3D sphere)
    const RoundLayers round = round_layers(shape.radius, spacing, layers);
    for (const double r : round.radii) {
      const int n = std::max(3, static_cast<int>(std::lround(2 * std::numbers::pi * r / spacing)));
      for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        out.push_back({r * std::cos(a), r * std::sin(a)});
      }
    }
    if (round.centre) out.push_back({0.0, 0.0});  // a last particle at the centre
    return out;
  }
  for (int k = 0; k < layers; ++k) {
    const double inset = (k + 0.5) * spacing;
    std::vector<Vec2d> contour = offset_inward(shape.polygon, inset);
    bool core = false;
    if (contour.empty()) {
      // The shape has no room for this layer: it is thinner than 2 inset. Its
      // core (the deepest contour there is, a sliver along the medial line)
      // gets particles too if it lies at least half a spacing inside the last
      // layer, or a body 3 dx thick would be hollow (two rows 2 dx apart).
      const double last = inset - spacing;  // the previous layer's inset (k >= 1), or 0
      double lo = std::max(last, 0.0), hi = inset;
      if (k == 0 || offset_inward(shape.polygon, lo + 0.5 * spacing).empty()) break;
      lo += 0.5 * spacing;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (offset_inward(shape.polygon, mid).empty() ? hi : lo) = mid;
      }
      contour = offset_inward(shape.polygon, lo);
      core = true;
    }
    const std::size_t first_of_layer = out.size();
    for (std::size_t i = 0; i < contour.size(); ++i) {
      const Vec2d a = contour[i], b = contour[(i + 1) % contour.size()];
      const double l = norm(sub(b, a));
      const int n = std::max(1, static_cast<int>(std::lround(l / spacing)));
      for (int s = 0; s < n; ++s) {
        const Vec2d q{a[0] + (b[0] - a[0]) * s / n, a[1] + (b[1] - a[1]) * s / n};
        if (core) {
          // The sliver's two sides nearly coincide: one particle where they do.
          bool taken = false;
          for (std::size_t j = first_of_layer; j < out.size() && !taken; ++j) taken = norm(sub(out[j], q)) < 0.5 * spacing;
          if (taken) continue;
        }
        out.push_back(q);
      }
    }
    if (core) break;
  }
  return out;
}

}  // namespace flotsam
