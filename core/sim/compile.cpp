// compile(): Scene -> immutable Model + initial State.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/compile_bodies.hpp"
#include "sim/compile_hinges.hpp"
#include "sim/compile_ptos.hpp"
#include "sim/compile_waves.hpp"
#include "sim/initial_fields.hpp"
#include "sim/paddle_absorption.hpp"
#include "sim/sampling.hpp"
#include "sim/simulation.hpp"
#include "sph/tait_eos.hpp"

namespace flotsam {

namespace {

// |v| of a scene vector in the scene's dimension.
double magnitude(const Vec3d& v, int dimension) {
  return dimension == 3 ? std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) : std::hypot(v[0], v[1]);
}

// Largest speed the run should see, for the automatic speed of sound:
// free fall over the deepest water column, water block and initial-flow speeds.
double expected_max_speed(const Scene& scene, const ParticleArrays& p, double row) {
  const int dim = scene.dimension();
  const double g = magnitude(scene.fluid.gravity, dim);
  const std::vector<Real>& height = *p.position(dim - 1);
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::fluid) top = std::max(top, static_cast<double>(height[i]));
  }
  double v = std::sqrt(2.0 * g * (top + 0.5 * row));  // to the water surface
  for (const WaterBlock& b : scene.water) v = std::max(v, magnitude(b.velocity, dim));
  if (scene.initial_flow.type == InitialFlowType::taylor_green) v = std::max(v, scene.initial_flow.speed);
  for (const BodySpec& b : scene.bodies) v = std::max(v, magnitude(b.velocity, dim));
  return v;
}

// What a 3D scene cannot have yet: a CompileError naming it.
void check_3d_support(const Scene& scene) {
  const auto unsupported = [](const std::string& what) {
    throw CompileError(what + " are not simulated in 3D yet (3D cases have water, walls, periodic directions, "
                              "a beach, damping zones, wave gauges, pressure probes, piston and flap paddles, "
                              "free, fixed or constant-velocity bodies and moorings)");
  };
  if (scene.initial_flow.type != InitialFlowType::none) unsupported("initial flows ([initial_flow])");
}

}  // namespace

