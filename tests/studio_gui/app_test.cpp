// StudioApp without a window: ImGui frames with the null viewport backend;
// keyboard shortcuts through ImGui's input state.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include "file_browser.hpp"
#include "imgui.h"
#include "record/reader.hpp"
#include "studio_app.hpp"
#include "headless_ui.hpp"
#include "tank_case.hpp"

namespace flotsam::studio {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::Headless;
using test::kDelete;
using test::kEscape;
using test::kSpace;

fs::path tiny_case() {
  return test::tank_case("tiny", 0.05, R"([[body]]
name = "float"
shape = { type = "box", size = [0.2, 0.15] }
position = [0.5, 0.3]
density = 500.0
)");
}

// The app with the tiny case open, its first frame drawn
struct OpenStudio {
  Headless ui;
  NullViewportBackend backend;
  StudioApp app{backend};
  OpenStudio() {
    std::string error;
    EXPECT_TRUE(app.open(tiny_case(), error)) << error;
    app.session()->sync().wait();
    ui.frame(app);
  }
};

TEST(StudioApp, OpensACaseAndDrawsItsParticlesThroughTheBackend) {
  OpenStudio s;
  auto& app = s.app;
  EXPECT_EQ(app.mode(), Mode::live);
  for (int k = 0; k < 2; ++k) s.ui.frame(app);
  EXPECT_TRUE(app.has_particles());
  EXPECT_GT(s.backend.draws, 0);
  EXPECT_NE(app.status_line().find("paused"), std::string::npos) << app.status_line();
}

TEST(StudioApp, ABadPathIsAnErrorNotACrash) {
  Headless ui;
  NullViewportBackend backend;
  StudioApp app(backend);
  std::string error;
  EXPECT_FALSE(app.open("/no/such/case.toml", error));
  EXPECT_FALSE(error.empty());
  ui.frame(app);
  EXPECT_EQ(app.mode(), Mode::none);
}

TEST(StudioApp, SpaceRunsAndPausesSStepsRResets) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  ui.frame(app, 'S');  // one step
  app.session()->sync().wait();
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (app.session()->status().steps < 1 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
  EXPECT_EQ(app.session()->status().steps, 1);
  ui.frame(app, kSpace);  // run
  app.session()->sync().wait();
  while (app.session()->status().state == session::RunState::running && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(2ms);
  EXPECT_EQ(app.session()->status().state, session::RunState::finished);
  ui.frame(app, 'R');  // reset
  app.session()->sync().wait();
  EXPECT_EQ(app.session()->status().steps, 0);
  EXPECT_EQ(app.session()->status().state, session::RunState::paused);
}

TEST(StudioApp, DeleteRemovesTheSelectedBodyAndRestartsTheSession) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  const auto gen = app.session()->status().generation;
  ASSERT_TRUE(app.select_body("float"));
  ui.frame(app, kDelete);
  EXPECT_TRUE(app.editor().scene().bodies.empty());
  app.session()->sync().wait();
  EXPECT_EQ(app.session()->status().generation, gen + 1);
  EXPECT_TRUE(app.session()->scene().bodies.empty());
}

TEST(StudioApp, TheMousePlacesAPaddleDragsABodyAndTurnsItByItsHandle) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  // A paddle where the viewport is clicked with the paddle tool
  const auto at = app.pixel_of({0.25, 0.3});
  ASSERT_TRUE(at);
  app.set_tool(Tool::paddle);
  ui.mouse(app, (*at)[0], (*at)[1], true);
  ui.mouse(app, (*at)[0], (*at)[1], false);
  ASSERT_EQ(app.editor().scene().paddles.size(), 1u);
  EXPECT_NEAR(app.editor().scene().paddles[0].x, 0.25, 0.01);
  EXPECT_EQ(app.tool(), Tool::select);
  // Press on the body (0.5, 0.3), drag 0.1 m to the right, release: it moves, the session restarts
  app.session()->sync().wait();
  ui.frame(app);
  const auto gen = app.session()->status().generation;
  const auto a = *app.pixel_of({0.5, 0.3});
  const auto b = *app.pixel_of({0.6, 0.3});
  ui.mouse(app, a[0], a[1], true);
  for (int k = 1; k <= 4; ++k) ui.mouse(app, a[0] + (b[0] - a[0]) * static_cast<float>(k) / 4.0f, a[1], true);
  ui.mouse(app, b[0], b[1], false);
  const BodySpec& body = app.editor().scene().bodies.at(0);
  EXPECT_NEAR(body.position[0], 0.6, 0.01);
  EXPECT_NEAR(body.position[1], 0.3, 0.01);
  app.session()->sync().wait();
  EXPECT_EQ(app.session()->status().generation, gen + 1);
  EXPECT_NEAR(app.session()->scene().bodies.at(0).position[0], 0.6, 0.01);
  // Drag the selected body's handle a quarter turn about its position
  const auto h = app.editor().rotation_handle();
  ASSERT_TRUE(h);
  const double r = (*h)[1] - body.position[1];
  const auto hp = *app.pixel_of(*h);
  ui.mouse(app, hp[0], hp[1], true);
  for (int k = 1; k <= 8; ++k) {
    const double t = 0.5 * std::numbers::pi * (1.0 + k / 8.0);  // from straight up to the left
    const auto p = *app.pixel_of({body.position[0] + r * std::cos(t), body.position[1] + r * std::sin(t)});
    ui.mouse(app, p[0], p[1], true);
  }
  ui.mouse(app, hp[0], hp[1], false);  // released (where does not matter)
  EXPECT_NEAR(app.editor().scene().bodies.at(0).angle_deg, 90.0, 2.0);
  EXPECT_NEAR(app.editor().scene().bodies.at(0).position[0], 0.6, 0.01);  // turned, not moved
}

