// Camera of a 3D frame: where the eye is, what it looks at, what is up, the
// projection; and the default framing of a tank (the whole box in the picture,
// seen from the front left above). Plain data and arithmetic; no GL.
#pragma once

#include <array>
#include <optional>

namespace flotsam::render {

using Vec3 = std::array<double, 3>;
using Mat4 = std::array<float, 16>;  // column-major (OpenGL's order)

enum class Projection { perspective, orthographic };

// As the case's [view] table gives it; what is not given is framed
// (frame_camera). World frame, z up, m.
struct Camera {
  Projection projection = Projection::perspective;
  std::optional<Vec3> position;  // the eye (unset: on the default direction, at the framing distance)
  std::optional<Vec3> target;    // looked at (unset: the box's centre)
  Vec3 up{0.0, 0.0, 1.0};        // up in the picture
  double fov_deg = 30.0;         // perspective: vertical field of view, deg
  std::optional<double> height;  // orthographic: height shown at the target, m (unset: framed)
  bool operator==(const Camera&) const = default;
};

// The default direction from the target to the eye: 35 deg round from the
// front (-y) towards -x (the left end of the tank), 30 deg above the horizon.
inline constexpr double kDefaultAzimuthDeg = 35.0;
inline constexpr double kDefaultElevationDeg = 30.0;
// What the framed box fills of the picture's half-width and half-height
inline constexpr double kFrameFill = 0.92;

// A camera with everything decided
struct CameraPose {
  Projection projection = Projection::perspective;
  Vec3 eye{0.0, 0.0, 0.0};
  Vec3 target{0.0, 0.0, 0.0};
  Vec3 up{0.0, 0.0, 1.0};
  double fov_deg = 30.0;
  double height = 1.0;          // orthographic, m
  double near = 0.01, far = 100.0;  // clip distances along the line of sight, m
};

// Fills in what `camera` leaves unset so that the box [box_min, box_max] is
// in the picture of width / height `aspect` (and its centre at the middle
// when the eye is not given), and picks near and far planes that hold it
// with room for splashes.
CameraPose frame_camera(const Camera& camera, const Vec3& box_min, const Vec3& box_max, double aspect);

// World -> eye (look-at: the eye at the origin looking down -z, up +y)
Mat4 view_matrix(const CameraPose& pose);
// Eye -> clip (OpenGL's perspective / orthographic matrices)
Mat4 projection_matrix(const CameraPose& pose, double aspect);

// Where a world point lands: pixel x, y in the viewport (origin top left)
// and the eye-space depth (distance in front of the eye, m); for tests.
std::array<double, 3> project_to_viewport(const CameraPose& pose, double aspect, const Vec3& p, int width,
                                          int height);

// The inverse: the line of sight through viewport pixel (x, y) (origin top
// left), from the near plane's side: every point origin + t direction (t >= 0)
// lands on that pixel. `direction` is a unit vector. For picking and dragging
// in the studio's 3D viewport.
struct Ray {
  Vec3 origin{0.0, 0.0, 0.0};
  Vec3 direction{0.0, 0.0, -1.0};
};
Ray ray_through_viewport(const CameraPose& pose, double aspect, double x, double y, int width, int height);

}  // namespace flotsam::render
