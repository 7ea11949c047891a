// Live steering of a running State (sim/steer.hpp): a paddle's new waves
// reached without a jump in its motion, without touching the Model, the
// time or the step count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/simulation.hpp"
#include "sim/steer.hpp"
#include "test_scenes.hpp"

namespace flotsam {
namespace {

using test::paddle_tank;

// Steps to time t, the paddle's x velocity after each step
std::vector<double> run_to(Compiled& c, double t) {
  std::vector<double> v;
  while (c.state.time < t) {
    const StepResult r = step(c.model, c.state, 1e9);
    EXPECT_TRUE(r.ok) << r.reason;
    if (!r.ok) break;
    v.push_back(c.state.bodies.back().velocity[0]);
  }
  return v;
}

double largest_change(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double m = 0.0;
  for (std::size_t k = std::max<std::size_t>(from, 1); k < std::min(to, v.size()); ++k)
    m = std::max(m, std::abs(v[k] - v[k - 1]));
  return m;
}

TEST(Steer, APaddleGlidesToItsNewWavesWithoutAJump) {
  Compiled c = compile(paddle_tank());
  ASSERT_EQ(c.state.paddles.size(), 1u);
  const PaddleMotion compiled = *c.model.bodies.back().paddle;
  std::vector<double> v = run_to(c, 0.7);
  const std::size_t before = v.size();
  const std::int64_t steps = c.state.step;
  const double time = c.state.time;

  const std::vector<std::string> warnings = steer_paddle(c.model, c.state, 0, 0.05, 0.8);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(c.state.step, steps) << "steering is not a restart";
  EXPECT_EQ(c.state.time, time);
  EXPECT_EQ(c.model.bodies.back().paddle->stroke, compiled.stroke) << "the Model is not changed";
  EXPECT_EQ(c.model.bodies.back().paddle->omega, compiled.omega);

  const std::vector<double> more = run_to(c, 0.7 + 1.0 + 1.0);  // the transition (1 s) and one more
  v.insert(v.end(), more.begin(), more.end());
  // The paddle's velocity changes from step to step across the change no
  // more than it did before it (a jump would be S/2 (omega' - omega) cos(phi),
  // hundreds of steps' worth)
  const double usual = largest_change(v, before / 2, before);
  ASSERT_GT(usual, 0.0);
  EXPECT_LT(largest_change(v, before - 5, before + 20), 1.5 * usual);

  // After the transition: the stroke and frequency a run compiled with the new waves has
  const Compiled fresh = compile(paddle_tank(0.05, 0.8));
  const PaddleMotion& target = *fresh.model.bodies.back().paddle;
  const DriveValues now = drive_at(c.state.paddles[0], c.state.time);
  EXPECT_EQ(now.omega, target.omega);
  EXPECT_EQ(now.amplitude, 0.5 * target.stroke);
  EXPECT_GT(std::abs(target.stroke - compiled.stroke), 0.3 * compiled.stroke) << "a change worth testing";
  EXPECT_GT(c.state.step, steps + 1000);
}

TEST(Steer, RefusesAMissingPaddleOrImpossibleWavesAndLeavesTheStateAsItWas) {
  Compiled c = compile(paddle_tank());
  run_to(c, 0.05);
  const std::vector<PaddleDrive> drives = c.state.paddles;
  EXPECT_THROW(steer_paddle(c.model, c.state, 1, 0.05, 0.8), std::invalid_argument);
  EXPECT_THROW(steer_paddle(c.model, c.state, 0, 0.0, 0.8), std::invalid_argument);
  EXPECT_THROW(steer_paddle(c.model, c.state, 0, 0.05, -1.0), std::invalid_argument);
  ASSERT_EQ(c.state.paddles.size(), 1u);
  EXPECT_EQ(c.state.paddles[0].start, drives[0].start);
  EXPECT_EQ(c.state.paddles[0].amplitude_to, drives[0].amplitude_to);
}

TEST(Steer, WarnsOfBreakingWavesAsCompileDoes) {
  Compiled c = compile(paddle_tank());
  const std::vector<std::string> w = steer_paddle(c.model, c.state, 0, 0.3, 0.8);  // H/L far above Miche's limit
  ASSERT_FALSE(w.empty());
  EXPECT_NE(w.front().find("Miche"), std::string::npos) << w.front();
}

}  // namespace
}  // namespace flotsam
