// Orientation of a 3D body: unit quaternions (body -> world), the exponential
// map that turns them, and roll/pitch/yaw angles in the ship-hydrodynamics
// convention. World frame: z up (design.md "3D"), right-handed.
//
// Roll/pitch/yaw (degrees) are intrinsic z-y'-x'' Tait-Bryan angles: turn by
// yaw about z, then by pitch about the new y, then by roll about the newer x,
//   R = Rz(yaw) Ry(pitch) Rx(roll)
// (the zyx convention of Fossen 2011, "Handbook of Marine Craft Hydrodynamics
// and Motion Control", ch. 2; Fossen's z points down, ours up: the formula is
// the same, the sense of a positive pitch on the water is not). Each turn is right-handed: positive roll takes the
// body's y axis towards +z, positive pitch takes its x axis towards -z (bow
// down for x forward), positive yaw takes its x axis towards +y.
#pragma once

#include <Eigen/Geometry>

namespace flotsam {

struct RollPitchYaw {
  double roll = 0.0;   // about the body x axis (last turn), deg
  double pitch = 0.0;  // about the once-turned y axis, deg, in [-90, 90]
  double yaw = 0.0;    // about the world z axis (first turn), deg
};

// q = qz(yaw) qy(pitch) qx(roll): body -> world.
Eigen::Quaterniond quaternion_from_roll_pitch_yaw(const RollPitchYaw& angles);

// The angles of a unit quaternion: roll and yaw in (-180, 180], pitch in
// [-90, 90]. At pitch = +-90 deg only yaw -+ roll is defined: roll is then 0.
RollPitchYaw roll_pitch_yaw_from_quaternion(const Eigen::Quaterniond& q);

// Exponential map: the unit quaternion of a turn by |phi| about phi / |phi|
// (phi a rotation vector, rad), exact also for |phi| -> 0.
Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& phi);

// q turned by the world-frame rotation vector phi: exp(phi) q, renormalised.
Eigen::Quaterniond turn_in_world(const Eigen::Quaterniond& q, const Eigen::Vector3d& phi);

}  // namespace flotsam
