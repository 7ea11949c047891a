// compile() for rigid bodies in 3D (compile_bodies.hpp): shapes -> body
// particles on a cubic lattice, the solid's mass properties, the water the
// bodies displace removed, the initial motion, the mooring lines.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bodies/body_motion.hpp"
#include "bodies/orientation_3d.hpp"
#include "sim/compile_bodies.hpp"
#include "sim/sampling.hpp"

namespace flotsam {

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Vector3d eigen(const Vec3d& v) { return {v[0], v[1], v[2]}; }

// The body's orientation at t = 0, body -> world (orientation_3d.hpp).
Quaterniond initial_orientation(const BodySpec& b) {
  return quaternion_from_roll_pitch_yaw({b.orientation[0], b.orientation[1], b.orientation[2]});
}

// The keys a 3D body cannot have (yet): a CompileError naming each.
void check_3d_body(const BodySpec& spec) {
  if (spec.motion == MotionType::prescribed && spec.prescribed.type != PrescribedType::constant) {
    throw body_error(spec, std::string("prescribed.type = \"") +
                               (spec.prescribed.type == PrescribedType::sinusoid ? "sinusoid" : "table") +
                               "\" is not simulated in 3D yet; a 3D prescribed body moves at constant velocity "
                               "(prescribed.type = \"constant\", with velocity and angular_velocity)");
  }
  if (spec.moment_of_inertia) {
    throw body_error(spec, "moment_of_inertia is a 2D key (kg m^2 per metre); a 3D body's inertia tensor "
                           "comes from its shape and mass");
  }
}

// One body: shape, mass properties, particles (offsets from the centre of mass).
BodyModel make_body_3d(const BodySpec& spec, double spacing, int layers) {
  check_3d_body(spec);
  BodyModel m;
  m.name = spec.name;
  m.motion = spec.motion;
  BodyModel3D& b = m.three_d;
  try {
    b.shape = make_body_shape_3d(spec.shape);
  } catch (const std::invalid_argument& e) {
    throw body_error(spec, e.what());
  }
  const double extent = smallest_extent_3d(b.shape);
  if (extent < 3 * spacing * (1 - 1e-9)) {
    throw body_error(spec, "it is " + number(extent) + " m across at its narrowest, less than 3 particle " +
                               "spacings (" + number(3 * spacing) + " m); make it larger or the spacing smaller");
  }
  // Mass from the solid's exact volume (or given); uniform density over it.
  const MeshMassProperties solid = solid_properties_3d(b.shape);
  m.mass = spec.mass ? *spec.mass : *spec.density * solid.volume;
  if (!(m.mass > 0)) throw body_error(spec, "its mass must be positive");
  b.centre_of_mass = spec.centre_of_mass ? *spec.centre_of_mass : solid.centroid;
  // Inertia about the centre of mass: the solid's about its centroid times
  // M / V, moved by d = c - centroid (parallel axes, Goldstein, Poole &
  // Safko 2002, sec. 5.3: I_c = I_g + M (|d|^2 E - d d^T)).
  Matrix3d inertia;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) inertia(r, c) = m.mass / solid.volume * solid.inertia[r][c];
  const Vector3d d = eigen(b.centre_of_mass) - eigen(solid.centroid);
  inertia += m.mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
  try {
    b.rigid = make_rigid_body_3d(m.mass, inertia, spec.dofs_3d);
  } catch (const std::invalid_argument& e) {
    throw body_error(spec, e.what());
  }
  for (const Vec3d& q : sample_body_particles_3d(b.shape, spacing, layers)) {
    b.offsets.push_back({q[0] - b.centre_of_mass[0], q[1] - b.centre_of_mass[1], q[2] - b.centre_of_mass[2]});
  }
  return m;
}

// A world point in a body's frame (origin at its case position, its initial orientation).
Vec3d to_body_frame(const BodySpec& b, const Quaterniond& q, const Vec3d& world) {
  const Vector3d p = q.conjugate() * (eigen(world) - eigen(b.position));
  return {p[0], p[1], p[2]};
}

// Whether a body-frame point lies within `margin` of the shape's bounds.
bool near_bounds(const BodyShape3D& shape, const Vec3d& p, double margin) {
  Vec3d lower, upper;
  body_bounds_3d(shape, lower, upper);
  for (int d = 0; d < 3; ++d) {
    if (p[d] < lower[d] - margin || p[d] > upper[d] + margin) return false;
  }
  return true;
}

// A paddle's particles as a solid wall (as 2D's solid_paddle_particles):
// `layers` columns dx apart behind its face, rows dx apart across the tank
// (y = (i + 1/2) dx: the water's own lattice, so a periodic y wraps it
// seamlessly) and up from its bottom to its top; offsets from the centre of mass.
void solid_paddle_particles_3d(double dx, int layers, BodyModel& paddle) {
  Vec3d lower, upper;
  body_bounds_3d(paddle.three_d.shape, lower, upper);
  const Vec3d& c = paddle.three_d.centre_of_mass;
  std::vector<Vec3d>& offsets = paddle.three_d.offsets;
  offsets.clear();
  for (int j = 0; lower[2] + (j + 0.5) * dx < upper[2]; ++j) {
    for (int i = 0; lower[1] + (i + 0.5) * dx < upper[1]; ++i) {
      for (int k = 0; k < layers; ++k) {
        offsets.push_back({upper[0] - (k + 0.5) * dx - c[0], lower[1] + (i + 0.5) * dx - c[1],
                           lower[2] + (j + 0.5) * dx - c[2]});
      }
    }
  }
}

