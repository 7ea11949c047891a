// Scene: the plain, editable description of a case (what a case file says and
// what the studio edits). SI units; 2D (y up) or 3D (z up). Every field has its
// default here; the case-file keys are in ../shared/design.md and
// core/scene/parameters.cpp. Spatial vectors are Vec3d in both dimensions: in
// 2D their component [2] is 0 and never written.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flotsam {

using Vec2d = std::array<double, 2>;  // (x, y), m or m/s; also [from, to] ranges and [t, value] points
using Vec3d = std::array<double, 3>;  // (x, y, z), m or m/s; z = 0 in 2D

// The (x, y) part of a vector, for code that is 2D only.
constexpr Vec2d xy(const Vec3d& v) { return {v[0], v[1]}; }
// A 2D vector as a scene vector (z = 0).
constexpr Vec3d xyz(const Vec2d& v) { return {v[0], v[1], 0.0}; }

// Gravity when a case does not give it: down is -y in 2D, -z in 3D.
constexpr Vec3d default_gravity(int dimension) {
  return dimension == 3 ? Vec3d{0.0, 0.0, -9.81} : Vec3d{0.0, -9.81, 0.0};
}

enum class KernelType { wendland, cubic };
enum class LatticeType { hexagonal, square };
enum class ViscosityModel { artificial, laminar_sps };
enum class DiffusionModel { fourtakas, molteni, none, antuono };
enum class PressureScheme { classic, riemann };  // riemann: Zhang, Hu & Adams 2017 (sph/zhang_hu_adams_2017.hpp)
enum class IntegratorType { symplectic, verlet };
enum class ShiftingModel { none, fickian, sun_2017 };
enum class WallModel { dynamic, adami_2012 };
enum class InitialFlowType { none, taylor_green, progressive_wave };
enum class ShapeType { wedge, cylinder, box, polygon, sphere, mesh };  // polygon 2D only; sphere, mesh 3D only
enum class MotionType { free, prescribed, fixed };
enum class PaddleType { piston, flap };
enum class PtoDof { x, y, rotation };                   // a 2D PTO's degree of freedom (as body dofs)
enum class PtoDof3D { x, y, z, roll, pitch, yaw };     // a 3D PTO's (as 3D body dofs)
enum class SeaSpectrum { regular, jonswap, pierson_moskowitz };
enum class PrescribedType { constant, sinusoid, table };
enum class TableQuantity { position, velocity };
enum class ProjectionType { perspective, orthographic };
enum class WaterLook { surface, particles, none };
enum class SurfaceColor { field, plain };
enum class SliceNormal { none, x, y, z };
enum class ReferenceKind { dam_break_front, hydrostatic_pressure, floating_equilibrium, taylor_green_decay,
                           dam_break_3d };

// [case]
struct CaseSettings {
  std::string name = "case";
  int dimension = 2;             // 2 or 3; in a file, optional: else the length of tank.size
  double end_time = 1.0;         // s
  double output_interval = 0.02; // s between recorded frames and CSV rows
};

// [fluid].viscosity
struct ViscositySettings {
  ViscosityModel model = ViscosityModel::artificial;
  double alpha = 0.01;  // Monaghan artificial viscosity coefficient, -
  double nu = 1.0e-6;   // kinematic viscosity for laminar_sps, m^2/s
};

// [fluid].density_diffusion
struct DensityDiffusionSettings {
  DiffusionModel model = DiffusionModel::fourtakas;
  double delta = 0.1;  // diffusion coefficient, -
};

// [fluid].shifting: particle shifting (fickian: Lind et al. 2012, Skillen et al. 2013;
// sun_2017: the delta-plus-SPH shifting of Sun et al. 2017, coefficient fixed by the paper)
struct ShiftingSettings {
  ShiftingModel model = ShiftingModel::none;
  double coefficient = 2.0;  // A in dr = -A h |v| dt grad C, -
};

