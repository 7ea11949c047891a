// A hinge (bodies/hinge_joint.hpp) on the body motion alone, no fluid: a
// body pinned above its centre of mass is a compound pendulum,
//   I_P theta'' = -m g d sin(theta),  I_P = I_G + m d^2,
// (e.g. Meriam & Kraige, "Engineering Mechanics: Dynamics", fixed-axis
// rotation) with the small-angle period T0 = 2 pi sqrt(I_P / (m g d)) and,
// to the amplitude's first order, T = T0 (1 + theta0^2 / 16); its energy
// I_P omega^2 / 2 + m g y_G is conserved; the pin holds it up with m g at rest
// and with m (g + omega^2 d) at the bottom of a swing, where
// omega^2 = 2 m g d (1 - cos theta0) / I_P. On a rotational PTO damper c it
// is the damped oscillator I_P theta'' + c theta' + m g d theta = 0: peaks
// one damped period T_d = 2 pi / (wn sqrt(1 - zeta^2)) apart, each
// exp(-zeta wn T_d) of the last (wn^2 = m g d / I_P, zeta = c / (2 I_P wn);
// Thomson & Dahleh, "Theory of Vibration with Applications", sec. 2.6).
// Stepped as step.cpp runs the body stage (loads, predictor, loads,
// corrector, work).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "bodies/body_motion.hpp"
#include "bodies/power_take_off.hpp"

namespace flotsam {
namespace {

constexpr double g = 9.81;
constexpr double mass = 2.0, inertia_g = 0.05, d = 0.3;  // kg/m, kg m^2/m, m (G below P)
constexpr double inertia_p = inertia_g + mass * d * d;   // 0.23 kg m^2/m

// A body pinned at P = (1, 1), its centre of mass d below P at angle 0,
// released from rest at theta0; with a rotational PTO damper c when c > 0.
struct Pendulum {
  std::vector<BodyModel> models;
  std::vector<BodyState> bodies;
  BodyConstants k;
  double t = 0.0;

