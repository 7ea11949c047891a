// The descriptor tables: every case-file key, its range, unit and meaning.
// Enum choices are listed in the enum's declaration order (index = value).
#include "scene/parameters.hpp"

#include <algorithm>

namespace flotsam {
namespace {

// Enum names as written in case files.
constexpr std::string_view kernel_names[] = {"wendland", "cubic"};
constexpr std::string_view lattice_names[] = {"hexagonal", "square"};
constexpr std::string_view viscosity_names[] = {"artificial", "laminar_sps"};
constexpr std::string_view diffusion_names[] = {"fourtakas", "molteni", "none", "antuono"};
constexpr std::string_view scheme_names[] = {"classic", "riemann"};
constexpr std::string_view integrator_names[] = {"symplectic", "verlet"};
constexpr std::string_view shifting_names[] = {"none", "fickian", "sun_2017"};
constexpr std::string_view wall_names[] = {"dynamic", "adami_2012"};
constexpr std::string_view initial_flow_names[] = {"none", "taylor_green", "progressive_wave"};
constexpr std::string_view shape_names[] = {"wedge", "cylinder", "box", "polygon", "sphere", "mesh"};
constexpr unsigned shape_dimensions[] = {in_both, in_both, in_both, in_2d, in_3d, in_3d};
constexpr std::string_view motion_names[] = {"free", "prescribed", "fixed"};
constexpr std::string_view paddle_names[] = {"piston", "flap"};
constexpr std::string_view spectrum_names[] = {"regular", "jonswap", "pierson_moskowitz"};
constexpr std::string_view prescribed_names[] = {"constant", "sinusoid", "table"};
constexpr std::string_view table_quantity_names[] = {"position", "velocity"};
constexpr std::string_view axis_names[] = {"x", "y", "z"};
constexpr unsigned axis_dimensions[] = {in_both, in_both, in_3d};
constexpr std::string_view dof_names[] = {"x", "y", "rotation"};
constexpr std::string_view dof_3d_names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
constexpr std::string_view pto_dof_names[] = {"x", "y", "rotation"};  // PtoDof order
constexpr std::string_view probe_mount_names[] = {"water", "wall"};
constexpr std::string_view reference_names[] = {"dam_break_front", "hydrostatic_pressure", "floating_equilibrium",
                                                "taylor_green_decay", "dam_break_3d"};
constexpr std::string_view projection_names[] = {"perspective", "orthographic"};
constexpr std::string_view water_look_names[] = {"surface", "particles", "none"};
constexpr std::string_view surface_color_names[] = {"field", "plain"};
constexpr std::string_view slice_normal_names[] = {"none", "x", "y", "z"};

}  // namespace

// [case]
std::span<const Param<CaseSettings>> case_parameters() {
  using C = CaseSettings;
  static constexpr Param<C> params[] = {
      param<&C::name>({.key = "name", .description = "case name, used in outputs"}),
      param<&C::end_time>({.key = "end_time", .unit = "s",
                           .description = "simulated time to run to", .range = positive()}),
      param<&C::output_interval>({.key = "output_interval", .unit = "s",
                                  .description = "time between recorded frames and CSV rows",
                                  .range = positive()}),
      param<&C::dimension>({.key = "dimension",
                            .description = "2 or 3; if not given, the number of components of tank.size",
                            .range = closed(2.0, 3.0)}),
  };
  return params;
}

// [fluid], with the inline tables viscosity and density_diffusion
std::span<const Param<FluidSettings>> fluid_parameters() {
  using F = FluidSettings;
  using V = ViscositySettings;
  using D = DensityDiffusionSettings;
  using S = ShiftingSettings;
  static constexpr Param<F> params[] = {
      param<&F::spacing>({.key = "spacing", .unit = "m", .description = "particle spacing dx",
                          .range = positive(), .required = true}),
      param<&F::lattice>({.key = "lattice", .description = "initial arrangement of the water particles",
                          .choices = lattice_names}),
      param<&F::density>({.key = "density", .unit = "kg/m^3",
                          .description = "rest density of the water", .range = positive()}),
      param<&F::gravity>({.key = "gravity", .unit = "m/s^2",
                          .description = "gravitational acceleration"}),
      param<&F::kernel>({.key = "kernel", .description = "smoothing kernel",
                         .choices = kernel_names}),
      param<&F::smoothing>({.key = "smoothing", .description = "smoothing length h / spacing",
                            .range = closed(1.0, 3.0)}),
      param<&F::sound_speed>({.key = "sound_speed", .unit = "m/s",
                              .description = "numerical speed of sound c0; 0 = automatic",
                              .range = non_negative()}),
      param<&F::background_pressure>(
          {.key = "background_pressure", .unit = "Pa",
           .description = "pressure added to the equation of state (0 with a free surface)",
           .range = non_negative()}),
      param<&F::scheme>({.key = "scheme",
                         .description = "pair terms of continuity and momentum: classic, or riemann (Zhang, Hu & "
                                        "Adams 2017, a Riemann solver with a low-dissipation limiter; needs "
                                        "density_diffusion.model = \"none\")",
                         .choices = scheme_names}),
      param<&F::viscosity, &V::model>({.key = "viscosity.model", .description = "viscosity model",
                                       .choices = viscosity_names, .selector = true}),
      param<&F::viscosity, &V::alpha>(
          {.key = "viscosity.alpha", .description = "artificial viscosity coefficient",
           .range = non_negative(), .applies_to = only(ViscosityModel::artificial)}),
      param<&F::viscosity, &V::nu>(
          {.key = "viscosity.nu", .unit = "m^2/s", .description = "kinematic viscosity",
           .range = non_negative(), .applies_to = only(ViscosityModel::laminar_sps)}),
      param<&F::density_diffusion, &D::model>(
          {.key = "density_diffusion.model",
           .description = "density diffusion term: fourtakas (Fourtakas et al. 2019), molteni (Molteni & "
                          "Colagrossi 2009), antuono (delta-SPH, Antuono et al. 2010; with shifting.model = "
                          "sun_2017 it is delta-plus-SPH, Sun et al. 2017) or none",
           .choices = diffusion_names, .selector = true}),
      param<&F::density_diffusion, &D::delta>(
          {.key = "density_diffusion.delta", .description = "density diffusion coefficient",
           .range = non_negative(),
           .applies_to = only(DiffusionModel::fourtakas, DiffusionModel::molteni, DiffusionModel::antuono)}),
      param<&F::shifting, &S::model>(
          {.key = "shifting.model",
           .description = "particle shifting (confined flows); sun_2017 with density_diffusion.model = "
                          "antuono is delta-plus-SPH (Sun et al. 2017)",
           .choices = shifting_names, .selector = true}),
      param<&F::shifting, &S::coefficient>(
          {.key = "shifting.coefficient", .description = "shifting coefficient A",
           .range = non_negative(), .applies_to = only(ShiftingModel::fickian)}),
      param<&F::walls>({.key = "walls",
                        .description = "pressure of the fixed walls: dynamic (by continuity) or adami_2012 "
                                       "(extrapolated from the water)",
                        .choices = wall_names}),
      param<&F::integrator>({.key = "integrator", .description = "time integrator",
                             .choices = integrator_names}),
      param<&F::verlet_euler_interval>(
          {.key = "verlet_euler_interval", .description = "Verlet: an Euler step every N steps",
           .range = at_least(1.0)}),
      param<&F::cfl>({.key = "cfl", .description = "Courant number of the time step",
                      .range = open_closed(0.0, 1.0)}),
  };
  return params;
}

// [tank]
std::span<const Param<TankSettings>> tank_parameters() {
  using T = TankSettings;
  static constexpr Param<T> params[] = {
      param<&T::size>({.key = "size", .unit = "m",
                       .description = "width and height (2D) or length, breadth and height (3D); "
                                      "its length is the case's dimension",
                       .range = positive(), .required = true}),
      param<&T::water_depth>({.key = "water_depth", .unit = "m",
                              .description = "still water depth; 0 = none",
                              .range = non_negative()}),
      param<&T::periodic>({.key = "periodic", .description = "periodic directions (no walls)",
                           .choices = axis_names, .choice_dimensions = axis_dimensions}),
  };
  return params;
}

// [[water]]
std::span<const Param<WaterBlock>> water_parameters() {
  using W = WaterBlock;
  static constexpr Param<W> params[] = {
      param<&W::min>({.key = "min", .unit = "m", .description = "lower left corner",
                      .required = true}),
      param<&W::max>({.key = "max", .unit = "m", .description = "upper right corner",
                      .required = true}),
      param<&W::velocity>({.key = "velocity", .unit = "m/s", .description = "initial velocity"}),
  };
  return params;
}

// [initial_flow]
std::span<const Param<InitialFlow>> initial_flow_parameters() {
  using I = InitialFlow;
  static constexpr Param<I> params[] = {
      param<&I::type>({.key = "type", .description = "analytic initial flow",
                       .choices = initial_flow_names, .selector = true}),
      param<&I::speed>({.key = "speed", .unit = "m/s", .description = "velocity amplitude U",
                        .range = positive(),
                        .applies_to = only(InitialFlowType::taylor_green)}),
      param<&I::amplitude>({.key = "amplitude", .unit = "m",
                            .description = "wave amplitude H / 2 (one wavelength over the periodic tank)",
                            .range = positive(), .applies_to = only(InitialFlowType::progressive_wave)}),
  };
  return params;
}

// [[body]], with the inline table shape (its keys depend on shape.type)
std::span<const Param<BodySpec>> body_parameters() {
  using B = BodySpec;
  using S = ShapeSpec;
  using P = PrescribedSpec;
  static constexpr Param<B> params[] = {
      param<&B::name>({.key = "name", .description = "unique body name", .required = true}),
      param<&B::shape, &S::type>({.key = "shape.type", .description = "shape of the body",
                                  .choices = shape_names, .required = true, .selector = true,
                                  .choice_dimensions = shape_dimensions}),
      param<&B::shape, &S::diameter>({.key = "shape.diameter", .unit = "m",
                                      .description = "cylinder or sphere diameter", .range = positive(),
                                      .required = true,
                                      .applies_to = only(ShapeType::cylinder, ShapeType::sphere)}),
      param<&B::shape, &S::length>({.key = "shape.length", .unit = "m",
                                    .description = "cylinder length along its axis; wedge length along y",
                                    .range = positive(), .required = true,
                                    .applies_to = only(ShapeType::cylinder, ShapeType::wedge),
                                    .dimensions = in_3d,
                                    .dimension_hint = "a 2D body is a section, per metre of width"}),
      param<&B::shape, &S::axis>({.key = "shape.axis", .description = "cylinder axis, body frame",
                                  .applies_to = only(ShapeType::cylinder), .dimensions = in_3d,
                                  .dimension_hint = "a 2D cylinder's axis is z, out of the plane"}),
      param<&B::shape, &S::deadrise_deg>({.key = "shape.deadrise_deg", .unit = "deg",
                                          .description = "wedge deadrise angle",
                                          .range = open(0.0, 90.0), .required = true,
                                          .applies_to = only(ShapeType::wedge)}),
      param<&B::shape, &S::breadth>({.key = "shape.breadth", .unit = "m",
                                     .description = "wedge breadth at the top",
                                     .range = positive(), .required = true,
                                     .applies_to = only(ShapeType::wedge)}),
      param<&B::shape, &S::height>({.key = "shape.height", .unit = "m",
                                    .description = "wedge height above the keel",
                                    .range = positive(), .required = true,
                                    .applies_to = only(ShapeType::wedge)}),
      param<&B::shape, &S::size>({.key = "shape.size", .unit = "m",
                                  .description = "box sides along x, y (and z in 3D)", .range = positive(),
                                  .required = true, .applies_to = only(ShapeType::box)}),
      param<&B::shape, &S::points>({.key = "shape.points", .unit = "m",
                                    .description = "polygon vertices, body frame",
                                    .required = true, .applies_to = only(ShapeType::polygon)}),
      param<&B::shape, &S::file>({.key = "shape.file",
                                  .description = "surface mesh file, relative to the case file",
                                  .required = true, .applies_to = only(ShapeType::mesh)}),
      param<&B::position>({.key = "position", .unit = "m",
                           .description = "centre (cylinder, box, polygon, sphere); keel apex (wedge)",
                           .required = true}),
      param<&B::angle_deg>({.key = "angle_deg", .unit = "deg", .description = "initial rotation",
                            .dimensions = in_2d,
                            .dimension_hint = "a 3D body takes orientation = [roll, pitch, yaw] (deg)"}),
      param<&B::orientation>({.key = "orientation", .unit = "deg",
                              .description = "initial [roll, pitch, yaw]", .dimensions = in_3d,
                              .dimension_hint = "a 2D body takes angle_deg (deg)"}),
      param<&B::density>({.key = "density", .unit = "kg/m^3",
                          .description = "body density (or give mass)", .range = positive()}),
      param<&B::mass>({.key = "mass", .unit = "kg/m",
                       .description = "mass per metre of width (or give density)",
                       .range = positive()}),
      param<&B::motion>({.key = "motion", .description = "how the body moves",
                         .choices = motion_names}),
      param<&B::velocity>({.key = "velocity", .unit = "m/s",
                           .description = "initial (free) or constant (prescribed) velocity"}),
      param<&B::angular_velocity>({.key = "angular_velocity", .unit = "rad/s",
                                   .description = "initial or constant angular velocity",
                                   .dimensions = in_2d}),
      param<&B::angular_velocity_3d>({.key = "angular_velocity", .unit = "rad/s",
                                      .description = "initial or constant angular velocity about x, y, z",
                                      .dimensions = in_3d}),
      param<&B::prescribed, &P::type>({.key = "prescribed.type", .description = "prescribed motion law",
                                       .choices = prescribed_names, .selector = true}),
      param<&B::prescribed, &P::amplitude>({.key = "prescribed.amplitude", .unit = "m",
                                            .description = "sinusoid: displacement amplitude",
                                            .applies_to = only(PrescribedType::sinusoid)}),
      param<&B::prescribed, &P::angle_amplitude_deg>(
          {.key = "prescribed.angle_amplitude_deg", .unit = "deg",
           .description = "sinusoid: rotation amplitude about the centre of mass",
           .applies_to = only(PrescribedType::sinusoid)}),
      param<&B::prescribed, &P::period>({.key = "prescribed.period", .unit = "s",
                                         .description = "sinusoid: period", .range = positive(),
                                         .required = true, .applies_to = only(PrescribedType::sinusoid)}),
      param<&B::prescribed, &P::phase_deg>({.key = "prescribed.phase_deg", .unit = "deg",
                                            .description = "sinusoid: phase at t = 0",
                                            .applies_to = only(PrescribedType::sinusoid)}),
      param<&B::prescribed, &P::of>({.key = "prescribed.of", .description = "table: what the values are",
                                     .choices = table_quantity_names,
                                     .applies_to = only(PrescribedType::table)}),
      param<&B::prescribed, &P::x>({.key = "prescribed.x", .unit = "s, m",
                                    .description = "table: [time, x displacement or velocity] points",
                                    .applies_to = only(PrescribedType::table)}),
      param<&B::prescribed, &P::y>({.key = "prescribed.y", .unit = "s, m",
                                    .description = "table: [time, y displacement or velocity] points",
                                    .applies_to = only(PrescribedType::table)}),
      param<&B::prescribed, &P::angle_deg>({.key = "prescribed.angle_deg", .unit = "s, deg",
                                            .description = "table: [time, rotation or its rate] points",
                                            .applies_to = only(PrescribedType::table)}),
      param<&B::dofs>({.key = "dofs", .description = "free degrees of freedom",
                       .choices = dof_names, .dimensions = in_2d}),
      param<&B::dofs_3d>({.key = "dofs", .description = "free degrees of freedom",
                          .choices = dof_3d_names, .dimensions = in_3d}),
      param<&B::centre_of_mass>({.key = "centre_of_mass", .unit = "m",
                                 .description = "centre of mass override, body frame"}),
      param<&B::moment_of_inertia>({.key = "moment_of_inertia", .unit = "kg m^2/m",
                                    .description = "moment of inertia override",
                                    .range = positive()}),
      param<&B::outline_pressure>({.key = "outline_pressure",
                                   .description = "write the pressure along the outline at each output time "
                                                  "(outline_<name>.csv)",
                                   .dimensions = in_2d,
                                   .dimension_hint = "the pressure along a body's outline is 2D only so far"}),
  };
  return params;
}

// [[mooring]]
std::span<const Param<MooringSpec>> mooring_parameters() {
  using M = MooringSpec;
  static constexpr Param<M> params[] = {
      param<&M::body>({.key = "body", .description = "name of the moored body",
                       .required = true}),
      param<&M::anchor>({.key = "anchor", .unit = "m", .description = "anchor point, world frame",
                         .required = true}),
      param<&M::attachment>({.key = "attachment", .unit = "m",
                             .description = "attachment point, body frame (from the body's position)"}),
      param<&M::slack>({.key = "slack", .unit = "m",
                        .description = "extension before the spring bites",
                        .range = non_negative()}),
      param<&M::stiffness>({.key = "stiffness", .unit = "N/m (2D: N/m/m)",
                            .description = "spring stiffness: the whole line's in 3D, per metre of width in 2D",
                            .range = non_negative(), .required = true}),
      param<&M::damping>({.key = "damping", .unit = "N s/m (2D: N s/m/m)",
                          .description = "damping: the whole line's in 3D, per metre of width in 2D",
                          .range = non_negative()}),
  };
  return params;
}

// [[pto]]
std::span<const Param<PtoSpec>> pto_parameters() {
  using T = PtoSpec;
  static constexpr Param<T> params[] = {
      param<&T::body>({.key = "body", .description = "name of the free body the PTO acts on", .required = true}),
      param<&T::dof>({.key = "dof", .description = "the degree of freedom it acts on (one of the body's dofs)",
                      .choices = pto_dof_names, .required = true, .dimensions = in_2d,
                      .dimension_hint = "a 3D PTO takes x, y, z, roll, pitch or yaw"}),
      param<&T::dof_3d>({.key = "dof", .description = "the degree of freedom it acts on (one of the body's dofs)",
                         .choices = dof_3d_names, .required = true, .dimensions = in_3d,
                         .dimension_hint = "a 2D PTO takes x, y or rotation"}),
      param<&T::damping>({.key = "damping", .unit = "N s/m or N m s/rad (2D: per metre)",
                          .description = "linear damping c: F = -c v", .range = non_negative(), .required = true}),
      param<&T::stiffness>({.key = "stiffness", .unit = "N/m or N m/rad (2D: per metre)",
                            .description = "spring k about the starting position: F = -k (q - q0)",
                            .range = non_negative()}),
      param<&T::friction>({.key = "friction", .unit = "N or N m (2D: per metre)",
                           .description = "Coulomb friction f_c: F = -f_c tanh(v / friction_velocity)",
                           .range = non_negative()}),
      param<&T::friction_velocity>({.key = "friction_velocity", .unit = "m/s or rad/s",
                                    .description = "speed over which the friction's sign is smoothed",
                                    .range = positive()}),
      param<&T::window>({.key = "window", .unit = "s",
                         .description = "[t0, t1] of the mean power and energy (default: the second half of the run)"}),
  };
  return params;
}

// [[hinge]]
std::span<const Param<HingeSpec>> hinge_parameters() {
  using H = HingeSpec;
  static constexpr Param<H> params[] = {
      param<&H::body>({.key = "body", .description = "name of the free body pinned at the hinge", .required = true}),
      param<&H::point>({.key = "point", .unit = "m", .description = "the hinge, world frame", .required = true}),
      param<&H::to>({.key = "to", .description = "another body to pin it to (not supported yet; leave out: the fixed frame)"}),
  };
  return params;
}

// [[paddle]]
std::span<const Param<PaddleSpec>> paddle_parameters() {
  using P = PaddleSpec;
  using W = WavesSpec;
  constexpr unsigned kIrregular = only(SeaSpectrum::jonswap, SeaSpectrum::pierson_moskowitz);
  static constexpr Param<P> params[] = {
      param<&P::type>({.key = "type", .description = "paddle type", .choices = paddle_names,
                       .selector = true}),
      param<&P::x>({.key = "x", .unit = "m", .description = "rest position of the paddle face"}),
      // Regular waves need both (scene/validate.cpp); an irregular sea (waves) takes neither
      param<&P::wave_height>({.key = "wave_height", .unit = "m",
                              .description = "target wave height H (regular waves)", .range = positive()}),
      param<&P::period>({.key = "period", .unit = "s", .description = "wave period T (regular waves)",
                         .range = positive()}),
      param<&P::ramp>({.key = "ramp", .unit = "s", .description = "ramp-up time",
                       .range = non_negative()}),
      param<&P::hinge_y>({.key = "hinge_y", .unit = "m", .description = "flap hinge height",
                          .range = non_negative(), .applies_to = only(PaddleType::flap),
                          .dimensions = in_2d,
                          .dimension_hint = "a 3D flap is hinged on the floor, its hinge line along y"}),
      param<&P::second_order>({.key = "second_order",
                               .description = "Madsen 1971 second-order correction"}),
      param<&P::absorption>({.key = "absorption",
                             .description = "active absorption of the waves coming back to the paddle "
                                            "(Schaffer & Klopman 2000)",
                             .applies_to = only(PaddleType::piston)}),
      param<&P::waves, &W::spectrum>({.key = "waves.spectrum", .description = "sea spectrum (regular: wave_height and period)",
                                      .choices = spectrum_names, .selector = true}),
      param<&P::waves, &W::hs>({.key = "waves.hs", .unit = "m", .description = "significant wave height Hm0 (random sea)",
                                .range = positive(), .applies_to = kIrregular}),
      param<&P::waves, &W::tp>({.key = "waves.tp", .unit = "s", .description = "peak period Tp",
                                .range = positive(), .required = true, .applies_to = kIrregular}),
      param<&P::waves, &W::gamma>({.key = "waves.gamma", .description = "JONSWAP peak enhancement factor",
                                   .range = closed(1.0, 20.0), .applies_to = only(SeaSpectrum::jonswap)}),
      param<&P::waves, &W::seed>({.key = "waves.seed", .description = "seed of the random phases",
                                  .range = non_negative(), .applies_to = kIrregular}),
      param<&P::waves, &W::focused>({.key = "waves.focused", .description = "a focused wave group (NewWave) instead of a random sea",
                                     .applies_to = kIrregular}),
      param<&P::waves, &W::amplitude>({.key = "waves.amplitude", .unit = "m",
                                       .description = "crest amplitude of the focused group", .range = positive(),
                                       .applies_to = kIrregular}),
      param<&P::waves, &W::focus_x>({.key = "waves.focus_x", .unit = "m", .description = "where the group focuses",
                                     .applies_to = kIrregular}),
      param<&P::waves, &W::focus_time>({.key = "waves.focus_time", .unit = "s", .description = "when the group focuses",
                                        .range = non_negative(), .applies_to = kIrregular}),
      param<&P::waves, &W::components>({.key = "waves.components",
                                        .description = "wave components between 0.5 and 3 peak frequencies",
                                        .range = closed(1.0, 4096.0), .applies_to = kIrregular}),
  };
  return params;
}

// [[damping_zone]]
std::span<const Param<DampingZoneSpec>> damping_zone_parameters() {
  using Z = DampingZoneSpec;
  static constexpr Param<Z> params[] = {
      param<&Z::x>({.key = "x", .unit = "m", .description = "damping grows from x[0] to x[1]",
                    .required = true}),
      param<&Z::strength>({.key = "strength", .description = "damping strength",
                           .range = non_negative()}),
  };
  return params;
}

// [beach]
std::span<const Param<BeachSpec>> beach_parameters() {
  using B = BeachSpec;
  static constexpr Param<B> params[] = {
      param<&B::toe_x>({.key = "toe_x", .unit = "m", .description = "where the slope starts",
                        .required = true}),
      param<&B::slope>({.key = "slope", .description = "rise over run", .range = positive()}),
  };
  return params;
}

// [reference]
std::span<const Param<ReferenceSpec>> reference_parameters() {
  using R = ReferenceSpec;
  static constexpr Param<R> params[] = {
      param<&R::kind>({.key = "kind", .description = "the reference the case's error is measured against",
                       .choices = reference_names, .required = true}),
  };
  return params;
}

// [[gauge]]
std::span<const Param<GaugeSpec>> gauge_parameters() {
  using G = GaugeSpec;
  static constexpr Param<G> params[] = {
      param<&G::name>({.key = "name", .description = "unique gauge name", .required = true}),
      param<&G::x>({.key = "x", .unit = "m", .description = "gauge position", .required = true}),
      param<&G::y>({.key = "y", .unit = "m", .description = "gauge position across the tank",
                    .required = true, .dimensions = in_3d,
                    .dimension_hint = "a 2D gauge takes x only"}),
  };
  return params;
}

// [[probe]]
std::span<const Param<ProbeSpec>> probe_parameters() {
  using P = ProbeSpec;
  static constexpr Param<P> params[] = {
      param<&P::name>({.key = "name", .description = "unique probe name", .required = true}),
      param<&P::position>({.key = "position", .unit = "m", .description = "probe position",
                           .required = true}),
      param<&P::on>({.key = "on",
                     .description = "\"water\": an interior probe; \"wall\": a sensor flush in the nearest "
                                    "tank wall (position on its face)",
                     .choices = probe_mount_names}),
      param<&P::diameter>({.key = "diameter", .unit = "m",
                           .description = "sensor face diameter the wall pressure is averaged over (on = \"wall\")",
                           .range = non_negative()}),
  };
  return params;
}

// [view] (3D only: a 2D picture shows the tank's rectangle)
std::span<const Param<ViewSpec>> view_parameters() {
  using V = ViewSpec;
  static constexpr std::string_view hint = "a 2D case's pictures show the whole tank; [view] is for 3D cases";
  static constexpr Param<V> params[] = {
      param<&V::projection>({.key = "projection", .description = "perspective or orthographic (parallel) projection",
                             .choices = projection_names, .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::position>({.key = "position", .unit = "m",
                           .description = "the camera's eye (default: front left above, the tank framed)",
                           .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::target>({.key = "target", .unit = "m", .description = "the point looked at (default: the tank's centre)",
                         .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::up>({.key = "up", .description = "the direction that is up in the picture (default: z)",
                     .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::fov_deg>({.key = "fov_deg", .unit = "deg", .description = "perspective: vertical field of view",
                          .range = open(0.0, 170.0), .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::height>({.key = "height", .unit = "m",
                         .description = "orthographic: the height the picture shows (default: the tank framed)",
                         .range = positive(), .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::water>({.key = "water",
                        .description = "the water as its free surface (reconstructed from the particles), as particles, or none",
                        .choices = water_look_names, .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::surface_color>({.key = "surface_color",
                                .description = "the free surface coloured by the frame's field, or plain water blue",
                                .choices = surface_color_names, .dimensions = in_3d, .dimension_hint = hint}),
      param<&V::slice, &V::Slice::normal>({.key = "slice.normal",
                                           .description = "the axis across the plane that shows the field (none: no slice)",
                                           .choices = slice_normal_names, .selector = true, .dimensions = in_3d,
                                           .dimension_hint = hint}),
      param<&V::slice, &V::Slice::at>({.key = "slice.at", .unit = "m",
                                       .description = "where the slice crosses its axis (default: the tank's middle)",
                                       .applies_to = only(SliceNormal::x, SliceNormal::y, SliceNormal::z),
                                       .dimensions = in_3d, .dimension_hint = hint}),
  };
  return params;
}

// Groups and selectors.
std::string_view key_group(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view key_leaf(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

const BoundParam* selector_of(std::span<const BoundParam> params, std::string_view group) {
  for (const BoundParam& p : params) {
    if (p.meta->selector && key_group(p.meta->key) == group) return &p;
  }
  return nullptr;
}

bool param_applies(std::span<const BoundParam> params, const BoundParam& p) {
  const BoundParam* sel = selector_of(params, key_group(p.meta->key));
  if (sel == nullptr || sel == &p) return true;
  const int choice = std::get<EnumRef>(sel->ref).value();
  return choice >= 0 && choice < 32 && ((p.meta->applies_to >> choice) & 1u) != 0;
}

// Type-erased view of the tables.
const ParamMeta* TableSchema::find(std::string_view key) const {
  const auto it =
      std::find_if(params.begin(), params.end(), [&](const ParamMeta* p) { return p->key == key; });
  return it == params.end() ? nullptr : *it;
}

namespace {
template <class M>
struct form_of {
  static constexpr TableForm value = TableForm::single;
};
template <class T>
struct form_of<std::optional<T>> {
  static constexpr TableForm value = TableForm::optional;
};
template <class T>
struct form_of<std::vector<T>> {
  static constexpr TableForm value = TableForm::array;
};
}  // namespace

std::vector<TableSchema> case_schema() {
  std::vector<TableSchema> out;
  Scene scratch;
  for_each_table(scratch, [&](const TableInfo& info, auto& member, auto params) {
    TableSchema table{info, form_of<std::remove_cvref_t<decltype(member)>>::value, {}};
    for (const auto& p : params) table.params.push_back(&p);
    out.push_back(std::move(table));
  });
  return out;
}

std::vector<std::string_view> subtable_names(const TableSchema& table) {
  std::vector<std::string_view> out;
  for (const ParamMeta* p : table.params) {
    const auto dot = p->key.find('.');
    if (dot == std::string_view::npos) continue;
    const std::string_view prefix = p->key.substr(0, dot);
    if (std::find(out.begin(), out.end(), prefix) == out.end()) out.push_back(prefix);
  }
  return out;
}

}  // namespace flotsam
