// Rigid bodies: the immutable description (BodyModel, MooringModel; in the
// Model) apart from the mutable motion (BodyState; in the State).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bodies/body_shape.hpp"
#include "bodies/body_shape_3d.hpp"
#include "bodies/hinge_joint.hpp"
#include "bodies/mooring_line.hpp"
#include "bodies/power_take_off_law.hpp"
#include "bodies/rigid_motion_3d.hpp"
#include "bodies/prescribed_motion.hpp"
#include "scene/scene.hpp"
#include "waves/paddle_drive.hpp"
#include "waves/wave_components.hpp"

namespace flotsam {

// A wavemaker paddle's prescribed motion (a body with motion "prescribed"):
// the stroke's half S/2 at the still-water level, ramped in smoothly,
//   X(t) = r(t) (S/2 sin(omega t) + A2 sin(2 omega t)),  r(t) = (1 - cos(pi t / ramp)) / 2 until the ramp ends
// (A2: Madsen's 1971 second-order term, 0 unless asked for);
// a piston translates by X, a flap turns about its hinge so that its face at
// the still-water level moves by X. S, A2 and omega here are the case's; live
// steering changes them in the State (State::paddles[drive], a PaddleDrive:
// waves/paddle_drive.hpp), with the phase kept continuous.
struct PaddleMotion {
  bool flap = false;
  double stroke = 0.0;            // S, m (as compiled)
  double second_order_amplitude = 0.0;  // A2, m (waves/madsen_1971_second_order.hpp; as compiled)
  double omega = 0.0;             // rad/s (as compiled)
  double ramp = 0.0;              // s
  Vec2d hinge{0.0, 0.0};          // world, m (flap)
  double lever = 0.0;             // still-water level above the hinge, m (flap)
  Vec2d rest_position{0.0, 0.0};  // centre of mass at rest, world, m
  bool second_order = false;      // A2 follows the wave height when it is steered
  std::size_t drive = 0;          // its PaddleDrive: State::paddles[drive]
  // An irregular sea's components (waves/wave_components.hpp), added to the
  // drive's law (whose stroke is then 0); empty for regular waves.
  std::vector<StrokeComponent> components{};  // [components] omega rad/s, S_n/2 m, phase rad
};

// The 3D parts of a body (3D runs; empty in 2D): docs/bodies.md "3D bodies".
// The body frame is the shape's (origin at the case's `position`); the rigid
// body's inertia is about the centre of mass in its axes.
struct BodyModel3D {
  BodyShape3D shape;                // body frame
  RigidBody3D rigid;                // mass (kg), inertia tensor (kg m^2), free dofs
  Vec3d centre_of_mass{0.0, 0.0, 0.0};  // body frame, m
  std::vector<Vec3d> offsets;       // [count] particle positions from the centre of mass, body frame, m
};

struct BodyModel {
  std::string name;
  BodyShape shape;                  // body frame (origin at the case's `position`)
  MotionType motion = MotionType::free;
  double mass = 0.0;                // kg per metre of width
  double inertia = 0.0;             // about the centre of mass, kg m^2 per metre
  Vec2d centre_of_mass{0.0, 0.0};   // body frame, m
  std::array<bool, 3> dofs{true, true, true};  // free x, y, rotation (free motion)
  std::optional<PaddleMotion> paddle;    // set for [[paddle]] bodies
  std::optional<PrescribedMotion> law;   // prescribed sinusoid or table (constant velocity: none)
  std::uint32_t first_id = 0;       // its particles have ids [first_id, first_id + offsets.size())
  std::vector<Vec2d> offsets;       // [count] particle positions from the centre of mass, body frame, m (2D)
  BodyModel3D three_d;              // 3D runs: shape, mechanics, particles (`mass` is then in kg)
  std::optional<PtoModel> pto;      // its [[pto]] (free bodies; none: no PTO term anywhere)
  std::optional<HingeModel> hinge;  // its [[hinge]] (2D free bodies): it only turns about the hinge (dofs unused)
};

// A mooring line (design.md [[mooring]]; its law: bodies/mooring_line.hpp):
// a two-phase linear spring from an anchor to an attachment point on a body.
// 2D: per metre of width, z components 0; 3D: the whole line.
struct MooringModel : MooringLaw {
  std::size_t body = 0;                 // index into Model::bodies
  Vec3d anchor{0.0, 0.0, 0.0};          // world frame, m
  Vec3d attachment{0.0, 0.0, 0.0};      // from the centre of mass, body frame, m
};

// The motion of a 3D body (3D runs; zero in 2D), as plain doubles (the
// checkpoint writes them: record/checkpoint.hpp). World frame, z up; the
// orientation a unit quaternion body -> world (w, x, y, z); loads whole-body
// (N, N m), torques about the centre of mass.
struct BodyState3D {
  Vec3d position{0.0, 0.0, 0.0};          // centre of mass, m
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // qw, qx, qy, qz
  Vec3d velocity{0.0, 0.0, 0.0};          // of the centre of mass, m/s
  Vec3d angular_velocity{0.0, 0.0, 0.0};  // rad/s
  Vec3d fluid_force{0.0, 0.0, 0.0}, fluid_torque{0.0, 0.0, 0.0};
  Vec3d mooring_force{0.0, 0.0, 0.0}, mooring_torque{0.0, 0.0, 0.0};  // sum over the body's lines
  Vec3d contact_force{0.0, 0.0, 0.0}, contact_torque{0.0, 0.0, 0.0};
  // Start of the step (symplectic scheme).
  Vec3d start_position{0.0, 0.0, 0.0};
  std::array<double, 4> start_orientation{1.0, 0.0, 0.0, 0.0};
  Vec3d start_velocity{0.0, 0.0, 0.0}, start_angular_velocity{0.0, 0.0, 0.0};
};

struct BodyState {
  Vec2d position{0.0, 0.0};         // centre of mass, world, m
  double angle = 0.0;               // rad, counter-clockwise
  Vec2d velocity{0.0, 0.0};         // of the centre of mass, m/s
  double angular_velocity = 0.0;    // rad/s
  // Loads at the last evaluation (per metre of width).
  Vec2d fluid_force{0.0, 0.0};      // N/m
  double fluid_torque = 0.0;        // about the centre of mass, N
  Vec2d mooring_force{0.0, 0.0};    // N/m
  double mooring_torque = 0.0;      // N
  Vec2d contact_force{0.0, 0.0};    // from walls and other bodies, N/m
  double contact_torque = 0.0;      // N
  // Start of the step (symplectic scheme).
  Vec2d start_position{0.0, 0.0}, start_velocity{0.0, 0.0};
  double start_angle = 0.0, start_angular_velocity = 0.0;
  BodyState3D three_d;              // 3D runs
  // Its PTO (BodyModel::pto; 0 without one), 2D and 3D: the load on the PTO's
  // dof at the last evaluation (N or N m; 2D per metre of width), the work it
  // absorbed since t = 0 and inside its window (J; 2D J/m).
  double pto_force = 0.0;
  double pto_energy = 0.0;
  double pto_window_energy = 0.0;
};

}  // namespace flotsam
