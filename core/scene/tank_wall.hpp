// The tank wall face nearest a point: the floor, the end walls x = 0 and
// x = lx and (3D) the side walls y = 0 and y = ly, each only where that
// direction is not periodic (design.md [tank]; the open top is no wall).
// Where a wall pressure sensor sits (probe.on = "wall").
#pragma once

#include <limits>

#include "scene/scene.hpp"

namespace flotsam {

struct TankWallFace {
  double distance = std::numeric_limits<double>::infinity();  // from the point to the face's plane, m
  Vec3d foot{0.0, 0.0, 0.0};    // the point projected onto the face, m
  Vec3d normal{0.0, 0.0, 0.0};  // unit normal of the face, into the tank
  bool found() const { return distance < std::numeric_limits<double>::infinity(); }
};

// The nearest face to `at` (a point inside the tank); on a tie the first of
// floor, x = 0, x = lx, y = 0, y = ly. Not found: every direction periodic.
inline TankWallFace nearest_tank_wall(const Scene& scene, const Vec3d& at) {
  const int dim = scene.dimension(), up = dim - 1;
  TankWallFace best;
  // A face at coordinate `plane` along axis `a`, normal `sign` along a.
  const auto consider = [&](int a, double plane, double sign) {
    const double d = sign * (at[static_cast<std::size_t>(a)] - plane);
    const double distance = d < 0 ? -d : d;
    if (distance >= best.distance) return;
    best.distance = distance;
    best.foot = at;
    best.foot[static_cast<std::size_t>(a)] = plane;
    best.normal = {0.0, 0.0, 0.0};
    best.normal[static_cast<std::size_t>(a)] = sign;
  };
  const std::array<double, 3>& size = scene.tank.size;
  if (!scene.tank.periodic[static_cast<std::size_t>(up)]) consider(up, 0.0, 1.0);
  if (!scene.tank.periodic[0]) {
    consider(0, 0.0, 1.0);
    consider(0, size[0], -1.0);
  }
  if (dim == 3 && !scene.tank.periodic[1]) {
    consider(1, 0.0, 1.0);
    consider(1, size[1], -1.0);
  }
  return best;
}

}  // namespace flotsam
