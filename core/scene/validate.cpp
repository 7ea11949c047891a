// Cross-field validation: tank and water, resolution, bodies, moorings,
// paddles, damping zones, beach, gauges and probes, and that the case has
// what its [reference] measure needs. In 2D or 3D: the last axis is up.
#include "scene/validate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>
#include <vector>

#include "scene/nearest_key.hpp"
#include "scene/tank_wall.hpp"
#include "scene/text_format.hpp"

namespace flotsam {
namespace {

constexpr double min_spacings_per_side = 4.0;

std::string fmt(double v) { return format_number(v); }
// Appends rather than "[" + ...: GCC 12 -O3 gives a false -Wrestrict on that.
std::string fmt(const Vec2d& v) {
  std::string out = "[";
  out += fmt(v[0]);
  out += ", ";
  out += fmt(v[1]);
  out += ']';
  return out;
}

// 4 significant digits, for derived quantities in messages.
std::string approx(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.4g", v);
  return buf.data();
}

// A vector with the case's number of components: "[1, 2]" or "[1, 2, 3]".
std::string fmt(const Vec3d& v, std::size_t dimension) {
  std::string out = "[";
  for (std::size_t d = 0; d < dimension; ++d) {
    if (d > 0) out += ", ";
    out += fmt(v[d]);
  }
  out += ']';
  return out;
}

// An axis-aligned box [lo, hi] in the case's dimension.
struct Box {
  Vec3d lo{0.0, 0.0, 0.0};
  Vec3d hi{0.0, 0.0, 0.0};
  std::size_t dimension = 2;
  std::string str() const {
    std::string out;
    for (std::size_t d = 0; d < dimension; ++d) {
      if (d > 0) out += " x ";
      out += fmt(Vec2d{lo[d], hi[d]});
    }
    return out;
  }
};

// A body's rotation in 3D from orientation = [roll, pitch, yaw] (deg):
// R = Rz(yaw) Ry(pitch) Rx(roll), applied to body-frame points.
struct Rotation3 {
  std::array<Vec3d, 3> m{};
  explicit Rotation3(const Vec3d& deg) {
    const double k = std::numbers::pi / 180.0;
    const double cr = std::cos(deg[0] * k), sr = std::sin(deg[0] * k);
    const double cp = std::cos(deg[1] * k), sp = std::sin(deg[1] * k);
    const double cy = std::cos(deg[2] * k), sy = std::sin(deg[2] * k);
    m = {Vec3d{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
         Vec3d{sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr}, Vec3d{-sp, cp * sr, cp * cr}};
  }
  Vec3d operator()(const Vec3d& p) const {
    Vec3d out{};
    for (std::size_t i = 0; i < 3; ++i) out[i] = m[i][0] * p[0] + m[i][1] * p[1] + m[i][2] * p[2];
    return out;
  }
};

struct Checker {
  const Scene& s;
  const LoadContext& ctx;
  std::size_t dim = s.dimension() == 3 ? 3 : 2;
  std::size_t up = dim - 1;  // the vertical axis: y in 2D, z in 3D
  Box tank{{0.0, 0.0, 0.0}, s.tank.size, dim};
  double eps = 1e-9 * *std::max_element(s.tank.size.begin(), s.tank.size.begin() + static_cast<std::ptrdiff_t>(dim));

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    ctx.fail(ctx.find(key), key, message);
  }
  std::string fmt(const Vec3d& v) const { return flotsam::fmt(v, dim); }
  static std::string fmt(double v) { return flotsam::fmt(v); }
  static std::string fmt(const Vec2d& v) { return flotsam::fmt(v); }
  bool inside(const Vec3d& p) const {
    for (std::size_t d = 0; d < dim; ++d) {
      if (p[d] < -eps || p[d] > tank.hi[d] + eps) return false;
    }
    return true;
  }
  bool inside(const Box& b) const { return inside(b.lo) && inside(b.hi); }
  bool inside_x(double x) const { return x >= -eps && x <= tank.hi[0] + eps; }
  double height() const { return s.tank.size[up]; }

