// The water of 3D frames end to end (cases/hydrostatic-3d.toml, coarse and
// short): the free surface (the default) fills the water's picture with
// shaded colour-table entries, warm low on its front face and near zero on
// top, and `flotsam render` gives the same bytes; --view on `flotsam render`
// gives the bytes --view on `flotsam run` gave; the slice shows exact
// (unlit) table entries on its plane; bad --view input is exit 1 naming the
// key, on both commands.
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
const std::string kRun = render_3d_test::hydrostatic_run("0.02");
const std::string kRender = "render out/run.h5 --field pressure --size 480x300 --quiet";

// Where the frames' style puts world points (pixels, origin top left)
struct Projector {
  render::FrameLayout l;
  render::CameraPose pose;
  std::array<int, 2> operator()(const render::Vec3& q) const {
    const int pw = l.plot[2] - l.plot[0], ph = l.plot[3] - l.plot[1];
    const auto v = render::project_to_viewport(pose, static_cast<double>(pw) / ph, q, pw, ph);
    return {l.plot[0] + static_cast<int>(v[0]), l.plot[1] + static_cast<int>(v[1])};
  }
};
Projector projector(const fs::path& run_h5) {
  const record::RunReader run(run_h5.string());
  const render::FrameStyle st = cli::frame_style_for(run.info(), render::Field::pressure, kSize);
  const render::FrameLayout l = render::frame_layout(st);
  return {l, render::frame_pose(st, l)};
}

}  // namespace

TEST(CliView3d, FreeSurfaceFillsTheWaterAndReplaysByteForByte) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_view_3d");
  const cli_test::CliResult r = run_flotsam(kRun, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const cli_test::CliResult p = run_flotsam(kRender + " -o replay", dir);
  ASSERT_EQ(p.code, 0) << p.err;
  for (const char* f : {"frame_00000.png", "frame_00001.png"})
    EXPECT_EQ(bytes(dir / "out/frames" / f), bytes(dir / "replay" / f)) << f;

  // Inside the picture of the water's block [0, 0.3] x [0, 0.3] x [0, 0.3]
  // (a margin of 6 pixels in): the surface, mostly shaded table entries
  const Projector at = projector(dir / "out/run.h5");
  const render::Image img = render::read_png(dir / "out/frames/frame_00001.png");
  const render::ColorTable table = render::color_table(render::ColorMap::cool_warm);
  std::size_t surface = 0, coloured = 0;
  for (const render::Vec3& q : {render::Vec3{0.15, 0.0, 0.15}, {0.0, 0.15, 0.15}, {0.15, 0.15, 0.3}}) {
    // Points on the three faces we see, a 5 x 5 pattern over each
    for (int a = -2; a <= 2; ++a)
      for (int b = -2; b <= 2; ++b) {
        render::Vec3 x = q;
        const int u = q[0] == 0.0 ? 1 : 0, w = q[2] == 0.3 ? 1 : 2;
        x[static_cast<std::size_t>(u)] += 0.05 * a, x[static_cast<std::size_t>(w)] += 0.05 * b;
        const auto px = at(x);
        const render::Rgb c = img.at(px[0], px[1]);
        if (c != render::kBackground && c != render::kTankFloorColor && c != render::kTankWallFaceColor) ++surface;
        if (shaded_entry(table, c)) ++coloured;
      }
  }
  EXPECT_EQ(surface, 75u) << "the water's faces are covered by the surface";
  EXPECT_GT(coloured, 60u) << "mostly shaded entries of the pressure map (the rest: the highlight)";
  // Warm low on the front face, near zero (grey-white) on top
  const render::Rgb low = img.at(at({0.15, 0.0, 0.05})[0], at({0.15, 0.0, 0.05})[1]);
  const render::Rgb top = img.at(at({0.15, 0.15, 0.3})[0], at({0.15, 0.15, 0.3})[1]);
  EXPECT_GT(low.r - low.b, 35) << int(low.r) << "," << int(low.g) << "," << int(low.b);
  EXPECT_LT(std::abs(top.r - top.b), 40) << int(top.r) << "," << int(top.g) << "," << int(top.b);
}

