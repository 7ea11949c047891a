// Orientation of 3D bodies: roll/pitch/yaw (intrinsic z-y'-x'', z up) against
// hand-checked turns, their round trip, the exponential map.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bodies/orientation_3d.hpp"

namespace flotsam {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Where the body's axis `body_axis` points in the world, to 1e-15.
void expect_maps(const Quaterniond& q, const Vector3d& body_axis, const Vector3d& world_axis) {
  const Vector3d got = q * body_axis;
  EXPECT_NEAR((got - world_axis).norm(), 0.0, 1e-15) << "body " << body_axis.transpose() << " -> "
                                                      << got.transpose() << ", expected " << world_axis.transpose();
}

TEST(Orientation3D, YawTurnsXTowardsY) {
  // yaw 90: x -> y, y -> -x, z stays; q = (cos 45, 0, 0, sin 45).
  const Quaterniond q = quaternion_from_roll_pitch_yaw({0.0, 0.0, 90.0});
  expect_maps(q, Vector3d::UnitX(), Vector3d::UnitY());
  expect_maps(q, Vector3d::UnitY(), -Vector3d::UnitX());
  expect_maps(q, Vector3d::UnitZ(), Vector3d::UnitZ());
  EXPECT_NEAR(q.w(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(q.z(), std::sqrt(0.5), 1e-15);
}

TEST(Orientation3D, PitchTurnsXTowardsMinusZ) {
  // pitch 90 (right-handed about y): x -> -z (bow down, z up), z -> x.
  const Quaterniond q = quaternion_from_roll_pitch_yaw({0.0, 90.0, 0.0});
  expect_maps(q, Vector3d::UnitX(), -Vector3d::UnitZ());
  expect_maps(q, Vector3d::UnitZ(), Vector3d::UnitX());
  expect_maps(q, Vector3d::UnitY(), Vector3d::UnitY());
}

TEST(Orientation3D, RollTurnsYTowardsZ) {
  // roll 90: y -> z, z -> -y.
  const Quaterniond q = quaternion_from_roll_pitch_yaw({90.0, 0.0, 0.0});
  expect_maps(q, Vector3d::UnitY(), Vector3d::UnitZ());
  expect_maps(q, Vector3d::UnitZ(), -Vector3d::UnitY());
  expect_maps(q, Vector3d::UnitX(), Vector3d::UnitX());
}

TEST(Orientation3D, YawFirstThenPitchAboutTheNewY) {
  // Two turns, by hand with the columns of R = Rz(yaw) Ry(pitch) Rx(roll):
  // roll 90, yaw 90: Rz(90) Rx(90) takes x -> x -> y, y -> z -> z, z -> -y -> x;
  // pitch 90, yaw 90: Rz(90) Ry(90) takes x -> -z -> -z, y -> y -> -x, z -> x -> y
  // (the other order, Ry(90) Rz(90), would take x -> y: this tells them apart).
  const Quaterniond a = quaternion_from_roll_pitch_yaw({90.0, 0.0, 90.0});
  expect_maps(a, Vector3d::UnitX(), Vector3d::UnitY());
  expect_maps(a, Vector3d::UnitY(), Vector3d::UnitZ());
  expect_maps(a, Vector3d::UnitZ(), Vector3d::UnitX());
  const Quaterniond b = quaternion_from_roll_pitch_yaw({0.0, 90.0, 90.0});
  expect_maps(b, Vector3d::UnitX(), -Vector3d::UnitZ());
  expect_maps(b, Vector3d::UnitY(), -Vector3d::UnitX());
  expect_maps(b, Vector3d::UnitZ(), Vector3d::UnitY());
}

TEST(Orientation3D, SmallTurnsAreTheirAnglesAboutTheWorldAxes) {
  // A small pitch alone is a turn about world y by that angle: exp((0, theta, 0)).
  const double theta = 0.3;  // rad
  const Quaterniond q = quaternion_from_roll_pitch_yaw({0.0, theta * 180.0 / std::numbers::pi, 0.0});
  EXPECT_NEAR(q.angularDistance(quaternion_exp(Vector3d(0.0, theta, 0.0))), 0.0, 1e-15);
}

TEST(Orientation3D, RollPitchYawRoundTrip) {
  // 1000 random orientations away from gimbal lock: angles -> q -> angles to
  // 1e-9 deg, and q -> angles -> q the same turn to 1e-12 rad.
  std::mt19937 random(20240611);
  std::uniform_real_distribution<double> turn(-179.9, 179.9), tilt(-89.0, 89.0);
  for (int n = 0; n < 1000; ++n) {
    const RollPitchYaw a{turn(random), tilt(random), turn(random)};
    const Quaterniond q = quaternion_from_roll_pitch_yaw(a);
    const RollPitchYaw b = roll_pitch_yaw_from_quaternion(q);
    EXPECT_NEAR(b.roll, a.roll, 1e-9);
    EXPECT_NEAR(b.pitch, a.pitch, 1e-9);
    EXPECT_NEAR(b.yaw, a.yaw, 1e-9);
    EXPECT_NEAR(quaternion_from_roll_pitch_yaw(b).angularDistance(q), 0.0, 1e-12);
  }
}

TEST(Orientation3D, GimbalLockPutsTheTurnInYaw) {
  // pitch +90: only yaw - roll is defined; roll 30, yaw 50 reads back as roll 0, yaw 20.
  const Quaterniond up = quaternion_from_roll_pitch_yaw({30.0, 90.0, 50.0});
  const RollPitchYaw a = roll_pitch_yaw_from_quaternion(up);
  EXPECT_NEAR(a.pitch, 90.0, 1e-6);
  EXPECT_EQ(a.roll, 0.0);
  EXPECT_NEAR(a.yaw, 20.0, 1e-6);
  EXPECT_NEAR(quaternion_from_roll_pitch_yaw(a).angularDistance(up), 0.0, 1e-7);
  // pitch -90: yaw + roll; roll 30, yaw 50 -> yaw 80.
  const Quaterniond down = quaternion_from_roll_pitch_yaw({30.0, -90.0, 50.0});
  const RollPitchYaw b = roll_pitch_yaw_from_quaternion(down);
  EXPECT_NEAR(b.pitch, -90.0, 1e-6);
  EXPECT_NEAR(b.yaw, 80.0, 1e-6);
  EXPECT_NEAR(quaternion_from_roll_pitch_yaw(b).angularDistance(down), 0.0, 1e-7);
}

TEST(Orientation3D, ExponentialMapIsUnitAndExactNearZero) {
  // exp(phi) against the angle-axis quaternion, on both sides of the Taylor switch.
  for (const double angle : {3.0, 1.0, 1e-3, 1.01e-4, 0.99e-4, 1e-8, 0.0}) {
    const Vector3d axis = Vector3d(1.0, -2.0, 0.5).normalized();
    const Quaterniond q = quaternion_exp(angle * axis);
    const Quaterniond expected(Eigen::AngleAxisd(angle, axis));
    EXPECT_NEAR(std::abs(q.norm() - 1.0), 0.0, 1e-15) << angle;
    EXPECT_NEAR((q.coeffs() - expected.coeffs()).norm(), 0.0, 4e-16) << angle;  // 2 ulp
  }
  // A world turn multiplies on the left: turning the x axis by 90 deg about z gives y.
  const Quaterniond q = turn_in_world(Quaterniond::Identity(), Vector3d(0.0, 0.0, std::numbers::pi / 2));
  expect_maps(q, Vector3d::UnitX(), Vector3d::UnitY());
}

}  // namespace
}  // namespace flotsam