  Pendulum(double theta0, double damping = 0.0) {
    k.gravity = {0.0, -g};
    BodyModel m;
    m.name = "pendulum";
    m.mass = mass;
    m.inertia = inertia_g;
    m.hinge = HingeModel{{1.0, 1.0}, {0.0, -d}, inertia_p};
    if (damping > 0.0) {
      PtoModel pto;
      pto.dof = 2;
      pto.damping = damping;
      pto.window_to = 1e9;
      m.pto = pto;
    }
    models.push_back(m);
    BodyState b;
    b.angle = theta0;
    place_on_hinge(*models[0].hinge, b);
    bodies.push_back(b);
  }
  void step(double dt) {
    gather_pto_loads(models, 2, bodies);
    body_predictor(models, k, t, dt, {}, bodies);
    gather_pto_loads(models, 2, bodies);
    body_corrector(models, k, t, dt, {}, bodies);
    add_pto_work(models, 2, t, dt, bodies);
    t += dt;
  }
  const BodyState& body() const { return bodies[0]; }
  double energy() const {
    const BodyState& b = body();
    return 0.5 * inertia_p * b.angular_velocity * b.angular_velocity + mass * g * b.position[1];
  }
  Vec2d reaction() const { return hinge_reaction(models[0], body(), k.gravity); }
};

// The times theta crosses 0 going up (linear interpolation between steps).
std::vector<double> upward_crossings(Pendulum& p, double dt, double until) {
  std::vector<double> times;
  while (p.t < until) {
    const double before = p.body().angle, t0 = p.t;
    p.step(dt);
    if (before < 0.0 && p.body().angle >= 0.0) times.push_back(t0 + dt * (-before) / (p.body().angle - before));
  }
  return times;
}

TEST(Hinge, CentreOfMassFollowsTheTurnRigidly) {
  Pendulum p(0.3);
  for (int i = 0; i < 500; ++i) p.step(1e-3);
  const BodyState& b = p.body();
  // |G - P| = d, and G at the angle the body has turned to; V = omega z x r
  const double rx = b.position[0] - 1.0, ry = b.position[1] - 1.0;
  EXPECT_NEAR(std::hypot(rx, ry), d, 1e-15);
  EXPECT_NEAR(rx, d * std::sin(b.angle), 1e-15);
  EXPECT_NEAR(ry, -d * std::cos(b.angle), 1e-15);
  EXPECT_NEAR(b.velocity[0], -b.angular_velocity * ry, 1e-15);
  EXPECT_NEAR(b.velocity[1], b.angular_velocity * rx, 1e-15);
}

TEST(Hinge, CompoundPendulumSwingsWithTheClosedFormPeriod) {
  const double t0 = 2 * std::numbers::pi * std::sqrt(inertia_p / (mass * g * d));  // 1.2420 s
  for (const double theta0 : {0.02, 0.2}) {
    Pendulum p(theta0);
    const double dt = 1e-3;
    const std::vector<double> up = upward_crossings(p, dt, 10.5 * t0);
    ASSERT_GE(up.size(), 10u);
    const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
    const double with_amplitude = t0 * (1 + theta0 * theta0 / 16);
    std::printf("theta0 %.2f: period %.7f s, small-angle %.7f s (%+.2e), with theta0^2/16 %.7f s (%+.2e)\n", theta0,
                period, t0, period / t0 - 1, with_amplitude, period / with_amplitude - 1);
    // The time step's phase error is (omega dt)^2 / 24 = 2e-6; the next
    // amplitude term 11 theta0^4 / 3072 is 6e-6 at 0.2 rad
    EXPECT_NEAR(period / with_amplitude, 1.0, 2e-5);
    if (theta0 < 0.05) {
      EXPECT_NEAR(period / t0, 1.0, 1e-4);  // small angle: the closed form itself
    }
  }
}

TEST(Hinge, CompoundPendulumConservesEnergy) {
  // A large swing (1 rad) over ten periods: the symplectic step keeps the
  // energy to O(dt^2), no drift
  Pendulum p(1.0);
  const double e0 = p.energy(), swing = mass * g * d * (1 - std::cos(1.0));
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    p.step(1e-3);
    worst = std::max(worst, std::abs(p.energy() - e0));
  }
  std::printf("energy: worst |E - E0| %.3e J/m of a swing of %.4f J/m (%.2e)\n", worst, swing, worst / swing);
  EXPECT_LT(worst, 1e-5 * swing);
}

TEST(Hinge, ReactionIsTheWeightAtRestAndMoreAtTheBottomOfASwing) {
  {
    Pendulum p(0.0);
    for (int i = 0; i < 100; ++i) p.step(1e-3);
    const Vec2d r = p.reaction();
    EXPECT_EQ(p.body().angle, 0.0);
    EXPECT_NEAR(r[0], 0.0, 1e-12);
    EXPECT_NEAR(r[1], mass * g, 1e-12);
  }
  // Released at 0.5 rad: at the bottom (theta = 0, interpolated between the
  // steps around it) R = (0, m (g + omega^2 d)), omega^2 from the energy
  const double theta0 = 0.5;
  const double w2 = 2 * mass * g * d * (1 - std::cos(theta0)) / inertia_p;
  const double expected = mass * (g + w2 * d);
  Pendulum p(theta0);
  Vec2d before = p.reaction();
  double angle_before = p.body().angle;
  int bottoms = 0;
  while (p.t < 4.0) {
    p.step(1e-3);
    const Vec2d now = p.reaction();
    const double angle = p.body().angle;
    if ((angle_before > 0.0) != (angle > 0.0)) {
      const double u = angle_before / (angle_before - angle);
      const double rx = before[0] + u * (now[0] - before[0]), ry = before[1] + u * (now[1] - before[1]);
      if (bottoms == 0)
        std::printf("bottom: R = (%.3e, %.6f) N/m, m (g + omega^2 d) = %.6f N/m (%+.2e)\n", rx, ry, expected,
                    ry / expected - 1);
      EXPECT_NEAR(ry, expected, 1e-5 * expected);
      EXPECT_NEAR(rx, 0.0, 1e-5 * expected);
      ++bottoms;
    }
    before = now;
    angle_before = angle;
  }
  EXPECT_GE(bottoms, 6);
}

TEST(Hinge, RotationalPtoDampsTheSwingAsTheDampedOscillator) {
  const double wn = std::sqrt(mass * g * d / inertia_p), zeta = 0.05;
  const double c = 2 * zeta * inertia_p * wn;  // N m s/rad per metre
  const double td = 2 * std::numbers::pi / (wn * std::sqrt(1 - zeta * zeta));
  Pendulum p(0.01, c);
  const double e0 = p.energy();
  // Peaks of theta (a parabola through the three steps around each)
  std::vector<double> times, peaks;
  double a = p.body().angle, b = a;
  double worst_balance = 0.0;
  const double dt = 1e-3;
  while (p.t < 6 * td) {
    p.step(dt);
    const double now = p.body().angle;
    if (b > a && b >= now && p.t > 2 * dt) {
      const double shift = 0.5 * (a - now) / (a - 2 * b + now);  // steps from the middle one
      times.push_back(p.t - dt + shift * dt);
      peaks.push_back(b - 0.25 * (a - now) * shift);
    }
    a = b;
    b = now;
    // What the PTO took is what the pendulum lost
    const double lost = e0 - p.energy();
    worst_balance = std::max(worst_balance, std::abs(lost - p.body().pto_energy));
  }
  ASSERT_GE(peaks.size(), 4u);
  const double ratio = std::exp(-zeta * wn * td);
  for (std::size_t i = 1; i < peaks.size(); ++i) {
    std::printf("peak %zu: t %.5f s (T_d %.5f s), ratio %.6f (closed form %.6f)\n", i, times[i] - times[i - 1], td,
                peaks[i] / peaks[i - 1], ratio);
    EXPECT_NEAR(times[i] - times[i - 1], td, 1e-5 * td);
    EXPECT_NEAR(peaks[i] / peaks[i - 1], ratio, 1e-5);
  }
  const double swing = e0 - mass * g * (1.0 - d);
  std::printf("energy balance: worst |lost - pto_energy| %.3e of %.3e J/m\n", worst_balance, swing);
  EXPECT_LT(worst_balance, 2e-5 * swing);
  // Its power is -M omega, M = -c omega
  const PtoReading r = pto_reading(*p.models[0].pto, p.body(), 2);
  EXPECT_DOUBLE_EQ(r.force, -c * p.body().angular_velocity);
  EXPECT_DOUBLE_EQ(r.power, c * p.body().angular_velocity * p.body().angular_velocity);
}

}  // namespace
}  // namespace flotsam