  // Depth, resolution and the water blocks.
  void tank_and_water() const {
    const double height = s.tank.size[up];
    if (s.tank.water_depth > height) {
      fail("tank.water_depth", "water deeper than the tank: water_depth " +
                                   fmt(s.tank.water_depth) + " > tank height " + fmt(height));
    }
    constexpr std::array<std::string_view, 2> sides_2d{"width ", "height "};
    constexpr std::array<std::string_view, 3> sides_3d{"length ", "breadth ", "height "};
    for (std::size_t d = 0; d < dim; ++d) {
      const double n = s.tank.size[d] / s.fluid.spacing;
      if (n < min_spacings_per_side) {
        fail("fluid.spacing", "spacing " + fmt(s.fluid.spacing) + " is too coarse for the tank: " +
                                  std::string(dim == 3 ? sides_3d[d] : sides_2d[d]) + fmt(s.tank.size[d]) +
                                  " m is only " + approx(n) + " spacings (need at least 4)");
      }
    }
    for (std::size_t i = 0; i < s.water.size(); ++i) {
      const WaterBlock& w = s.water[i];
      const std::string path = element_path("water", i, "");
      bool ordered = true;
      for (std::size_t d = 0; d < dim; ++d) ordered = ordered && w.min[d] < w.max[d];
      if (!ordered) {
        fail(path + ".max", std::string("max must be greater than min in ") +
                                (dim == 3 ? "x, y and z" : "x and in y") + ": min " + fmt(w.min) +
                                ", max " + fmt(w.max));
      }
      if (!inside(w.min)) fail(path + ".min", "min " + fmt(w.min) + " is outside the tank " + tank.str());
      if (!inside(w.max)) fail(path + ".max", "max " + fmt(w.max) + " is outside the tank " + tank.str());
    }
    if (s.tank.water_depth <= 0.0 && s.water.empty()) {
      fail("tank.water_depth", "no water: set tank.water_depth > 0 or add a [[water]] block");
    }
  }

  // World bounding box of a 2D body at its initial position and angle.
  static Box bounds_2d(const BodySpec& b) {
    const ShapeSpec& sh = b.shape;
    std::vector<Vec2d> corners;
    switch (sh.type) {
      case ShapeType::cylinder: {
        const double r = 0.5 * sh.diameter;
        return {{b.position[0] - r, b.position[1] - r, 0.0}, {b.position[0] + r, b.position[1] + r, 0.0}, 2};
      }
      case ShapeType::box: {
        const double hx = 0.5 * sh.size[0], hy = 0.5 * sh.size[1];
        corners = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
        break;
      }
      case ShapeType::wedge: {
        const double half = 0.5 * sh.breadth;
        const double v = std::min(sh.height, half * std::tan(sh.deadrise_deg * std::numbers::pi / 180.0));
        corners = {{0.0, 0.0}, {half, v}, {half, sh.height}, {-half, sh.height}, {-half, v}};
        break;
      }
      case ShapeType::polygon: corners = sh.points; break;
      case ShapeType::sphere:  // 3D only (the loader refuses them in 2D)
      case ShapeType::mesh: corners = {{0.0, 0.0}}; break;
    }
    const double a = b.angle_deg * std::numbers::pi / 180.0;
    const double c = std::cos(a), sn = std::sin(a);
    constexpr double inf = std::numeric_limits<double>::infinity();
    Box box{{inf, inf, 0.0}, {-inf, -inf, 0.0}, 2};
    for (const Vec2d& p : corners) {
      const Vec2d w{b.position[0] + c * p[0] - sn * p[1], b.position[1] + sn * p[0] + c * p[1]};
      for (std::size_t d = 0; d < 2; ++d) {
        box.lo[d] = std::min(box.lo[d], w[d]);
        box.hi[d] = std::max(box.hi[d], w[d]);
      }
    }
    return box;
  }

