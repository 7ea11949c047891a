// Snapshot: a read-only copy of what observers (recorder, renderer, CSV
// writers, progress) need at an output time. Ordered by particle id.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace flotsam {

// One rigid body at the snapshot time (design.md bodies.csv columns).
struct BodyFrame {
  std::string name;
  double x = 0, y = 0;          // centre of mass, m
  double angle = 0;             // rad
  double vx = 0, vy = 0;        // m/s
  double omega = 0;             // rad/s
  double fx = 0, fy = 0;        // the fluid's force on the body, N/m
  double torque = 0;            // the fluid's torque about the centre of mass, N
  double mooring_fx = 0, mooring_fy = 0;  // N/m
  // 3D runs (design.md "3D" bodies.csv columns; x, y, vx, vy, fx, fy and
  // mooring_fx, mooring_fy above are then the 3D ones' first two, in N; the
  // 2D angle, omega and torque 0): z up, whole-body loads.
  double z = 0, vz = 0;                   // m, m/s
  double qw = 1, qx = 0, qy = 0, qz = 0;  // orientation, unit quaternion body -> world
  double roll = 0, pitch = 0, yaw = 0;    // the same as z-y'-x'' angles, deg (orientation_3d.hpp)
  double wx = 0, wy = 0, wz = 0;          // angular velocity, world frame, rad/s
  double fz = 0;                          // N
  double tx = 0, ty = 0, tz = 0;          // the fluid's torque about the centre of mass, world frame, N m
  double mooring_fz = 0;                  // N
  // Its power take-off (bodies/power_take_off.hpp), both dimensions; all 0
  // for a body without one. Per metre of width in 2D (N/m or N, W/m, J/m).
  bool has_pto = false;
  double pto_force = 0;                   // F on the PTO's dof now, N or N m
  double pto_power = 0;                   // P = -F v now, W
  double pto_energy = 0;                  // absorbed inside the window so far, J
  double pto_mean_power = 0;              // that energy over the window's part run so far, W
  double pto_window_from = 0, pto_window_to = 0;  // the window [t0, t1], s
  // Its hinge (bodies/hinge_joint.hpp; 2D): the pin's force on the body now,
  // N/m; 0 for a body without one.
  bool has_hinge = false;
  double hinge_fx = 0, hinge_fy = 0;
};

// One mooring line at the snapshot time (moorings.csv), its body where the
// frame has it (bodies/mooring_line.hpp).
struct MooringFrame {
  std::size_t body = 0;    // index into Snapshot::bodies
  double tension = 0;      // N/m per metre of width (2D), N (3D); 0 while slack
  double extension = 0;    // L - L0 - slack, m (negative while slack: the slack left)
};

struct Snapshot {
  double time = 0.0;               // s
  std::int64_t step = 0;
  double dt = 0.0;                 // last time step, s
  int dimension = 2;               // 2 (x, y; y up) or 3 (x, y, z; z up)
  std::vector<float> x, y, z;      // [n] m (z: 3D only, else empty)
  std::vector<float> vx, vy, vz;   // [n] m/s (vz: 3D only, else empty)
  std::vector<float> pressure;     // [n] Pa
  std::vector<float> density;      // [n] kg/m^3
  std::vector<std::uint8_t> kind;  // [n] ParticleKind
  std::vector<std::uint32_t> id;   // [n] ascending
  std::vector<BodyFrame> bodies;  // [bodies] in case order
  std::vector<MooringFrame> moorings;  // [moorings] in case order
  std::size_t size() const { return x.size(); }
};

}  // namespace flotsam