// [fluid]
struct FluidSettings {
  double spacing = 0.02;       // particle spacing dx, m (area per fluid particle dx^2)
  // Initial arrangement of the water. A square lattice under pressure is an
  // unstable equilibrium of the SPH momentum equation (rows shear and the
  // particles rearrange, releasing energy); the hexagonal one is stable.
  LatticeType lattice = LatticeType::hexagonal;
  double density = 1000.0;     // rest density rho0, kg/m^3
  Vec3d gravity = default_gravity(2);  // m/s^2 (the loader uses default_gravity(dimension))
  KernelType kernel = KernelType::wendland;
  double smoothing = 1.3;      // h / spacing
  double sound_speed = 0.0;    // c0, m/s; 0 = automatic (10 x largest expected speed)
  double background_pressure = 0.0;  // p_b added to the EOS, Pa (for flows without a free surface)
  // The pair terms of continuity and momentum: classic (Monaghan's symmetric
  // pressure term, plus the viscosity and density diffusion below) or riemann
  // (Zhang, Hu & Adams 2017: a pairwise Riemann solver with a low-dissipation
  // limiter; needs density_diffusion.model = "none").
  PressureScheme scheme = PressureScheme::classic;
  ViscositySettings viscosity;
  DensityDiffusionSettings density_diffusion;
  ShiftingSettings shifting;
  // Pressure of the fixed walls' particles (tank, beach): integrated by
  // continuity like the water's (dynamic boundary particles, Crespo et al.
  // 2007), or extrapolated from the water each step (Adami et al. 2012, as
  // the bodies' always are). Dynamic walls keep their density at or above the
  // rest density, so a wall that the water (or a paddle's foot) leaves and
  // covers again, cycle after cycle, ratchets its pressure up.
  WallModel walls = WallModel::dynamic;
  IntegratorType integrator = IntegratorType::symplectic;
  int verlet_euler_interval = 40;  // Verlet: an Euler step every N steps
  double cfl = 0.2;            // Courant number of the variable time step, -
};

// [tank]: walls at x = 0, x = size[0], y = 0 (2D; 3D also y = size[1] and
// z = 0); open top. A periodic direction has no walls: the domain wraps over
// [0, size[d]). The number of components of size is the case's dimension.
struct TankSettings {
  Vec3d size{3.0, 2.5, 0.0};       // m (2D: width, height; 3D: length x, breadth y, height z)
  double water_depth = 0.0;        // still water up to this height, m (0: none)
  std::array<bool, 3> periodic{false, false, false};  // case key: periodic = ["x", "y"] ("z" in 3D)
};

// [[water]]: an extra rectangle of water (e.g. a dam-break column)
struct WaterBlock {
  Vec3d min{0.0, 0.0, 0.0};  // m
  Vec3d max{0.0, 0.0, 0.0};  // m
  Vec3d velocity{0.0, 0.0, 0.0};  // initial velocity, m/s
};

// [initial_flow]: an analytic initial velocity/pressure field over all water
struct InitialFlow {
  InitialFlowType type = InitialFlowType::none;
  double speed = 1.0;  // velocity amplitude U, m/s (taylor_green)
  double amplitude = 0.05;  // wave amplitude a = H / 2, m (progressive_wave; wavelength = tank width)
};

// [[body]].shape
struct ShapeSpec {
  ShapeType type = ShapeType::cylinder;
  double diameter = 0.5;        // cylinder, sphere, m
  double deadrise_deg = 30.0;   // wedge, deg
  double breadth = 0.5;         // wedge, m
  double height = 0.2;          // wedge, m
  Vec3d size{0.5, 0.3, 0.0};    // box, m
  std::vector<Vec2d> points;    // polygon (2D), body frame, m
  double length = 1.0;          // 3D cylinder (along axis), 3D wedge (extruded along y), m
  Vec3d axis{0.0, 1.0, 0.0};    // 3D cylinder axis, body frame
  std::string file;             // 3D mesh: surface file as written in the case (relative to it)
  std::string resolved_file;    // the same resolved against the case file's folder (not a key)
};

// [[body]].prescribed: the law of a body with motion = "prescribed"
// (bodies/prescribed_motion.hpp); "constant" moves at `velocity`.
struct PrescribedSpec {
  PrescribedType type = PrescribedType::constant;
  Vec3d amplitude{0.0, 0.0, 0.0};   // sinusoid: displacement amplitude, m
  double angle_amplitude_deg = 0.0; // sinusoid: rotation amplitude, deg
  double period = 1.0;              // sinusoid, s
  double phase_deg = 0.0;           // sinusoid, deg
  TableQuantity of = TableQuantity::position;  // table: the values are displacements or velocities
  std::vector<Vec2d> x, y, angle_deg;  // table: [time s, value] points (m, m/s; deg, deg/s)
};

// [[body]]
struct BodySpec {
  std::string name;
  ShapeSpec shape;
  Vec3d position{0.0, 0.0, 0.0}; // centre (cylinder, box, polygon origin, sphere); keel apex (wedge), m
  double angle_deg = 0.0;        // 2D: initial rotation, deg
  Vec3d orientation{0.0, 0.0, 0.0};  // 3D: initial [roll, pitch, yaw], deg
  std::optional<double> density; // kg/m^3   (exactly one of density, mass)
  std::optional<double> mass;    // kg per metre of width
  MotionType motion = MotionType::free;
  Vec3d velocity{0.0, 0.0, 0.0}; // initial (free) or constant (prescribed) velocity, m/s
  double angular_velocity = 0.0; // 2D: rad/s
  Vec3d angular_velocity_3d{0.0, 0.0, 0.0};  // 3D: about x, y, z, rad/s (case key angular_velocity)
  PrescribedSpec prescribed;     // motion law (prescribed)
  std::array<bool, 3> dofs{true, true, true};  // 2D: free x, y, rotation
  std::array<bool, 6> dofs_3d{true, true, true, true, true, true};  // 3D: x, y, z, roll, pitch, yaw (case key dofs)
  std::optional<Vec3d> centre_of_mass;     // body frame override, m
  std::optional<double> moment_of_inertia; // kg m^2 per metre override
  std::string source_location;   // "file:line:column" of the [[body]] table, for messages
  bool outline_pressure = false; // 2D: write outline_<name>.csv, the pressure along the outline (measure/body_outline.hpp)
};

