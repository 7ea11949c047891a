#include "session/scene_editor.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "bodies/body_shape.hpp"
#include "scene/case_file.hpp"
#include "sim/compile_waves.hpp"
#include "sim/sampling.hpp"

namespace flotsam::session {

const char* object_kind_name(ObjectKind k) {
  switch (k) {
    case ObjectKind::body: return "body";
    case ObjectKind::paddle: return "paddle";
    case ObjectKind::mooring: return "mooring";
    case ObjectKind::gauge: return "gauge";
    case ObjectKind::probe: return "probe";
    case ObjectKind::damping_zone: return "damping zone";
    case ObjectKind::water: return "water";
    case ObjectKind::tank: return "tank";
    case ObjectKind::still_water: return "still water";
  }
  return "?";
}

namespace {

const char* shape_base_name(ShapeType t) {
  switch (t) {
    case ShapeType::cylinder: return "cylinder";
    case ShapeType::box: return "box";
    case ShapeType::wedge: return "wedge";
    case ShapeType::polygon: return "polygon";
    case ShapeType::sphere: return "sphere";
    case ShapeType::mesh: return "mesh";
  }
  return "body";
}

// A world point in the body's frame
Vec2d to_body(const BodySpec& b, Vec2d world) {
  return rotate({world[0] - b.position[0], world[1] - b.position[1]},
                -b.angle_deg * std::numbers::pi / 180.0);
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// Layers of wall particles (compile: about 2h / dx for the default
// smoothing): tank walls, body shells, and a paddle's wall behind its face
// (x - layers dx .. x)
constexpr double kWallLayers = 3.0;

}  // namespace

SceneEditor::SceneEditor(Scene scene) : scene_(std::move(scene)) {}

Scene& SceneEditor::edit() {
  changed();
  return scene_;
}

void SceneEditor::changed() {
  dirty_ = true;
  ++revision_;
}

std::string SceneEditor::unique_name(const std::string& base) const {
  auto taken = [&](const std::string& n) {
    return std::any_of(scene_.bodies.begin(), scene_.bodies.end(), [&](const BodySpec& b) { return b.name == n; }) ||
           std::any_of(scene_.gauges.begin(), scene_.gauges.end(), [&](const GaugeSpec& g) { return g.name == n; }) ||
           std::any_of(scene_.probes.begin(), scene_.probes.end(), [&](const ProbeSpec& p) { return p.name == n; });
  };
  if (!taken(base)) return base;
  for (int k = 2;; ++k) {
    const std::string n = base + "-" + std::to_string(k);
    if (!taken(n)) return n;
  }
}

std::size_t SceneEditor::add_body(ShapeType type, Vec2d position) {
  BodySpec b;
  b.name = unique_name(shape_base_name(type));
  b.shape.type = type;
  // A size in proportion to the tank (a fifth of its smaller side), and at
  // least 6 spacings so that it compiles. Only the keys of this shape are
  // set: the others keep their defaults (as a loaded case has them).
  const double side = std::min(scene_.tank.size[0], scene_.tank.size[1]);
  const double d = std::max(0.2 * side, 6.0 * scene_.fluid.spacing);
  switch (type) {
    case ShapeType::cylinder: b.shape.diameter = d; break;
    case ShapeType::box: b.shape.size = {d, 0.6 * d}; break;
    case ShapeType::wedge:
      b.shape.breadth = d;
      b.shape.deadrise_deg = 30.0;
      b.shape.height = 0.6 * d;
      break;
    case ShapeType::polygon: b.shape.points = {{-0.5 * d, -0.3 * d}, {0.5 * d, -0.3 * d}, {0.0, 0.4 * d}}; break;
    case ShapeType::sphere: b.shape.diameter = d; break;  // 3D shapes: the 2D editor does not offer them
    case ShapeType::mesh: break;
  }
  b.position = xyz(position);
  b.density = 500.0;
  scene_.bodies.push_back(std::move(b));
  selection_ = Selection{ObjectKind::body, scene_.bodies.size() - 1};
  changed();
  return scene_.bodies.size() - 1;
}

std::size_t SceneEditor::add_paddle(double x, PaddleType type) {
  PaddleSpec p;
  p.type = type;
  p.x = x;
  p.wave_height = 0.1;  // m, s: replaced from the depth below where there is water
  p.period = 2.0;
  const double depth = scene_.tank.water_depth;
  if (depth > 0.0) {
    // Linear dispersion, omega^2 = g k tanh(k h) (Dean & Dalrymple 1991, eq. 3.30), at k h = pi/2
    const double g = std::max(1e-6, std::hypot(scene_.fluid.gravity[0], scene_.fluid.gravity[1]));
    const double k = 0.5 * std::numbers::pi / depth;
    p.period = 2.0 * std::numbers::pi / std::sqrt(g * k * std::tanh(k * depth));
    p.wave_height = 0.1 * depth;
  }
  scene_.paddles.push_back(p);
  selection_ = Selection{ObjectKind::paddle, scene_.paddles.size() - 1};
  changed();
  return scene_.paddles.size() - 1;
}

std::size_t SceneEditor::add_mooring(std::size_t body, Vec2d anchor) {
  const BodySpec& b = scene_.bodies.at(body);
  MooringSpec m;
  m.body = b.name;
  m.anchor = xyz(anchor);
  // Attached where the outline comes nearest the anchor (body frame)
  const std::vector<Vec2d> outline = body_outline(b);
  double best = INFINITY, xmin = INFINITY, xmax = -INFINITY;
  Vec2d at = xy(b.position);
  for (const Vec2d& p : outline) {
    const double d = std::hypot(p[0] - anchor[0], p[1] - anchor[1]);
    if (d < best) {
      best = d;
      at = p;
    }
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
  }
  m.attachment = xyz(to_body(b, at));
  // The waterline stiffness rho g B of a body of width B (per metre)
  const double g = std::hypot(scene_.fluid.gravity[0], scene_.fluid.gravity[1]);
  const double width = outline.empty() ? 6.0 * scene_.fluid.spacing : xmax - xmin;
  m.stiffness = scene_.fluid.density * g * width;
  scene_.moorings.push_back(std::move(m));
  selection_ = Selection{ObjectKind::mooring, scene_.moorings.size() - 1};
  changed();
  return scene_.moorings.size() - 1;
}

std::size_t SceneEditor::add_gauge(double x) {
  GaugeSpec g;
  g.name = unique_name("gauge");
  g.x = x;
  scene_.gauges.push_back(std::move(g));
  selection_ = Selection{ObjectKind::gauge, scene_.gauges.size() - 1};
  changed();
  return scene_.gauges.size() - 1;
}

std::size_t SceneEditor::add_probe(Vec2d position) {
  ProbeSpec p;
  p.name = unique_name("probe");
  p.position = xyz(position);
  scene_.probes.push_back(std::move(p));
  selection_ = Selection{ObjectKind::probe, scene_.probes.size() - 1};
  changed();
  return scene_.probes.size() - 1;
}

std::size_t SceneEditor::add_damping_zone(double x) {
  const double w = scene_.tank.size[0];
  DampingZoneSpec z;
  z.x = {std::clamp(x, 0.0, w), w};
  if (z.x[1] - z.x[0] < 0.2 * w) z.x[0] = 0.8 * w;
  scene_.damping_zones.push_back(z);
  selection_ = Selection{ObjectKind::damping_zone, scene_.damping_zones.size() - 1};
  changed();
  return scene_.damping_zones.size() - 1;
}

std::size_t SceneEditor::add_water_block(Vec2d centre) {
  const Vec2d tank = xy(scene_.tank.size);
  const Vec2d half{0.1 * tank[0], 0.2 * tank[1]};
  WaterBlock b;
  for (int d = 0; d < 2; ++d) {
    const double c = std::clamp(centre[d], half[d], tank[d] - half[d]);
    b.min[d] = c - half[d];
    b.max[d] = c + half[d];
  }
  scene_.water.push_back(b);
  selection_ = Selection{ObjectKind::water, scene_.water.size() - 1};
  changed();
  return scene_.water.size() - 1;
}

void SceneEditor::resize_tank(Vec2d size) {
  const double least = 4.0 * std::max(scene_.fluid.spacing, 0.0);
  for (int d = 0; d < 2; ++d) scene_.tank.size[d] = std::max(size[d], least);
  scene_.tank.water_depth = std::min(scene_.tank.water_depth, scene_.tank.size[1]);
  changed();
}

void SceneEditor::set_water_depth(double depth) {
  scene_.tank.water_depth = std::clamp(depth, 0.0, scene_.tank.size[1]);
  changed();
}

Vec2d SceneEditor::tank_handle() const { return xy(scene_.tank.size); }
Vec2d SceneEditor::water_handle() const { return {scene_.tank.size[0], scene_.tank.water_depth}; }

double SceneEditor::sampled_water_depth() const {
  if (!(scene_.fluid.spacing > 0.0)) return 0.0;
  return still_water_depth(scene_, water_lattice(scene_));
}

std::optional<Selection> SceneEditor::pick(Vec2d world, double tolerance) const {
  // Small marks first: mooring anchors and probes lie on top of the rest
  for (std::size_t i = scene_.moorings.size(); i-- > 0;) {
    const Vec3d& a = scene_.moorings[i].anchor;
    if (std::hypot(world[0] - a[0], world[1] - a[1]) <= tolerance) return Selection{ObjectKind::mooring, i};
  }
  for (std::size_t i = scene_.probes.size(); i-- > 0;) {
    const Vec3d& p = scene_.probes[i].position;
    if (std::hypot(world[0] - p[0], world[1] - p[1]) <= tolerance) return Selection{ObjectKind::probe, i};
  }
  const auto near = [&](Vec2d p) { return std::hypot(world[0] - p[0], world[1] - p[1]) <= tolerance; };
  if (near(tank_handle())) return Selection{ObjectKind::tank, 0};
  if (near(water_handle())) return Selection{ObjectKind::still_water, 0};
  for (std::size_t i = scene_.bodies.size(); i-- > 0;) {
    const BodySpec& b = scene_.bodies[i];
    try {
      const BodyShape shape = make_body_shape(b.shape);
      if (signed_distance(shape, to_body(b, world)) <= tolerance) return Selection{ObjectKind::body, i};
    } catch (const std::exception&) {
      // an impossible shape cannot be picked by its outline; by its position it can
      if (std::hypot(world[0] - b.position[0], world[1] - b.position[1]) <= tolerance)
        return Selection{ObjectKind::body, i};
    }
  }
  const double thickness = kWallLayers * scene_.fluid.spacing;
  if (world[1] >= -tolerance && world[1] <= scene_.tank.size[1] + tolerance) {
    for (std::size_t i = scene_.paddles.size(); i-- > 0;) {
      const double x = scene_.paddles[i].x;
      if (world[0] >= x - thickness - tolerance && world[0] <= x + tolerance) return Selection{ObjectKind::paddle, i};
    }
  }
  for (std::size_t i = scene_.gauges.size(); i-- > 0;)
    if (std::abs(world[0] - scene_.gauges[i].x) <= tolerance) return Selection{ObjectKind::gauge, i};
  for (std::size_t i = scene_.water.size(); i-- > 0;) {
    const WaterBlock& b = scene_.water[i];
    if (world[0] >= b.min[0] - tolerance && world[0] <= b.max[0] + tolerance && world[1] >= b.min[1] - tolerance &&
        world[1] <= b.max[1] + tolerance)
      return Selection{ObjectKind::water, i};
  }
  if (world[1] >= -tolerance && world[1] <= scene_.tank.size[1] + tolerance) {
    for (std::size_t i = scene_.damping_zones.size(); i-- > 0;) {
      const Vec2d& x = scene_.damping_zones[i].x;
      if (world[0] >= std::min(x[0], x[1]) - tolerance && world[0] <= std::max(x[0], x[1]) + tolerance)
        return Selection{ObjectKind::damping_zone, i};
    }
  }
  return std::nullopt;
}

void SceneEditor::select(std::optional<Selection> s) {
  if (s) {
    if (s->index >= count(s->kind)) s.reset();
  }
  selection_ = s;
}

std::size_t SceneEditor::count(ObjectKind k) const {
  switch (k) {
    case ObjectKind::body: return scene_.bodies.size();
    case ObjectKind::paddle: return scene_.paddles.size();
    case ObjectKind::mooring: return scene_.moorings.size();
    case ObjectKind::gauge: return scene_.gauges.size();
    case ObjectKind::probe: return scene_.probes.size();
    case ObjectKind::damping_zone: return scene_.damping_zones.size();
    case ObjectKind::water: return scene_.water.size();
    case ObjectKind::tank:
    case ObjectKind::still_water: return 1;
  }
  return 0;
}

BodySpec* SceneEditor::selected_body() {
  if (!selection_ || selection_->kind != ObjectKind::body || selection_->index >= scene_.bodies.size())
    return nullptr;
  return &scene_.bodies[selection_->index];
}

bool SceneEditor::move_selected(Vec2d delta) {
  if (!selection_) return false;
  switch (selection_->kind) {
    case ObjectKind::body: {
      BodySpec& b = scene_.bodies.at(selection_->index);
      b.position = {b.position[0] + delta[0], b.position[1] + delta[1], b.position[2]};
      break;
    }
    case ObjectKind::paddle: scene_.paddles.at(selection_->index).x += delta[0]; break;
    case ObjectKind::mooring: {
      Vec3d& a = scene_.moorings.at(selection_->index).anchor;
      a = {a[0] + delta[0], a[1] + delta[1], a[2]};
      break;
    }
    case ObjectKind::gauge: scene_.gauges.at(selection_->index).x += delta[0]; break;
    case ObjectKind::probe: {
      Vec3d& p = scene_.probes.at(selection_->index).position;
      p = {p[0] + delta[0], p[1] + delta[1], p[2]};
      break;
    }
    case ObjectKind::damping_zone: {
      Vec2d& x = scene_.damping_zones.at(selection_->index).x;
      x = {x[0] + delta[0], x[1] + delta[0]};
      break;
    }
    case ObjectKind::water: {
      WaterBlock& b = scene_.water.at(selection_->index);
      for (int d = 0; d < 2; ++d) {
        b.min[d] += delta[d];
        b.max[d] += delta[d];
      }
      break;
    }
    case ObjectKind::tank:
      resize_tank({scene_.tank.size[0] + delta[0], scene_.tank.size[1] + delta[1]});
      return true;
    case ObjectKind::still_water:
      set_water_depth(scene_.tank.water_depth + delta[1]);
      return true;
  }
  changed();
  return true;
}

bool SceneEditor::rotate_selected(double degrees) {
  BodySpec* b = selected_body();
  if (!b) return false;
  b->angle_deg = std::remainder(b->angle_deg + degrees, 360.0);
  changed();
  return true;
}

bool SceneEditor::rotate_selected_by_drag(Vec2d from, Vec2d to) {
  const BodySpec* b = selected_body();
  if (!b) return false;
  const Vec2d c = xy(b->position);
  const double a0 = std::atan2(from[1] - c[1], from[0] - c[0]);
  const double a1 = std::atan2(to[1] - c[1], to[0] - c[0]);
  if (!std::isfinite(a0) || !std::isfinite(a1)) return false;
  return rotate_selected(degrees(std::remainder(a1 - a0, 2.0 * std::numbers::pi)));
}

std::optional<Vec2d> SceneEditor::rotation_handle() const {
  if (!selection_ || selection_->kind != ObjectKind::body || selection_->index >= scene_.bodies.size())
    return std::nullopt;
  const BodySpec& b = scene_.bodies[selection_->index];
  double reach = 0.0;
  for (const Vec2d& p : body_outline(b)) reach = std::max(reach, std::hypot(p[0] - b.position[0], p[1] - b.position[1]));
  if (!(reach > 0.0)) return std::nullopt;
  const Vec2d up = rotate({0.0, 1.25 * reach}, b.angle_deg * std::numbers::pi / 180.0);
  return Vec2d{b.position[0] + up[0], b.position[1] + up[1]};
}

bool SceneEditor::delete_selected() {
  if (!selection_) return false;
  const std::size_t i = selection_->index;
  switch (selection_->kind) {
    case ObjectKind::body: {
      const std::string name = scene_.bodies.at(i).name;
      scene_.bodies.erase(scene_.bodies.begin() + static_cast<std::ptrdiff_t>(i));
      std::erase_if(scene_.moorings, [&](const MooringSpec& m) { return m.body == name; });
      std::erase_if(scene_.ptos, [&](const PtoSpec& p) { return p.body == name; });  // its PTO goes with it
      std::erase_if(scene_.hinges, [&](const HingeSpec& h) { return h.body == name; });  // and its hinge
      break;
    }
    case ObjectKind::paddle: scene_.paddles.erase(scene_.paddles.begin() + static_cast<std::ptrdiff_t>(i)); break;
    case ObjectKind::mooring: scene_.moorings.erase(scene_.moorings.begin() + static_cast<std::ptrdiff_t>(i)); break;
    case ObjectKind::gauge: scene_.gauges.erase(scene_.gauges.begin() + static_cast<std::ptrdiff_t>(i)); break;
    case ObjectKind::probe: scene_.probes.erase(scene_.probes.begin() + static_cast<std::ptrdiff_t>(i)); break;
    case ObjectKind::damping_zone:
      scene_.damping_zones.erase(scene_.damping_zones.begin() + static_cast<std::ptrdiff_t>(i));
      break;
    case ObjectKind::water: scene_.water.erase(scene_.water.begin() + static_cast<std::ptrdiff_t>(i)); break;
    case ObjectKind::tank:
    case ObjectKind::still_water: return false;  // always there
  }
  selection_.reset();
  changed();
  return true;
}

std::string SceneEditor::problems() const {
  try {
    (void)load_case_string(save_case(scene_), scene_.source_path.empty() ? "scene" : scene_.source_path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

SceneEditor::ParticleEstimate SceneEditor::estimate_particles() const {
  ParticleEstimate e;
  const double dx = scene_.fluid.spacing;
  if (!(dx > 0.0)) return e;
  const double w = scene_.tank.size[0], h = scene_.tank.size[1];
  double water = w * std::min(scene_.tank.water_depth, h);
  for (const WaterBlock& b : scene_.water)
    water += std::max(0.0, b.max[0] - b.min[0]) * std::max(0.0, b.max[1] - b.min[1]);
  double solid = 0.0, perimeter = 0.0;
  for (const BodySpec& b : scene_.bodies) {
    try {
      const BodyShape shape = make_body_shape(b.shape);
      solid += area_moments(shape).area;
      const std::vector<Vec2d> o = body_outline(b);
      for (std::size_t k = 0; k < o.size(); ++k) {
        const Vec2d& p = o[k];
        const Vec2d& q = o[(k + 1) % o.size()];
        perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
      }
    } catch (const std::exception&) {
    }
  }
  const double layers = kWallLayers;
  // A paddle is a solid wall `layers` columns thick up to the top of the
  // tank (compile_bodies: solid_paddle_particles), with no water behind it
  double paddle_wall = 0.0, behind = 0.0;
  for (const PaddleSpec& p : scene_.paddles) {
    paddle_wall += layers * h / dx;
    behind = std::max(behind, std::clamp(p.x, 0.0, w) * std::min(scene_.tank.water_depth, h));
  }
  e.fluid = static_cast<std::size_t>(std::max(0.0, water - solid - behind) / (dx * dx));
  e.wall = static_cast<std::size_t>(layers * (w + 2.0 * h) / dx);
  e.body = static_cast<std::size_t>(layers * perimeter / dx + paddle_wall);
  return e;
}

void SceneEditor::save(const std::filesystem::path& path) {
  const std::string text = save_case(scene_);
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
  scene_.source_path = path.string();
  dirty_ = false;
}

SceneEditor SceneEditor::load(const std::filesystem::path& path) {
  return SceneEditor(load_case_file(path.string()));
}

std::vector<Vec2d> body_outline(const BodySpec& body) {
  std::vector<Vec2d> local;
  try {
    const BodyShape shape = make_body_shape(body.shape);
    if (shape.circle) {
      constexpr int kPoints = 48;
      for (int k = 0; k < kPoints; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kPoints;
        local.push_back({shape.radius * std::cos(a), shape.radius * std::sin(a)});
      }
    } else {
      local = shape.polygon;
    }
  } catch (const std::exception&) {
    return {};
  }
  const double rad = body.angle_deg * std::numbers::pi / 180.0;
  for (Vec2d& p : local) {
    const Vec2d r = rotate(p, rad);
    p = {body.position[0] + r[0], body.position[1] + r[1]};
  }
  return local;
}

}  // namespace flotsam::session