  // World bounding box of a 3D body at its initial position and orientation.
  // A mesh's extent is not known before its file is read: its position only.
  static Box bounds_3d(const BodySpec& b) {
    const ShapeSpec& sh = b.shape;
    const Rotation3 rotate(b.orientation);
    Box box{b.position, b.position, 3};
    const auto extend = [&](const Vec3d& offset) {
      for (std::size_t d = 0; d < 3; ++d) {
        box.lo[d] = std::min(box.lo[d], b.position[d] + offset[d]);
        box.hi[d] = std::max(box.hi[d], b.position[d] + offset[d]);
      }
    };
    const auto extend_corners = [&](const Vec3d& lo, const Vec3d& hi) {
      for (unsigned c = 0; c < 8; ++c) {
        extend(rotate({(c & 1u) ? hi[0] : lo[0], (c & 2u) ? hi[1] : lo[1], (c & 4u) ? hi[2] : lo[2]}));
      }
    };
    switch (sh.type) {
      case ShapeType::sphere: {
        const double r = 0.5 * sh.diameter;
        extend({-r, -r, -r});
        extend({r, r, r});
        break;
      }
      case ShapeType::box:
        extend_corners({-0.5 * sh.size[0], -0.5 * sh.size[1], -0.5 * sh.size[2]},
                       {0.5 * sh.size[0], 0.5 * sh.size[1], 0.5 * sh.size[2]});
        break;
      case ShapeType::cylinder: {
        // The exact box of a cylinder along unit axis a: |a_i| l/2 + r sqrt(1 - a_i^2)
        const double n = std::hypot(sh.axis[0], sh.axis[1], sh.axis[2]);
        const Vec3d a = rotate({sh.axis[0] / n, sh.axis[1] / n, sh.axis[2] / n});
        const double r = 0.5 * sh.diameter;
        Vec3d e{};
        for (std::size_t d = 0; d < 3; ++d) {
          e[d] = std::abs(a[d]) * 0.5 * sh.length + r * std::sqrt(std::max(0.0, 1.0 - a[d] * a[d]));
        }
        extend({-e[0], -e[1], -e[2]});
        extend(e);
        break;
      }
      case ShapeType::wedge:  // the 2D section in x-z, extruded along y
        extend_corners({-0.5 * sh.breadth, -0.5 * sh.length, 0.0}, {0.5 * sh.breadth, 0.5 * sh.length, sh.height});
        break;
      case ShapeType::polygon:  // 2D only (the loader refuses them in 3D)
      case ShapeType::mesh: break;
    }
    return box;
  }

  Box bounds(const BodySpec& b) const { return dim == 3 ? bounds_3d(b) : bounds_2d(b); }

  static double polygon_area(const std::vector<Vec2d>& p) {
    double twice = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2d& a = p[i];
      const Vec2d& b = p[(i + 1) % p.size()];
      twice += a[0] * b[1] - b[0] * a[1];
    }
    return 0.5 * std::abs(twice);
  }

  // Names, density xor mass, polygon sanity, inside the tank.
  void bodies() const {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
      const BodySpec& b = s.bodies[i];
      const std::string path = element_path("body", i, b.name);
      if (b.name.empty()) fail(path + ".name", "a body needs a non-empty name");
      if (!seen.insert(b.name).second) {
        fail(path + ".name", "two bodies are named '" + b.name + "'; body names must be unique");
      }
      // outline_<name>.csv: the name becomes part of a file name
      if (b.outline_pressure && b.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789-_.") != std::string::npos) {
        fail(path + ".outline_pressure", "the outline's pressure is written to outline_<name>.csv: body '" +
                                             b.name + "' needs a name of letters, digits, '-', '_' and '.' only");
      }
      if (b.density && b.mass) fail(path + ".mass", "give density or mass, not both");
      if (!b.density && !b.mass) fail(path, "give the body's density or its mass (exactly one)");
      if (dim == 3 && b.shape.type == ShapeType::cylinder &&
          !(std::hypot(b.shape.axis[0], b.shape.axis[1], b.shape.axis[2]) > 0.0)) {
        fail(path + ".shape.axis", "a cylinder's axis must not be zero, got " + fmt(b.shape.axis));
      }
      if (b.shape.type == ShapeType::polygon) {
        if (b.shape.points.size() < 3) {
          fail(path + ".shape.points", "a polygon needs at least 3 points, got " +
                                           std::to_string(b.shape.points.size()));
        }
        if (polygon_area(b.shape.points) <= 0.0) fail(path + ".shape.points", "the polygon has no area");
      }
      // A wedge's sides rise from the keel to the knuckles (+-breadth/2, breadth/2 tan(deadrise)):
      // it cannot be lower than them (core/bodies/body_shape.cpp refuses it too, without a position)
      if (b.shape.type == ShapeType::wedge) {
        const double knuckle = 0.5 * b.shape.breadth * std::tan(b.shape.deadrise_deg * std::numbers::pi / 180.0);
        if (b.shape.height < knuckle * (1 - 1e-9)) {
          std::ostringstream k;
          k << std::setprecision(4) << knuckle;
          fail(path + ".shape.height", "a wedge must be at least as high as its knuckles, breadth/2 tan(deadrise) = " +
                                           k.str() + " m, got " + fmt(b.shape.height));
        }
      }
      const Box box = bounds(b);
      if (!inside(box)) {
        fail(path + ".position", "body '" + b.name + "' does not fit in the tank: it spans " +
                                     box.str() + ", the tank is " + tank.str());
      }
    }
  }

