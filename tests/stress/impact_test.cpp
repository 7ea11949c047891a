// Violent impacts (issue 8): a wedge entering calm water at 10 and 20 m/s, a
// heavy box dropped from height onto the water and the floor, a dam break
// against the far wall. Each run must finish (no divergence), with every value
// finite, no fluid through a wall (checked after every step: the divergence
// bound of check_state, and again here at the end) and no particle lost.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "stress_support.hpp"

namespace flotsam {
namespace {

// Run, print a line, check the end and what is left. `may_spill`: water may
// leave the domain over the walls' top (removed and counted), never through a
// wall (the divergence check stops a run with fluid behind a wall's first layer).
void expect_impact_survived(Compiled& c, double end_time, const std::string& what, bool may_spill = false) {
  const std::size_t fluid0 = c.model.initial_fluid;
  const stress::RunEnd end = stress::run_until(c, end_time, 2'000'000);
  std::printf("%s: %zu particles, c0 %.1f m/s, %lld steps to t = %.4g s, %s; %zu fluid particles left the domain\n",
              what.c_str(), c.state.particles.size(), c.model.sound_speed, static_cast<long long>(end.steps), end.time,
              end.diverged ? end.reason.c_str() : "ok", static_cast<std::size_t>(c.state.removed));
  ASSERT_FALSE(end.diverged) << what << ": " << end.reason;
  ASSERT_FALSE(end.hung) << what;
  stress::expect_contained(c, 0.5 * c.model.spacing, what);
  if (!may_spill) {
    EXPECT_EQ(c.state.removed, 0u) << what;
  }
  EXPECT_EQ(count_particles(c.state).fluid + c.state.removed, fluid0) << what << ": every particle kept or counted";
}

// A 30 degree wedge, 0.2 m across, 40 kg/m, free to move vertically, its keel
// at the still surface moving down at `speed`; run until it has gone a
// wedge height (0.1 m) in at that speed.
void wedge_entry(double speed, double dx) {
  Scene s = stress::still_water(dx, 0.8, 0.6, 0.3);
  BodySpec wedge;
  wedge.name = "wedge";
  wedge.shape.type = ShapeType::wedge;
  wedge.shape.deadrise_deg = 30;
  wedge.shape.breadth = 0.2;
  wedge.shape.height = 0.1;
  wedge.position = {0.4, 0.3};
  wedge.mass = 40.0;
  wedge.velocity = {0.0, -speed};
  wedge.dofs = {false, true, false};
  s.bodies.push_back(wedge);
  Compiled c = compile(s);
  expect_impact_survived(c, 0.1 / speed, "wedge at " + std::to_string(speed) + " m/s");
  // It went in and slowed down, still above the floor
  const BodyState& b = c.state.bodies[0];
  EXPECT_LT(b.position[1], 0.3);
  EXPECT_GT(b.velocity[1], -speed);
  EXPECT_GT(b.position[1], 0.05);
}

// A 0.1 m square box of density 3000 dropped from 0.3 m above the water onto
// its floor (0.3 m deep): it must end on the floor, not through it.
void box_drop(double dx, double end_time) {
  Scene s = stress::still_water(dx, 0.6, 0.8, 0.3);
  BodySpec box;
  box.name = "box";
  box.shape.type = ShapeType::box;
  box.shape.size = {0.1, 0.1};
  box.position = {0.3, 0.65};
  box.density = 3000.0;
  s.bodies.push_back(box);
  Compiled c = compile(s);
  expect_impact_survived(c, end_time, "heavy box drop");
  const BodyState& b = c.state.bodies[0];
  EXPECT_LT(b.position[1], 0.05 + 2 * dx) << "the box is not on the floor";
  EXPECT_GT(b.position[1], 0.05 - dx) << "the box went into the floor";
}

// Dam break: a 0.2 x 0.4 m column in a 0.8 m tank; the front hits the far wall
// at t ~ 0.3 s, runs up it and falls back.
// The jet that runs up the right wall after the impact is thin and fast: at
// dx 0.005 some particles reach the domain's top (twice the tank's height,
// 1.2 m for this 0.6 m tank and 0.4 m column) and leave it there, so the fine
// run may spill (counted); none may go through a wall.
void dam_break_run(double dx, double end_time, double cfl = 0.2) {
  Scene s = stress::dam_break(dx, {0.8, 0.6}, {0.2, 0.4});
  s.fluid.cfl = cfl;
  Compiled c = compile(s);
  expect_impact_survived(c, end_time, "dam break dx " + std::to_string(dx) + " cfl " + std::to_string(cfl), dx < 0.01);
}

// The heavy box lands on the floor at t ~ 0.43 s. With body-wall contact
// within one spacing it squeezed the water film under it through the floor
// (diverged: fluid 1.0 dx deep in the floor at dx 0.02, 1.2 dx at 0.01);
// contact within two spacings leaves that film room (docs/reliability.md).
#ifndef FLOTSAM_STRESS_LONG
TEST(Impact, WedgeAt10MetresPerSecond) { wedge_entry(10.0, 0.01); }
TEST(Impact, WedgeAt20MetresPerSecond) { wedge_entry(20.0, 0.01); }
TEST(Impact, DamBreakAgainstTheWall) { dam_break_run(0.02, 1.0); }
TEST(Impact, HeavyBoxDroppedFromHeight) { box_drop(0.02, 1.0); }
#else
TEST(ImpactLong, WedgeAt10MetresPerSecond) { wedge_entry(10.0, 0.004); }
TEST(ImpactLong, WedgeAt20MetresPerSecond) { wedge_entry(20.0, 0.004); }
TEST(ImpactLong, HeavyBoxDroppedFromHeightFine) { box_drop(0.01, 1.0); }
TEST(ImpactLong, DamBreakAgainstTheWall) { dam_break_run(0.005, 2.0); }
#endif

}  // namespace
}  // namespace flotsam
