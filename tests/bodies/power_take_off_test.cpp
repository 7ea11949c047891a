// The power take-off (bodies/power_take_off.hpp) on the body motion alone, no
// fluid: a body on a PTO spring + damper is a damped oscillator,
//   m x'' + c x' + k x = 0,  x(0) = A, x'(0) = 0,
//   x(t) = A e^{-zeta wn t} (cos wd t + zeta / sqrt(1 - zeta^2) sin wd t),
//   wn = sqrt(k / m), zeta = c / (2 sqrt(k m)), wd = wn sqrt(1 - zeta^2)
// (e.g. Thomson & Dahleh, "Theory of Vibration with Applications", 5th ed.,
// sec. 2.6), stepped by the body stage as step.cpp does (loads, predictor,
// loads, corrector, work) in 2D (heave, rotation) and 3D (heave, pitch).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <vector>

#include "bodies/body_motion.hpp"
#include "bodies/power_take_off.hpp"

namespace flotsam {
namespace {

// The closed form of the free damped oscillator from rest at A.
struct DampedOscillator {
  double mass, stiffness, damping, amplitude;
  double wn() const { return std::sqrt(stiffness / mass); }
  double zeta() const { return damping / (2.0 * std::sqrt(stiffness * mass)); }
  double wd() const { return wn() * std::sqrt(1.0 - zeta() * zeta()); }
  double x(double t) const {
    const double z = zeta();
    return amplitude * std::exp(-z * wn() * t) * (std::cos(wd() * t) + z / std::sqrt(1 - z * z) * std::sin(wd() * t));
  }
  double v(double t) const {  // dx/dt = -A wn / sqrt(1 - zeta^2) e^{-zeta wn t} sin wd t
    const double z = zeta();
    return -amplitude * wn() / std::sqrt(1 - z * z) * std::exp(-z * wn() * t) * std::sin(wd() * t);
  }
  // The mechanical energy m v^2 / 2 + k x^2 / 2 (what the damper has not yet taken).
  double energy(double t) const { return 0.5 * mass * v(t) * v(t) + 0.5 * stiffness * x(t) * x(t); }
};

// One step as step.cpp runs the body stage (no fluid: only the PTO loads).
void step(const std::vector<BodyModel>& models, const BodyConstants& k, double t, double dt,
          std::vector<BodyState>& bodies) {
  gather_pto_loads(models, k.dimension, bodies);
  body_predictor(models, k, t, dt, {}, bodies);
  gather_pto_loads(models, k.dimension, bodies);
  body_corrector(models, k, t, dt, {}, bodies);
  add_pto_work(models, k.dimension, t, dt, bodies);
}

// A 2D or 3D body free in one dof, on a PTO spring + damper there.
struct Rig {
  std::vector<BodyModel> models;
  std::vector<BodyState> bodies;
  BodyConstants k;
};
Rig rig(int dimension, int dof, double inertia_or_mass, const PtoLaw& law, double window_from, double window_to) {
  Rig r;
  r.k.dimension = dimension;
  r.k.gravity = {0.0, 0.0};
  r.k.gravity_3d = {0.0, 0.0, 0.0};
  BodyModel m;
  m.name = "float";
  m.mass = inertia_or_mass;
  m.inertia = inertia_or_mass;
  m.offsets = {{0.1, 0.0}, {-0.1, 0.0}};
  m.dofs = {dof == 0, dof == 1, dof == 2};
  if (dimension == 3) {
    Dofs3D free{};
    free[static_cast<std::size_t>(dof)] = true;
    m.three_d.rigid = make_rigid_body_3d(inertia_or_mass, inertia_or_mass * Eigen::Matrix3d::Identity(), free);
  }
  PtoModel pto;
  static_cast<PtoLaw&>(pto) = law;
  pto.dof = dof;
  pto.window_from = window_from;
  pto.window_to = window_to;
  m.pto = pto;
  r.models = {m};
  r.bodies.resize(1);
  return r;
}

// The dof's coordinate and rate of the rig's body.
double coordinate(const Rig& r) { return pto_reading(*r.models[0].pto, r.bodies[0], r.k.dimension).displacement; }
double rate(const Rig& r) { return pto_reading(*r.models[0].pto, r.bodies[0], r.k.dimension).rate; }

// Runs the rig from q = A at rest over `periods` damped periods and checks it
// against the closed form: the path within 1e-5 A at every step, the period
// from the zero crossings within 1e-5 and the logarithmic decrement within
// 1e-4 of 2 pi zeta / sqrt(1 - zeta^2); the PTO's work equal to the body's
// lost kinetic energy (the discrete work-energy identity of the scheme, to
// rounding) and, less the spring's stored part k (q^2 - A^2) / 2, to the
// damper's dissipation E(0) - E(t) of the closed form within 1e-5 E(0).
void check_oscillator(Rig& r, const std::function<void(Rig&, double)>& displace, double inertia, const PtoLaw& law) {
  const double amplitude = 0.1;
  displace(r, amplitude);
  const DampedOscillator o{inertia, law.stiffness, law.damping, amplitude};
  const double period = 2 * std::numbers::pi / o.wd();
  const double dt = period / 4000.0;
  const int steps = 3 * 4000;
  double worst = 0.0;
  std::vector<double> crossings, peaks;
  double prev_q = coordinate(r), prev_v = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    step(r.models, r.k, t, dt, r.bodies);
    const double q = coordinate(r), v = rate(r);
    worst = std::max(worst, std::abs(q - o.x(t + dt)));
    if ((prev_q > 0) != (q > 0)) crossings.push_back(t + dt * prev_q / (prev_q - q));  // linear between steps
    if (prev_v > 0 && v <= 0) peaks.push_back(q);  // a maximum (to the step)
    prev_q = q;
    prev_v = v;
  }
  const double t_end = steps * dt;
  EXPECT_LT(worst, 1e-5 * amplitude);
  ASSERT_GE(crossings.size(), 5u);
  const double measured = 2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 1e-5);
  ASSERT_GE(peaks.size(), 2u);
  const double decrement = std::log(peaks[0] / peaks[1]);
  const double zeta = o.zeta();
  EXPECT_NEAR(decrement / (2 * std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)), 1.0, 1e-4);
  // Work and energy
  const BodyState& b = r.bodies[0];
  const double v = rate(r), q = coordinate(r);
  const double kinetic = 0.5 * inertia * v * v;
  EXPECT_NEAR(b.pto_energy, 0.0 - kinetic, 1e-12 * o.energy(0.0));
  const double dissipated = b.pto_energy - 0.5 * law.stiffness * (q * q - amplitude * amplitude);
  EXPECT_NEAR(dissipated, o.energy(0.0) - o.energy(t_end), 1e-5 * o.energy(0.0));
  std::printf("path error %.3g A, period %.3g, decrement %.3g (relative errors), work - lost kinetic energy %.3g E0, "
              "dissipated - closed form %.3g E0\n",
              worst / amplitude, measured / period - 1, decrement / (2 * std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)) - 1,
              (b.pto_energy + kinetic) / o.energy(0.0), (dissipated - (o.energy(0.0) - o.energy(t_end))) / o.energy(0.0));
  EXPECT_GT(dissipated, 0.5 * o.energy(0.0));  // zeta 0.05 over 3 periods: 1 - e^{-6 pi zeta} = 61% gone
}