  std::vector<std::string_view> body_names() const {
    std::vector<std::string_view> names;
    for (const BodySpec& b : s.bodies) names.push_back(b.name);
    return names;
  }

  // Moorings name a body; anchors inside the tank.
  void moorings() const {
    const std::vector<std::string_view> names = body_names();
    for (std::size_t i = 0; i < s.moorings.size(); ++i) {
      const MooringSpec& m = s.moorings[i];
      const std::string path = element_path("mooring", i, "");
      if (std::find(names.begin(), names.end(), m.body) == names.end()) {
        fail(path + ".body", "no body named '" + m.body + "'" +
                                 (names.empty() ? "; the case has no [[body]]" : suggestion(m.body, names)));
      }
      if (!inside(m.anchor)) {
        fail(path + ".anchor", "anchor " + fmt(m.anchor) + " is outside the tank " + tank.str());
      }
    }
  }

  // A PTO acts on a free body's free degree of freedom, one PTO per body;
  // its window [t0, t1] has t0 < t1 (bodies/power_take_off.hpp).
  void ptos() const {
    const std::vector<std::string_view> names = body_names();
    std::vector<std::string_view> taken;
    for (std::size_t i = 0; i < s.ptos.size(); ++i) {
      const PtoSpec& p = s.ptos[i];
      const std::string path = element_path("pto", i, "");
      const auto it = std::find_if(s.bodies.begin(), s.bodies.end(), [&](const BodySpec& b) { return b.name == p.body; });
      if (it == s.bodies.end()) {
        fail(path + ".body", "no body named '" + p.body + "'" +
                                 (names.empty() ? "; the case has no [[body]]" : suggestion(p.body, names)));
      }
      if (it->motion != MotionType::free) {
        fail(path + ".body", "body '" + p.body + "' is not free (motion = \"free\"): a PTO acts on a body the water moves");
      }
      if (std::find(taken.begin(), taken.end(), p.body) != taken.end()) {
        fail(path + ".body", "body '" + p.body + "' already has a [[pto]]: one PTO per body");
      }
      taken.push_back(p.body);
      static constexpr std::array<std::string_view, 3> names_2d{"x", "y", "rotation"};
      static constexpr std::array<std::string_view, 6> names_3d{"x", "y", "z", "roll", "pitch", "yaw"};
      const bool free = dim == 3 ? it->dofs_3d[static_cast<std::size_t>(p.dof_3d)] : it->dofs[static_cast<std::size_t>(p.dof)];
      if (!free) {
        const std::string_view dof = dim == 3 ? names_3d[static_cast<std::size_t>(p.dof_3d)] : names_2d[static_cast<std::size_t>(p.dof)];
        fail(path + ".dof", "dof \"" + std::string(dof) + "\" is not free on body '" + p.body +
                                "': add it to the body's dofs or choose one of its free dofs");
      }
      if (p.window && !((*p.window)[0] >= 0.0 && (*p.window)[0] < (*p.window)[1])) {
        fail(path + ".window", "window " + fmt(*p.window) + " must be [t0, t1] with 0 <= t0 < t1 (s)");
      }
    }
  }

