// flotsam info and flotsam render on a 3D run.h5 (hand-made: 3D scenes do not
// compile yet): info says 3D and prints the three ranges of the domain;
// render draws it (its case has no tank: the camera frames the particles'
// box at t = 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"
#include "record/run_3d_fixture.hpp"

namespace fs = std::filesystem;

namespace {

fs::path test_dir() { return cli_test::fresh_test_dir("flotsam_cli_record_3d"); }

cli_test::CliResult run_flotsam(const std::string& args, const fs::path& cwd) {
  return cli_test::run_in(FLOTSAM_EXE, args, cwd);
}

}  // namespace

TEST(CliRecord3d, InfoPrintsTheDimensionAndTheThreeDimensionalDomain) {
  const fs::path dir = test_dir();
  record_test::write_run_3d(dir, 3);
  const cli_test::CliResult info = run_flotsam("info run.h5", dir);
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_NE(info.out.find("case:      unit-3d"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("frames:    3, t = 0 .. 0.2 s"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("domain:    [-0.1, 1.1] x [-0.2, 1.2] x [-0.3, 1.3] m (3D, z up)\n"), std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("4 in the last frame"), std::string::npos) << info.out;
}

TEST(CliRecord3d, RenderDrawsAHandMadeThreeDimensionalRun) {
  const fs::path dir = test_dir();
  record_test::write_run_3d(dir, 2);
  const cli_test::CliResult r = run_flotsam("render run.h5 -o frames --size 320x200", dir);
  EXPECT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_TRUE(fs::exists(dir / "frames/frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames/frame_00001.png"));
  EXPECT_FALSE(fs::exists(dir / "frames/frame_00002.png"));
}
