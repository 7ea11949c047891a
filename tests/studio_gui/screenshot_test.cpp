// flotsam-studio CASE --frames N --screenshot OUT.png in a real window under
// Xvfb: exit 0, and the image holds the UI (panels, text) and the particles
// (exact renderer colours in the viewport). Skipped when xvfb-run is missing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "colormap.hpp"
#include "image.hpp"
#include "record/reader.hpp"
#include "renderer.hpp"
#include "scene_3d.hpp"
#include "tank_case.hpp"

namespace {

namespace fs = std::filesystem;

bool have(const char* program) {
  const std::string cmd = std::string("command -v ") + program + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(StudioScreenshot, TheWindowHoldsTheUiAndTheParticles) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run not found (Debian package xvfb): cannot open the studio's window headless";
  const fs::path c = flotsam::studio::test::tank_case("shot", 0.2, R"([[body]]
name = "float"
shape = { type = "cylinder", diameter = 0.2 }
position = [0.5, 0.32]
density = 500.0
)");
  const fs::path dir = c.parent_path();
  const fs::path png = dir / "shot.png";
  const std::string cmd = "OMP_NUM_THREADS=1 xvfb-run -a -s '-screen 0 1280x800x24' '" FLOTSAM_STUDIO_EXE "' '" +
                          c.string() + "' --frames 30 --screenshot '" + png.string() + "' --size 1024x700 2> '" +
                          (dir / "stderr.txt").string() + "'";
  ASSERT_EQ(run(cmd), 0) << cmd;
  ASSERT_TRUE(fs::exists(png));
  const flotsam::render::Image img = flotsam::render::read_png(png);
  ASSERT_EQ(img.width, 1024);
  ASSERT_EQ(img.height, 700);

  // The UI: the left panel (x < 370) has many colours (text, buttons)
  std::set<int> panel_colours;
  for (int y = 30; y < 690; y += 2)
    for (int x = 2; x < 365; x += 2) {
      const auto p = img.at(x, y);
      panel_colours.insert(p.r << 16 | p.g << 8 | p.b);
    }
  EXPECT_GT(panel_colours.size(), 20u);

  // The particles: viridis entries (the fluid, speed) and wall grey, body
  // orchid in the viewport (right of the panel, above the plots)
  std::set<int> viridis;
  for (const auto& e : flotsam::render::color_table(flotsam::render::ColorMap::viridis)) viridis.insert(e.r << 16 | e.g << 8 | e.b);
  int fluid = 0, wall = 0, body = 0;
  for (int y = 20; y < 700 - 230; ++y)
    for (int x = 372; x < 860; ++x) {  // left of the colour bar
      const auto p = img.at(x, y);
      if (viridis.count(p.r << 16 | p.g << 8 | p.b)) ++fluid;
      if (p == flotsam::render::kWallColor) ++wall;
      if (p == flotsam::render::kBodyColor) ++body;
    }
  EXPECT_GT(fluid, 2000);
  EXPECT_GT(wall, 500);
  EXPECT_GT(body, 50);
}

// --record DIR in the window, then the recording replayed with
// --export-view: the run.h5 it wrote and the PNG of the view
TEST(StudioScreenshot, RecordsARunThenReplaysItAndExportsTheView) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run not found (Debian package xvfb): cannot open the studio's window headless";
  const fs::path c = flotsam::studio::test::tank_case("rec", 0.04);
  const fs::path dir = c.parent_path();
  fs::remove_all(dir / "out");
  const std::string xvfb = "OMP_NUM_THREADS=1 xvfb-run -a -s '-screen 0 1280x800x24' '" FLOTSAM_STUDIO_EXE "' '";
  const std::string log = " 2>> '" + (dir / "stderr.txt").string() + "'";
  ASSERT_EQ(run(xvfb + c.string() + "' --frames 60 --record '" + (dir / "out").string() + "' --size 800x600" + log), 0);
  const fs::path h5 = dir / "out" / "run.h5";
  ASSERT_TRUE(fs::exists(h5));
  {
    const flotsam::record::RunReader r(h5);
    EXPECT_GE(r.frames(), 1u);
    EXPECT_EQ(r.info().case_name, "rec");
  }
  ASSERT_EQ(run(xvfb + h5.string() + "' --frames 3 --export-view --size 800x600" + log), 0);
  const fs::path png = dir / "out" / "view_00000_velocity.png";
  ASSERT_TRUE(fs::exists(png));
  const flotsam::render::Image img = flotsam::render::read_png(png);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 720);
  std::set<int> viridis;
  for (const auto& e : flotsam::render::color_table(flotsam::render::ColorMap::viridis)) viridis.insert(e.r << 16 | e.g << 8 | e.b);
  int fluid = 0;
  for (int y = 0; y < img.height; y += 2)
    for (int x = 0; x < img.width; x += 2) fluid += viridis.count(img.at(x, y).r << 16 | img.at(x, y).g << 8 | img.at(x, y).b) ? 1 : 0;
  EXPECT_GT(fluid, 1000);
}