  // A hinge pins a free 2D body to the fixed frame at a point inside the tank
  // (bodies/hinge_joint.hpp). It replaces the body's dofs (they must be left
  // as they are, all free) and its initial velocity (it only turns: give
  // angular_velocity); a PTO on it acts on its turn (dof = "rotation"). One
  // hinge per body; `to` (a pin to another body) is not supported yet.
  void hinges() const {
    const std::vector<std::string_view> names = body_names();
    std::vector<std::string_view> taken;
    for (std::size_t i = 0; i < s.hinges.size(); ++i) {
      const HingeSpec& h = s.hinges[i];
      const std::string path = element_path("hinge", i, "");
      if (dim == 3) {
        fail(path + ".body", "hinges are 2D only for now: a 3D body cannot be pinned yet (fix its dofs instead)");
      }
      const auto it = std::find_if(s.bodies.begin(), s.bodies.end(), [&](const BodySpec& b) { return b.name == h.body; });
      if (it == s.bodies.end()) {
        fail(path + ".body", "no body named '" + h.body + "'" +
                                 (names.empty() ? "; the case has no [[body]]" : suggestion(h.body, names)));
      }
      const BodySpec& b = *it;
      const std::string body_path = element_path("body", static_cast<std::size_t>(it - s.bodies.begin()), b.name);
      if (!h.to.empty()) {
        fail(path + ".to", "a hinge between two bodies is not supported yet; leave out 'to' to pin body '" + h.body +
                               "' to the fixed frame at 'point'");
      }
      if (b.motion != MotionType::free) {
        fail(path + ".body", "body '" + h.body + "' is not free (motion = \"free\"): a hinge holds a body the water turns");
      }
      if (std::find(taken.begin(), taken.end(), h.body) != taken.end()) {
        fail(path + ".body", "body '" + h.body + "' already has a [[hinge]]: one hinge per body");
      }
      taken.push_back(h.body);
      if (!inside(h.point)) fail(path + ".point", "point " + fmt(h.point) + " is outside the tank " + tank.str());
      if (b.dofs != std::array<bool, 3>{true, true, true}) {
        fail(body_path + ".dofs", "body '" + h.body + "' has a [[hinge]], which leaves it only the turn about the "
                                  "hinge: leave out dofs");
      }
      if (b.velocity[0] != 0.0 || b.velocity[1] != 0.0) {
        fail(body_path + ".velocity", "body '" + h.body + "' has a [[hinge]] and only turns about it: leave out "
                                      "velocity (give angular_velocity)");
      }
      for (std::size_t j = 0; j < s.ptos.size(); ++j) {
        if (s.ptos[j].body == h.body && s.ptos[j].dof != PtoDof::rotation) {
          fail(element_path("pto", j, "") + ".dof", "body '" + h.body + "' has a [[hinge]]: its PTO acts on the "
                                                     "turn about the hinge, dof = \"rotation\"");
        }
      }
    }
  }

