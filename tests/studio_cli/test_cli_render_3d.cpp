// PNG frames of a 3D run (cases/hydrostatic-3d.toml, coarse and short):
// `flotsam run` writes them, `flotsam render RUN.h5` writes the same bytes;
// a frame shows the water where the tank is (shaded colour-map entries, warm
// below the surface) and background outside the tank's picture, as particles
// (--view water=particles) or as its free surface (the default); a [view]
// given with --set or --view changes the picture and replays the same; the
// slice shows exact colour-table entries on its plane; a bad [view] or
// --view is exit 1 naming the key.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "camera.hpp"
#include "cli_support.hpp"
#include "render_3d_support.hpp"
#include "colormap.hpp"
#include "image.hpp"
#include "record/reader.hpp"
#include "render_setup.hpp"
#include "renderer.hpp"
#include "scene_3d.hpp"

namespace fs = std::filesystem;
using namespace flotsam;

namespace {

using render_3d_test::bytes;
using render_3d_test::run_flotsam;
using render_3d_test::shaded_entry;

using render_3d_test::kSize;
const std::string kRun = render_3d_test::hydrostatic_run("0.04");

std::string png(std::size_t k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05zu.png", k);
  return buf;
}

// Every live frame equals its replay, byte for byte
void expect_replay_equal(const fs::path& dir, std::size_t frames) {
  for (std::size_t k = 0; k < frames; ++k) {
    SCOPED_TRACE(png(k));
    ASSERT_TRUE(fs::exists(dir / "out/frames" / png(k)));
    ASSERT_TRUE(fs::exists(dir / "replay" / png(k)));
    EXPECT_EQ(bytes(dir / "out/frames" / png(k)), bytes(dir / "replay" / png(k)));
  }
}

}  // namespace

TEST(CliRender3d, LiveFramesShowTheWaterAndReplayByteForByte) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_render_3d");
  const cli_test::CliResult r = run_flotsam(kRun + " --view water=particles", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const cli_test::CliResult p = run_flotsam("render out/run.h5 --field pressure --size 480x300 -o replay", dir);
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_NE(p.err.find("3 frames of pressure"), std::string::npos) << p.err;
  expect_replay_equal(dir, 3);

  // What frame 2 shows, where the style the frames were drawn with puts it
  const record::RunReader run((dir / "out/run.h5").string());
  const render::FrameStyle st = cli::frame_style_for(run.info(), render::Field::pressure, kSize);
  ASSERT_EQ(st.dimension, 3);
  EXPECT_EQ(st.tank_max, (render::Vec3{0.3, 0.3, 0.5}));  // the case's tank.size
  const render::FrameLayout l = render::frame_layout(st);
  const render::CameraPose pose = render::frame_pose(st, l);
  const int pw = l.plot[2] - l.plot[0], ph = l.plot[3] - l.plot[1];
  const auto pixel = [&](const render::Vec3& q) {
    const auto v = render::project_to_viewport(pose, static_cast<double>(pw) / ph, q, pw, ph);
    return std::array<int, 2>{l.plot[0] + static_cast<int>(v[0]), l.plot[1] + static_cast<int>(v[1])};
  };
  const render::Image img = render::read_png(dir / "out/frames" / png(2));
  ASSERT_EQ(img.width, kSize[0]);
  ASSERT_EQ(img.height, kSize[1]);
  const render::ColorTable table = render::color_table(render::ColorMap::cool_warm);
  const auto top = pixel({0.15, 0.15, 0.28}), front = pixel({0.15, 0.0, 0.12});
  const render::Rgb t = img.at(top[0], top[1]), f = img.at(front[0], front[1]);
  EXPECT_TRUE(shaded_entry(table, t)) << int(t.r) << "," << int(t.g) << "," << int(t.b);
  EXPECT_TRUE(shaded_entry(table, f)) << int(f.r) << "," << int(f.g) << "," << int(f.b);
  // Below the surface the pressure is warm (about +1800 Pa of +-2600: red above
  // blue even where the shading is darkest), at the surface near 0 (grey)
  EXPECT_GT(f.r - f.b, 35) << "below the surface the pressure is warm";
  EXPECT_GT(f.r - f.b, t.r - t.b + 20) << "warmer below the surface than at it";
  // Background outside the corners' picture, water-coloured pixels inside it
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;
  for (int k = 0; k < 8; ++k) {
    const auto c = pixel({(k & 1) ? 0.3 : 0.0, (k & 2) ? 0.3 : 0.0, (k & 4) ? 0.5 : 0.0});
    x0 = std::min(x0, c[0]), y0 = std::min(y0, c[1]), x1 = std::max(x1, c[0]), y1 = std::max(y1, c[1]);
  }
  std::size_t outside = 0, water = 0;
  for (int y = l.plot[1]; y < l.plot[3]; y += 3)
    for (int x = l.plot[0]; x < l.plot[2]; x += 3) {
      if (x < x0 - 10 || x > x1 + 10 || y < y0 - 10 || y > y1 + 10) {
        ++outside;
        EXPECT_EQ(img.at(x, y), render::kBackground) << x << "," << y;
      } else if (shaded_entry(table, img.at(x, y))) {
        ++water;
      }
    }
  EXPECT_GT(outside, 500u);
  EXPECT_GT(water, 800u);
}

TEST(CliRender3d, ViewFromTheCaseAndItsErrors) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_render_3d");
  const cli_test::CliResult r =
      run_flotsam(kRun + " --set view.projection=orthographic --set \"view.position=[0.15, -1.0, 0.2]\""
                         " --view water=particles", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const cli_test::CliResult p = run_flotsam("render out/run.h5 --field pressure --size 480x300 -o replay", dir);
  ASSERT_EQ(p.code, 0) << p.err;
  expect_replay_equal(dir, 3);
  // Straight from the front: the plot's middle is the water's front face, warm
  const render::Image img = render::read_png(dir / "out/frames" / png(0));
  const record::RunReader run((dir / "out/run.h5").string());
  const render::FrameLayout l = render::frame_layout(cli::frame_style_for(run.info(), render::Field::pressure, kSize));
  const render::Rgb mid = img.at((l.plot[0] + l.plot[2]) / 2, (l.plot[1] + l.plot[3]) / 2 + 10);
  EXPECT_TRUE(shaded_entry(render::color_table(render::ColorMap::cool_warm), mid))
      << int(mid.r) << "," << int(mid.g) << "," << int(mid.b);
  EXPECT_GT(mid.r - mid.b, 30);

  const fs::path bad = cli_test::fresh_test_dir("flotsam_cli_render_3d_bad");
  const cli_test::CliResult e = run_flotsam(kRun + " --set \"view.up=[0, 0, 0]\"", bad);
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.err.find("key 'view.up': up must not be [0, 0, 0]"), std::string::npos) << e.err;
  const cli_test::CliResult s = run_flotsam(kRun + " --smooth", bad);
  EXPECT_EQ(s.code, 1);
  EXPECT_NE(s.err.find("--smooth and --vectors draw 2D runs only"), std::string::npos) << s.err;
}
