#include "camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotsam::render {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 scale(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0.0 ? scale(a, 1.0 / n) : Vec3{0.0, 0.0, 0.0};
}
double radians(double deg) { return deg * std::numbers::pi / 180.0; }

// The camera's frame: forward f (eye to target), right r, up u (orthonormal).
// An up along f falls back to y, then x, so the frame always exists.
struct Basis {
  Vec3 f, r, u;
};
Basis basis(const Vec3& forward, const Vec3& up) {
  Basis b;
  b.f = normalized(forward);
  for (const Vec3& candidate : {up, Vec3{0.0, 1.0, 0.0}, Vec3{1.0, 0.0, 0.0}}) {
    const Vec3 r = cross(b.f, candidate);
    if (norm(r) > 1e-9 * std::max(1.0, norm(candidate))) {
      b.r = normalized(r);
      break;
    }
  }
  b.u = cross(b.r, b.f);
  return b;
}

// The eight corners of the box
std::array<Vec3, 8> corners(const Vec3& lo, const Vec3& hi) {
  std::array<Vec3, 8> c{};
  for (int k = 0; k < 8; ++k) c[static_cast<std::size_t>(k)] = {(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]};
  return c;
}

// Perspective framing distance: the smallest D with every corner c (about the
// target) inside the fill fraction of the half-widths, |c.r| <= k tx (D + c.f)
// and |c.u| <= k ty (D + c.f) (eye = target - D f)
double framing_distance(const std::array<Vec3, 8>& cs, const Vec3& target, const Basis& b, double tx, double ty) {
  double d = 0.0;
  for (const Vec3& p : cs) {
    const Vec3 c = sub(p, target);
    d = std::max(d, std::abs(dot(c, b.r)) / (kFrameFill * tx) - dot(c, b.f));
    d = std::max(d, std::abs(dot(c, b.u)) / (kFrameFill * ty) - dot(c, b.f));
  }
  return d;
}

}  // namespace

CameraPose frame_camera(const Camera& camera, const Vec3& box_min, const Vec3& box_max, double aspect) {
  CameraPose pose;
  pose.projection = camera.projection;
  pose.up = camera.up;
  pose.fov_deg = camera.fov_deg;
  aspect = aspect > 0.0 ? aspect : 1.0;
  const std::array<Vec3, 8> cs = corners(box_min, box_max);
  const double diagonal = std::max(1e-6, norm(sub(box_max, box_min)));
  Vec3 target = camera.target.value_or(scale(add(box_min, box_max), 0.5));

  // Line of sight: from the eye given, else the default three-quarter direction
  const double az = radians(kDefaultAzimuthDeg), el = radians(kDefaultElevationDeg);
  const Vec3 to_eye{-std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
  const Basis b = basis(camera.position ? sub(target, *camera.position) : scale(to_eye, -1.0), camera.up);

  if (camera.projection == Projection::perspective) {
    const double ty = std::tan(0.5 * radians(camera.fov_deg)), tx = ty * aspect;
    if (camera.position) {
      pose.eye = *camera.position;
    } else {
      // Fit the distance; without a given target, centre the box's picture
      // (two passes: moving the target changes the fit a little)
      double d = framing_distance(cs, target, b, tx, ty);
      for (int pass = 0; pass < 2 && !camera.target; ++pass) {
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (const Vec3& p : cs) {
          const Vec3 c = sub(p, target);
          const double depth = d + dot(c, b.f);
          x0 = std::min(x0, dot(c, b.r) / depth), x1 = std::max(x1, dot(c, b.r) / depth);
          y0 = std::min(y0, dot(c, b.u) / depth), y1 = std::max(y1, dot(c, b.u) / depth);
        }
        target = add(target, add(scale(b.r, 0.5 * (x0 + x1) * d), scale(b.u, 0.5 * (y0 + y1) * d)));
        d = framing_distance(cs, target, b, tx, ty);
      }
      pose.eye = sub(target, scale(b.f, d));
    }
  } else {
    // Orthographic: centre the box's picture (unless the target is given),
    // its height the box's extent across the line of sight
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Vec3& p : cs) {
      const Vec3 c = sub(p, target);
      x0 = std::min(x0, dot(c, b.r)), x1 = std::max(x1, dot(c, b.r));
      y0 = std::min(y0, dot(c, b.u)), y1 = std::max(y1, dot(c, b.u));
    }
    if (!camera.target) {
      target = add(target, add(scale(b.r, 0.5 * (x0 + x1)), scale(b.u, 0.5 * (y0 + y1))));
      const double hx = 0.5 * (x1 - x0), hy = 0.5 * (y1 - y0);
      x0 = -hx, x1 = hx, y0 = -hy, y1 = hy;
    }
    const double half = std::max({std::abs(x0), std::abs(x1)}) / aspect;
    pose.height = camera.height.value_or(2.0 * std::max({half, std::abs(y0), std::abs(y1)}) / kFrameFill);
    pose.eye = camera.position.value_or(sub(target, scale(b.f, 2.0 * diagonal)));
  }
  pose.target = target;

  // Near and far: the box's depths with half a diagonal more (splashes)
  double d0 = 1e300, d1 = -1e300;
  for (const Vec3& p : cs) {
    const double depth = dot(sub(p, pose.eye), b.f);
    d0 = std::min(d0, depth), d1 = std::max(d1, depth);
  }
  pose.far = d1 + diagonal;
  pose.near = camera.projection == Projection::perspective ? std::max(1e-3 * diagonal, d0 - 0.5 * diagonal)
                                                            : d0 - diagonal;
  return pose;
}

