// Scene: the plain, editable description of a case (what a case file says and
// what the studio edits). SI units, y up, 2D. Every field has its default here;
// the case-file keys are in ../shared/design.md and core/scene/parameters.cpp.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace flotsam {

using Vec2d = std::array<double, 2>;  // (x, y), m or m/s

enum class KernelType { wendland, cubic };
enum class LatticeType { hexagonal, square };
enum class ViscosityModel { artificial, laminar_sps };
enum class DiffusionModel { fourtakas, molteni, none };
enum class IntegratorType { symplectic, verlet };
enum class ShiftingModel { none, fickian, sun_2017 };
enum class WallModel { dynamic, adami_2012 };
enum class InitialFlowType { none, taylor_green, progressive_wave };
enum class ShapeType { wedge, cylinder, box, polygon };
enum class MotionType { free, prescribed, fixed };
enum class PaddleType { piston, flap };
enum class PrescribedType { constant, sinusoid, table };
enum class TableQuantity { position, velocity };
enum class ReferenceKind { dam_break_front, hydrostatic_pressure, floating_equilibrium, taylor_green_decay };

// [case]
struct CaseSettings {
  std::string name = "case";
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
  Vec2d gravity{0.0, -9.81};   // m/s^2
  KernelType kernel = KernelType::wendland;
  double smoothing = 1.3;      // h / spacing
  double sound_speed = 0.0;    // c0, m/s; 0 = automatic (10 x largest expected speed)
  double background_pressure = 0.0;  // p_b added to the EOS, Pa (for flows without a free surface)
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

// [tank]: walls at x = 0, x = size[0], y = 0; open top. A periodic direction
// has no walls: the domain wraps over [0, size[d]).
struct TankSettings {
  Vec2d size{3.0, 2.5};            // m
  double water_depth = 0.0;        // still water up to this height, m (0: none)
  std::array<bool, 2> periodic{false, false};  // case key: periodic = ["x", "y"]
};

// [[water]]: an extra rectangle of water (e.g. a dam-break column)
struct WaterBlock {
  Vec2d min{0.0, 0.0};  // m
  Vec2d max{0.0, 0.0};  // m
  Vec2d velocity{0.0, 0.0};  // initial velocity, m/s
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
  double diameter = 0.5;        // cylinder, m
  double deadrise_deg = 30.0;   // wedge, deg
  double breadth = 0.5;         // wedge, m
  double height = 0.2;          // wedge, m
  Vec2d size{0.5, 0.3};         // box, m
  std::vector<Vec2d> points;    // polygon, body frame, m
};

// [[body]].prescribed: the law of a body with motion = "prescribed"
// (bodies/prescribed_motion.hpp); "constant" moves at `velocity`.
struct PrescribedSpec {
  PrescribedType type = PrescribedType::constant;
  Vec2d amplitude{0.0, 0.0};        // sinusoid: displacement amplitude, m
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
  Vec2d position{0.0, 0.0};      // centre (cylinder, box, polygon origin); keel apex (wedge), m
  double angle_deg = 0.0;        // initial rotation, deg
  std::optional<double> density; // kg/m^3   (exactly one of density, mass)
  std::optional<double> mass;    // kg per metre of width
  MotionType motion = MotionType::free;
  Vec2d velocity{0.0, 0.0};      // initial (free) or constant (prescribed) velocity, m/s
  double angular_velocity = 0.0; // rad/s
  PrescribedSpec prescribed;     // motion law (prescribed)
  std::array<bool, 3> dofs{true, true, true};  // free x, y, rotation
  std::optional<Vec2d> centre_of_mass;     // body frame override, m
  std::optional<double> moment_of_inertia; // kg m^2 per metre override
  std::string source_location;   // "file:line:column" of the [[body]] table, for messages
};

// [[mooring]]
struct MooringSpec {
  std::string body;
  Vec2d anchor{0.0, 0.0};      // world frame, m
  Vec2d attachment{0.0, 0.0};  // body frame, m
  double slack = 0.0;          // extension before the spring bites, m
  double stiffness = 0.0;      // N/m per metre of width
  double damping = 0.0;        // N s/m per metre of width
  std::string source_location;
};

// [[paddle]]
struct PaddleSpec {
  PaddleType type = PaddleType::piston;
  double x = 0.2;            // rest position of the paddle face, m
  double wave_height = 0.1;  // m
  double period = 2.0;       // s
  double ramp = 2.0;         // s
  double hinge_y = 0.0;      // flap hinge height, m
  bool second_order = false; // Madsen 1971 correction
  std::string source_location;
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
};

// [[probe]]
struct ProbeSpec {
  std::string name;
  Vec2d position{0.0, 0.0};  // m
  std::string source_location;
};

// [reference]: what the case's result is measured against (flotsam bench's
// error column, docs/performance.md; the measures are in core/measure):
//   dam_break_front       surge front vs Martin & Moyce 1952 and Koshizuka & Oka 1996
//   hydrostatic_pressure  pressure on the centre line vs the Tait fluid at rest
//   floating_equilibrium  the body's centre height vs Archimedes
//   taylor_green_decay    kinetic-energy decay rate vs 16 pi^2 nu / L^2
struct ReferenceSpec {
  ReferenceKind kind = ReferenceKind::dam_break_front;
};

// The whole case.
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
  std::vector<PaddleSpec> paddles;
  std::vector<DampingZoneSpec> damping_zones;
  std::optional<BeachSpec> beach;
  std::vector<GaugeSpec> gauges;
  std::vector<ProbeSpec> probes;
  std::optional<ReferenceSpec> reference;
};

}  // namespace flotsam