TEST(StudioApp, RecordWritesARunFileThatReplays) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  std::string error;
  const fs::path dir = tiny_case().parent_path() / "rec";
  fs::remove_all(dir);
  fs::remove_all(dir.string() + "-2");
  ASSERT_TRUE(app.set_recording(true, dir));
  ui.frame(app);
  EXPECT_TRUE(app.recording());
  app.start();
  app.session()->sync().wait();
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (app.session()->status().state == session::RunState::running && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(2ms);
  ASSERT_EQ(app.session()->status().state, session::RunState::finished) << app.session()->status().message;
  ui.frame(app);
  EXPECT_FALSE(app.recording());  // ended with the run
  ASSERT_NE(app.last_recording(), nullptr);
  EXPECT_EQ(app.last_recording()->path(), dir / "run.h5");
  {
    const record::RunReader r(dir / "run.h5");
    EXPECT_EQ(r.status(), "ok");
    ASSERT_EQ(r.frames(), 6u);  // t = 0, 0.01, ..., 0.05
    EXPECT_NEAR(r.times().back(), 0.05, 1e-9);
    EXPECT_EQ(r.info().case_name, "tiny");
    ASSERT_EQ(r.info().bodies.size(), 1u);
    EXPECT_EQ(r.body_series(0).size(), 6u);
  }
  EXPECT_TRUE(fs::exists(dir / "run.xdmf"));
  EXPECT_TRUE(fs::exists(dir / "bodies.csv"));  // as flotsam run's OUTDIR
  EXPECT_EQ(session::SceneEditor::load(dir / "case.toml").scene().bodies.size(), 1u);
  // A second recording does not replace the first; stopping it ends it "interrupted"
  app.session()->reset();
  app.session()->sync().wait();
  ASSERT_TRUE(app.set_recording(true, dir));
  app.session()->sync().wait();
  ASSERT_TRUE(app.set_recording(false));
  app.session()->sync().wait();
  EXPECT_EQ(app.last_recording()->path(), dir.string() + "-2/run.h5");
  const record::RunReader r2(dir.string() + "-2/run.h5");
  EXPECT_EQ(r2.status(), "interrupted");
  EXPECT_EQ(r2.frames(), 1u);
  // And the recording opens for replay
  ASSERT_TRUE(app.open(dir / "run.h5", error)) << error;
  EXPECT_EQ(app.mode(), Mode::replay);
  ui.frame(app);
  EXPECT_TRUE(app.has_particles());
}

// A click with `tool` at world point w
void click(Headless& ui, StudioApp& app, Tool tool, const Vec2d& w) {
  const auto at = app.pixel_of(w);
  ASSERT_TRUE(at);
  app.set_tool(tool);
  ui.mouse(app, (*at)[0], (*at)[1], true);
  ui.mouse(app, (*at)[0], (*at)[1], false);
}

// A left-button drag from world point a to b in a few frames
void drag(Headless& ui, StudioApp& app, const Vec2d& a, const Vec2d& b) {
  const auto pa = *app.pixel_of(a), pb = *app.pixel_of(b);
  ui.mouse(app, pa[0], pa[1], true);
  for (int k = 1; k <= 4; ++k)
    ui.mouse(app, pa[0] + (pb[0] - pa[0]) * static_cast<float>(k) / 4.0f, pa[1] + (pb[1] - pa[1]) * static_cast<float>(k) / 4.0f, true);
  ui.mouse(app, pb[0], pb[1], false);
}

