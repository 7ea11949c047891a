// The worker-thread session: commands, snapshots, steering, and reading
// while the worker steps (run these under -fsanitize=thread as well).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include <thread>

#include "scene/case_file.hpp"
#include "session/session.hpp"
#include "sim/simulation.hpp"

namespace flotsam::session {
namespace {

using namespace std::chrono_literals;

// Still water 0.3 m deep in a 1.0 x 0.6 m tank at dx = 0.05: a few hundred particles
Scene tiny_tank() {
  Scene s;
  s.case_settings.name = "tiny";
  s.case_settings.end_time = 0.05;
  s.case_settings.output_interval = 0.01;
  s.fluid.spacing = 0.05;
  s.tank.size = {1.0, 0.6};
  s.tank.water_depth = 0.3;
  return s;
}

// Waits (polling the latest frame) until pred(frame) holds, at most `limit`
template <class Pred>
std::shared_ptr<const Frame> wait_for(const Session& s, Pred pred, std::chrono::seconds limit = 60s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  for (;;) {
    auto f = s.latest();
    if (pred(*f)) return f;
    if (std::chrono::steady_clock::now() > end) return f;
    std::this_thread::sleep_for(2ms);
  }
}

TEST(Session, CompilesAndPublishesTheFirstFrameThenWaitsPaused) {
  Session s(tiny_tank());
  s.sync().wait();
  const auto f = s.latest();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->status.state, RunState::paused);
  EXPECT_EQ(f->status.time, 0.0);
  EXPECT_EQ(f->status.steps, 0);
  EXPECT_GT(f->snapshot.size(), 100u);
  EXPECT_LT(f->snapshot.size(), 2000u);
  ASSERT_NE(f->constants, nullptr);
  EXPECT_EQ(f->constants->case_name, "tiny");
  EXPECT_DOUBLE_EQ(f->constants->spacing, 0.05);
  EXPECT_GT(f->constants->fluid, 0u);
  EXPECT_GT(f->constants->view_max[1], 0.3);
  // Paused: nothing moves
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(s.latest()->status.steps, 0);
}

TEST(Session, StepAdvancesExactlyThatManyStepsThenPauses) {
  Session s(tiny_tank());
  s.step(3);
  const auto f = wait_for(s, [](const Frame& fr) { return fr.status.steps >= 3; });
  s.sync().wait();
  const auto g = s.latest();
  EXPECT_EQ(g->status.steps, 3);
  EXPECT_EQ(g->snapshot.step, 3);
  EXPECT_GT(g->status.time, 0.0);
  EXPECT_EQ(g->status.state, RunState::paused);
  EXPECT_DOUBLE_EQ(g->snapshot.time, g->status.time);
}

TEST(Session, RunsToTheEndTimeAndRecordsTheOutputTimes) {
  Session s(tiny_tank());
  s.start();
  const auto f = wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  ASSERT_EQ(f->status.state, RunState::finished) << f->status.message;
  EXPECT_NEAR(f->status.time, 0.05, 1e-9);
  EXPECT_NEAR(f->snapshot.time, 0.05, 1e-9);
  History h;
  s.read_history(h);
  ASSERT_EQ(h.points.size(), 6u);  // t = 0, 0.01, ..., 0.05
  for (std::size_t k = 0; k < h.points.size(); ++k) EXPECT_NEAR(h.points[k].time, 0.01 * static_cast<double>(k), 1e-9);
  // Start again at the end: refused with a message, nothing changes
  s.start();
  s.sync().wait();
  EXPECT_EQ(s.latest()->status.state, RunState::finished);
  EXPECT_NE(s.latest()->status.message.find("end time"), std::string::npos);
}

TEST(Session, PauseStopsAndStartGoesOn) {
  Scene sc = tiny_tank();
  sc.case_settings.end_time = 10.0;
  Session s(sc);
  s.start();
  wait_for(s, [](const Frame& fr) { return fr.status.steps >= 5; });
  s.pause();
  s.sync().wait();
  const auto paused = s.latest();
  EXPECT_EQ(paused->status.state, RunState::paused);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(s.latest()->status.steps, paused->status.steps);
  s.start();
  const auto f = wait_for(s, [&](const Frame& fr) { return fr.status.steps > paused->status.steps; });
  EXPECT_GT(f->status.steps, paused->status.steps);
  EXPECT_EQ(f->status.state, RunState::running);
}

TEST(Session, ResetGoesBackToTimeZeroWithANewGeneration) {
  Session s(tiny_tank());
  s.step(4);
  s.sync().wait();
  wait_for(s, [](const Frame& fr) { return fr.status.steps == 4; });
  const auto before = s.latest();
  s.reset();
  s.sync().wait();
  const auto f = s.latest();
  EXPECT_EQ(f->status.steps, 0);
  EXPECT_EQ(f->status.time, 0.0);
  EXPECT_EQ(f->status.generation, before->status.generation + 1);
  EXPECT_EQ(f->status.state, RunState::paused);
  History h;
  s.read_history(h);
  EXPECT_EQ(h.generation, f->status.generation);
  EXPECT_EQ(h.points.size(), 1u);
}

TEST(Session, SteersCflViscosityOutputIntervalAndEndTimeWithoutRestarting) {
  Scene sc = tiny_tank();
  sc.case_settings.end_time = 10.0;
  Session s(sc);
  s.start();
  wait_for(s, [](const Frame& fr) { return fr.status.steps >= 3; });
  const std::uint64_t gen = s.latest()->status.generation;
  s.set_parameter("fluid.cfl", "0.1");
  s.set_parameter("fluid.viscosity.alpha", "0.05");
  s.set_parameter("case.output_interval", "0.005");
  s.set_parameter("case.end_time", "0.2");
  s.sync().wait();
  const auto f = s.latest();
  EXPECT_EQ(f->status.generation, gen);  // no restart
  EXPECT_GT(f->status.steps, 0);
  EXPECT_DOUBLE_EQ(f->status.cfl, 0.1);
  EXPECT_DOUBLE_EQ(f->status.alpha, 0.05);
  EXPECT_DOUBLE_EQ(f->status.output_interval, 0.005);
  EXPECT_DOUBLE_EQ(f->status.end_time, 0.2);
  const Scene now = s.scene();
  EXPECT_DOUBLE_EQ(now.fluid.cfl, 0.1);
  EXPECT_DOUBLE_EQ(now.fluid.viscosity.alpha, 0.05);
  EXPECT_DOUBLE_EQ(now.case_settings.output_interval, 0.005);
  EXPECT_DOUBLE_EQ(now.case_settings.end_time, 0.2);
  // The run goes on to the new end time
  const auto end = wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  ASSERT_EQ(end->status.state, RunState::finished) << end->status.message;
  EXPECT_NEAR(end->status.time, 0.2, 1e-9);
  // A shorter dt from the smaller CFL: compare with a run at the default
  Session ref(tiny_tank());
  ref.step(1);
  s.reset();  // keeps the steered scene
  s.step(1);
  ref.sync().wait();
  s.sync().wait();
  const auto a = wait_for(ref, [](const Frame& fr) { return fr.status.steps == 1; });
  const auto b = wait_for(s, [](const Frame& fr) { return fr.status.steps == 1; });
  EXPECT_NEAR(b->status.dt, 0.5 * a->status.dt, 1e-12 + 1e-6 * a->status.dt);
  // Raising the end time of a finished run lets it go on
  s.set_parameter("case.end_time", "0.01");
  s.start();
  wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  s.set_parameter("case.end_time", "0.02");
  s.sync().wait();
  EXPECT_EQ(s.latest()->status.state, RunState::paused);
}

TEST(Session, AGeometryParameterRestartsFromTheEditedScene) {
  Session s(tiny_tank());
  s.step(2);
  s.sync().wait();
  const auto before = wait_for(s, [](const Frame& fr) { return fr.status.steps == 2; });
  s.set_parameter("tank.water_depth", "0.4");
  s.sync().wait();
  const auto f = s.latest();
  EXPECT_EQ(f->status.generation, before->status.generation + 1);
  EXPECT_EQ(f->status.steps, 0);
  EXPECT_GT(f->constants->fluid, before->constants->fluid);
  EXPECT_DOUBLE_EQ(s.scene().tank.water_depth, 0.4);
}

TEST(Session, ABadParameterIsRefusedWithAMessageAndChangesNothing) {
  Session s(tiny_tank());
  s.sync().wait();
  const auto before = s.latest();
  s.set_parameter("fluid.cfl", "-1");
  s.sync().wait();
  auto f = s.latest();
  EXPECT_EQ(f->status.generation, before->status.generation);
  EXPECT_DOUBLE_EQ(f->status.cfl, 0.2);
  EXPECT_NE(f->status.message.find("fluid.cfl"), std::string::npos) << f->status.message;
  s.set_parameter("fluid.no_such_key", "1");
  s.sync().wait();
  f = s.latest();
  EXPECT_NE(f->status.message.find("no_such_key"), std::string::npos) << f->status.message;
  EXPECT_EQ(f->status.state, RunState::paused);
}

TEST(Session, ReplaceSceneCompilesTheNewOneAndAnImpossibleOneIsReported) {
  Session s(tiny_tank());
  Scene b = tiny_tank();
  b.case_settings.name = "other";
  b.tank.water_depth = 0.2;
  s.replace_scene(b);
  s.sync().wait();
  auto f = s.latest();
  EXPECT_EQ(f->constants->case_name, "other");
  EXPECT_EQ(s.scene().case_settings.name, "other");
  Scene dry = tiny_tank();
  dry.tank.water_depth = 0.0;  // no water: compile refuses it
  s.replace_scene(dry);
  s.sync().wait();
  f = s.latest();
  EXPECT_EQ(f->status.state, RunState::empty);
  EXPECT_FALSE(f->status.message.empty());
  EXPECT_EQ(f->snapshot.size(), 0u);
  s.start();  // nothing to run: no crash, still empty
  s.sync().wait();
  EXPECT_EQ(s.latest()->status.state, RunState::empty);
}

// An OutputSink that keeps what it was given (its fields are only read after
// the session has synced or ended it)
struct KeepingSink final : OutputSink {
  std::vector<double> times;  // begin's frame, then each frame()
  std::vector<std::size_t> particles;
  std::string status;         // finish()
  bool throw_at_frame = false;
  void begin(const Model&, const Scene& scene, const Snapshot& first) override {
    EXPECT_EQ(scene.case_settings.name, "tiny");
    times.push_back(first.time);
    particles.push_back(first.size());
  }
  void frame(const Snapshot& s) override {
    if (throw_at_frame) throw std::runtime_error("disk full");
    times.push_back(s.time);
    particles.push_back(s.size());
  }
  void finish(std::string_view st) override { status = st; }
};

TEST(Session, RecordsTheStartFrameAndEveryOutputTimeUntilTheEnd) {
  Session s(tiny_tank());
  auto sink = std::make_shared<KeepingSink>();
  s.record(sink);
  s.start();
  const auto f = wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  ASSERT_EQ(f->status.state, RunState::finished) << f->status.message;
  s.sync().wait();
  EXPECT_EQ(sink->status, "ok");
  ASSERT_EQ(sink->times.size(), 6u);  // t = 0, 0.01, ..., 0.05
  for (std::size_t k = 0; k < sink->times.size(); ++k) EXPECT_NEAR(sink->times[k], 0.01 * static_cast<double>(k), 1e-9);
  EXPECT_EQ(sink->particles.front(), f->snapshot.size());
  const auto g = s.latest();
  EXPECT_FALSE(g->status.recording);
  EXPECT_EQ(g->status.frames_recorded, 6u);
  // Recording a finished run: its last frame, finished at once
  auto last = std::make_shared<KeepingSink>();
  s.record(last);
  s.sync().wait();
  EXPECT_EQ(last->status, "ok");
  ASSERT_EQ(last->times.size(), 1u);
  EXPECT_NEAR(last->times[0], 0.05, 1e-9);
  EXPECT_FALSE(s.latest()->status.recording);
}

TEST(Session, StoppingOrRestartingEndsTheRecordingInterrupted) {
  Session s(tiny_tank());
  auto a = std::make_shared<KeepingSink>();
  s.record(a);
  s.step(2);
  s.sync().wait();
  EXPECT_TRUE(s.latest()->status.recording);
  s.record(nullptr);  // the Record toggle off
  s.sync().wait();
  EXPECT_EQ(a->status, "interrupted");
  EXPECT_EQ(a->times.size(), 1u);  // two steps reach no output time
  EXPECT_FALSE(s.latest()->status.recording);
  auto b = std::make_shared<KeepingSink>();
  s.record(b);
  s.reset();
  s.sync().wait();
  EXPECT_EQ(b->status, "interrupted");
  EXPECT_FALSE(s.latest()->status.recording);
}

TEST(Session, ASinkThatFailsIsDroppedWithItsMessage) {
  Session s(tiny_tank());
  auto sink = std::make_shared<KeepingSink>();
  sink->throw_at_frame = true;
  s.record(sink);
  s.start();
  s.sync().wait();  // recording from here
  const auto f = wait_for(s, [](const Frame& fr) { return !fr.status.recording; });
  s.pause();
  s.sync().wait();
  EXPECT_FALSE(f->status.recording);
  EXPECT_NE(s.latest()->status.message.find("disk full"), std::string::npos) << s.latest()->status.message;
  EXPECT_EQ(sink->status, "");  // dropped, not finished
  EXPECT_EQ(s.latest()->status.frames_recorded, 1u);
}

TEST(Session, GaugeAndProbeSeriesFollowTheWater) {
  Scene sc = tiny_tank();
  sc.tank.water_depth = 0.0;
  sc.water.push_back({{0.0, 0.0}, {0.4, 0.4}, {0.0, 0.0}});  // a column that collapses
  sc.gauges.push_back({"g1", 0.1, ""});
  sc.gauges.push_back({"g2", 0.8, ""});
  sc.probes.push_back({"p1", {0.2, 0.1}, ""});
  sc.case_settings.end_time = 0.1;
  sc.case_settings.output_interval = 0.05;
  Session s(sc);
  s.start();
  const auto f = wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  ASSERT_EQ(f->status.state, RunState::finished) << f->status.message;
  History h;
  s.read_history(h);
  ASSERT_EQ(h.points.size(), 3u);
  for (const SeriesPoint& p : h.points) ASSERT_EQ(p.gauges.size(), 2u);
  EXPECT_EQ(h.points[0].gauges[0], 0.0);
  // The column falls at its foot (g1) and the front has not reached g2 by 0.1 s
  EXPECT_LT(h.points[2].gauges[0], -0.01);
  // The probe 0.1 m up the column: about hydrostatic at the start, rho g (H - 0.1)
  // with H the column as sampled, the 8 whole rows of the lattice below 0.4 m
  // (19 columns fitted across the 1 m tank, rows dx^2 / column = 0.0475 m apart)
  for (const SeriesPoint& p : h.points) ASSERT_EQ(p.probes.size(), 1u);
  const double column_height = 8 * 0.05 * 0.05 / (1.0 / 19);
  EXPECT_NEAR(h.points[0].probes[0], 1000.0 * 9.81 * (column_height - 0.1),
              0.15 * 1000.0 * 9.81 * (column_height - 0.1));
}

TEST(Session, TwoSessionsRunSideBySide) {
  Session a(tiny_tank()), b(tiny_tank());
  a.start();
  b.start();
  const auto fa = wait_for(a, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  const auto fb = wait_for(b, [](const Frame& fr) { return fr.status.state == RunState::finished; });
  EXPECT_EQ(fa->status.steps, fb->status.steps);  // same scene, same steps
  ASSERT_EQ(fa->snapshot.size(), fb->snapshot.size());
  EXPECT_EQ(fa->snapshot.x, fb->snapshot.x);
}

// The front end reads frames, status, scene and history and sends commands
// while the worker steps; ThreadSanitizer checks this test for races.
TEST(Session, ReadingWhileSteppingIsRaceFree) {
  Scene sc = tiny_tank();
  sc.case_settings.end_time = 0.2;
  sc.case_settings.output_interval = 0.002;
  SessionOptions o;
  o.publish_interval_s = 0.0;  // publish after every step
  Session s(sc, o);
  s.start();
  History h;
  std::uint64_t last_serial = 0;
  std::size_t reads = 0;
  const auto end = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < end) {
    const auto f = s.latest();
    EXPECT_GE(f->serial, last_serial);  // never goes back
    last_serial = f->serial;
    // A frame is immutable and self-consistent
    EXPECT_EQ(f->snapshot.x.size(), f->snapshot.kind.size());
    EXPECT_DOUBLE_EQ(f->snapshot.time, f->status.time);
    s.read_history(h);
    (void)s.scene();
    ++reads;
    if (reads % 50 == 0) s.set_parameter("fluid.viscosity.alpha", reads % 100 == 0 ? "0.02" : "0.01");
    if (f->status.state == RunState::finished) break;
    std::this_thread::sleep_for(200us);  // a front end reads at its frame rate
  }
  s.sync().wait();
  EXPECT_EQ(s.latest()->status.state, RunState::finished);
  s.read_history(h);
  EXPECT_EQ(h.points.size(), 101u);
}

TEST(Session, DestroyingARunningSessionStopsItsWorker) {
  Scene sc = tiny_tank();
  sc.case_settings.end_time = 100.0;
  auto s = std::make_unique<Session>(sc, SessionOptions{.autostart = true});
  wait_for(*s, [](const Frame& fr) { return fr.status.steps > 0; });
  EXPECT_EQ(s->latest()->status.state, RunState::running);
  s.reset();  // joins: the test ends rather than hangs
  SUCCEED();
}

TEST(Session, LiveParameters) {
  EXPECT_TRUE(is_live_parameter("fluid.cfl"));
  EXPECT_TRUE(is_live_parameter("case.end_time"));
  EXPECT_FALSE(is_live_parameter("fluid.spacing"));
  EXPECT_FALSE(is_live_parameter("tank.size"));
  EXPECT_TRUE(is_live_parameter("paddle.0.wave_height"));
  EXPECT_TRUE(is_live_parameter("paddle[2].period"));
  EXPECT_EQ(steered_paddle("paddle[2].period"), std::optional<std::size_t>(2));
  EXPECT_EQ(steered_paddle("paddle.11.wave_height"), std::optional<std::size_t>(11));
  EXPECT_FALSE(is_live_parameter("paddle.0.x"));
  EXPECT_FALSE(is_live_parameter("paddle.0.ramp"));
  EXPECT_FALSE(is_live_parameter("paddle.period"));
  EXPECT_FALSE(is_live_parameter("paddle[0.period"));
  EXPECT_FALSE(is_live_parameter("paddles.0.period"));
}

// The tiny tank with a piston at x = 0.15 (H = 0.02 m, T = 0.8 s), 3 s long
Scene paddle_tank() {
  Scene s = tiny_tank();
  s.case_settings.end_time = 3.0;
  PaddleSpec p;
  p.x = 0.15;
  p.wave_height = 0.02;
  p.period = 0.8;
  p.ramp = 0.2;
  s.paddles.push_back(p);
  return s;
}

// Upward crossings of v (linear between the points) at times t after `from`
std::vector<double> upward_crossings(const std::vector<double>& t, const std::vector<double>& v, double from) {
  std::vector<double> out;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (t[k - 1] >= from && v[k - 1] < 0.0 && v[k] >= 0.0) out.push_back(t[k - 1] + (t[k] - t[k - 1]) * v[k - 1] / (v[k - 1] - v[k]));
  return out;
}

TEST(Session, SteersAPaddleLiveWithoutARestart) {
  Session s(paddle_tank());
  s.start();
  wait_for(s, [](const Frame& fr) { return fr.status.time >= 0.3; });
  s.pause();
  s.sync().wait();
  const Status before = s.status();
  ASSERT_EQ(before.paddles.size(), 1u);
  EXPECT_DOUBLE_EQ(before.paddles[0].period, 0.8);
  s.set_parameter("paddle.0.period", "0.5");
  s.set_parameter("paddle[0].wave_height", "0.03");
  s.sync().wait();
  const Status after = s.status();
  EXPECT_EQ(after.generation, before.generation) << "no restart";
  EXPECT_EQ(after.steps, before.steps) << "the step count goes on";
  EXPECT_EQ(after.time, before.time);
  EXPECT_EQ(after.state, RunState::paused);
  EXPECT_TRUE(after.message.empty()) << after.message;
  ASSERT_EQ(after.paddles.size(), 1u);
  EXPECT_DOUBLE_EQ(after.paddles[0].period, 0.5);
  EXPECT_DOUBLE_EQ(after.paddles[0].wave_height, 0.03);
  EXPECT_DOUBLE_EQ(s.scene().paddles[0].period.value(), 0.5) << "the scene keeps the steered values (saving, reset)";
  EXPECT_DOUBLE_EQ(s.scene().paddles[0].wave_height.value(), 0.03);

  s.start();
  const auto end = wait_for(s, [](const Frame& fr) { return fr.status.state == RunState::finished; }, 120s);
  ASSERT_EQ(end->status.state, RunState::finished) << end->status.message;
  EXPECT_EQ(end->status.generation, before.generation);
  History h;
  s.read_history(h);
  ASSERT_GT(h.points.size(), 250u);
  EXPECT_EQ(h.points.front().time, 0.0) << "one history from t = 0";
  // The paddle (the only moving object) about its rest position
  std::vector<double> t, x;
  const double rest = h.points.front().bodies.at(0).x;
  for (const SeriesPoint& p : h.points) {
    t.push_back(p.time);
    x.push_back(p.bodies.at(0).x - rest);
  }
  // After the transition (0.8 s, one wave of the longer period): the new
  // period, and the stroke a run compiled with the new waves has
  const std::vector<double> new_ups = upward_crossings(t, x, before.time + 0.85);
  ASSERT_GE(new_ups.size(), 3u);
  for (std::size_t k = 1; k < new_ups.size(); ++k) EXPECT_NEAR(new_ups[k] - new_ups[k - 1], 0.5, 2e-3);
  double reach = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= before.time + 0.85) reach = std::max(reach, std::abs(x[k]));
  Scene target = paddle_tank();
  target.paddles[0].period = 0.5;
  target.paddles[0].wave_height = 0.03;
  const double stroke = compile(target).model.bodies.back().paddle->stroke;
  const double old_stroke = compile(paddle_tank()).model.bodies.back().paddle->stroke;
  EXPECT_NEAR(reach, 0.5 * stroke, 0.01 * stroke);
  EXPECT_GT(std::abs(stroke - old_stroke), 0.2 * old_stroke) << "a change worth testing";
}

TEST(Session, ABadPaddleValueIsRefusedAndTheRunGoesOnAsItWas) {
  Session s(paddle_tank());
  s.step(5);
  s.sync().wait();
  const Status before = wait_for(s, [](const Frame& fr) { return fr.status.steps == 5; })->status;
  s.set_parameter("paddle.0.period", "-1");
  s.sync().wait();
  Status f = s.status();
  EXPECT_EQ(f.generation, before.generation);
  EXPECT_EQ(f.steps, 5);
  EXPECT_DOUBLE_EQ(f.paddles.at(0).period, 0.8);
  EXPECT_NE(f.message.find("period"), std::string::npos) << f.message;
  s.set_parameter("paddle.1.period", "1.0");  // there is one paddle
  s.sync().wait();
  f = s.status();
  EXPECT_EQ(f.generation, before.generation);
  EXPECT_NE(f.message.find("paddle"), std::string::npos) << f.message;
  EXPECT_DOUBLE_EQ(s.scene().paddles.at(0).period.value(), 0.8);
}

}  // namespace
}  // namespace flotsam::session
