// `flotsam rao`: the RAO and capture width read from a sweep folder whose
// body records are known sinusoids (so the answer is exact), its errors, and
// `flotsam sweep --rao` on a tiny flume end to end.
#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

using Result = cli_test::CliResult;

fs::path test_dir() { return cli_test::fresh_test_dir("flotsam_cli_rao"); }

Result flotsam(const std::string& args, const fs::path& cwd) { return cli_test::run_in(FLOTSAM_EXE, args, cwd); }

// A small flume: a piston paddle, a floating box free in heave
const char* kFlume = R"([case]
name = "tiny-flume"
end_time = 3.0
output_interval = 0.05

[fluid]
spacing = 0.04

[tank]
size = [2.4, 0.6]
water_depth = 0.4

[[paddle]]
type = "piston"
x = 0.1
wave_height = 0.04
period = 1.0
ramp = 0.5

[[body]]
name = "float"
shape = { type = "box", size = [0.32, 0.16] }
position = [1.2, 0.4]
density = 500.0
motion = "free"
dofs = ["y"]
)";


// A sweep folder by hand: two runs over paddle.0.period, the float heaving at
// amplitude `amp[i]` with a mean power `power[i]` in its summary
fs::path fake_sweep(const fs::path& dir, const std::vector<double>& periods, const std::vector<double>& amp,
                    const std::vector<double>& power) {
  const fs::path sw = dir / "sw";
  fs::create_directories(sw);
  nlohmann::json plan;
  plan["case"] = "tiny-flume.toml";
  plan["case_text"] = kFlume;
  plan["fixed"] = std::vector<std::string>{"paddle.0.wave_height=0.05"};
  plan["axes"] = {{{"key", "paddle.0.period"}, {"values", {"x"}}}};
  std::ofstream(sw / "sweep.json") << plan.dump();
  std::ofstream table(sw / "sweep.csv");
  table << "run,paddle.0.period,status,exit_code,steps,sim_time,wall_s\n";
  for (std::size_t i = 0; i < periods.size(); ++i) {
    const std::string run = "run_00" + std::to_string(i);
    table << run << ',' << periods[i] << ",ok,0,1,10,1\n";
    fs::create_directories(sw / run);
    std::ofstream csv(sw / run / "bodies.csv");
    csv << "time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy\n";
    const double w = 2.0 * M_PI / periods[i];
    for (int k = 0; k <= 1000; ++k) {
      const double t = 0.01 * k;
      const double y = 0.4 + amp[i] * std::sin(w * t) + 0.1 * amp[i] * std::cos(2.0 * w * t);
      csv << t << ",float,1.2," << y << ",0,0,0,0,0,0,0,0,0\n";
    }
    nlohmann::json summary;
    summary["status"] = "ok";
    summary["bodies"]["float"]["mean_power"] = power[i];
    std::ofstream(sw / run / "summary.json") << summary.dump();
  }
  table << "run_009,2.0,diverged,2,1,1,1\n";  // left out: not ok
  return sw;
}

}  // namespace

TEST(CliRao, AmplitudeOverHalfTheWaveHeight) {
  const fs::path dir = test_dir();
  const fs::path sw = fake_sweep(dir, {1.0, 1.25}, {0.02, 0.04}, {1.5, 3.0});
  const Result r = flotsam("rao sw --body float --dof y", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("run_009 left out"), std::string::npos) << r.err;
  const auto rows = cli_test::read_csv_rows(sw / "rao.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"run", "period", "wave_height", "amplitude", "rao", "phase_deg",
                                               "window_from", "window_to", "mean_power", "energy_flux",
                                               "capture_width_ratio"}));
  // H = 0.05 (the fixed key): RAO = amplitude / 0.025
  EXPECT_NEAR(std::stod(rows[1][4]), 0.02 / 0.025, 1e-4);
  EXPECT_NEAR(std::stod(rows[2][4]), 0.04 / 0.025, 1e-4);
  // The window: whole periods of the second half (t 5 to 10 s)
  EXPECT_NEAR(std::stod(rows[1][7]), 10.0, 1e-9);
  EXPECT_NEAR(std::stod(rows[1][6]), 5.0, 1e-9);
  EXPECT_NEAR(std::stod(rows[2][6]), 10.0 - 4 * 1.25, 1e-9);
  // sin = cos shifted by -90 deg
  EXPECT_NEAR(std::stod(rows[1][5]), -90.0, 0.01);
  // Capture width ratio = P / J, J from the wave's own energy flux
  const double J = std::stod(rows[1][9]);
  EXPECT_GT(J, 0.0);
  EXPECT_NEAR(std::stod(rows[1][10]), 1.5 / J, 1e-9 * (1.5 / J) + 1e-12);
  EXPECT_TRUE(fs::exists(sw / "rao.png"));
  EXPECT_TRUE(fs::exists(sw / "capture_width.png"));
}

TEST(CliRao, BadBodyColumnAndFolder) {
  const fs::path dir = test_dir();
  fake_sweep(dir, {1.0}, {0.02}, {1.0});
  Result r = flotsam("rao sw --body buoy --no-plot", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no body 'buoy' (it has float)"), std::string::npos) << r.err;
  r = flotsam("rao sw --body float --dof z --no-plot", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no column 'z'"), std::string::npos) << r.err;
  r = flotsam("rao sw --body float --dof heave", dir);
  EXPECT_EQ(r.code, 1);
  fs::create_directories(dir / "empty");
  r = flotsam("rao empty --body float", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no sweep.json"), std::string::npos) << r.err;
}

TEST(CliRao, SweepWithRaoOnATinyFlume) {
  const fs::path dir = test_dir();
  std::ofstream(dir / "flume.toml") << kFlume;
  // A body the case lacks is refused before any run
  Result r = flotsam("sweep flume.toml -o sw --set paddle.0.period=0.8,1.0 --rao buoy", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no body 'buoy'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sw" / "sweep.csv"));
  r = flotsam("sweep flume.toml -o sw --set paddle.0.period=0.8,1.0 --jobs 2 --rao float:y", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = cli_test::read_csv_rows(dir / "sw" / "rao.csv");
  ASSERT_EQ(rows.size(), 3u) << r.err;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    // The float heaves in the waves: a response of the order of the wave, not zero, not wild
    const double rao = std::stod(rows[i][4]);
    EXPECT_GT(rao, 0.05) << i;
    EXPECT_LT(rao, 3.0) << i;
  }
  EXPECT_EQ(rows[1][1], "0.8");
  EXPECT_TRUE(fs::exists(dir / "sw" / "rao.png"));
}
