#include "sim/sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace flotsam {

WaterLattice water_lattice(const Scene& scene) {
  const double dx = scene.fluid.spacing;
  const int dim = scene.dimension(), up = dim - 1;
  WaterLattice l;
  l.dimension = dim;
  l.hexagonal = scene.fluid.lattice == LatticeType::hexagonal;
  l.column = l.hexagonal ? dx * std::sqrt(2.0 / std::sqrt(3.0)) : dx;
  l.row = l.hexagonal ? dx * std::sqrt(std::sqrt(3.0) / 2.0) : dx;
  l.depth = dx;
  // 3D: a whole number of layers across the tank, half a layer from each side
  // wall (or wrapping in a periodic y).
  if (dim == 3) l.depth = scene.tank.size[1] / std::max(1.0, std::round(scene.tank.size[1] / dx));
  const double cell = dim == 3 ? dx * dx * dx / l.depth : dx * dx;  // the x-vertical area per particle
  // A whole number of columns across the tank: between side walls every
  // hexagonal row then holds the same number of particles (below), and in a
  // periodic direction the lattice wraps.
  if (scene.tank.periodic[0] || l.hexagonal) {
    const double n = std::max(1.0, std::round(scene.tank.size[0] / l.column));
    l.column = scene.tank.size[0] / n;
    if (!scene.tank.periodic[0]) l.row = cell / l.column;  // area dx^2 (volume dx^3) per particle
  } else if (dim == 3) {
    l.row = cell / l.column;  // volume dx^3 per particle with the fitted depth
  }
  if (scene.tank.periodic[up]) {
    double m = std::max(1.0, std::round(scene.tank.size[up] / l.row));
    if (l.hexagonal && std::fmod(m, 2.0) != 0.0) m += 1.0;  // rows alternate: an even count wraps
    l.row = scene.tank.size[up] / m;
  }
  return l;
}

int wall_layers(double spacing, double support_radius) {
  return std::max(2, static_cast<int>(std::ceil(support_radius / spacing - 1e-9)));
}

namespace {

// Whether a point (x, y[, z]) is in the still water or a water block; a
// block's velocity is written to `velocity`.
bool in_water(const Scene& scene, const std::array<double, 3>& at, Vec3d* velocity) {
  const int dim = scene.dimension();
  bool inside = at[dim - 1] < scene.tank.water_depth;
  for (const WaterBlock& b : scene.water) {
    bool in_block = true;
    for (int d = 0; d < dim; ++d) in_block = in_block && at[d] >= b.min[d] && at[d] < b.max[d];
    if (in_block) {
      inside = true;
      *velocity = b.velocity;
    }
  }
  return inside;
}

}  // namespace

