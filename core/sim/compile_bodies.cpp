#include "sim/compile_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bodies/body_motion.hpp"
#include "sim/sampling.hpp"
#include "sim/simulation.hpp"
#include "waves/biesel_1951_wavemaker.hpp"
#include "waves/madsen_1971_second_order.hpp"

namespace flotsam {

namespace {

std::string where(const BodySpec& b) {
  return (b.source_location.empty() ? std::string() : b.source_location + ": ") + "body '" + b.name + "': ";
}

}  // namespace

CompileError body_error(const BodySpec& b, const std::string& what) {
  return CompileError(where(b) + what, !b.source_location.empty());
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

namespace {

// A world point in a body's frame (origin at its case position, angle 0).
Vec2d to_body_frame(const BodySpec& b, Vec2d world) {
  return rotate({world[0] - b.position[0], world[1] - b.position[1]}, -b.angle_deg * std::numbers::pi / 180.0);
}

// One body: shape, mass properties, particles (offsets from the centre of mass).
BodyModel make_body(const BodySpec& spec, double spacing, int layers) {
  BodyModel m;
  m.name = spec.name;
  try {
    m.shape = make_body_shape(spec.shape);
  } catch (const std::invalid_argument& e) {
    throw body_error(spec, e.what());
  }
  const double extent = smallest_extent(m.shape);
  if (extent < 3 * spacing * (1 - 1e-9)) {
    throw body_error(spec, "it is " + number(extent) + " m across at its narrowest, less than 3 particle " +
                               "spacings (" + number(3 * spacing) + " m); make it larger or the spacing smaller");
  }
  const AreaMoments am = area_moments(m.shape);
  m.motion = spec.motion;
  m.mass = spec.mass ? *spec.mass : *spec.density * am.area;
  if (!(m.mass > 0)) throw body_error(spec, "its mass must be positive");
  m.centre_of_mass = spec.centre_of_mass ? xy(*spec.centre_of_mass) : am.centroid;
  const double dcx = m.centre_of_mass[0] - am.centroid[0], dcy = m.centre_of_mass[1] - am.centroid[1];
  // Uniform density over the shape, moved to the centre of mass (parallel axes).
  m.inertia = spec.moment_of_inertia ? *spec.moment_of_inertia
                                     : m.mass * (am.polar_moment / am.area + dcx * dcx + dcy * dcy);
  if (!(m.inertia > 0)) throw body_error(spec, "its moment of inertia must be positive");
  m.dofs = spec.dofs;
  for (const Vec2d& q : sample_body_particles(m.shape, spacing, layers)) {
    m.offsets.push_back({q[0] - m.centre_of_mass[0], q[1] - m.centre_of_mass[1]});
  }
  return m;
}

// The motion law of a prescribed sinusoid or table, from the body's start.
std::optional<PrescribedMotion> motion_law(const BodySpec& spec, const BodyState& start) {
  const PrescribedSpec& p = spec.prescribed;
  if (spec.motion != MotionType::prescribed || p.type == PrescribedType::constant) return std::nullopt;
  constexpr double deg = std::numbers::pi / 180.0;
  PrescribedMotion law;
  law.type = p.type;
  law.rest_position = start.position;
  law.rest_angle = start.angle;
  law.amplitude = xy(p.amplitude);
  law.angle_amplitude = p.angle_amplitude_deg * deg;
  law.omega = 2 * std::numbers::pi / p.period;
  law.phase = p.phase_deg * deg;
  law.of_velocity = p.of == TableQuantity::velocity;
  const std::vector<Vec2d>* columns[3] = {&p.x, &p.y, &p.angle_deg};
  const char* names[3] = {"x", "y", "angle_deg"};
  bool any = false;
  for (std::size_t c = 0; c < 3; ++c) {
    std::vector<Vec2d> points = *columns[c];
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (points[k][0] < 0 || (k > 0 && !(points[k][0] > points[k - 1][0]))) {
        throw body_error(spec, std::string("prescribed.") + names[c] + ": times must start at 0 or later and increase " +
                               "(point " + std::to_string(k + 1) + " has t = " + std::to_string(points[k][0]) + " s)");
      }
      if (c == 2) points[k][1] *= deg;
    }
    any = any || !points.empty();
    law.table[c] = std::move(points);
  }
  if (p.type == PrescribedType::table && !any) {
    throw body_error(spec, "prescribed.type = \"table\" needs at least one of prescribed.x, y, angle_deg");
  }
  return law;
}

}  // namespace

BodySpec paddle_body(const Scene& scene, const PaddleSpec& p, std::size_t index, double thickness) {
  BodySpec b;
  b.name = "paddle" + std::to_string(index + 1);
  b.shape.type = ShapeType::box;
  const double bottom = p.type == PaddleType::flap ? p.hinge_y : 0.0;
  if (scene.dimension() == 3) {
    // 3D: across the tank's whole width (y in [0, ly]: the period when y is periodic), z up
    const double top = scene.tank.size[2], width = scene.tank.size[1];
    b.shape.size = {thickness, width, top - bottom};
    b.position = {p.x - 0.5 * thickness, 0.5 * width, 0.5 * (bottom + top)};
  } else {
    const double top = scene.tank.size[1];
    b.shape.size = {thickness, top - bottom};
    b.position = {p.x - 0.5 * thickness, 0.5 * (bottom + top)};
  }
  b.mass = 1.0;  // prescribed: its mass plays no part
  b.motion = MotionType::prescribed;
  b.source_location = p.source_location;
  return b;
}

// A paddle's particles as a solid wall: `layers` columns dx apart behind its
// face, rows dx apart from its bottom to its top. (Contours at (k + 1/2) dx
// inside a box only `layers` spacings thick leave its middle column out when
// `layers` is odd, and the water leaks through the paddle.)
void solid_paddle_particles(double dx, int layers, BodyModel& paddle) {
  const auto& poly = paddle.shape.polygon;  // the box, centred on the body origin
  double top = poly.front()[1], face = poly.front()[0];
  for (const Vec2d& q : poly) {
    top = std::max(top, q[1]);
    face = std::max(face, q[0]);
  }
  paddle.offsets.clear();
  for (int j = 0; (j + 0.5) * dx < 2 * top; ++j) {
    for (int k = 0; k < layers; ++k) {
      paddle.offsets.push_back({face - (k + 0.5) * dx - paddle.centre_of_mass[0],
                                -top + (j + 0.5) * dx - paddle.centre_of_mass[1]});
    }
  }
}

void paddle_wave_warnings(const std::string& where, double wave_height, const PaddleSetting& setting, double depth,
                          bool second_order, std::vector<std::string>& warnings) {
  const double k = setting.wavenumber;
  if (second_order && !madsen_valid(wave_height, k, depth)) {
    warnings.push_back(where + "the Ursell number H L^2 / h^3 is above 8 pi^2 / 3: Madsen's second-order "
                               "correction does not hold there");
  }
  const double limit = miche_limit_height(k, depth);
  if (wave_height > limit) {
    warnings.push_back(where + "wave_height " + std::to_string(wave_height) + " m is above the Miche breaking limit " +
                       std::to_string(limit) + " m for this period and depth: the waves will break");
  }
  if (k * depth < std::numbers::pi / 10) {
    warnings.push_back(where + "kh = " + std::to_string(k * depth) +
                       " is shallow water; linear wavemaker theory is poor there (cnoidal waves)");
  }
}

PaddleMotion paddle_motion(const PaddleSpec& p, double depth, Vec2d rest_position, double g,
                           std::vector<std::string>& warnings) {
  const std::string where = (p.source_location.empty() ? std::string() : p.source_location + ": ") + "paddle: ";
  const auto error = [&](const std::string& what) { return CompileError(where + what, !p.source_location.empty()); };
  if (!(depth > 0)) throw error("a paddle needs still water (tank.water_depth > 0)");
  if (p.second_order && p.type == PaddleType::flap)
    throw error("second_order (Madsen 1971) is for a piston; a flap takes first-order motion only");
  if (p.type == PaddleType::flap && p.hinge_y != 0.0)
    throw error("a flap hinged above the floor (hinge_y > 0) is not implemented yet");
  PaddleMotion motion;
  motion.flap = p.type == PaddleType::flap;
  motion.second_order = p.second_order;
  motion.ramp = p.ramp;
  motion.hinge = {p.x, p.hinge_y};
  motion.lever = depth - p.hinge_y;
  motion.rest_position = rest_position;
  if (p.waves.spectrum != SeaSpectrum::regular) {
    // An irregular sea: the drive's own stroke is 0 (it keeps the peak
    // frequency), the components make the waves (waves/wave_components.hpp)
    const WavesSpec& w = p.waves;
    const SpectrumSampling sampling{.spectrum = w.spectrum == SeaSpectrum::jonswap ? SpectrumType::jonswap
                                                                                    : SpectrumType::pierson_moskowitz,
                                    .peak_period = w.tp,
                                    .gamma = w.gamma,
                                    .count = w.components};
    const std::vector<WaveComponent> sea =
        w.focused ? focused_group(sampling, w.amplitude.value_or(0.0), w.focus_x.value_or(p.x) - p.x,
                                  w.focus_time.value_or(0.0), depth, g)
                  : random_sea(sampling, w.hs.value_or(0.0), static_cast<std::uint64_t>(w.seed), depth, g);
    motion.components = paddle_strokes(sea, motion.flap, depth);
    motion.omega = 2 * std::numbers::pi / w.tp;
    if (!w.focused) {
      const PaddleSetting peak = paddle_setting(motion.flap, false, *w.hs, w.tp, depth, g);
      paddle_wave_warnings(where, *w.hs, peak, depth, false, warnings);
    }
    return motion;
  }
  if (!p.period || !p.wave_height) throw error("regular waves take wave_height and period");
  if (!(*p.period > 0) || !(*p.wave_height > 0)) throw error("period and wave_height must be positive");
  const PaddleSetting setting = paddle_setting(motion.flap, p.second_order, *p.wave_height, *p.period, depth, g);
  motion.omega = setting.omega;
  motion.stroke = setting.stroke;
  motion.second_order_amplitude = setting.second_order_amplitude;
  paddle_wave_warnings(where, *p.wave_height, setting, depth, p.second_order, warnings);
  return motion;
}

void compile_bodies(const Scene& scene, int layers, Model& m, State& s) {
  if (scene.bodies.empty() && scene.paddles.empty()) return;
  if (scene.dimension() == 3) return compile_bodies_3d(scene, layers, m, s);
  const double dx = m.spacing;
  std::vector<BodySpec> specs = scene.bodies;
  for (std::size_t i = 0; i < scene.paddles.size(); ++i) {
    specs.push_back(paddle_body(scene, scene.paddles[i], i, layers * dx));
  }

  // Bodies and their initial motion.
  for (const BodySpec& spec : specs) {
    m.bodies.push_back(make_body(spec, dx, layers));
    if (m.bodies.size() > scene.bodies.size()) solid_paddle_particles(dx, layers, m.bodies.back());
    const BodyModel& bm = m.bodies.back();
    BodyState b;
    b.angle = spec.angle_deg * std::numbers::pi / 180.0;
    const Vec2d com = rotate(bm.centre_of_mass, b.angle);
    b.position = {spec.position[0] + com[0], spec.position[1] + com[1]};
    if (spec.motion != MotionType::fixed) {
      b.velocity = xy(spec.velocity);
      b.angular_velocity = spec.angular_velocity;
    }
    m.bodies.back().law = motion_law(spec, b);
    if (m.bodies.back().law) {
      const RigidPose start = prescribed_pose(*m.bodies.back().law, 0.0);
      b.velocity = start.velocity;
      b.angular_velocity = start.angular_velocity;
    }
    s.bodies.push_back(b);
  }
  const double g = std::hypot(m.gravity[0], m.gravity[1]);
  for (std::size_t i = 0; i < scene.paddles.size(); ++i) {
    BodyModel& bm = m.bodies[scene.bodies.size() + i];
    bm.paddle = paddle_motion(scene.paddles[i], m.still_water_depth, s.bodies[scene.bodies.size() + i].position, g,
                              m.warnings);
    bm.paddle->drive = i;
    s.paddles.push_back(compiled_drive(*bm.paddle));
  }

  // No two bodies may overlap: no particle of one inside another.
  for (std::size_t a = 0; a < m.bodies.size(); ++a) {
    for (std::size_t c = 0; c < m.bodies.size(); ++c) {
      if (a == c) continue;
      const BodySpec& sa = specs[a];
      const BodySpec& sc = specs[c];
      for (const Vec2d& off : m.bodies[a].offsets) {
        const Vec2d arm = rotate(off, s.bodies[a].angle);
        const Vec2d world{s.bodies[a].position[0] + arm[0], s.bodies[a].position[1] + arm[1]};
        if (signed_distance(m.bodies[c].shape, to_body_frame(sc, world)) < 0) {
          throw body_error(sa, "it overlaps body '" + sc.name + "'" +
                             (sc.source_location.empty() ? "" : " (" + sc.source_location + ")") +
                             "; move one of them");
        }
      }
    }
  }

  // Remove the water within half a spacing of a body, renumber what is left.
  ParticleArrays& p = s.particles;
  remove_water(p, [&](double x, double y) {
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      if (signed_distance(m.bodies[b].shape, to_body_frame(specs[b], {x, y})) < 0.5 * dx) return true;
    }
    // No water behind a paddle.
    for (const PaddleSpec& paddle : scene.paddles) {
      if (x < paddle.x + 0.5 * dx) return true;
    }
    return false;
  });

