// Pressure on a wall face as a flush-mounted sensor measures it: the fluid's
// pressure carried to points of the face by the boundary-pressure
// extrapolation of Adami, Hu & Adams 2012 (J. Comput. Phys. 231:7057,
// eq. 27) for a wall at rest, a one-sided kernel sum over the fluid alone,
//   p(s) = sum_f (p_f + rho_f g . (s - r_f)) W(s - r_f) / sum_f W(s - r_f),
// averaged over the sensor's circular face (2D: the segment of the face's
// length `diameter` along the wall). A point of the face with no fluid
// particle within a kernel support is dry and reads 0 (the air's pressure,
// gauge), so a half-wetted sensor reads half its wet part's mean; a sensor
// dry all over reads NaN, as an interior probe in the air does.
// 2D and 3D from one source (the snapshot's dimension).
#pragma once

#include <array>
#include <vector>

#include "scene/scene.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

struct WallSensorSite {
  Vec3d centre{0.0, 0.0, 0.0};  // on the wall face, m (z = 0 in 2D)
  Vec3d normal{0.0, 0.0, 0.0};  // unit normal of the face, into the water
  double diameter = 0.0;        // face diameter, m (0: the centre alone)
};

struct WallSensorOptions {
  KernelType kernel = KernelType::wendland;
  double smoothing_length = 0.0;         // h, m
  double spacing = 0.0;                  // dx, m: the face is sampled about every dx / 4
  std::array<double, 3> gravity{0.0, -9.81, 0.0};  // m/s^2 (third component 3D only)
};

// The points of a sensor's face its reading averages, each standing for an
// equal part of the face's length (2D) or area (3D): the centre for
// diameter 0, else midpoints of about dx / 4 long pieces (2D) or the centres
// of a dx / 4 square grid that lie inside the disc (3D). [points] m.
std::vector<Vec3d> sensor_face_points(const WallSensorSite& site, int dimension, double spacing);

// Pressure of each sensor, Pa (NaN: dry over its whole face).
std::vector<double> wall_sensor_pressures(const Snapshot& snap, const std::vector<WallSensorSite>& sites,
                                          const WallSensorOptions& options);

}  // namespace flotsam