constexpr PtoLaw kLaw{.damping = 2.0, .stiffness = 200.0};  // m = 2: wn = 10 rad/s, zeta = 0.05

TEST(PowerTakeOff, HeaveIn2DIsTheDampedOscillator) {
  Rig r = rig(2, 1, 2.0, kLaw, 0.0, 1e9);
  check_oscillator(r, [](Rig& g, double a) { g.bodies[0].position[1] = a; }, 2.0, kLaw);
}

TEST(PowerTakeOff, RotationIn2DIsTheDampedOscillator) {
  Rig r = rig(2, 2, 2.0, kLaw, 0.0, 1e9);
  check_oscillator(r, [](Rig& g, double a) { g.bodies[0].angle = a; }, 2.0, kLaw);
}

TEST(PowerTakeOff, HeaveIn3DIsTheDampedOscillator) {
  Rig r = rig(3, 2, 2.0, kLaw, 0.0, 1e9);
  check_oscillator(r, [](Rig& g, double a) { g.bodies[0].three_d.position[2] = a; }, 2.0, kLaw);
}

TEST(PowerTakeOff, PitchIn3DIsTheDampedOscillator) {
  // Turned by A about y from the rest orientation (identity): q = (cos A/2, 0, sin A/2, 0)
  Rig r = rig(3, 4, 2.0, kLaw, 0.0, 1e9);
  check_oscillator(
      r, [](Rig& g, double a) { g.bodies[0].three_d.orientation = {std::cos(0.5 * a), 0.0, std::sin(0.5 * a), 0.0}; },
      2.0, kLaw);
}