  // Append the body particles, ids contiguous per body.
  for (BodyModel& bm : m.bodies) {
    bm.first_id = static_cast<std::uint32_t>(p.size());
    const std::size_t start = p.size();
    p.resize(start + bm.offsets.size());
    for (std::size_t k = 0; k < bm.offsets.size(); ++k) {
      p.kind[start + k] = ParticleKind::body;
      p.id[start + k] = static_cast<std::uint32_t>(start + k);
      p.density[start + k] = static_cast<Real>(m.rest_density);
    }
  }
  place_body_particles(m.bodies, s.bodies, p);

  // Moorings: attachment from the centre of mass, the line's length at t = 0.
  for (const MooringSpec& spec : scene.moorings) {
    MooringModel line = mooring_line(scene, spec);
    const BodyModel& bm = m.bodies[line.body];
    line.anchor = xyz(xy(spec.anchor));
    line.attachment = {spec.attachment[0] - bm.centre_of_mass[0], spec.attachment[1] - bm.centre_of_mass[1], 0.0};
    const Vec2d arm = rotate(xy(line.attachment), s.bodies[line.body].angle);
    line.initial_length = std::hypot(s.bodies[line.body].position[0] + arm[0] - spec.anchor[0],
                                     s.bodies[line.body].position[1] + arm[1] - spec.anchor[1]);
    m.moorings.push_back(line);
  }
}