  // A paddle makes regular waves (wave_height and period) or the sea of its
  // waves table: a random sea (hs) or a focused group (amplitude, focus_x,
  // focus_time), never both.
  void paddle_waves(const PaddleSpec& p, const std::string& path) const {
    const WavesSpec& w = p.waves;
    if (w.spectrum == SeaSpectrum::regular) {
      for (const auto& [key, value, what] : {std::tuple{"wave_height", &p.wave_height, "the wave height H, m"},
                                             std::tuple{"period", &p.period, "the wave period T, s"}}) {
        if (!value->has_value())
          fail(path + "." + key, std::string("missing required key '") + key + "' in [[paddle]] (" + what +
                                     "): regular waves take wave_height and period; an irregular sea takes "
                                     "waves = { spectrum = \"jonswap\", hs = ..., tp = ... }");
      }
      return;
    }
    const std::string sea = "waves.spectrum = \"" + std::string(w.spectrum == SeaSpectrum::jonswap ? "jonswap" : "pierson_moskowitz") + "\"";
    for (const auto& [key, value] : {std::pair{"wave_height", &p.wave_height}, std::pair{"period", &p.period}}) {
      if (value->has_value())
        fail(path + "." + key, std::string("'") + key + "' does not apply with " + sea +
                                   " (the sea's hs and tp set the waves)");
    }
    if (p.second_order) fail(path + ".second_order", "second_order (Madsen 1971) is for regular waves, not with " + sea);
    const std::string wv = path + ".waves";
    if (!w.focused) {
      if (!w.hs) fail(wv + ".hs", "missing required key 'hs' in " + wv + " (significant wave height Hm0, m) for a random sea");
      for (const auto& [key, value] : {std::pair{"amplitude", &w.amplitude}, std::pair{"focus_x", &w.focus_x},
                                       std::pair{"focus_time", &w.focus_time}}) {
        if (value->has_value())
          fail(wv + "." + key, std::string("'") + key + "' is for a focused group: set focused = true, or remove it");
      }
      return;
    }
    if (w.hs) fail(wv + ".hs", "'hs' is for a random sea; a focused group takes amplitude, focus_x and focus_time");
    for (const auto& [key, value, what] :
         {std::tuple{"amplitude", &w.amplitude, "the crest amplitude at focus, m"},
          std::tuple{"focus_x", &w.focus_x, "where the group focuses, m"},
          std::tuple{"focus_time", &w.focus_time, "when the group focuses, s"}}) {
      if (!value->has_value())
        fail(wv + "." + key, std::string("missing required key '") + key + "' in " + wv + " (" + what + ") for a focused group");
    }
    if (!(*w.focus_x > p.x) || !inside_x(*w.focus_x))
      fail(wv + ".focus_x", "focus_x = " + fmt(*w.focus_x) + " must lie in the tank beyond the paddle (x = " + fmt(p.x) +
                                ")");
  }

  // Paddles, damping zones and the beach lie along the tank.
  void waves() const {
    const std::string width = "[0, " + fmt(s.tank.size[0]) + "]";
    for (std::size_t i = 0; i < s.paddles.size(); ++i) {
      const PaddleSpec& p = s.paddles[i];
      const std::string path = element_path("paddle", i, "");
      if (!inside_x(p.x)) fail(path + ".x", "x = " + fmt(p.x) + " is outside the tank " + width);
      paddle_waves(p, path);
      if (p.type == PaddleType::flap && p.hinge_y > height()) {
        fail(path + ".hinge_y", "hinge_y " + fmt(p.hinge_y) + " is above the tank height " +
                                    fmt(height()));
      }
    }
    for (std::size_t i = 0; i < s.damping_zones.size(); ++i) {
      const DampingZoneSpec& z = s.damping_zones[i];
      const std::string path = element_path("damping_zone", i, "");
      if (z.x[0] == z.x[1]) fail(path + ".x", "x[0] and x[1] must differ, got " + fmt(z.x));
      if (!inside_x(z.x[0]) || !inside_x(z.x[1])) {
        fail(path + ".x", "x " + fmt(z.x) + " is outside the tank " + width);
      }
    }
    if (s.initial_flow.type == InitialFlowType::progressive_wave) {
      // One wavelength over the tank: it must wrap in x and stand on still water.
      if (!s.tank.periodic[0]) {
        fail("initial_flow.type", "a progressive wave needs a tank periodic in x: tank.periodic = [\"x\"]");
      }
      if (!(s.tank.water_depth > 0.0)) {
        fail("initial_flow.type", "a progressive wave needs still water: tank.water_depth > 0");
      }
      const Vec3d& g = s.fluid.gravity;
      const bool down = dim == 3 ? g[2] < 0.0 && g[0] == 0.0 && g[1] == 0.0 : g[1] < 0.0 && g[0] == 0.0;
      if (!down) {
        fail("initial_flow.type", std::string("a progressive wave needs gravity straight down: fluid.gravity = ") +
                                      (dim == 3 ? "[0, 0, -g]" : "[0, -g]") + ", got " + fmt(g));
      }
      const double a = s.initial_flow.amplitude;
      if (!(a < 0.5 * s.tank.water_depth) || s.tank.water_depth + a > height()) {
        fail("initial_flow.amplitude", "amplitude " + fmt(a) + " must be under half the water depth " +
                                           fmt(s.tank.water_depth) + " and its crest under the tank top " +
                                           fmt(height()));
      }
    }
    if (s.beach && !(s.beach->toe_x >= 0.0 && s.beach->toe_x < s.tank.size[0])) {
      fail("beach.toe_x", "toe_x = " + fmt(s.beach->toe_x) + " is outside the tank [0, " +
                              fmt(s.tank.size[0]) + ")");
    }
  }