// --steer T:KEY=VALUE steers the run in the window without a restart;
// --until T holds the last frame until the run has got there
TEST(StudioScreenshot, SteersAPaddleFromTheCommandLineAndStopsAtTheTimeAsked) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run not found (Debian package xvfb)";
  const fs::path c = flotsam::studio::test::tank_case("steer-shot", 2.0, R"([[paddle]]
x = 0.15
wave_height = 0.02
period = 0.8
ramp = 0.2
)");
  const fs::path dir = c.parent_path();
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = "OMP_NUM_THREADS=1 xvfb-run -a -s '-screen 0 1280x800x24' '" FLOTSAM_STUDIO_EXE "' '" +
                          c.string() + "' --frames 3 --until 0.4 --steer 0.1:paddle.0.period=0.5 --steer " +
                          "0.1:paddle[0].wave_height=0.03 2> '" + err.string() + "'";
  ASSERT_EQ(run(cmd), 0) << cmd;
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("steered paddle.0.period = 0.5"), std::string::npos) << text;
  EXPECT_NE(text.find("steered paddle[0].wave_height = 0.03"), std::string::npos) << text;
  // The status line at the end: the run at or past 0.4 s, its step count never reset
  const std::size_t at = text.find("frames; ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::size_t t = text.find("t = ", at);
  ASSERT_NE(t, std::string::npos) << text;
  EXPECT_GE(std::strtod(text.c_str() + t + 4, nullptr), 0.4) << text;
  const std::size_t steps = text.find("steps ", at);
  ASSERT_NE(steps, std::string::npos) << text;
  EXPECT_GT(std::strtol(text.c_str() + steps + 6, nullptr, 10), 500) << "0.4 s of steps at dt about 5e-4 s: " << text;
  // A --steer of a key that is not live is a usage error
  EXPECT_EQ(run("xvfb-run -a '" FLOTSAM_STUDIO_EXE "' '" + c.string() + "' --frames 2 --steer 0.1:tank.water_depth=0.2 2> /dev/null"), 1);
}

// A 3D case in the window: the viewport shows render/'s 3D frame (the
// tank's box: its far faces and edges in their exact colours, no wall
// particles as a 2D frame draws them); --steer and --until work on it
TEST(StudioScreenshot, A3dCaseShowsThe3dViewportAndSteers) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run not found (Debian package xvfb)";
  const fs::path c = flotsam::studio::test::basin_3d_case("shot-3d", 0.025, 1.0, R"([[body]]
name = "box"
shape = { type = "box", size = [0.15, 0.15, 0.08] }
position = [0.2, 0.15, 0.12]
density = 500.0
[[mooring]]
body = "box"
anchor = [0.05, 0.05, 0.0]
attachment = [-0.075, -0.075, -0.04]
stiffness = 100.0
)");
  const fs::path dir = c.parent_path();
  const fs::path png = dir / "shot-3d.png", err = dir / "stderr.txt";
  const std::string cmd = "OMP_NUM_THREADS=1 xvfb-run -a -s '-screen 0 1280x800x24' '" FLOTSAM_STUDIO_EXE "' '" +
                          c.string() + "' --frames 5 --until 0.004 --steer 0.002:fluid.cfl=0.15 --screenshot '" +
                          png.string() + "' --size 1024x700 2> '" + err.string() + "'";
  ASSERT_EQ(run(cmd), 0) << cmd;
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("steered fluid.cfl = 0.15"), std::string::npos) << text;
  const std::size_t t = text.find("t = ", text.find("frames; "));
  ASSERT_NE(t, std::string::npos) << text;
  EXPECT_GE(std::strtod(text.c_str() + t + 4, nullptr), 0.004) << text;

  const flotsam::render::Image img = flotsam::render::read_png(png);
  ASSERT_EQ(img.width, 1024);
  ASSERT_EQ(img.height, 700);
  // In the viewport (right of the panel, above the plots): the tank's faces
  // and edges; many colours (lit spheres, the shaded surface); hardly any
  // wall grey (a 2D frame of this tank would be framed in it)
  int tank = 0, wall = 0;
  std::set<int> colours;
  for (int y = 20; y < 700 - 230; ++y)
    for (int x = 372; x < 860; ++x) {
      const auto p = img.at(x, y);
      if (p == flotsam::render::kTankFloorColor || p == flotsam::render::kTankWallFaceColor ||
          p == flotsam::render::kTankEdgeColor)
        ++tank;
      if (p == flotsam::render::kWallColor) ++wall;
      colours.insert(p.r << 16 | p.g << 8 | p.b);
    }
  EXPECT_GT(tank, 2000) << "the tank's box";
  EXPECT_LT(wall, 50) << "no wall particles";
  EXPECT_GT(colours.size(), 100u) << "shading";
}

TEST(StudioScreenshot, AMissingCaseIsExitOne) {
  if (!have("xvfb-run")) GTEST_SKIP() << "xvfb-run not found (Debian package xvfb)";
  EXPECT_EQ(run("xvfb-run -a '" FLOTSAM_STUDIO_EXE "' /no/such/case.toml --frames 2 2> /dev/null"), 1);
}

}  // namespace