TEST(PowerTakeOff, LawAddsDamperSpringAndSmoothedFriction) {
  const PtoLaw law{.damping = 3.0, .stiffness = 5.0, .friction = 2.0, .friction_velocity = 0.01};
  EXPECT_DOUBLE_EQ(pto_force(law, 0.2, 0.0), -1.0);  // the spring alone at rest
  EXPECT_NEAR(pto_force(law, 0.0, 1.0), -3.0 - 2.0, 1e-12);  // |v| >> v_f: the full friction against v
  EXPECT_NEAR(pto_force(law, 0.0, -1.0), 3.0 + 2.0, 1e-12);
  EXPECT_NEAR(pto_force(law, 0.0, 0.005), -3.0 * 0.005 - 2.0 * std::tanh(0.5), 1e-12);
}

TEST(PowerTakeOff, CoulombFrictionStopsASlidingBody) {
  // Friction alone, |v| >> v_f: constant deceleration f_c / m, so a body at v0
  // stops after v0 m / f_c and slides v0^2 m / (2 f_c); the PTO then holds all
  // of its kinetic energy m v0^2 / 2. Within 1% (the tanh's last millimetres per second).
  const PtoLaw law{.friction = 4.0, .friction_velocity = 1e-4};
  Rig r = rig(2, 0, 2.0, law, 0.0, 1e9);
  r.bodies[0].velocity[0] = 1.0;
  const double dt = 1e-4;
  double t = 0.0;
  while (rate(r) > 1e-3 && t < 2.0) {
    step(r.models, r.k, t, dt, r.bodies);
    t += dt;
  }
  EXPECT_NEAR(t, 1.0 * 2.0 / 4.0, 0.01 * 0.5);
  EXPECT_NEAR(r.bodies[0].position[0], 1.0 * 2.0 / (2 * 4.0), 0.01 * 0.25);
  EXPECT_NEAR(r.bodies[0].pto_energy, 0.5 * 2.0 * 1.0, 0.01);
  EXPECT_GT(r.bodies[0].pto_energy, 0.0);
}

TEST(PowerTakeOff, WindowEnergyIsTheWorkInsideTheWindow) {
  // A window [0.3, 0.7] s over steps of 0.001 s (the window's ends fall on
  // step boundaries): the window's energy is the total at 0.7 less that at 0.3.
  Rig r = rig(2, 1, 2.0, kLaw, 0.3, 0.7);
  r.bodies[0].position[1] = 0.1;
  const double dt = 1e-3;
  double at_from = 0.0, at_to = 0.0;
  for (int n = 0; n < 1000; ++n) {
    step(r.models, r.k, n * dt, dt, r.bodies);
    if (n + 1 == 300) at_from = r.bodies[0].pto_energy;
    if (n + 1 == 700) at_to = r.bodies[0].pto_energy;
  }
  EXPECT_NEAR(r.bodies[0].pto_window_energy, at_to - at_from, 1e-12);
  EXPECT_NEAR(pto_mean_power(*r.models[0].pto, r.bodies[0], 1.0), (at_to - at_from) / 0.4, 1e-10);
  EXPECT_NEAR(pto_mean_power(*r.models[0].pto, r.bodies[0], 0.5), r.bodies[0].pto_window_energy / 0.2, 1e-10);
  EXPECT_EQ(pto_mean_power(*r.models[0].pto, r.bodies[0], 0.2), 0.0);
}

}  // namespace
}  // namespace flotsam
