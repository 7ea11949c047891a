#include "bodies/orientation_3d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flotsam {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;  // rad per degree

// An angle in degrees from atan2, moved from -180 to 180: the range (-180, 180].
double half_open_degrees(double rad) {
  const double deg = rad / kDegree;
  return deg <= -180.0 ? deg + 360.0 : deg;
}

}  // namespace

Eigen::Quaterniond quaternion_from_roll_pitch_yaw(const RollPitchYaw& a) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): intrinsic z-y'-x'' (orientation_3d.hpp).
  const Eigen::Quaterniond qz(Eigen::AngleAxisd(a.yaw * kDegree, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond qy(Eigen::AngleAxisd(a.pitch * kDegree, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond qx(Eigen::AngleAxisd(a.roll * kDegree, Eigen::Vector3d::UnitX()));
  return (qz * qy * qx).normalized();
}

RollPitchYaw roll_pitch_yaw_from_quaternion(const Eigen::Quaterniond& q) {
  // From the entries of R = Rz(psi) Ry(theta) Rx(phi):
  //   R20 = -sin theta,  R21 = cos theta sin phi,  R22 = cos theta cos phi,
  //   R00 = cos psi cos theta,  R10 = sin psi cos theta.
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  RollPitchYaw a;
  a.pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) / kDegree;
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  if (cos_pitch > 1e-10) {
    a.roll = half_open_degrees(std::atan2(r(2, 1), r(2, 2)));
    a.yaw = half_open_degrees(std::atan2(r(1, 0), r(0, 0)));
    return a;
  }
  // Gimbal lock (pitch = +-90 deg): R01 = -sin(psi -+ phi), R11 = cos(psi -+ phi);
  // all of the turn about z is put in yaw.
  a.pitch = r(2, 0) < 0 ? 90.0 : -90.0;
  a.roll = 0.0;
  a.yaw = half_open_degrees(std::atan2(-r(0, 1), r(1, 1)));
  return a;
}

Eigen::Quaterniond quaternion_exp(const Eigen::Vector3d& phi) {
  // exp(phi) = (cos(|phi|/2), sin(|phi|/2) phi/|phi|); sin(x/2)/x by its
  // Taylor series 1/2 - x^2/48 near 0 (next term x^4/3840: below rounding).
  const double angle = phi.norm();
  const double c = std::cos(0.5 * angle);
  const double s = angle > 1e-4 ? std::sin(0.5 * angle) / angle : 0.5 - angle * angle / 48.0;
  return Eigen::Quaterniond(c, s * phi.x(), s * phi.y(), s * phi.z());
}

Eigen::Quaterniond turn_in_world(const Eigen::Quaterniond& q, const Eigen::Vector3d& phi) {
  // A world-frame turn multiplies on the left (body -> world, then the turn).
  return (quaternion_exp(phi) * q).normalized();
}

}  // namespace flotsam
