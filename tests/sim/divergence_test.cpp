// check_state(): each bound names the particle (id), where it is and what went
// out of bounds; a NaN state is not recordable, the others are.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "sim/simulation.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

using test::small_tank;

// Change the first fluid particle with `edit`, then check the state
struct Breached {
  StepResult result;
  std::uint32_t id = 0;
};
Breached breach_first_fluid(Compiled& c, const std::function<void(ParticleArrays&, std::size_t)>& edit) {
  ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != ParticleKind::fluid) continue;
    edit(p, i);
    return {check_state(c.model, c.state), p.id[i]};
  }
  ADD_FAILURE() << "no fluid particle";
  return {};
}

TEST(Divergence, StillWaterIsWithinEveryBound) {
  Compiled c = compile(small_tank());
  EXPECT_TRUE(check_state(c.model, c.state).ok);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(step(c.model, c.state, 1.0).ok);
}

TEST(Divergence, NaNIsNamedAndNotRecordable) {
  Compiled c = compile(small_tank());
  const Breached b = breach_first_fluid(c, [](ParticleArrays& p, std::size_t i) { p.y[i] = std::nan(""); });
  EXPECT_FALSE(b.result.ok);
  EXPECT_FALSE(b.result.recordable);
  EXPECT_NE(b.result.reason.find("particle " + std::to_string(b.id) + " at ("), std::string::npos) << b.result.reason;
  EXPECT_NE(b.result.reason.find("non-finite"), std::string::npos) << b.result.reason;
}

TEST(Divergence, InfiniteDensityOfAWallParticleToo) {
  Compiled c = compile(small_tank());
  ParticleArrays& p = c.state.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == ParticleKind::wall) { p.density[i] = INFINITY; break; }
  const StepResult r = check_state(c.model, c.state);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.recordable);
}

TEST(Divergence, DensityBelowTheBandSaysTheBand) {
  Compiled c = compile(small_tank());
  const Breached b = breach_first_fluid(c, [](ParticleArrays& p, std::size_t i) { p.density[i] = 600; });
  EXPECT_FALSE(b.result.ok);
  EXPECT_TRUE(b.result.recordable);
  EXPECT_NE(b.result.reason.find("density 600 kg/m^3 outside [700, 1300]"), std::string::npos) << b.result.reason;
}

TEST(Divergence, SpeedAboveTheSpeedOfSound) {
  Compiled c = compile(small_tank());
  const double c0 = c.model.sound_speed;
  const Breached b =
      breach_first_fluid(c, [c0](ParticleArrays& p, std::size_t i) { p.vx[i] = static_cast<Real>(1.01 * c0); });
  EXPECT_FALSE(b.result.ok);
  EXPECT_NE(b.result.reason.find("above the speed of sound"), std::string::npos) << b.result.reason;
  // Just below c0 is fine
  Compiled d = compile(small_tank());
  EXPECT_TRUE(breach_first_fluid(d, [c0](ParticleArrays& p, std::size_t i) {
                p.vx[i] = static_cast<Real>(0.99 * c0);
              }).result.ok);
}

TEST(Divergence, FluidThroughEachWallIsNamed) {
  const double dx = small_tank().fluid.spacing;
  struct Case {
    double x, y;
    const char* wall;
  };
  for (const Case& w : {Case{-0.6 * dx, 0.2, "the left wall"}, Case{1.0 + 0.6 * dx, 0.2, "the right wall"},
                        Case{0.5, -0.6 * dx, "the bottom"}}) {
    Compiled c = compile(small_tank());
    const Breached b = breach_first_fluid(c, [&](ParticleArrays& p, std::size_t i) {
      p.x[i] = static_cast<Real>(w.x);
      p.y[i] = static_cast<Real>(w.y);
    });
    EXPECT_FALSE(b.result.ok) << w.wall;
    EXPECT_TRUE(b.result.recordable);
    EXPECT_NE(b.result.reason.find(std::string("went through ") + w.wall), std::string::npos) << b.result.reason;
  }
  // In front of the first wall layer (dx/2 behind the face) is still inside; the open top has no wall;
  // above the tank top, beyond a side wall, is over the wall, not through it
  const double top = small_tank().tank.size[1];
  for (const Case& w : {Case{-0.4 * dx, 0.2, ""}, Case{0.5, -0.4 * dx, ""}, Case{0.5, 5.0, ""},
                        Case{-0.6 * dx, top + 0.1 * dx, ""}, Case{1.0 + 2.0 * dx, top + 0.5, ""}}) {
    Compiled c = compile(small_tank());
    EXPECT_TRUE(breach_first_fluid(c, [&](ParticleArrays& p, std::size_t i) {
                  p.x[i] = static_cast<Real>(w.x);
                  p.y[i] = static_cast<Real>(w.y);
                }).result.ok)
        << w.x << ", " << w.y;
  }
}

TEST(Divergence, PeriodicDirectionsHaveNoWall) {
  Scene s = small_tank();
  s.tank.periodic = {true, false};
  Compiled c = compile(s);
  EXPECT_EQ(c.model.fluid_min[0], -INFINITY);
  EXPECT_EQ(c.model.fluid_max[0], INFINITY);
  EXPECT_EQ(c.model.fluid_min[1], -0.5 * s.fluid.spacing);
  EXPECT_EQ(c.model.fluid_max[1], INFINITY);
}

}  // namespace
}  // namespace flotsam
