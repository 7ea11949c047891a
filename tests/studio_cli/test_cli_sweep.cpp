// `flotsam sweep` end to end: every combination run, one table, bad input
// refused before any run starts, and a run that fails reported as such.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Result = cli_test::CliResult;

fs::path test_dir() { return cli_test::fresh_test_dir("flotsam_cli_sweep"); }

Result flotsam(const std::string& args, const fs::path& cwd) { return cli_test::run_in(FLOTSAM_EXE, args, cwd); }

// A small hydrostatic tank, a few steps
const char* kTinyCase = R"([case]
name = "tiny-tank"
end_time = 0.004
output_interval = 0.002

[fluid]
spacing = 0.02

[tank]
size = [0.2, 0.2]
water_depth = 0.1
)";

fs::path write_case(const fs::path& dir) {
  std::ofstream(dir / "tiny.toml", std::ios::binary) << kTinyCase;
  return dir / "tiny.toml";
}


}  // namespace

TEST(CliSweep, RunsEveryCombinationIntoOneTable) {
  const fs::path dir = test_dir();
  write_case(dir);
  const Result r = flotsam(
      "sweep tiny.toml -o sw --set tank.water_depth=0.08:0.12:3 --set case.end_time=0.002,0.004 "
      "--set case.output_interval=0.002 --jobs 2 --collect particles.fluid --collect bodies.none",
      dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = cli_test::read_csv_rows(dir / "sw" / "sweep.csv");
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "tank.water_depth", "case.end_time", "status", "exit_code",
                                               "steps", "sim_time", "wall_s", "particles.fluid", "bodies.none"}));
  int previous_fluid = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), rows[0].size()) << i;
    EXPECT_EQ(rows[i][3], "ok") << i;
    EXPECT_EQ(rows[i][4], "0") << i;
    EXPECT_DOUBLE_EQ(std::stod(rows[i][6]), std::stod(rows[i][2])) << "sim_time is the run's end_time";
    EXPECT_TRUE(rows[i][9].empty()) << "an absent path is an empty cell";
    // Deeper water, more fluid particles (depth is the slow axis)
    const int fluid = std::stoi(rows[i][8]);
    if (i % 2 == 1) {
      EXPECT_GT(fluid, previous_fluid) << i;
      previous_fluid = fluid;
    }
    EXPECT_TRUE(fs::exists(dir / "sw" / rows[i][0] / "summary.json"));
    EXPECT_TRUE(fs::exists(dir / "sw" / rows[i][0] / "log.txt"));
    EXPECT_FALSE(fs::exists(dir / "sw" / rows[i][0] / "frames" / "frame_00000.png")) << "no PNG by default";
  }
  EXPECT_EQ(rows[1][1], "0.08");
  EXPECT_EQ(rows[6][1], "0.12");
  EXPECT_EQ(rows[2][2], "0.004");
}

TEST(CliSweep, BadKeyIsRefusedBeforeAnyRun) {
  const fs::path dir = test_dir();
  write_case(dir);
  const Result r = flotsam("sweep tiny.toml -o sw --set tank.water_dept=0.08:0.12:3", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("water_dept"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no run started"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sw" / "sweep.csv"));
}

TEST(CliSweep, BadValueInOneCombinationIsRefused) {
  const fs::path dir = test_dir();
  write_case(dir);
  // A negative depth is out of range in the third run only
  const Result r = flotsam("sweep tiny.toml -o sw --set tank.water_depth=0.1,0.05,-0.1", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("run_002"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("water_depth"), std::string::npos) << r.err;
}

TEST(CliSweep, BadSpecAndNothingSwept) {
  const fs::path dir = test_dir();
  write_case(dir);
  Result r = flotsam("sweep tiny.toml -o sw --set tank.water_depth=0.1:0.2", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("a:b:n"), std::string::npos) << r.err;
  r = flotsam("sweep tiny.toml -o sw --set tank.water_depth=0.1", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("nothing is swept"), std::string::npos) << r.err;
}

TEST(CliSweep, RunThatDoesNotEndOkIsReported) {
  const fs::path dir = test_dir();
  write_case(dir);
  // A sound speed far below sqrt(2 g H) diverges at once (as in CliRun's test): the
  // second run exits 2, the sweep goes on with the others and exits 2
  const Result r =
      flotsam("sweep tiny.toml -o sw --set case.end_time=0.5 --set fluid.sound_speed=20,0.3,20 --jobs 1", dir);
  EXPECT_EQ(r.code, 2) << r.err;
  const auto rows = cli_test::read_csv_rows(dir / "sw" / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u) << r.err;
  EXPECT_EQ(rows[1][2], "ok");
  EXPECT_EQ(rows[2][2], "diverged");
  EXPECT_EQ(rows[2][3], "2");
  EXPECT_EQ(rows[3][2], "ok") << "the sweep goes on after a run that diverged";
  EXPECT_NE(r.err.find("run_001 ended with exit code 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 not ok"), std::string::npos) << r.err;
}