TEST(StudioApp, TheMousePlacesFlapsDampingZonesAndWaterBlocksAndDragsThem) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  click(ui, app, Tool::flap, {0.2, 0.3});
  ASSERT_EQ(app.editor().scene().paddles.size(), 1u);
  EXPECT_EQ(app.editor().scene().paddles[0].type, PaddleType::flap);
  EXPECT_NEAR(app.editor().scene().paddles[0].x, 0.2, 0.01);
  click(ui, app, Tool::damping_zone, {0.75, 0.2});
  ASSERT_EQ(app.editor().scene().damping_zones.size(), 1u);
  EXPECT_NEAR(app.editor().scene().damping_zones[0].x[0], 0.75, 0.01);
  EXPECT_DOUBLE_EQ(app.editor().scene().damping_zones[0].x[1], 1.0);
  click(ui, app, Tool::water, {0.45, 0.45});
  ASSERT_EQ(app.editor().scene().water.size(), 1u);
  EXPECT_EQ(app.tool(), Tool::select);
  app.session()->sync().wait();
  ui.frame(app);
  // The session runs the scene with all three
  const Scene run = app.session()->scene();
  EXPECT_EQ(run.paddles.size(), 1u);
  EXPECT_EQ(run.damping_zones.size(), 1u);
  EXPECT_EQ(run.water.size(), 1u);
  EXPECT_EQ(app.session()->status().state, session::RunState::paused) << app.session()->status().message;
  // Drag the water block 0.1 m left (it was selected by placing it; press on it) and the zone 0.05 m left
  const WaterBlock before = app.editor().scene().water[0];
  const Vec2d centre{0.5 * (before.min[0] + before.max[0]), 0.5 * (before.min[1] + before.max[1])};
  drag(ui, app, centre, {centre[0] - 0.1, centre[1]});
  EXPECT_NEAR(app.editor().scene().water[0].min[0], before.min[0] - 0.1, 0.01);
  EXPECT_NEAR(app.editor().scene().water[0].min[1], before.min[1], 0.01);
  drag(ui, app, {0.9, 0.1}, {0.85, 0.1});
  EXPECT_NEAR(app.editor().scene().damping_zones[0].x[0], 0.70, 0.01);
  app.session()->sync().wait();
  EXPECT_NEAR(app.session()->scene().damping_zones.at(0).x[0], 0.70, 0.01);
  // Delete the selected zone with the key
  ASSERT_TRUE(app.editor().selection());
  EXPECT_EQ(app.editor().selection()->kind, session::ObjectKind::damping_zone);
  ui.frame(app, kDelete);
  EXPECT_TRUE(app.editor().scene().damping_zones.empty());
  EXPECT_EQ(app.editor().scene().water.size(), 1u);
}

TEST(StudioApp, DraggingTheTanksCornerResizesItAndTheRunRestartsInTheNewTank) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  const auto gen = app.session()->status().generation;
  const std::size_t fluid = app.session()->latest()->constants->fluid;
  drag(ui, app, {1.0, 0.6}, {1.2, 0.6});  // the corner handle at (1.0, 0.6), 0.2 m to the right
  EXPECT_NEAR(app.editor().scene().tank.size[0], 1.2, 0.01);
  EXPECT_NEAR(app.editor().scene().tank.size[1], 0.6, 0.01);
  EXPECT_EQ(app.editor().selection()->kind, session::ObjectKind::tank);
  app.session()->sync().wait();
  EXPECT_EQ(app.session()->status().generation, gen + 1);
  EXPECT_NEAR(app.session()->scene().tank.size[0], 1.2, 0.01);
  EXPECT_GT(app.session()->latest()->constants->fluid, fluid + fluid / 10) << "more water in the longer tank";
  // The still water's handle on the right wall: up by 0.1 m
  ui.frame(app);
  const double depth = app.editor().scene().tank.water_depth;
  drag(ui, app, {app.editor().scene().tank.size[0], depth}, {app.editor().scene().tank.size[0], depth + 0.1});
  EXPECT_NEAR(app.editor().scene().tank.water_depth, depth + 0.1, 0.01);
  EXPECT_EQ(app.editor().selection()->kind, session::ObjectKind::still_water);
  ui.frame(app, kDelete);  // the tank and its water stay
  EXPECT_NEAR(app.editor().scene().tank.water_depth, depth + 0.1, 0.01);
}

