// Power take-offs end to end (issue 20; docs/wave-energy.md):
// - cases/point-absorber.toml briefly, its float kicked into heave: it ends
//   "ok", bodies.csv gains pto_force and pto_power, summary.json's
//   bodies.float has mean_power > 0 and energy equal to the integral of
//   pto_power over the window (trapezoids of bodies.csv's rows, within 1%)
//   and to mean_power times the window's length;
// - a run with a PTO stopped and continued (--restart) gives the same
//   bodies.csv and PTO state bit for bit (the checkpoint's bodies_pto).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "record/reader.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::slurp;

cli_test::CliResult run_flotsam(const std::string& args, const fs::path& cwd) {
  return cli_test::run_in(FLOTSAM_EXE, args, cwd);
}

// The header and the rows of a CSV file, split at commas.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};
Csv read_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  Csv csv;
  std::string line;
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::istringstream cells_in(l);
    for (std::string c; std::getline(cells_in, c, ',');) cells.push_back(c);
    return cells;
  };
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

TEST(CliPto, PointAbsorberAbsorbsWhatItsPowerIntegratesTo) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_pto");
  const fs::path absorber = fs::path(FLOTSAM_SOURCE_DIR) / "cases" / "point-absorber.toml";
  // 0.3 s, the float kicked upwards at 0.3 m/s; output every 0.01 s; the window [0.15, 0.3]
  const auto r = run_flotsam("run " + cli_test::quoted(absorber) +
                                 " -o out --set case.end_time=0.3 --set case.output_interval=0.01"
                                 " --set body.float.velocity=[0.0,0.3] --set pto.0.window=[0.15,0.3]"
                                 " --threads 1 --quiet --no-png",
                             dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv bodies = read_csv(dir / "out" / "bodies.csv");
  EXPECT_EQ(bodies.header.size(), 15u);
  EXPECT_EQ(bodies.header.at(13), "pto_force");
  EXPECT_EQ(bodies.header.at(14), "pto_power");
  const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  const auto& f = summary["bodies"]["float"];
  const double mean_power = f["mean_power"].get<double>(), energy = f["energy"].get<double>();
  EXPECT_EQ(f["pto_window"], nlohmann::json::array({0.15, 0.3}));
  // The integral of pto_power over [0.15, 0.3] by trapezoids over the rows
  const std::size_t t_col = bodies.column("time"), p_col = bodies.column("pto_power"), v_col = bodies.column("vy"),
                    f_col = bodies.column("pto_force"), b_col = bodies.column("body");
  // The float's rows (the paddle's, "paddle1", have no PTO: 0, 0)
  std::vector<std::vector<std::string>> rows;
  for (const auto& row : bodies.rows) {
    if (row[b_col] == "float") rows.push_back(row);
    else EXPECT_EQ(row[p_col], "0");
  }
  ASSERT_EQ(rows.size(), 31u);  // t = 0, 0.01, ..., 0.3
  double integral = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t0 = std::stod(rows[i - 1][t_col]), t1 = std::stod(rows[i][t_col]);
    if (t0 < 0.15 - 1e-9) continue;
    integral += 0.5 * (t1 - t0) * (std::stod(rows[i - 1][p_col]) + std::stod(rows[i][p_col]));
  }
  // Each row's power is -F v with F = -c v (damping only): c v^2
  for (const auto& row : rows) {
    const double v = std::stod(row[v_col]);
    EXPECT_NEAR(std::stod(row[f_col]), -1000.0 * v, 1e-6 * (1.0 + 1000.0 * std::abs(v)));
    EXPECT_NEAR(std::stod(row[p_col]), 1000.0 * v * v, 1e-6 * (1.0 + 1000.0 * v * v));
  }
  std::printf("point absorber 0.3 s: mean_power %.5g W/m, energy %.5g J/m, trapezoids of pto_power %.5g J/m (%+.3f%%)\n",
              mean_power, energy, integral, 100 * (energy / integral - 1));
  EXPECT_GT(mean_power, 0.0);
  EXPECT_NEAR(energy, integral, 0.01 * integral);
  EXPECT_NEAR(energy, mean_power * 0.15, 1e-9 * energy);
}

TEST(CliPto, RestartContinuesThePtoBitForBit) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_pto_restart");
  std::ofstream(dir / "case.toml") << R"(
[case]
name = "tiny-absorber"
end_time = 0.2
output_interval = 0.02

[fluid]
spacing = 0.02

[tank]
size = [1.2, 0.6]
water_depth = 0.3

[[body]]
name = "buoy"
shape = { type = "cylinder", diameter = 0.12 }
position = [0.6, 0.32]
density = 500.0
motion = "free"
dofs = ["y"]

[[pto]]
body = "buoy"
dof = "y"
damping = 40.0
stiffness = 100.0
friction = 0.5
window = [0.05, 0.15]
)";
  cli_test::run_whole_and_restarted(FLOTSAM_EXE, dir, "0.1", "0.2", " --threads 2 --quiet --no-png");
  if (HasFatalFailure()) return;
  EXPECT_EQ(slurp(dir / "whole" / "bodies.csv"), slurp(dir / "part" / "bodies.csv"));
  const auto a = nlohmann::json::parse(slurp(dir / "whole" / "summary.json"))["bodies"]["buoy"];
  const auto b = nlohmann::json::parse(slurp(dir / "part" / "summary.json"))["bodies"]["buoy"];
  EXPECT_EQ(a["energy"], b["energy"]);
  EXPECT_EQ(a["mean_power"], b["mean_power"]);
  EXPECT_GT(a["energy"].get<double>(), 0.0);
  const flotsam::record::RunReader ra(dir / "whole" / "run.h5"), rb(dir / "part" / "run.h5");
  const auto ca = ra.checkpoint(), cb = rb.checkpoint();
  ASSERT_TRUE(ca && cb);
  ASSERT_EQ(ca->state.bodies.size(), 1u);
  EXPECT_EQ(ca->state.bodies[0].pto_force, cb->state.bodies[0].pto_force);
  EXPECT_EQ(ca->state.bodies[0].pto_energy, cb->state.bodies[0].pto_energy);
  EXPECT_EQ(ca->state.bodies[0].pto_window_energy, cb->state.bodies[0].pto_window_energy);
  EXPECT_NE(ca->state.bodies[0].pto_energy, 0.0);
}

}  // namespace