// [[mooring]]
struct MooringSpec {
  std::string body;
  Vec3d anchor{0.0, 0.0, 0.0};      // world frame, m
  Vec3d attachment{0.0, 0.0, 0.0};  // body frame, m
  double slack = 0.0;          // extension before the spring bites, m
  double stiffness = 0.0;      // N/m (3D: the whole line), N/m per metre of width (2D)
  double damping = 0.0;        // N s/m (3D), N s/m per metre of width (2D)
  std::string source_location;
};

// [[pto]]: a power take-off on one degree of freedom of a free body,
// relative to the fixed frame (bodies/power_take_off.hpp):
//   F = -c v - k (q - q0) - f_c tanh(v / v_f)
// on the coordinate q (position along x, y, z or the angle about an axis)
// and its rate v; the absorbed power is P = -F v. 2D: per metre of width.
struct PtoSpec {
  std::string body;
  PtoDof dof = PtoDof::y;             // 2D: x, y or rotation
  PtoDof3D dof_3d = PtoDof3D::z;      // 3D: x, y, z, roll, pitch or yaw (case key dof)
  double damping = 0.0;               // c: N s/m or N m s/rad (2D: per metre of width)
  double stiffness = 0.0;             // k: N/m or N m/rad (2D: per metre of width)
  double friction = 0.0;              // f_c: Coulomb force, N or N m (2D: per metre of width)
  double friction_velocity = 1.0e-3;  // v_f: the speed (m/s or rad/s) over which the friction's sign is smoothed
  std::optional<Vec2d> window;        // [t0, t1] of summary.json's mean_power and energy, s (unset: second half of the run)
  std::string source_location;
};

// [[hinge]]: a body pinned to the fixed frame at a point, about which alone
// it turns (bodies/hinge_joint.hpp; 2D). A hinge replaces the body's dofs.
// `to` names another body to pin it to instead: not supported yet (refused).
struct HingeSpec {
  std::string body;
  Vec3d point{0.0, 0.0, 0.0};  // the hinge, world frame, m
  std::string to;              // the body it is pinned to ("": the fixed frame)
  std::string source_location;
};

// [[paddle]]
// [[paddle]] waves = { ... }: an irregular sea or a focused wave group
// (waves/wave_components.hpp) instead of regular waves. `spectrum` regular:
// the paddle's wave_height and period make regular waves.
struct WavesSpec {
  SeaSpectrum spectrum = SeaSpectrum::regular;
  std::optional<double> hs;          // significant wave height Hm0, m (random sea)
  double tp = 1.0;                   // peak period, s
  double gamma = 3.3;                // JONSWAP peak enhancement, -
  int seed = 1;                      // draws the random phases
  bool focused = false;              // a focused group (NewWave) instead of a random sea
  std::optional<double> amplitude;   // the group's crest at focus, m
  std::optional<double> focus_x;     // where the group focuses, m
  std::optional<double> focus_time;  // when, s
  int components = 256;              // frequencies from 0.5 to 3 peak frequencies
};

struct PaddleSpec {
  PaddleType type = PaddleType::piston;
  double x = 0.2;            // rest position of the paddle face, m
  std::optional<double> wave_height;  // regular waves' H, m (required for regular waves)
  std::optional<double> period;       // regular waves' T, s (required for regular waves)
  double ramp = 2.0;         // s
  double hinge_y = 0.0;      // flap hinge height, m
  bool second_order = false; // Madsen 1971 correction
  std::string source_location{};
  WavesSpec waves{};         // an irregular sea (last: {type, x, ...} initialisers stay as they were)
  bool absorption = false;   // active absorption at the face (Schaffer & Klopman 2000; pistons)
};

// [[damping_zone]]
struct DampingZoneSpec {
  Vec2d x{0.0, 0.0};       // m, damping grows from x[0] to x[1]
  double strength = 1.0;   // -
  std::string source_location;
};

// [beach]
struct BeachSpec {
  double toe_x = 0.0;  // m
  double slope = 0.1;  // rise over run, -
};