MooringModel mooring_line(const Scene& scene, const MooringSpec& spec) {
  MooringModel line;
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    if (scene.bodies[b].name == spec.body) line.body = b;
  }
  line.slack = spec.slack;
  line.stiffness = spec.stiffness;
  line.damping = spec.damping;
  return line;
}

void impact_start_warnings(const Scene& scene, double surface, std::vector<std::string>& warnings) {
  const double depth = scene.tank.water_depth, dx = scene.fluid.spacing;
  for (const BodySpec& b : scene.bodies) {
    if (b.motion == MotionType::fixed || !(b.velocity[1] < 0)) continue;
    // Lowest point of the outline in the world frame
    const BodyShape shape = make_body_shape(b.shape);
    const double angle = b.angle_deg * std::numbers::pi / 180.0;
    double lowest = shape.circle ? b.position[1] - shape.radius : 1e300;
    for (const Vec2d& v : shape.polygon) lowest = std::min(lowest, b.position[1] + rotate(v, angle)[1]);
    const double shift = surface - lowest;  // m, what puts the lowest point on the surface
    if (std::abs(shift) < 0.05 * dx || std::abs(shift) > dx) continue;  // touching, or clearly apart
    std::ostringstream msg;
    msg << std::fixed << std::setprecision(4);
    msg << (b.source_location.empty() ? std::string() : b.source_location + ": ") << "body '" << b.name
        << "' moves down with its lowest point at " << lowest << " m, " << std::setprecision(1)
        << std::abs(shift) * 1e3 << " mm " << (shift > 0 ? "under" : "above") << " the water's surface as sampled, "
        << std::setprecision(4) << surface << " m (tank.water_depth " << depth
        << " m in whole lattice rows, compressed at rest); for first contact at t = 0 set its position's y to "
        << b.position[1] + shift << " m";
    warnings.push_back(msg.str());
  }
}

}  // namespace flotsam
