// SceneEditor's 3D placing and moving (z up, the floor at z = 0): bodies,
// moorings, gauges and probes with three coordinates.
#include <algorithm>
#include <cmath>

#include "session/scene_editor.hpp"

namespace flotsam::session {

Vec3d body_half_extents(const ShapeSpec& s) {
  switch (s.type) {
    case ShapeType::box: return {0.5 * s.size[0], 0.5 * s.size[1], 0.5 * s.size[2]};
    case ShapeType::sphere: return {0.5 * s.diameter, 0.5 * s.diameter, 0.5 * s.diameter};
    case ShapeType::cylinder: {
      const double r = 0.5 * s.diameter, l = 0.5 * s.length;
      return {std::abs(s.axis[0]) > 0.5 ? l : r, std::abs(s.axis[1]) > 0.5 ? l : r, std::abs(s.axis[2]) > 0.5 ? l : r};
    }
    case ShapeType::wedge: return {0.5 * s.breadth, 0.5 * s.length, 0.5 * s.height};
    case ShapeType::polygon:
    case ShapeType::mesh: break;
  }
  return {0.0, 0.0, 0.0};
}

std::size_t SceneEditor::add_body_at(ShapeType type, Vec3d position) {
  // The 2D add names, selects and sets the density; the 3D sizes replace its own
  const std::size_t i = add_body(type, xy(position));
  BodySpec& b = scene_.bodies[i];
  const Vec3d& t = scene_.tank.size;
  const double d = std::max(0.2 * std::min({t[0], t[1], t[2]}), 6.0 * scene_.fluid.spacing);
  switch (type) {
    case ShapeType::box: b.shape.size = {d, d, 0.6 * d}; break;
    case ShapeType::sphere:
    case ShapeType::cylinder:
      b.shape.diameter = d;
      b.shape.length = d;
      break;
    case ShapeType::wedge:
      b.shape.breadth = d;
      b.shape.height = 0.6 * d;
      b.shape.length = d;
      break;
    case ShapeType::polygon:
    case ShapeType::mesh: break;
  }
  // Moved inside the tank where it reaches out (where it fits at all)
  const Vec3d h = body_half_extents(b.shape);
  const double lift = type == ShapeType::wedge ? h[2] : 0.0;  // a wedge's position is its keel apex
  for (std::size_t k = 0; k < 3; ++k) {
    const double lo = h[k] - (k == 2 ? lift : 0.0), hi = t[k] - h[k] - (k == 2 ? lift : 0.0);
    position[k] = lo <= hi ? std::clamp(position[k], lo, hi) : position[k];
  }
  b.position = position;
  return i;
}

std::size_t SceneEditor::add_mooring_at(std::size_t body, Vec3d anchor) {
  const BodySpec& b = scene_.bodies.at(body);
  MooringSpec m;
  m.body = b.name;
  m.anchor = anchor;
  // The anchor in the body's frame (before its orientation turns it), the
  // nearest point of the body's box (a sphere: of its surface) to it
  const Vec3d h = body_half_extents(b.shape);
  Vec3d a{anchor[0] - b.position[0], anchor[1] - b.position[1], anchor[2] - b.position[2]};
  if (b.shape.type == ShapeType::wedge) a[2] -= h[2];  // a wedge's position is its keel apex
  if (b.shape.type == ShapeType::sphere) {
    const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    m.attachment = n > 0.0 ? Vec3d{h[0] * a[0] / n, h[0] * a[1] / n, h[0] * a[2] / n} : Vec3d{0.0, 0.0, -h[0]};
  } else {
    for (std::size_t k = 0; k < 3; ++k) m.attachment[k] = std::clamp(a[k], -h[k], h[k]);
  }
  if (b.shape.type == ShapeType::wedge) m.attachment[2] += h[2];
  // Waterplane stiffness rho g A (A: the box's horizontal section)
  const double g = std::hypot(scene_.fluid.gravity[0], scene_.fluid.gravity[1], scene_.fluid.gravity[2]);
  const double area = std::max(4.0 * h[0] * h[1], 36.0 * scene_.fluid.spacing * scene_.fluid.spacing);
  m.stiffness = scene_.fluid.density * g * area;
  scene_.moorings.push_back(std::move(m));
  selection_ = Selection{ObjectKind::mooring, scene_.moorings.size() - 1};
  changed();
  return scene_.moorings.size() - 1;
}

std::size_t SceneEditor::add_gauge_at(double x, double y) {
  const std::size_t i = add_gauge(x);
  scene_.gauges[i].y = y;
  return i;
}

std::size_t SceneEditor::add_probe_at(Vec3d position) {
  const std::size_t i = add_probe(xy(position));
  scene_.probes[i].position = position;
  return i;
}

std::optional<Vec3d> SceneEditor::selected_point() const {
  if (!selection_) return std::nullopt;
  const std::size_t i = selection_->index;
  switch (selection_->kind) {
    case ObjectKind::body: return scene_.bodies.at(i).position;
    case ObjectKind::mooring: return scene_.moorings.at(i).anchor;
    case ObjectKind::probe: return scene_.probes.at(i).position;
    case ObjectKind::gauge: return Vec3d{scene_.gauges.at(i).x, scene_.gauges.at(i).y, 0.0};
    default: return std::nullopt;
  }
}

bool SceneEditor::move_selected_by(Vec3d delta) {
  if (!selected_point()) return false;
  const std::size_t i = selection_->index;
  const auto add = [&](Vec3d& p) {
    for (std::size_t k = 0; k < 3; ++k) p[k] += delta[k];
  };
  switch (selection_->kind) {
    case ObjectKind::body: add(scene_.bodies.at(i).position); break;
    case ObjectKind::mooring: add(scene_.moorings.at(i).anchor); break;
    case ObjectKind::probe: add(scene_.probes.at(i).position); break;
    case ObjectKind::gauge:
      scene_.gauges.at(i).x += delta[0];
      scene_.gauges.at(i).y += delta[1];
      break;
    default: return false;
  }
  changed();
  return true;
}

}  // namespace flotsam::session