Mat4 view_matrix(const CameraPose& pose) {
  const Basis b = basis(sub(pose.target, pose.eye), pose.up);
  const auto f = [](double v) { return static_cast<float>(v); };
  // Rows r, u, -f with the eye moved to the origin; column-major storage
  return {f(b.r[0]), f(b.u[0]), f(-b.f[0]), 0.0f,
          f(b.r[1]), f(b.u[1]), f(-b.f[1]), 0.0f,
          f(b.r[2]), f(b.u[2]), f(-b.f[2]), 0.0f,
          f(-dot(b.r, pose.eye)), f(-dot(b.u, pose.eye)), f(dot(b.f, pose.eye)), 1.0f};
}

Mat4 projection_matrix(const CameraPose& pose, double aspect) {
  const double n = pose.near, fa = pose.far;
  const auto f = [](double v) { return static_cast<float>(v); };
  if (pose.projection == Projection::perspective) {
    // gluPerspective: x, y over the frustum's half-widths at depth, z to [-1, 1] over [near, far]
    const double t = 1.0 / std::tan(0.5 * radians(pose.fov_deg));
    return {f(t / aspect), 0.0f, 0.0f, 0.0f,
            0.0f, f(t), 0.0f, 0.0f,
            0.0f, 0.0f, f((fa + n) / (n - fa)), -1.0f,
            0.0f, 0.0f, f(2.0 * fa * n / (n - fa)), 0.0f};
  }
  // glOrtho of the half-height h, half-width h aspect
  const double h = 0.5 * pose.height, w = h * aspect;
  return {f(1.0 / w), 0.0f, 0.0f, 0.0f,
          0.0f, f(1.0 / h), 0.0f, 0.0f,
          0.0f, 0.0f, f(-2.0 / (fa - n)), 0.0f,
          0.0f, 0.0f, f(-(fa + n) / (fa - n)), 1.0f};
}

std::array<double, 3> project_to_viewport(const CameraPose& pose, double aspect, const Vec3& p, int width,
                                          int height) {
  const Mat4 v = view_matrix(pose), pr = projection_matrix(pose, aspect);
  std::array<double, 4> e{}, c{};
  for (int i = 0; i < 4; ++i)
    e[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)] * p[0] + v[static_cast<std::size_t>(4 + i)] * p[1] +
                                     v[static_cast<std::size_t>(8 + i)] * p[2] + v[static_cast<std::size_t>(12 + i)];
  for (int i = 0; i < 4; ++i) {
    double s = 0.0;
    for (int k = 0; k < 4; ++k) s += pr[static_cast<std::size_t>(4 * k + i)] * e[static_cast<std::size_t>(k)];
    c[static_cast<std::size_t>(i)] = s;
  }
  const double x = c[0] / c[3], y = c[1] / c[3];
  return {0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height, -e[2]};
}

Ray ray_through_viewport(const CameraPose& pose, double aspect, double x, double y, int width, int height) {
  const Basis b = basis(sub(pose.target, pose.eye), pose.up);
  // Normalised device coordinates of the pixel (as project_to_viewport maps them)
  const double nx = 2.0 * x / std::max(1, width) - 1.0, ny = 1.0 - 2.0 * y / std::max(1, height);
  Ray ray;
  if (pose.projection == Projection::perspective) {
    // Through the eye and the pixel's point on the image plane at unit depth
    const double ty = std::tan(0.5 * radians(pose.fov_deg)), tx = ty * aspect;
    ray.origin = pose.eye;
    ray.direction = normalized(add(b.f, add(scale(b.r, nx * tx), scale(b.u, ny * ty))));
  } else {
    // Parallel to the line of sight, from the pixel's point in the eye's plane
    const double h = 0.5 * pose.height, w = h * aspect;
    ray.origin = add(pose.eye, add(scale(b.r, nx * w), scale(b.u, ny * h)));
    ray.direction = b.f;
  }
  return ray;
}

}  // namespace flotsam::render