  // Unique, non-empty names for the measurements.
  template <class T>
  void unique_names(const std::vector<T>& items, std::string_view table) const {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string path = element_path(table, i, items[i].name) + ".name";
      if (items[i].name.empty()) fail(path, "a " + std::string(table) + " needs a non-empty name");
      if (!seen.insert(items[i].name).second) {
        fail(path, "two " + std::string(table) + "s are named '" + items[i].name + "'");
      }
    }
  }

  void measurements() const {
    unique_names(s.gauges, "gauge");
    unique_names(s.probes, "probe");
    for (std::size_t i = 0; i < s.gauges.size(); ++i) {
      const GaugeSpec& g = s.gauges[i];
      if (!inside_x(g.x)) {
        fail(element_path("gauge", i, g.name) + ".x",
             "x = " + fmt(g.x) + " is outside the tank [0, " + fmt(s.tank.size[0]) + "]");
      }
      if (dim == 3 && !(g.y >= -eps && g.y <= s.tank.size[1] + eps)) {
        fail(element_path("gauge", i, g.name) + ".y",
             "y = " + fmt(g.y) + " is outside the tank [0, " + fmt(s.tank.size[1]) + "]");
      }
    }
    for (std::size_t i = 0; i < s.probes.size(); ++i) {
      const ProbeSpec& p = s.probes[i];
      if (!inside(p.position)) {
        fail(element_path("probe", i, p.name) + ".position",
             "position " + fmt(p.position) + " is outside the tank " + tank.str());
      }
      wall_sensor(p, i);
    }
  }

  // A sensor (on = "wall") sits on the face of the nearest tank wall, within
  // a spacing of it (it is put exactly on the face); a diameter belongs to a
  // sensor, and its face must fit on the wall.
  void wall_sensor(const ProbeSpec& p, std::size_t i) const {
    const std::string path = element_path("probe", i, p.name);
    if (p.on != ProbeMount::wall) {
      if (p.diameter > 0)
        fail(path + ".diameter", "diameter is the face of a wall sensor: it needs on = \"wall\"");
      return;
    }
    const TankWallFace face = nearest_tank_wall(s, p.position);
    if (!face.found()) fail(path + ".on", "the tank has no walls (every direction is periodic)");
    if (face.distance > s.fluid.spacing + eps) {
      fail(path + ".position", "a wall sensor must lie on a tank wall: position " + fmt(p.position) + " is " +
                                   fmt(face.distance) + " m from the nearest wall (at most the spacing " +
                                   fmt(s.fluid.spacing) + " m)");
    }
    // The face's extent along each axis in its plane: the sensor's rim
    // must stay inside the tank.
    for (std::size_t d = 0; d < dim; ++d) {
      if (face.normal[d] != 0 || s.tank.periodic[d]) continue;  // a periodic face has no end
      const double r = 0.5 * p.diameter;
      if (face.foot[d] - r < -eps || face.foot[d] + r > tank.hi[d] + eps)
        fail(path + ".diameter", "the sensor's face (diameter " + fmt(p.diameter) + " m) reaches past the end of " +
                                     "its wall at " + fmt(face.foot));
    }
  }

  // [view]: a camera that can look: up not zero nor along the line of sight,
  // the eye not at the target, height only for an orthographic view
  void view() const {
    if (!s.view || dim != 3) return;
    const ViewSpec& v = *s.view;
    const Vec3d target = v.target.value_or(Vec3d{0.5 * s.tank.size[0], 0.5 * s.tank.size[1], 0.5 * s.tank.size[2]});
    const auto norm = [](const Vec3d& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); };
    const Vec3d view_up = v.up.value_or(Vec3d{0.0, 0.0, 1.0});
    const double un = norm(view_up);
    if (!(un > 0.0)) fail("view.up", "up must not be [0, 0, 0]");
    if (v.position) {
      const Vec3d d{target[0] - (*v.position)[0], target[1] - (*v.position)[1], target[2] - (*v.position)[2]};
      const double dn = norm(d);
      if (!(dn > eps)) {
        fail(v.target ? "view.target" : "view.position",
             "the eye " + fmt(*v.position) + " is at the target " + fmt(target) + ": the camera looks nowhere");
      }
      const Vec3d c{d[1] * view_up[2] - d[2] * view_up[1], d[2] * view_up[0] - d[0] * view_up[2], d[0] * view_up[1] - d[1] * view_up[0]};
      if (!(norm(c) > 1e-6 * dn * un)) {
        fail("view.up", "up " + fmt(view_up) + " is along the line of sight from " + fmt(*v.position) + " to " +
                            fmt(target) + "; give an up across it");
      }
    }
    if (v.slice.normal != SliceNormal::none && v.slice.at) {
      const int axis = static_cast<int>(v.slice.normal) - 1;
      const double at = *v.slice.at;
      if (!(at > 0.0 && at < s.tank.size[axis]))
        fail("view.slice.at", "the slice at " + fmt(at) + " m is not inside the tank: 0 < at < " +
                                  fmt(s.tank.size[axis]) + " m along " + std::string("xyz").substr(axis, 1));
    }
    if (v.height && v.projection != ProjectionType::orthographic) {
      fail("view.height", "height is the orthographic view's; a perspective view takes fov_deg "
                          "(or set projection = \"orthographic\")");
    }
  }

  // The Riemann scheme (Zhang, Hu & Adams 2017) carries the continuity's
  // dissipation in its star velocity U*: a density diffusion term on top would
  // count it twice. The artificial viscosity may stay (alpha = 0 turns it off).
  void fluid_scheme() const {
    if (s.fluid.scheme == PressureScheme::riemann && s.fluid.density_diffusion.model != DiffusionModel::none) {
      fail("fluid.scheme", "scheme = \"riemann\" brings its own dissipation (the Riemann solver's star state, "
                           "Zhang, Hu & Adams 2017): set density_diffusion = { model = \"none\" }");
    }
  }

  // The [reference] measure needs its case (core/measure; flotsam bench).
  void reference() const {
    if (!s.reference) return;
    const auto need = [&](bool ok, const std::string& what) {
      if (!ok) fail("reference.kind", "this reference needs " + what);
    };
    switch (s.reference->kind) {
      case ReferenceKind::dam_break_front:
        need(s.water.size() == 1, "exactly one [[water]] block (the dam-break column)");
        break;
      case ReferenceKind::hydrostatic_pressure:
        need(s.tank.water_depth > 0.0, "still water: tank.water_depth > 0");
        break;
      case ReferenceKind::floating_equilibrium:
        need(s.bodies.size() == 1 && s.bodies[0].motion == MotionType::free, "exactly one [[body]], with motion = \"free\"");
        need(s.tank.water_depth > 0.0, "still water: tank.water_depth > 0");
        break;
      case ReferenceKind::taylor_green_decay:
        need(s.initial_flow.type == InitialFlowType::taylor_green, "[initial_flow] type = \"taylor_green\"");
        need(s.fluid.viscosity.model == ViscosityModel::laminar_sps,
             "a kinematic viscosity: fluid.viscosity = { model = \"laminar_sps\", nu = ... }");
        break;
      case ReferenceKind::dam_break_3d:
        need(s.dimension() == 3, "a 3D case (tank.size with three components)");
        need(s.water.size() == 1, "exactly one [[water]] block (the dam-break column)");
        break;
    }
  }
};

}  // namespace

void validate_scene(const Scene& scene, const LoadContext& ctx) {
  const Checker check{scene, ctx};
  check.tank_and_water();
  check.fluid_scheme();
  check.bodies();
  check.moorings();
  check.ptos();
  check.hinges();
  check.waves();
  check.measurements();
  check.reference();
  check.view();
}

}  // namespace flotsam
