#include "sim/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace flotsam {

WaterLattice water_lattice(const Scene& scene) {
  const double dx = scene.fluid.spacing;
  WaterLattice l;
  l.hexagonal = scene.fluid.lattice == LatticeType::hexagonal;
  l.column = l.hexagonal ? dx * std::sqrt(2.0 / std::sqrt(3.0)) : dx;
  l.row = l.hexagonal ? dx * std::sqrt(std::sqrt(3.0) / 2.0) : dx;
  // A whole number of columns across the tank: between side walls every
  // hexagonal row then holds the same number of particles (below), and in a
  // periodic direction the lattice wraps.
  if (scene.tank.periodic[0] || l.hexagonal) {
    const double n = std::max(1.0, std::round(scene.tank.size[0] / l.column));
    l.column = scene.tank.size[0] / n;
    if (!scene.tank.periodic[0]) l.row = dx * dx / l.column;  // area dx^2 per particle
  }
  if (scene.tank.periodic[1]) {
    double m = std::max(1.0, std::round(scene.tank.size[1] / l.row));
    if (l.hexagonal && std::fmod(m, 2.0) != 0.0) m += 1.0;  // rows alternate: an even count wraps
    l.row = scene.tank.size[1] / m;
  }
  return l;
}

int wall_layers(double spacing, double support_radius) {
  return std::max(2, static_cast<int>(std::ceil(support_radius / spacing - 1e-9)));
}

namespace {

bool in_water(const Scene& scene, double x, double y, Vec2d* velocity) {
  bool inside = y < scene.tank.water_depth;
  for (const WaterBlock& b : scene.water) {
    if (x >= b.min[0] && x < b.max[0] && y >= b.min[1] && y < b.max[1]) {
      inside = true;
      *velocity = xy(b.velocity);
    }
  }
  return inside;
}

}  // namespace

ParticleArrays sample_tank(const Scene& scene, const WaterLattice& lattice, int layers) {
  const double dx = scene.fluid.spacing;
  const double lx = scene.tank.size[0], ly = scene.tank.size[1];
  const bool px = scene.tank.periodic[0], py = scene.tank.periodic[1];

  ParticleArrays p;
  auto add = [&](double x, double y, Vec2d v, ParticleKind kind) {
    p.x.push_back(static_cast<Real>(x));
    p.y.push_back(static_cast<Real>(y));
    p.vx.push_back(static_cast<Real>(v[0]));
    p.vy.push_back(static_cast<Real>(v[1]));
    p.kind.push_back(kind);
  };

  // Walls: square layers at (k + 1/2) dx behind x = 0, x = lx (up to the tank
  // top) and y = 0, corners included; none in a periodic direction.
  auto coordinates = [&](double length, bool walled, bool far_wall) {
    std::vector<double> v;
    if (walled) for (int k = layers - 1; k >= 0; --k) v.push_back(-(k + 0.5) * dx);
    for (int i = 0; (i + 0.5) * dx < length; ++i) v.push_back((i + 0.5) * dx);
    if (walled && far_wall) for (int k = 0; k < layers; ++k) v.push_back(length + (k + 0.5) * dx);
    return v;
  };
  const std::vector<double> xs = coordinates(lx, !px, true), ys = coordinates(ly, !py, false);
  for (double y : ys) {
    for (double x : xs) {
      if ((!px && (x < 0 || x > lx)) || (!py && y < 0)) add(x, y, {0.0, 0.0}, ParticleKind::wall);
    }
  }

  // Water on its lattice inside the tank.
  for (int j = 0; (j + 0.5) * lattice.row < ly; ++j) {
    const double y = (j + 0.5) * lattice.row;
    for (int i = 0; (i + lattice.offset(j)) * lattice.column < lx; ++i) {
      const double x = (i + lattice.offset(j)) * lattice.column;
      Vec2d v{0.0, 0.0};
      if (in_water(scene, x, y, &v)) add(x, y, v, ParticleKind::fluid);
    }
  }

  const std::size_t n = p.x.size();
  p.density.assign(n, static_cast<Real>(scene.fluid.density));
  p.pressure.assign(n, 0);
  p.id.resize(n);
  for (std::size_t i = 0; i < n; ++i) p.id[i] = static_cast<std::uint32_t>(i);
  return p;
}

void remove_water(ParticleArrays& p, const std::function<bool(double x, double y)>& remove) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::fluid && remove(p.x[i], p.y[i])) continue;
    p.x[kept] = p.x[i]; p.y[kept] = p.y[i]; p.vx[kept] = p.vx[i]; p.vy[kept] = p.vy[i];
    p.density[kept] = p.density[i]; p.pressure[kept] = p.pressure[i]; p.kind[kept] = p.kind[i];
    p.id[kept] = static_cast<std::uint32_t>(kept);
    ++kept;
  }
  p.resize(kept);
}

}  // namespace flotsam