// [[gauge]]
struct GaugeSpec {
  std::string name;
  double x = 0.0;  // m
  std::string source_location;
  double y = 0.0;  // 3D only, m (last: {name, x, source_location} initialisers stay 2D)
};

// Where a probe measures (probe.on).
enum class ProbeMount { water, wall };

// [[probe]]: an interior pressure probe, or (with `on`) a pressure sensor
// flush in a tank wall that measures the pressure on the wall's face
// (measure/wall_sensor.hpp).
struct ProbeSpec {
  std::string name;
  Vec3d position{0.0, 0.0, 0.0};  // m
  std::string source_location;
  ProbeMount on = ProbeMount::water;  // an interior probe, or a sensor on the nearest tank wall
  double diameter = 0.0;          // sensor face diameter the reading is averaged over, m (0: a point)
  // Set by compile() for a sensor (sim/compile_waves.hpp): the unit normal of
  // its wall face, pointing into the water.
  Vec3d normal{0.0, 0.0, 0.0};
};

// [reference]: what the case's result is measured against (flotsam bench's
// error column, docs/performance.md; the measures are in core/measure):
//   dam_break_front       surge front vs Martin & Moyce 1952 and Koshizuka & Oka 1996
//   hydrostatic_pressure  pressure on the centre line vs the Tait fluid at rest
//   floating_equilibrium  the body's centre height vs Archimedes
//   taylor_green_decay    kinetic-energy decay rate vs 16 pi^2 nu / L^2
//   dam_break_3d          3D dam break against an obstacle: front and water heights at three
//                         stations vs DualSPHysics 5.4 (refdata dualsphysics_dambreak3d.txt)
struct ReferenceSpec {
  ReferenceKind kind = ReferenceKind::dam_break_front;
};

// [view] (3D): the camera of the run's pictures (render/camera.hpp frames
// what is not given: the tank whole in the picture, seen from the front left
// above; docs/rendering.md)
struct ViewSpec {
  ProjectionType projection = ProjectionType::perspective;
  std::optional<Vec3d> position;  // the eye, m (unset: on the default direction, at the distance that frames the tank)
  std::optional<Vec3d> target;    // the point looked at, m (unset: the tank's centre)
  std::optional<Vec3d> up;        // what is up in the picture (unset: z)
  double fov_deg = 30.0;          // perspective: vertical field of view, deg
  std::optional<double> height;   // orthographic: the height the picture shows, m (unset: the tank framed)
  WaterLook water = WaterLook::surface;          // the water as its free surface, as particles, or not at all
  SurfaceColor surface_color = SurfaceColor::field;  // the surface coloured by the frame's field or plain water blue
  // slice = { normal = "y", at = 0.15 }: the field on a plane across the
  // basin, the water on the eye's side of it cut away
  struct Slice {
    SliceNormal normal = SliceNormal::none;
    std::optional<double> at;  // m along the normal (unset: the tank's middle)
  } slice;
};

// The whole case.
// The kind of scene the numerical defaults were chosen for, and the
// [fluid] keys they set because the case left them out (scene_numerics.hpp).
struct NumericsChoice {
  std::string profile = "free_surface_flow";  // waves, periodic_flow, still_water, free_surface_flow
  std::string reason;                          // what in the scene chose it, e.g. "paddle 'wavemaker'"
  std::vector<std::pair<std::string, std::string>> applied;  // key, TOML value text
};

struct Scene {
  std::string source_path;  // file the scene was loaded from ("" if built in code)
  std::string source_text;  // the case text as loaded (recorded with the run)
  CaseSettings case_settings;
  FluidSettings fluid;
  TankSettings tank;
  std::vector<WaterBlock> water;
  InitialFlow initial_flow;
  std::vector<BodySpec> bodies;
  std::vector<MooringSpec> moorings;
  std::vector<PtoSpec> ptos;
  std::vector<HingeSpec> hinges;
  std::vector<PaddleSpec> paddles;
  std::vector<DampingZoneSpec> damping_zones;
  std::optional<BeachSpec> beach;
  std::vector<GaugeSpec> gauges;
  std::vector<ProbeSpec> probes;
  std::optional<ReferenceSpec> reference;
  std::optional<ViewSpec> view;
  NumericsChoice numerics;  // set by the loader: what the numerical defaults followed

  int dimension() const { return case_settings.dimension; }
};

// An empty scene of the given dimension (2 or 3) with that dimension's
// defaults: gravity down the last axis and a tank of that many sides.
inline Scene make_scene(int dimension) {
  Scene s;
  s.case_settings.dimension = dimension;
  s.fluid.gravity = default_gravity(dimension);
  if (dimension == 3) s.tank.size = {3.0, 1.0, 2.5};
  return s;
}

}  // namespace flotsam
