// Rigid-body shapes in their body frame: outline, mass properties, signed
// distance and the boundary particles that represent them.
//
// Body frame: origin at the case's `position` (centre of a cylinder or box,
// keel apex of a wedge, origin of a polygon's points), x to the right, y up
// at angle 0. A wedge's apex points down; its bottom rises at the deadrise
// angle to the knuckles at (+-breadth/2, breadth/2 tan(deadrise)), and
// vertical sides go on up to `height` above the apex (Zhao et al. 1996 rig).
#pragma once

#include <cmath>

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace flotsam {

// v turned counter-clockwise by `angle` (rad): body frame to world frame.
inline Vec2d rotate(Vec2d v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

struct BodyShape {
  bool circle = false;
  double radius = 0.0;              // circle, m (centre at the origin)
  std::vector<Vec2d> polygon;       // otherwise: counter-clockwise vertices, m
};

// The shape of a body spec; throws std::invalid_argument with a message that
// names the key when the shape is impossible (wedge lower than its knuckles,
// self-intersecting polygon, ...).
BodyShape make_body_shape(const ShapeSpec& spec);

// Area (m^2 per metre of width), centroid (body frame, m) and the polar
// second moment of area about the centroid (m^4 per metre): for polygons the
// shoelace formulas (Bourke 1988, "Calculating the area and centroid of a polygon").
struct AreaMoments {
  double area = 0.0;
  Vec2d centroid{0.0, 0.0};
  double polar_moment = 0.0;  // int (x^2 + y^2) dA about the centroid
};
AreaMoments area_moments(const BodyShape& shape);

// Smallest extent of the shape (diameter; for polygons the smallest width
// over the edge normals), m.
double smallest_extent(const BodyShape& shape);

// Axis-aligned bounds in the body frame, m.
void body_bounds(const BodyShape& shape, Vec2d& min, Vec2d& max);

// Signed distance from a body-frame point to the outline: < 0 inside, m.
double signed_distance(const BodyShape& shape, Vec2d point);

// Length of the outline, m (per metre of width: a perimeter).
double outline_length(const BodyShape& shape);

// Arc length (m), along the outline counter-clockwise from its start, of the
// outline point nearest `point` (body frame). The start: a polygon's first
// vertex (a wedge's keel apex, a box's lower left corner; a polygon given
// clockwise is reversed, so its last point), a circle's lowest point (0, -R).
double arc_length_at(const BodyShape& shape, Vec2d point);

// Boundary particles, body frame: `layers` contours at (k + 1/2) spacing
// inside the outline (so the fluid, kept half a spacing outside, meets the
// true surface), each sampled at about `spacing` along its length, vertices
// included. Inner contours stop where the offset shape vanishes.
std::vector<Vec2d> sample_body_particles(const BodyShape& shape, double spacing, int layers);

}  // namespace flotsam
