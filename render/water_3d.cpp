#include "water_3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "field_splat.hpp"
#include "marching_tetrahedra.hpp"
#include "sph/wendland_1995.hpp"
#include "volume_splat.hpp"

namespace flotsam::render {

double field_value_3d(const Snapshot& f, Field field, std::size_t p) {
  switch (field) {
    case Field::velocity: {
      const double vx = f.vx[p], vy = f.vy[p], vz = f.vz[p];
      return std::sqrt(vx * vx + vy * vy + vz * vz);
    }
    case Field::pressure: return f.pressure[p];
    case Field::density: return f.density[p];
  }
  return 0.0;
}

bool cut_by_slice(const FrameStyle& st, const Vec3& eye, const Vec3& p) {
  if (st.slice_axis < 0) return false;
  const int a = st.slice_axis;
  return eye[a] < st.slice_at ? p[a] < st.slice_at : p[a] > st.slice_at;
}

namespace {

// The lattice over the fluid particles plus the kernel's reach, its points
// on whole steps of the world origin; with a slice, on whole steps of the
// plane along its axis, ending at the plane on the eye's side (a single
// layer in the plane when the surface is not drawn). Empty without water.
VolumeGrid water_lattice(const Snapshot& frame, const FrameStyle& st, const Vec3& eye, double h) {
  VolumeGrid g;
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-lo[0], -lo[1], -lo[2]};
  for (std::size_t p = 0; p < frame.size(); ++p) {
    if (frame.kind[p] != 0) continue;
    const Vec3 x{frame.x[p], frame.y[p], frame.z[p]};
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) continue;
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
  }
  if (!(lo[0] <= hi[0])) return g;
  const double reach = WendlandC2Kernel::support_factor * h;
  g.step = kSurfaceStepPerSpacing * st.spacing;
  for (;;) {
    for (int a = 0; a < 3; ++a) {
      const double base = a == st.slice_axis ? st.slice_at : 0.0;  // a lattice plane
      const double k0 = std::floor((lo[a] - reach - base) / g.step), k1 = std::ceil((hi[a] + reach - base) / g.step);
      g.origin[a] = base + k0 * g.step;
      g.n[a] = static_cast<int>(k1 - k0) + 1;
    }
    if (g.size() <= kMaxSurfacePoints) break;
    g.step *= 1.25;  // a very large run: a coarser surface rather than no frame
  }
  if (st.slice_axis >= 0) {
    // Only the far side of the plane (the plane itself included)
    const int a = st.slice_axis;
    const int plane = static_cast<int>(std::lround((st.slice_at - g.origin[a]) / g.step));
    const bool surface = st.water == WaterDraw::surface;
    if (plane < 0 || plane >= g.n[a]) {
      // The plane misses the water: a surface on the far side only
      if ((eye[a] < st.slice_at) == (plane >= g.n[a]) || !surface) g.n = {0, 0, 0};
      return g;
    }
    if (!surface) {
      g.origin[a] = st.slice_at, g.n[a] = 1;
    } else if (eye[a] < st.slice_at) {
      g.origin[a] = st.slice_at, g.n[a] -= plane;
    } else {
      g.n[a] = plane + 1;
    }
  }
  return g;
}

}  // namespace

WaterPicture3d water_picture_3d(const Snapshot& frame, const FrameStyle& st, const Vec3& eye) {
  WaterPicture3d out;
  const bool surface = st.water == WaterDraw::surface;
  if ((!surface && st.slice_axis < 0) || frame.z.size() != frame.size()) return out;
  const double h = render_smoothing_length(st);
  const VolumeGrid g = water_lattice(frame, st, eye, h);
  if (g.size() == 0) return out;
  const VolumeSplat v =
      splat_volume(frame, st.spacing, h, g, [&](std::size_t p) { return field_value_3d(frame, st.field, p); });
  if (surface) out.surface = marching_tetrahedra(g, v, kSurfaceKernelSum);

  // The slice: the lattice layer in the plane (its first or last layer)
  if (st.slice_axis < 0) return out;
  const int a = st.slice_axis, u = a == 0 ? 1 : 0, w = a == 2 ? 1 : 2;
  const int layer = std::abs(g.origin[a] - st.slice_at) < 0.5 * g.step ? 0 : g.n[a] - 1;
  if (std::abs(g.origin[a] + layer * g.step - st.slice_at) > 0.5 * g.step) return out;  // the plane misses the water
  out.slice_size = {g.n[u], g.n[w]};
  out.slice_texels.reserve(2 * static_cast<std::size_t>(g.n[u]) * static_cast<std::size_t>(g.n[w]));
  std::array<int, 3> ijk{};
  ijk[a] = layer;
  for (int iv = 0; iv < g.n[w]; ++iv)
    for (int iu = 0; iu < g.n[u]; ++iu) {
      ijk[u] = iu, ijk[w] = iv;
      const std::size_t q = g.index(ijk[0], ijk[1], ijk[2]);
      const double s = v.kernel_sum[q];
      out.slice_texels.push_back(static_cast<float>(s > 0.0 ? v.weighted[q] / s : 0.0));
      out.slice_texels.push_back(static_cast<float>(s));
    }
  const auto at = [&](int iu, int iv) {
    std::array<int, 3> c{};
    c[a] = layer, c[u] = iu, c[w] = iv;
    const auto p = g.point(c[0], c[1], c[2]);
    return Vec3{p[0], p[1], p[2]};
  };
  out.slice_corners = {at(0, 0), at(g.n[u] - 1, 0), at(g.n[u] - 1, g.n[w] - 1), at(0, g.n[w] - 1)};
  return out;
}

}  // namespace flotsam::render
