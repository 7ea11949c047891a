// Cross-field validation: tank and water, resolution, bodies, moorings,
// paddles, damping zones, beach, gauges and probes, and that the case has
// what its [reference] measure needs.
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
#include <vector>

#include "scene/nearest_key.hpp"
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

// An axis-aligned box [lo, hi].
struct Box {
  Vec2d lo{0.0, 0.0};
  Vec2d hi{0.0, 0.0};
  std::string str() const {
    std::string out = fmt(Vec2d{lo[0], hi[0]});
    out += " x ";
    out += fmt(Vec2d{lo[1], hi[1]});
    return out;
  }
};

struct Checker {
  const Scene& s;
  const LoadContext& ctx;
  Box tank{{0.0, 0.0}, s.tank.size};
  double eps = 1e-9 * std::max(s.tank.size[0], s.tank.size[1]);

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    ctx.fail(ctx.find(key), key, message);
  }
  bool inside(const Vec2d& p) const {
    return p[0] >= -eps && p[1] >= -eps && p[0] <= tank.hi[0] + eps && p[1] <= tank.hi[1] + eps;
  }
  bool inside(const Box& b) const { return inside(b.lo) && inside(b.hi); }
  bool inside_x(double x) const { return x >= -eps && x <= tank.hi[0] + eps; }

  // Depth, resolution and the water blocks.
  void tank_and_water() const {
    const double height = s.tank.size[1];
    if (s.tank.water_depth > height) {
      fail("tank.water_depth", "water deeper than the tank: water_depth " +
                                   fmt(s.tank.water_depth) + " > tank height " + fmt(height));
    }
    for (std::size_t d = 0; d < 2; ++d) {
      const double n = s.tank.size[d] / s.fluid.spacing;
      if (n < min_spacings_per_side) {
        fail("fluid.spacing", "spacing " + fmt(s.fluid.spacing) + " is too coarse for the tank: " +
                                  (d == 0 ? "width " : "height ") + fmt(s.tank.size[d]) +
                                  " m is only " + approx(n) + " spacings (need at least 4)");
      }
    }
    for (std::size_t i = 0; i < s.water.size(); ++i) {
      const WaterBlock& w = s.water[i];
      const std::string path = element_path("water", i, "");
      if (!(w.min[0] < w.max[0] && w.min[1] < w.max[1])) {
        fail(path + ".max", "max must be greater than min in x and in y: min " + fmt(w.min) +
                                ", max " + fmt(w.max));
      }
      if (!inside(w.min)) fail(path + ".min", "min " + fmt(w.min) + " is outside the tank " + tank.str());
      if (!inside(w.max)) fail(path + ".max", "max " + fmt(w.max) + " is outside the tank " + tank.str());
    }
    if (s.tank.water_depth <= 0.0 && s.water.empty()) {
      fail("tank.water_depth", "no water: set tank.water_depth > 0 or add a [[water]] block");
    }
  }

  // World bounding box of a body at its initial position and angle.
  static Box bounds(const BodySpec& b) {
    const ShapeSpec& sh = b.shape;
    std::vector<Vec2d> corners;
    switch (sh.type) {
      case ShapeType::cylinder: {
        const double r = 0.5 * sh.diameter;
        return {{b.position[0] - r, b.position[1] - r}, {b.position[0] + r, b.position[1] + r}};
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
    }
    const double a = b.angle_deg * std::numbers::pi / 180.0;
    const double c = std::cos(a), sn = std::sin(a);
    constexpr double inf = std::numeric_limits<double>::infinity();
    Box box{{inf, inf}, {-inf, -inf}};
    for (const Vec2d& p : corners) {
      const Vec2d w{b.position[0] + c * p[0] - sn * p[1], b.position[1] + sn * p[0] + c * p[1]};
      for (std::size_t d = 0; d < 2; ++d) {
        box.lo[d] = std::min(box.lo[d], w[d]);
        box.hi[d] = std::max(box.hi[d], w[d]);
      }
    }
    return box;
  }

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
      if (b.density && b.mass) fail(path + ".mass", "give density or mass, not both");
      if (!b.density && !b.mass) fail(path, "give the body's density or its mass (exactly one)");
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

  // Paddles, damping zones and the beach lie along the tank.
  void waves() const {
    const std::string width = "[0, " + fmt(s.tank.size[0]) + "]";
    for (std::size_t i = 0; i < s.paddles.size(); ++i) {
      const PaddleSpec& p = s.paddles[i];
      const std::string path = element_path("paddle", i, "");
      if (!inside_x(p.x)) fail(path + ".x", "x = " + fmt(p.x) + " is outside the tank " + width);
      if (p.type == PaddleType::flap && p.hinge_y > s.tank.size[1]) {
        fail(path + ".hinge_y", "hinge_y " + fmt(p.hinge_y) + " is above the tank height " +
                                    fmt(s.tank.size[1]));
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
      if (!(s.fluid.gravity[1] < 0.0) || s.fluid.gravity[0] != 0.0) {
        fail("initial_flow.type", "a progressive wave needs gravity straight down: fluid.gravity = [0, -g], got " +
                                      fmt(s.fluid.gravity));
      }
      const double a = s.initial_flow.amplitude;
      if (!(a < 0.5 * s.tank.water_depth) || s.tank.water_depth + a > s.tank.size[1]) {
        fail("initial_flow.amplitude", "amplitude " + fmt(a) + " must be under half the water depth " +
                                           fmt(s.tank.water_depth) + " and its crest under the tank top " +
                                           fmt(s.tank.size[1]));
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
    }
    for (std::size_t i = 0; i < s.probes.size(); ++i) {
      const ProbeSpec& p = s.probes[i];
      if (!inside(p.position)) {
        fail(element_path("probe", i, p.name) + ".position",
             "position " + fmt(p.position) + " is outside the tank " + tank.str());
      }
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
    }
  }
};

}  // namespace

void validate_scene(const Scene& scene, const LoadContext& ctx) {
  const Checker check{scene, ctx};
  check.tank_and_water();
  check.bodies();
  check.moorings();
  check.waves();
  check.measurements();
  check.reference();
}

}  // namespace flotsam