TEST(CliView3d, SliceOnRunAndOnRenderGiveTheSameBytes) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_view_3d");
  // Live with the slice, and a run without it rendered with --view
  ASSERT_EQ(run_flotsam(kRun + " --view slice.normal=y --view surface_color=plain", dir).code, 0);
  fs::create_directories(dir / "plain");
  const cli_test::CliResult r = run_flotsam(kRun, dir / "plain");
  ASSERT_EQ(r.code, 0) << r.err;
  const cli_test::CliResult p =
      run_flotsam(kRender + " -o ../viewed --view slice.normal=y --view surface_color=plain", dir / "plain");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(bytes(dir / "out/frames/frame_00001.png"), bytes(dir / "viewed/frame_00001.png"));
  EXPECT_NE(bytes(dir / "out/frames/frame_00001.png"), bytes(dir / "plain/out/frames/frame_00001.png"));

  // On the plane y = 0.15: exact table entries (unlit, as 2D frames), warm
  // at the bottom, near zero at the top; plain water blue on the surface's
  // far side beside it
  const Projector at = projector(dir / "out/run.h5");
  const render::Image img = render::read_png(dir / "out/frames/frame_00001.png");
  const render::ColorTable table = render::color_table(render::ColorMap::cool_warm);
  const auto entry = [&](render::Rgb c) { return std::find(table.begin(), table.end(), c) != table.end(); };
  for (double z = 0.03; z < 0.28; z += 0.05)
    for (double x = 0.03; x < 0.28; x += 0.05) {
      const auto px = at({x, 0.15, z});
      EXPECT_TRUE(entry(img.at(px[0], px[1]))) << x << "," << z;
    }
  const render::Rgb low = img.at(at({0.15, 0.15, 0.03})[0], at({0.15, 0.15, 0.03})[1]);
  const render::Rgb high = img.at(at({0.15, 0.15, 0.27})[0], at({0.15, 0.15, 0.27})[1]);
  EXPECT_GT(low.r - low.b, 100);
  EXPECT_LT(std::abs(high.r - high.b), 40);
  // The left face of the water behind the plane (x = 0, y = 0.22) is lit plain blue
  const render::Rgb side = img.at(at({0.0, 0.22, 0.15})[0], at({0.0, 0.22, 0.15})[1]);
  EXPECT_GT(side.b, side.r + 40) << int(side.r) << "," << int(side.g) << "," << int(side.b);
}

TEST(CliView3d, BadViewInputIsExitOneNamingTheKey) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_view_3d");
  const cli_test::CliResult at = run_flotsam(kRun + " --view slice.normal=y --view slice.at=0.5", dir);
  EXPECT_EQ(at.code, 1);
  EXPECT_NE(at.err.find("key 'view.slice.at': the slice at 0.5 m is not inside the tank: 0 < at < 0.3 m along y"),
            std::string::npos)
      << at.err;
  ASSERT_EQ(run_flotsam(kRun, dir).code, 0);
  const struct {
    std::string view, message;
  } cases[] = {
      {"fov_deg=500", "--view fov_deg=500: key 'view.fov_deg': expected a value in (0, 170), got 500"},
      {"fov=20", "unknown key 'view.fov'"},
      {"water=foam", "key 'view.water': expected one of \"surface\", \"particles\", \"none\", got \"foam\""},
      {"slice.at=0.1", "'at' does not apply when view.slice.normal = \"none\""},
      {"nokv", "--view: expected KEY=VALUE of [view], got 'nokv'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.view);
    const cli_test::CliResult e = run_flotsam(kRender + " -o bad --view " + c.view, dir);
    EXPECT_EQ(e.code, 1);
    EXPECT_NE(e.err.find(c.message), std::string::npos) << e.err;
    EXPECT_FALSE(fs::exists(dir / "bad/frame_00000.png"));
  }
  // A 2D run has no [view]
  const cli_test::CliResult d = run_flotsam(std::string("run ") + FLOTSAM_SOURCE_DIR +
                                                "/cases/dam-break.toml -o out2d --set case.end_time=0.001"
                                                " --no-png --quiet --threads 1 --view fov_deg=20",
                                            dir);
  EXPECT_EQ(d.code, 1);
  EXPECT_NE(d.err.find("[view] is for 3D cases"), std::string::npos) << d.err;
}
