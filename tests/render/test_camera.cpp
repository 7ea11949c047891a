// The 3D camera (render/camera.hpp): the default framing keeps the whole
// tank in the picture and fills it, from the front left above; a given eye
// and target put the target at the picture's centre; orthographic framing.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "camera.hpp"

using namespace flotsam::render;

namespace {

constexpr int kW = 800, kH = 500;
constexpr double kAspect = static_cast<double>(kW) / kH;
const Vec3 kLo{0.0, 0.0, 0.0}, kHi{3.0, 1.0, 1.2};  // a flume-like tank, m

// Pixel bounds of the eight corners: x0, y0, x1, y1
std::array<double, 4> corner_bounds(const CameraPose& pose) {
  std::array<double, 4> b{1e30, 1e30, -1e30, -1e30};
  for (int k = 0; k < 8; ++k) {
    const Vec3 p{(k & 1) ? kHi[0] : kLo[0], (k & 2) ? kHi[1] : kLo[1], (k & 4) ? kHi[2] : kLo[2]};
    const auto q = project_to_viewport(pose, kAspect, p, kW, kH);
    EXPECT_GT(q[2], pose.near) << "corner " << k << " in front of the near plane";
    EXPECT_LT(q[2], pose.far) << "corner " << k << " before the far plane";
    b = {std::min(b[0], q[0]), std::min(b[1], q[1]), std::max(b[2], q[0]), std::max(b[3], q[1])};
  }
  return b;
}

// The tank inside the picture, centred, and filling it in one direction
void expect_framed(const CameraPose& pose) {
  const auto b = corner_bounds(pose);
  EXPECT_GE(b[0], 0.0);
  EXPECT_GE(b[1], 0.0);
  EXPECT_LE(b[2], kW);
  EXPECT_LE(b[3], kH);
  const double fill = std::max((b[2] - b[0]) / kW, (b[3] - b[1]) / kH);
  EXPECT_GT(fill, 0.85) << "the tank fills too little of the picture";
  EXPECT_NEAR(0.5 * (b[0] + b[2]), 0.5 * kW, 0.02 * kW);
  EXPECT_NEAR(0.5 * (b[1] + b[3]), 0.5 * kH, 0.02 * kH);
}


TEST(Camera, DefaultFramesTheTankFromTheFrontLeftAbove) {
  const CameraPose pose = frame_camera(Camera{}, kLo, kHi, kAspect);
  expect_framed(pose);
  EXPECT_LT(pose.eye[0], 1.5);  // left of the middle
  EXPECT_LT(pose.eye[1], 0.0);  // in front of the front wall
  EXPECT_GT(pose.eye[2], 1.2);  // above the top
  // Up in the world is up in the picture: the top of a vertical edge is higher
  const auto bottom = project_to_viewport(pose, kAspect, {0.0, 0.0, 0.0}, kW, kH);
  const auto top = project_to_viewport(pose, kAspect, {0.0, 0.0, 1.2}, kW, kH);
  EXPECT_LT(top[1], bottom[1] - 50.0);
}

TEST(Camera, OrthographicDefaultFramesTheTankToo) {
  Camera c;
  c.projection = Projection::orthographic;
  const CameraPose pose = frame_camera(c, kLo, kHi, kAspect);
  expect_framed(pose);
  // Parallel projection: the tank's two vertical front edges are as long
  const auto a0 = project_to_viewport(pose, kAspect, {0.0, 0.0, 0.0}, kW, kH);
  const auto a1 = project_to_viewport(pose, kAspect, {0.0, 0.0, 1.2}, kW, kH);
  const auto b0 = project_to_viewport(pose, kAspect, {3.0, 1.0, 0.0}, kW, kH);
  const auto b1 = project_to_viewport(pose, kAspect, {3.0, 1.0, 1.2}, kW, kH);
  EXPECT_NEAR(a0[1] - a1[1], b0[1] - b1[1], 1e-3);
}

TEST(Camera, GivenEyeAndTargetPutTheTargetAtTheCentre) {
  Camera c;
  c.position = Vec3{1.5, -4.0, 0.6};
  c.target = Vec3{1.0, 0.5, 0.3};
  c.fov_deg = 40.0;
  const CameraPose pose = frame_camera(c, kLo, kHi, kAspect);
  EXPECT_EQ(pose.eye, *c.position);
  EXPECT_EQ(pose.target, *c.target);
  const auto q = project_to_viewport(pose, kAspect, *c.target, kW, kH);
  EXPECT_NEAR(q[0], 0.5 * kW, 1e-3);
  EXPECT_NEAR(q[1], 0.5 * kH, 1e-3);
  // A point to the right of the target (x grows to the right, seen from -y) lands right of it
  EXPECT_GT(project_to_viewport(pose, kAspect, {1.5, 0.5, 0.3}, kW, kH)[0], 0.5 * kW + 10.0);
}

TEST(Camera, UpAlongTheLineOfSightStillGivesAFrame) {
  Camera c;
  c.position = Vec3{1.5, 0.5, 5.0};  // straight above, looking down: z up is along the sight line
  const CameraPose pose = frame_camera(c, kLo, kHi, kAspect);
  const auto q = project_to_viewport(pose, kAspect, {1.5, 0.5, 0.6}, kW, kH);
  EXPECT_NEAR(q[0], 0.5 * kW, 1e-3);
  EXPECT_NEAR(q[1], 0.5 * kH, 1e-3);
}

// The ray through a point's pixel passes through the point, in both projections
TEST(Camera, TheRayThroughAPointsPixelPassesThroughThePoint) {
  for (const Projection proj : {Projection::perspective, Projection::orthographic}) {
    Camera c;
    c.projection = proj;
    const CameraPose pose = frame_camera(c, kLo, kHi, kAspect);
    for (const Vec3& p : {Vec3{0.2, 0.1, 0.3}, Vec3{2.9, 0.8, 1.1}, Vec3{1.5, 0.5, 0.0}}) {
      const auto q = project_to_viewport(pose, kAspect, p, kW, kH);
      const Ray r = ray_through_viewport(pose, kAspect, q[0], q[1], kW, kH);
      // Distance of p from the line: |(p - o) x d| with |d| = 1
      const Vec3 a{p[0] - r.origin[0], p[1] - r.origin[1], p[2] - r.origin[2]};
      const Vec3& d = r.direction;
      EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-12);
      const Vec3 x{a[1] * d[2] - a[2] * d[1], a[2] * d[0] - a[0] * d[2], a[0] * d[1] - a[1] * d[0]};
      EXPECT_LT(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 1e-5) << "projection " << static_cast<int>(proj);
      EXPECT_GT(a[0] * d[0] + a[1] * d[1] + a[2] * d[2], 0.0) << "the point is ahead along the ray";
    }
  }
}

}  // namespace
