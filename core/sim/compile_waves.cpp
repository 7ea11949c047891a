#include "sim/compile_waves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "scene/tank_wall.hpp"

namespace flotsam {

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

double still_water_depth(const Scene& scene, const WaterLattice& lattice) {
  const double depth = scene.tank.water_depth;
  if (!(depth > 0)) return 0.0;
  return std::ceil(depth / lattice.row - 0.5) * lattice.row;  // rows j with (j + 1/2) row < depth
}

double beach_height(const Scene& scene, double x) {
  if (!scene.beach || x <= scene.beach->toe_x) return 0.0;
  return scene.beach->slope * (x - scene.beach->toe_x);
}

void add_beach(const Scene& scene, double dx, int layers, ParticleArrays& p) {
  if (!scene.beach) return;
  // The beach's section lies in the x-vertical plane (x-y in 2D, x-z in 3D);
  // in 3D it is the same section at every y across the tank.
  const int up = scene.dimension() - 1;
  const bool three_d = up == 2;
  const double toe = scene.beach->toe_x, s = scene.beach->slope;
  const double lx = scene.tank.size[0], lv = scene.tank.size[up];
  const double norm = std::sqrt(1.0 + s * s);
  const double tx = 1.0 / norm, tv = s / norm;  // along the slope, up
  const double nx = -tv, nv = tx;               // out of the beach, into the water

  // Remove the water below the surface or within half a spacing above it
  // (signed distance from the surface, along its normal).
  remove_water_at(p, [&](const Vec3d& at) { return at[0] >= toe && (at[0] - toe) * nx + at[up] * nv < 0.5 * dx; });

  // Across the tank (3D): the floor's rows at (i + 1/2) dx between the side
  // walls (whose own layers fill the space beside them); 2D: one section.
  std::vector<double> across{0.0};
  if (three_d) {
    across.clear();
    for (int i = 0; (i + 0.5) * dx < scene.tank.size[1]; ++i) across.push_back((i + 0.5) * dx);
  }

  // Wall particles: line k at depth (k + 1/2) dx under the surface, points dx
  // apart along it, from the floor (height >= 0: the floor's own layers lie
  // below) to the far wall and the tank top, at each place across.
  const double length = (lx - toe) * norm;  // along the surface to x = lx
  for (int k = 0; k < layers; ++k) {
    const double depth = (k + 0.5) * dx;
    for (int j = 0;; ++j) {
      const double u = (j + 0.5) * dx;
      const double x = toe + u * tx - depth * nx, v = u * tv - depth * nv;
      if (x > lx || v > lv || u > length + layers * dx) break;
      if (v < 0 || x < 0) continue;
      for (const double a : across) {
        const Real rho = static_cast<Real>(scene.fluid.density);
        const auto id = static_cast<std::uint32_t>(p.id.size());
        if (three_d) p.push(static_cast<Real>(x), static_cast<Real>(a), static_cast<Real>(v), 0, 0, 0, rho,
                            ParticleKind::wall, id);
        else p.push(static_cast<Real>(x), static_cast<Real>(v), 0, 0, 0, 0, rho, ParticleKind::wall, id);
      }
    }
  }
}

void place_probes(const Scene& scene, Model& m) {
  const double support = m.support_radius;
  // x along the tank, y across it (3D), the vertical: y in 2D, z in 3D.
  const int dim = scene.dimension(), up = dim - 1;
  const bool three_d = dim == 3;
  const double lx = scene.tank.size[0], ly = three_d ? scene.tank.size[1] : 0.0;
  const bool side_walls = three_d && !scene.tank.periodic[1];
  // A position as written in messages: [x, y] (2D) or [x, y, z] (3D).
  const auto where = [&](const Vec3d& at) {
    std::string w = "[" + fmt(at[0]) + ", " + fmt(at[1]);
    if (three_d) w += ", " + fmt(at[2]);
    return w + "]";
  };
  // Paddle faces at their furthest excursion into the water.
  std::vector<double> faces;
  for (std::size_t i = 0; i < scene.paddles.size(); ++i) {
    const BodyModel& b = m.bodies[scene.bodies.size() + i];
    const double reach = b.paddle ? 0.5 * b.paddle->stroke + std::abs(b.paddle->second_order_amplitude) : 0.0;
    faces.push_back(scene.paddles[i].x + reach);
  }
  for (const ProbeSpec& spec : scene.probes) {
    ProbeSpec probe = spec;
    if (spec.on == ProbeMount::wall) {
      // A sensor stays where it was placed, put exactly on its wall's face
      // (validate.cpp: within a spacing of it), and keeps the face's normal.
      const TankWallFace face = nearest_tank_wall(scene, spec.position);
      probe.position = face.foot;
      probe.normal = face.normal;
      m.probes.push_back(probe);
      continue;
    }
    double& x = probe.position[0];
    double& v = probe.position[up];  // height above the floor
    std::vector<std::string> moved_from;
    // Two passes: near a corner (the floor at the beach's toe) one move can
    // bring the probe within reach of the other wall.
    for (int pass = 0; pass < 2; ++pass) {
      if (v < support) { v = support; moved_from.push_back("the floor"); }
      if (x < support) { x = support; moved_from.push_back("the wall at x = 0"); }
      if (x > lx - support) { x = lx - support; moved_from.push_back("the wall at x = " + fmt(lx)); }
      if (side_walls) {
        // 3D: the side walls at y = 0 and y = ly.
        double& y = probe.position[1];
        if (y < support) { y = support; moved_from.push_back("the wall at y = 0"); }
        if (y > ly - support) { y = ly - support; moved_from.push_back("the wall at y = " + fmt(ly)); }
      }
      for (std::size_t i = 0; i < faces.size(); ++i) {
        if (x >= scene.paddles[i].x - support && x < faces[i] + support) {
          x = faces[i] + support;
          moved_from.push_back("paddle " + std::to_string(i + 1) + " (its face reaches x = " + fmt(faces[i]) + ")");
        }
      }
      if (scene.beach) {
        // Distance along the beach's outward normal from its surface (the
        // normal lies in the x-vertical plane).
        const double s = scene.beach->slope, norm = std::sqrt(1 + s * s);
        const double nx = -s / norm, nv = 1 / norm;
        const double d = (x - scene.beach->toe_x) * nx + v * nv;
        if (x > scene.beach->toe_x && d < support) {
          x += (support - d) * nx;
          v += (support - d) * nv;
          moved_from.push_back("the beach");
        }
      }
    }
    if (!moved_from.empty()) {
      std::string from;
      for (std::size_t k = 0; k < moved_from.size(); ++k) {
        if (std::find(moved_from.begin(), moved_from.begin() + static_cast<std::ptrdiff_t>(k), moved_from[k]) !=
            moved_from.begin() + static_cast<std::ptrdiff_t>(k))
          continue;
        from += (from.empty() ? "" : ", ") + moved_from[k];
      }
      m.warnings.push_back((spec.source_location.empty() ? std::string() : spec.source_location + ": ") + "probe '" +
                           spec.name + "': moved from " + where(spec.position) + " to " + where(probe.position) +
                           ", a kernel support (" + fmt(support) + " m) from " + from +
                           ", so its kernel sum is not cut by the wall");
    }
    m.probes.push_back(probe);
  }
}

}  // namespace flotsam