TEST(StudioApp, SteeringAPaddleKeepsTheRunGoing) {
  Headless ui;
  NullViewportBackend backend;
  StudioApp app(backend);
  std::string error;
  ASSERT_TRUE(app.open(test::tank_case("steer", 2.0, R"([[paddle]]
x = 0.15
wave_height = 0.02
period = 0.8
ramp = 0.2
)"),
                       error))
      << error;
  app.session()->step(20);
  app.session()->sync().wait();
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (app.session()->status().steps < 20 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
  ui.frame(app);
  const auto gen = app.session()->status().generation;
  EXPECT_TRUE(app.steer("paddle.0.period", "0.6"));
  EXPECT_TRUE(app.steer("paddle.0.wave_height", "0.025"));
  EXPECT_FALSE(app.steer("tank.water_depth", "0.2")) << "not a live key";
  app.session()->sync().wait();
  ui.frame(app);
  const session::Status st = app.session()->status();
  EXPECT_EQ(st.generation, gen) << "no restart";
  EXPECT_EQ(st.steps, 20);
  ASSERT_EQ(st.paddles.size(), 1u);
  EXPECT_DOUBLE_EQ(st.paddles[0].period, 0.6);
  EXPECT_DOUBLE_EQ(st.paddles[0].wave_height, 0.025);
  // The editor keeps the steered values (a save has them) and sees no edit to send
  EXPECT_DOUBLE_EQ(app.editor().scene().paddles[0].period.value(), 0.6);
  EXPECT_DOUBLE_EQ(app.editor().scene().paddles[0].wave_height.value(), 0.025);
  for (int k = 0; k < 3; ++k) ui.frame(app);
  app.session()->sync().wait();
  EXPECT_EQ(app.session()->status().generation, gen);
}

TEST(StudioApp, AnImpossibleSettingIsShownAndTheSessionKeepsTheLastGoodScene) {
  OpenStudio s;
  auto& ui = s.ui;
  auto& app = s.app;
  const auto gen = app.session()->status().generation;
  // An impossible value: refused with the loader's message naming the key, no crash
  app.session()->set_parameter("tank.water_depth", "5.0");  // deeper than the tank
  app.session()->sync().wait();
  ui.frame(app);
  EXPECT_NE(app.session()->status().message.find("water_depth"), std::string::npos) << app.session()->status().message;
  EXPECT_EQ(app.session()->status().generation, gen);
  EXPECT_EQ(app.session()->status().state, session::RunState::paused);
}

TEST(StudioApp, TheLoadersMessageGoesUnderTheRowOfTheKeyItNames) {
  Scene sc;
  sc.fluid.spacing = 0.05;
  sc.tank.size = {1.0, 0.6};
  sc.tank.water_depth = 5.0;  // deeper than the tank
  const std::string problem = session::SceneEditor(sc).problems();
  const std::string about = message_about(problem, "tank.water_depth");
  EXPECT_NE(about.find("deeper"), std::string::npos) << problem;
  EXPECT_EQ(about.find("water_depth'"), std::string::npos) << about;  // the text after the key
  EXPECT_EQ(message_about(problem, "tank.size"), "");
  EXPECT_EQ(message_about(problem, "tank.water"), "");
  EXPECT_EQ(message_about("", "tank.water_depth"), "");
}

TEST(FileBrowser, ListsFoldersFirstThenTheWantedFiles) {
  const fs::path dir = tiny_case().parent_path() / "browse";
  fs::remove_all(dir);
  fs::create_directories(dir / "b-cases");
  fs::create_directories(dir / "a-runs");
  fs::create_directories(dir / ".hidden");
  std::ofstream(dir / "z.toml") << "x";
  std::ofstream(dir / "m.h5") << "x";
  std::ofstream(dir / "notes.txt") << "x";
  std::string error;
  const auto e = list_directory(dir, {".toml", ".h5"}, error);
  EXPECT_EQ(error, "");
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[0].name, "a-runs");
  EXPECT_TRUE(e[0].directory);
  EXPECT_EQ(e[1].name, "b-cases");
  EXPECT_EQ(e[2].name, "m.h5");
  EXPECT_FALSE(e[2].directory);
  EXPECT_EQ(e[2].size, 1u);
  EXPECT_EQ(e[3].name, "z.toml");
  EXPECT_EQ(list_directory(dir, {}, error).size(), 5u);  // all files
  EXPECT_TRUE(list_directory(dir / "nope", {}, error).empty());
  EXPECT_NE(error.find("cannot read"), std::string::npos);
}

}  // namespace
}  // namespace flotsam::studio
