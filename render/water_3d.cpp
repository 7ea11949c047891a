#include "water_3d.hpp"

#include <algorithm>
#include <cmath>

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

// The faces of the tank the water meets: both ends in x and y, the floor
// (the top is open). Lattice points outside them are not water.
bool walled(int axis, bool high) { return !(axis == 2 && high); }

// The fluid particles (finite position and value) and their mirror images
// in the tank's walls within the kernel's reach (each wall near a particle,
// and the pairs and triples of them at edges and corners), so that S is
// about 1 up to the walls and the surface meets them flat instead of
// rounding off 2h before them (mirror images as a wall's kernel completion:
// Takeda, Miyama & Sekiya 1994)
VolumeSources water_sources(const Snapshot& frame, const FrameStyle& st, double reach) {
  VolumeSources src;
  for (std::size_t p = 0; p < frame.size(); ++p) {
    if (frame.kind[p] != 0) continue;
    const Vec3 x{frame.x[p], frame.y[p], frame.z[p]};
    const double f = field_value_3d(frame, st.field, p);
    if (!std::isfinite(f) || !std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) continue;
    // Per axis: the particle itself and its image in a wall it is near (inside the tank)
    std::array<std::array<double, 2>, 3> coord{};
    std::array<int, 3> count{};
    for (int a = 0; a < 3; ++a) {
      coord[a][0] = x[a], count[a] = 1;
      const double lo = x[a] - st.tank_min[a], hi = st.tank_max[a] - x[a];
      if (lo >= 0.0 && lo < reach && hi >= 0.0) coord[a][count[a]++] = 2.0 * st.tank_min[a] - x[a];
      else if (walled(a, true) && hi >= 0.0 && hi < reach && lo >= 0.0) coord[a][count[a]++] = 2.0 * st.tank_max[a] - x[a];
    }
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j)
        for (int k = 0; k < count[2]; ++k) {
          src.position.push_back({coord[0][i], coord[1][j], coord[2][k]});
          src.value.push_back(f);
        }
  }
  return src;
}

// The lattice over the sources plus the kernel's reach, its points half a
// step off the tank's low walls, at most one point past each wall; with a
// slice, on whole steps of the plane along its axis, ending at the plane on
// the eye's side (a single layer in the plane when the surface is not
// drawn). Empty without water.
VolumeGrid water_lattice(const VolumeSources& src, const FrameStyle& st, const Vec3& eye, double reach) {
  VolumeGrid g;
  if (src.position.empty()) return g;
  Vec3 lo = src.position[0], hi = src.position[0];
  for (const auto& x : src.position)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
  g.step = kSurfaceStepPerSpacing * st.spacing;
  for (;;) {
    for (int a = 0; a < 3; ++a) {
      // A lattice plane: the slice's plane, else half a step inside the
      // tank's low wall (so the surface crosses midway to the point past it: on the wall)
      const double base = a == st.slice_axis ? st.slice_at : st.tank_min[a] + 0.5 * g.step;
      double k0 = std::floor((lo[a] - reach - base) / g.step), k1 = std::ceil((hi[a] + reach - base) / g.step);
      // One point past each wall, outside it
      k0 = std::max(k0, std::ceil((st.tank_min[a] - base) / g.step - 1e-9) - 1.0);
      if (walled(a, true)) k1 = std::min(k1, std::floor((st.tank_max[a] - base) / g.step + 1e-9) + 1.0);
      g.origin[a] = base + k0 * g.step;
      g.n[a] = std::max(0, static_cast<int>(k1 - k0) + 1);
    }
    if (g.size() <= kMaxSurfacePoints) break;
    g.step *= 1.25;  // a very large run: a coarser surface rather than no frame
  }
  if (st.slice_axis >= 0 && g.size() > 0) {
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

// No water outside the tank's walls (where the mirror images are)
void clear_outside_walls(const VolumeGrid& g, const FrameStyle& st, VolumeSplat& v) {
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const auto x = g.point(i, j, k);
        bool outside = false;
        for (int a = 0; a < 3; ++a)
          outside = outside || x[a] < st.tank_min[a] - 1e-9 || (walled(a, true) && x[a] > st.tank_max[a] + 1e-9);
        if (!outside) continue;
        const std::size_t q = g.index(i, j, k);
        v.kernel_sum[q] = 0.0, v.weighted[q] = 0.0;
      }
}

}  // namespace

WaterPicture3d water_picture_3d(const Snapshot& frame, const FrameStyle& st, const Vec3& eye) {
  WaterPicture3d out;
  const bool surface = st.water == WaterDraw::surface;
  if ((!surface && st.slice_axis < 0) || frame.z.size() != frame.size()) return out;
  const double h = render_smoothing_length(st);
  const double reach = WendlandC2Kernel::support_factor * h;
  const VolumeSources src = water_sources(frame, st, reach);
  const VolumeGrid g = water_lattice(src, st, eye, reach);
  if (g.size() == 0) return out;
  VolumeSplat v = splat_volume(src, st.spacing, h, g);
  clear_outside_walls(g, st, v);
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