ParticleArrays sample_tank(const Scene& scene, const WaterLattice& lattice, int layers) {
  const double dx = scene.fluid.spacing;
  const int dim = scene.dimension(), up = dim - 1;
  const bool three_d = dim == 3;
  // Lengths and periodicity along x, across (3D: y) and up.
  const double lx = scene.tank.size[0], la = three_d ? scene.tank.size[1] : 0.0, lv = scene.tank.size[up];
  const bool px = scene.tank.periodic[0], pa = three_d && scene.tank.periodic[1], pv = scene.tank.periodic[up];

  ParticleArrays p;
  p.dimension = dim;
  // (x, across, up) -> the particle's (x, y[, z])
  auto add = [&](double x, double a, double v, const Vec3d& vel, ParticleKind kind) {
    if (three_d) p.push(x, a, v, vel[0], vel[1], vel[2], 0, kind, 0);
    else p.push(x, v, 0, vel[0], vel[1], 0, 0, kind, 0);
  };

  // Walls: square layers at (k + 1/2) dx behind x = 0, x = lx, (3D: y = 0,
  // y = ly,) up to the tank top, and the floor, corners included; none in a
  // periodic direction.
  auto coordinates = [&](double length, bool walled, bool far_wall) {
    std::vector<double> v;
    if (walled) for (int k = layers - 1; k >= 0; --k) v.push_back(-(k + 0.5) * dx);
    for (int i = 0; (i + 0.5) * dx < length; ++i) v.push_back((i + 0.5) * dx);
    if (walled && far_wall) for (int k = 0; k < layers; ++k) v.push_back(length + (k + 0.5) * dx);
    return v;
  };
  const std::vector<double> xs = coordinates(lx, !px, true), vs = coordinates(lv, !pv, false);
  const std::vector<double> as = three_d ? coordinates(la, !pa, true) : std::vector<double>{0.0};
  const Vec3d still{0.0, 0.0, 0.0};
  for (double v : vs) {
    for (double a : as) {
      const bool beside_across = three_d && !pa && (a < 0 || a > la);
      for (double x : xs) {
        if ((!px && (x < 0 || x > lx)) || beside_across || (!pv && v < 0)) add(x, a, v, still, ParticleKind::wall);
      }
    }
  }

  // Water on its lattice inside the tank.
  const int across_layers = three_d ? static_cast<int>(std::lround(la / lattice.depth)) : 1;
  for (int j = 0; (j + 0.5) * lattice.row < lv; ++j) {
    const double v = (j + 0.5) * lattice.row;
    for (int k = 0; k < across_layers; ++k) {
      const double a = three_d ? (k + 0.5) * lattice.depth : 0.0;
      for (int i = 0; (i + lattice.offset(j)) * lattice.column < lx; ++i) {
        const double x = (i + lattice.offset(j)) * lattice.column;
        Vec3d vel{0.0, 0.0, 0.0};
        const std::array<double, 3> at = three_d ? std::array<double, 3>{x, a, v} : std::array<double, 3>{x, v, 0.0};
        if (in_water(scene, at, &vel)) add(x, a, v, vel, ParticleKind::fluid);
      }
    }
  }

  const std::size_t n = p.x.size();
  p.density.assign(n, static_cast<Real>(scene.fluid.density));
  p.pressure.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = static_cast<std::uint32_t>(i);
  return p;
}

void remove_water(ParticleArrays& p, const std::function<bool(double x, double y)>& remove) {
  remove_water_at(p, [&](const Vec3d& at) { return remove(at[0], at[1]); });
}

void remove_water_at(ParticleArrays& p, const std::function<bool(const Vec3d& at)>& remove) {
  const bool three_d = p.dimension == 3;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3d at{p.x[i], p.y[i], three_d ? p.z[i] : 0.0};
    if (p.kind[i] == ParticleKind::fluid && remove(at)) continue;
    p.x[kept] = p.x[i]; p.y[kept] = p.y[i]; p.vx[kept] = p.vx[i]; p.vy[kept] = p.vy[i];
    if (three_d) { p.z[kept] = p.z[i]; p.vz[kept] = p.vz[i]; }
    p.density[kept] = p.density[i]; p.pressure[kept] = p.pressure[i]; p.kind[kept] = p.kind[i];
    p.id[kept] = static_cast<std::uint32_t>(kept);
    ++kept;
  }
  p.resize(kept);
}

void remove_water_3d(ParticleArrays& p, const std::function<bool(double x, double y, double z)>& remove) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::fluid && remove(p.x[i], p.y[i], p.z[i])) continue;
    p.x[kept] = p.x[i]; p.y[kept] = p.y[i]; p.z[kept] = p.z[i];
    p.vx[kept] = p.vx[i]; p.vy[kept] = p.vy[i]; p.vz[kept] = p.vz[i];
    p.density[kept] = p.density[i]; p.pressure[kept] = p.pressure[i]; p.kind[kept] = p.kind[i];
    p.id[kept] = static_cast<std::uint32_t>(kept);
    ++kept;
  }
  p.resize(kept);
}

}  // namespace flotsam