// The paddles' bodies after the case's, with their laws (PaddleMotion, in the
// x-z plane) and drives in s.paddles; `specs` gets their BodySpecs.
void compile_paddles_3d(const Scene& scene, int layers, Model& m, State& s, std::vector<BodySpec>& specs,
                        std::vector<Quaterniond>& start) {
  const double dx = m.spacing;
  const double g = std::sqrt(m.gravity[0] * m.gravity[0] + m.gravity[1] * m.gravity[1] + m.gravity[2] * m.gravity[2]);
  for (std::size_t i = 0; i < scene.paddles.size(); ++i) {
    specs.push_back(paddle_body(scene, scene.paddles[i], i, layers * dx));
    BodyModel bm = make_body_3d(specs.back(), dx, layers);
    solid_paddle_particles_3d(dx, layers, bm);
    start.push_back(Quaterniond::Identity());
    BodyState b;
    b.three_d.position = {specs.back().position[0] + bm.three_d.centre_of_mass[0],
                          specs.back().position[1] + bm.three_d.centre_of_mass[1],
                          specs.back().position[2] + bm.three_d.centre_of_mass[2]};
    // The law in the vertical plane along the tank: (x, z)
    bm.paddle = paddle_motion(scene.paddles[i], m.still_water_depth, {b.three_d.position[0], b.three_d.position[2]},
                              g, m.warnings);
    bm.paddle->drive = i;
    s.paddles.push_back(compiled_drive(*bm.paddle));
    follow_paddle_law_3d(bm, s.paddles, 0.0, b.three_d);  // the law's pose at t = 0
    // At rest at t = 0, as a 2D paddle (compile_bodies.cpp: its state starts
    // at the spec's zero velocity, and the law sets the velocity from the
    // first step's first stage on). With a ramp the law's velocity at t = 0
    // is zero anyway; without one it is not, and the 3D section's first force
    // evaluation would see the paddle moving where the 2D flume's sees it at rest.
    b.three_d.velocity = {0.0, 0.0, 0.0};
    b.three_d.angular_velocity = {0.0, 0.0, 0.0};
    m.bodies.push_back(std::move(bm));
    s.bodies.push_back(b);
  }
}

}  // namespace

void compile_bodies_3d(const Scene& scene, int layers, Model& m, State& s) {
  const double dx = m.spacing;
  std::vector<BodySpec> specs = scene.bodies;  // and the paddles' (compile_paddles_3d)
  std::vector<Quaterniond> start;  // each body's orientation at t = 0

  // Bodies and their initial motion: the centre of mass at X0 + q0 c.
  for (const BodySpec& spec : specs) {
    m.bodies.push_back(make_body_3d(spec, dx, layers));
    const BodyModel& bm = m.bodies.back();
    start.push_back(initial_orientation(spec));
    RigidState3D r;
    r.orientation = start.back();
    r.position = eigen(spec.position) + start.back() * eigen(bm.three_d.centre_of_mass);
    if (spec.motion != MotionType::fixed) {
      r.velocity = eigen(spec.velocity);
      r.angular_velocity = eigen(spec.angular_velocity_3d);
    }
    BodyState b;
    set_rigid_state(r, b.three_d);
    s.bodies.push_back(b);
  }
  compile_paddles_3d(scene, layers, m, s, specs, start);

  // No two bodies may overlap: no particle of one inside another.
  for (std::size_t a = 0; a < m.bodies.size(); ++a) {
    const RigidState3D ra = rigid_state(s.bodies[a].three_d);
    for (std::size_t c = 0; c < m.bodies.size(); ++c) {
      if (a == c) continue;
      for (const Vec3d& off : m.bodies[a].three_d.offsets) {
        const Vector3d w = point_position(ra, eigen(off));
        const Vec3d q = to_body_frame(specs[c], start[c], {w[0], w[1], w[2]});
        if (near_bounds(m.bodies[c].three_d.shape, q, 0) && signed_distance_3d(m.bodies[c].three_d.shape, q) < 0) {
          throw body_error(specs[a], "it overlaps body '" + specs[c].name + "'" +
                                         (specs[c].source_location.empty() ? "" : " (" + specs[c].source_location + ")") +
                                         "; move one of them");
        }
      }
    }
  }

  // Remove the water inside or within half a spacing of a body, renumber what is left.
  ParticleArrays& p = s.particles;
  remove_water_3d(p, [&](double x, double y, double z) {
    for (std::size_t b = 0; b < m.bodies.size(); ++b) {
      const Vec3d q = to_body_frame(specs[b], start[b], {x, y, z});
      const BodyShape3D& shape = m.bodies[b].three_d.shape;
      if (near_bounds(shape, q, 0.5 * dx) && signed_distance_3d(shape, q, 0.5 * dx) < 0.5 * dx) return true;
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
    const std::size_t first = p.size();
    p.resize(first + bm.three_d.offsets.size());
    for (std::size_t k = 0; k < bm.three_d.offsets.size(); ++k) {
      p.kind[first + k] = ParticleKind::body;
      p.id[first + k] = static_cast<std::uint32_t>(first + k);
      p.density[first + k] = static_cast<Real>(m.rest_density);
    }
  }
  place_body_particles_3d(m.bodies, s.bodies, p);

  // Moorings: the attachment from the centre of mass (body frame), the line's
  // length at t = 0 from the attachment's world position X0 + q0 a.
  for (const MooringSpec& spec : scene.moorings) {
    MooringModel line = mooring_line(scene, spec);
    const Vec3d& c = m.bodies[line.body].three_d.centre_of_mass;
    line.anchor = spec.anchor;
    line.attachment = {spec.attachment[0] - c[0], spec.attachment[1] - c[1], spec.attachment[2] - c[2]};
    const Vector3d point = point_position(rigid_state(s.bodies[line.body].three_d), eigen(line.attachment));
    line.initial_length = (point - eigen(line.anchor)).norm();
    m.moorings.push_back(line);
  }
}

}  // namespace flotsam