Compiled compile(const Scene& scene) {
  const int dim = scene.dimension();
  if (dim == 3) check_3d_support(scene);
  Compiled c;
  Model& m = c.model;
  State& s = c.state;
  m.case_name = scene.case_settings.name;
  m.dimension = dim;

  // Fluid constants.
  m.spacing = scene.fluid.spacing;
  m.rest_density = scene.fluid.density;
  const WaterLattice lattice = water_lattice(scene);
  m.particle_mass = m.rest_density * lattice.volume();  // walls too: one mass for all particles
  m.smoothing_length = scene.fluid.smoothing * m.spacing;
  m.support_radius = 2.0 * m.smoothing_length;
  m.gravity = scene.fluid.gravity;
  if (dim == 2) m.gravity[2] = 0.0;  // a 2D scene has no z
  m.kernel = scene.fluid.kernel;
  m.viscosity = scene.fluid.viscosity.model;
  m.artificial_alpha = scene.fluid.viscosity.alpha;
  m.kinematic_viscosity = m.viscosity == ViscosityModel::laminar_sps ? scene.fluid.viscosity.nu : 0.0;
  m.diffusion = scene.fluid.density_diffusion.model;
  m.diffusion_delta = m.diffusion == DiffusionModel::none ? 0.0 : scene.fluid.density_diffusion.delta;
  m.walls = scene.fluid.walls;
  m.integrator = scene.fluid.integrator;
  m.verlet_euler_interval = scene.fluid.verlet_euler_interval;
  m.cfl = scene.fluid.cfl;
  m.shifting = scene.fluid.shifting.model;
  m.shifting_coefficient = scene.fluid.shifting.coefficient;
  m.end_time = scene.case_settings.end_time;
  m.output_interval = scene.case_settings.output_interval;

  // Particles.
  const int layers = wall_layers(m.spacing, m.support_radius);
  s.particles = sample_tank(scene, lattice, layers);
  add_beach(scene, m.spacing, layers, s.particles);
  m.still_water_depth = still_water_depth(scene, lattice);
  compile_bodies(scene, layers, m, s);
  compile_ptos(scene, m, s);
  compile_hinges(scene, m, s);
  place_probes(scene, m);
  if (std::none_of(s.particles.kind.begin(), s.particles.kind.end(),
                   [](ParticleKind k) { return k == ParticleKind::fluid; })) {
    throw CompileError("the scene has no water particles (water_depth and [[water]] blocks are empty at spacing " +
                       std::to_string(m.spacing) + " m)");
  }

  // Speed of sound and equation of state.
  m.sound_speed = scene.fluid.sound_speed > 0 ? scene.fluid.sound_speed
                                              : 10.0 * expected_max_speed(scene, s.particles, lattice.row);
  if (!(m.sound_speed > 0)) {
    throw CompileError("fluid.sound_speed: cannot choose it automatically (no gravity, no flow); set it");
  }
  m.eos_stiffness = m.sound_speed * m.sound_speed * m.rest_density / m.eos_gamma;
  m.background_pressure = scene.fluid.background_pressure;

  // Domain: the tank and its walls, a support radius around them, and as much
  // headroom again above the tank top; periodic directions wrap over [0, L).
  const double wall = layers * m.spacing + m.support_radius;
  const int up = dim - 1;
  for (int d = 0; d < dim; ++d) {
    m.periodic[d] = scene.tank.periodic[d];
    if (m.periodic[d]) {
      m.domain_min[d] = 0.0;
      m.domain_max[d] = scene.tank.size[d];
      m.period[d] = scene.tank.size[d];
    } else {
      m.domain_min[d] = -wall;
      m.domain_max[d] = scene.tank.size[d] + (d != up ? wall : scene.tank.size[d]);
    }
  }

  // Rigid bodies: contact springs as stiff as the water (K = B, Pa = N/m per m per pair).
  m.body_constants = BodyConstants{static_cast<Real>(m.particle_mass), static_cast<Real>(m.spacing),
                                   static_cast<Real>(m.eos_stiffness), {m.gravity[0], m.gravity[1]}};
  m.body_constants.dimension = dim;
  m.body_constants.gravity_3d = m.gravity;
  m.body_contact = !m.bodies.empty();

  // Divergence bounds: density within 30% of rest (as DualSPHysics' RhopOut), speed below c0.
  m.density_min = 0.7 * m.rest_density;
  m.density_max = 1.3 * m.rest_density;
  m.speed_max = m.sound_speed;
  // Walls (x = 0, x = size[0], y = 0) have their first particle layer dx/2 behind the face
  // (sampling.cpp); the open top and periodic directions have none.
  const double inf = std::numeric_limits<double>::infinity();
  for (int d = 0; d < dim; ++d) {
    m.fluid_min[d] = m.periodic[d] ? -inf : -0.5 * m.spacing;
    m.fluid_max[d] = m.periodic[d] || d == up ? inf : scene.tank.size[d] + 0.5 * m.spacing;
  }
  m.wall_top = scene.tank.size[up];

  m.fluid = FluidParameters{m.kernel, m.viscosity, m.diffusion,
                            static_cast<Real>(m.smoothing_length), static_cast<Real>(m.spacing),
                            static_cast<Real>(m.particle_mass), static_cast<Real>(m.sound_speed),
                            static_cast<Real>(m.rest_density), static_cast<Real>(m.eos_stiffness),
                            static_cast<Real>(m.eos_gamma), static_cast<Real>(m.background_pressure),
                            static_cast<Real>(m.artificial_alpha),
                            static_cast<Real>(m.kinematic_viscosity), static_cast<Real>(m.diffusion_delta),
                            {static_cast<Real>(m.gravity[0]), static_cast<Real>(m.gravity[1]),
                             static_cast<Real>(m.gravity[2])},
                            m.dimension, scene.fluid.scheme};

  // Initial density (hydrostatic) and analytic initial flows.
  const TaitEos eos{static_cast<Real>(m.rest_density), static_cast<Real>(m.eos_stiffness),
                    static_cast<Real>(m.eos_gamma), static_cast<Real>(m.background_pressure)};
  set_hydrostatic_density(scene, lattice, eos, s.particles);
  if (scene.tank.water_depth > 0) {
    // The still-water surface as sampled and compressed: the top particle plus half a row.
    const std::vector<Real>& height = *s.particles.position(up);
    double top = -1e300;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      if (s.particles.kind[i] == ParticleKind::fluid) top = std::max(top, static_cast<double>(height[i]));
    }
    m.still_water_surface = top + 0.5 * lattice.row;
    if (dim == 2) impact_start_warnings(scene, m.still_water_surface, m.warnings);  // 2D outlines
  }
  if (scene.initial_flow.type == InitialFlowType::taylor_green) set_taylor_green(scene, eos, s.particles);
  if (scene.initial_flow.type == InitialFlowType::progressive_wave) {
    set_progressive_wave(scene, m.still_water_surface, eos, s.particles);
  }

  // Neighbour grid over the domain.
  std::array<Real, 3> grid_lower{}, grid_upper{};
  for (int d = 0; d < 3; ++d) {
    grid_lower[d] = static_cast<Real>(m.domain_min[d]);
    grid_upper[d] = static_cast<Real>(m.domain_max[d]);
  }
  if (!configure_grid(s.grid, m.dimension, grid_lower, grid_upper, static_cast<Real>(m.support_radius),
                      m.periodic)) {
    throw CompileError("a periodic direction of the tank must be at least 2 kernel supports (" +
                       std::to_string(2 * m.support_radius) + " m) long");
  }

  // Stage list for this scene.
  m.stages = {Stage::neighbour_grid, Stage::fluid_forces, Stage::integrate};
  compile_absorbers(scene, m, s);
  if (!m.absorbers.empty()) m.stages.push_back(Stage::absorption);
  if (!m.bodies.empty()) m.stages.push_back(Stage::body_motion);
  for (const DampingZoneSpec& z : scene.damping_zones) m.damping_zones.push_back({z.x[0], z.x[1], z.strength});
  if (!m.damping_zones.empty()) m.stages.push_back(Stage::damping);
  m.gauges = scene.gauges;
  if (m.shifting != ShiftingModel::none) m.stages.push_back(Stage::shifting);
  m.stages.push_back(Stage::remove_escaped);

  const ParticleCounts counts = count_particles(s);
  m.initial_fluid = counts.fluid;
  m.initial_wall = counts.wall;
  m.initial_body = counts.body;
  return c;
}

ParticleCounts count_particles(const State& state) {
  ParticleCounts c;
  for (ParticleKind k : state.particles.kind) {
    if (k == ParticleKind::fluid) ++c.fluid;
    else if (k == ParticleKind::wall) ++c.wall;
    else ++c.body;
  }
  return c;
}

}  // namespace flotsam
