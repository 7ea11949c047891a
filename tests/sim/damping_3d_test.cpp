// Damping zones in 3D: the damping stage relaxes all three velocity
// components of the water in the zone, by exp(-strength s^2 dt) with s from 0
// at x[0] to 1 at x[1], and leaves the water before the zone alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "sim/simulation.hpp"

namespace flotsam {
namespace {

// A 3D block of water 1.0 x 0.3 x 0.3 m moving at (0.1, 0.05, 0.2) m/s with
// no gravity (so nothing but the zone slows it), dx 0.05.
Scene moving_block() {
  Scene s = make_scene(3);
  s.fluid.spacing = 0.05;
  s.fluid.gravity = {0.0, 0.0, 0.0};
  s.fluid.sound_speed = 5.0;
  s.tank.size = {1.0, 0.3, 0.6};
  s.water = {WaterBlock{{0.0, 0.0, 0.0}, {1.0, 0.3, 0.3}, {0.1, 0.05, 0.2}}};
  return s;
}

// Fluid velocities by particle id.
std::map<std::uint32_t, Vec3d> velocities(const State& s) {
  std::map<std::uint32_t, Vec3d> v;
  const ParticleArrays& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == ParticleKind::fluid) v[p.id[i]] = {p.vx[i], p.vy[i], p.vz[i]};
  }
  return v;
}

TEST(Damping3d, OneStepRelaxesVxVyVzByTheZonesFactor) {
  Scene s = moving_block();
  Compiled plain = compile(s);
  s.damping_zones = {DampingZoneSpec{{0.5, 0.9}, 20.0, ""}};
  Compiled damped = compile(s);
  ASSERT_EQ(damped.model.dimension, 3);
  ASSERT_NE(std::find(damped.model.stages.begin(), damped.model.stages.end(), Stage::damping),
            damped.model.stages.end());
  ASSERT_TRUE(step(plain.model, plain.state, 1.0).ok);
  ASSERT_TRUE(step(damped.model, damped.state, 1.0).ok);
  ASSERT_EQ(plain.state.dt, damped.state.dt);  // the step is chosen before the zone acts
  const double dt = damped.state.dt;
  const auto before = velocities(plain.state);
  const ParticleArrays& p = damped.state.particles;
  std::size_t in_zone = 0, full = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    const Vec3d& v = before.at(p.id[i]);
    const double u = std::clamp((p.x[i] - 0.5) / 0.4, 0.0, 1.0);
    const double f = std::exp(-20.0 * u * u * dt);
    in_zone += u > 0;
    full += u >= 1;
    EXPECT_NEAR(p.vx[i], v[0] * f, 1e-12) << p.x[i];
    EXPECT_NEAR(p.vy[i], v[1] * f, 1e-12) << p.x[i];
    EXPECT_NEAR(p.vz[i], v[2] * f, 1e-12) << p.x[i];
    if (u >= 1) {
      EXPECT_LT(p.vz[i], v[2] * (1 - 10.0 * dt)) << p.x[i];  // exp(-20 dt) < 1 - 10 dt: damped
    }
    if (u == 0) {
      EXPECT_EQ(p.vz[i], v[2]) << p.x[i];  // before the zone: untouched
    }
  }
  EXPECT_GT(in_zone, 0u);
  EXPECT_GT(full, 0u);
}

TEST(Damping3d, TheVerticalMotionDiesAwayInTheZoneOverATenthOfASecond) {
  Scene s = moving_block();
  Compiled plain = compile(s);
  s.damping_zones = {DampingZoneSpec{{0.5, 0.7}, 20.0, ""}};
  Compiled damped = compile(s);
  for (Compiled* c : {&plain, &damped}) {
    while (c->state.time < 0.1) ASSERT_TRUE(step(c->model, c->state, 0.1).ok);
  }
  // Mean vz of the water past the zone's full strength (x > 0.75) and well
  // before it (x < 0.3).
  const auto mean_vz = [](const State& st, double from, double to) {
    const ParticleArrays& p = st.particles;
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] == ParticleKind::fluid && p.x[i] > from && p.x[i] < to) sum += p.vz[i], ++n;
    }
    return n ? sum / n : 0.0;
  };
  const double far_plain = mean_vz(plain.state, 0.75, 1.0), far_damped = mean_vz(damped.state, 0.75, 1.0);
  const double near_plain = mean_vz(plain.state, 0.0, 0.3), near_damped = mean_vz(damped.state, 0.0, 0.3);
  // Undamped, the water still rises (0.160 m/s when written: the floor holds
  // the block's bottom back); past the zone's full strength (20 1/s) for
  // 0.1 s it keeps about exp(-2) = 0.135 of that (0.115 when written: the
  // zone slows vx too, so less water is pushed up the far wall); before the
  // zone the motion is as undamped (equal to 5 digits when written).
  EXPECT_GT(far_plain, 0.1);
  EXPECT_GT(far_damped, 0.0);
  EXPECT_LT(far_damped / far_plain, 1.5 * std::exp(-2.0));
  EXPECT_NEAR(near_damped / near_plain, 1.0, 0.01);
}

}  // namespace
}  // namespace flotsam
