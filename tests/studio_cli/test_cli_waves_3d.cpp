// flotsam run of a small 3D flume with a wave gauge, a pressure probe, a
// damping zone and a beach: the run ends ok and writes gauges.csv and
// probes.csv with the 3D columns (the probe moved off the floor, with a
// warning), and run.h5 records the gauge at (x, y) and the probe at (x, y, z)
// with the numbers of the CSV files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "record/reader.hpp"

namespace fs = std::filesystem;

namespace {

// 1.0 x 0.24 x 0.5 m (z up), water 0.25 m deep, dx 0.04: about 700 water
// particles, 3 frames (t = 0, 0.01, 0.02).
const char* kFlume3d = R"([case]
name = "flume-3d"
end_time = 0.02
output_interval = 0.01

[fluid]
spacing = 0.04

[tank]
size = [1.0, 0.24, 0.5]
water_depth = 0.25

[[damping_zone]]
x = [0.6, 0.9]
strength = 5.0

[beach]
toe_x = 0.5
slope = 0.3

[[gauge]]
name = "g1"
x = 0.3
y = 0.12

[[probe]]
name = "p1"
position = [0.3, 0.12, 0.1]
)";

std::vector<std::string> lines_of(const fs::path& file) {
  std::istringstream in(cli_test::slurp(file));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double last_number(const std::string& row) { return std::stod(row.substr(row.rfind(',') + 1)); }

}  // namespace

TEST(CliWaves3d, GaugeProbeDampingZoneAndBeachRunOkWithTheThreeDimensionalColumns) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_waves_3d");
  std::ofstream(dir / "flume.toml") << kFlume3d;
  const cli_test::CliResult r = cli_test::run_in(FLOTSAM_EXE, "run flume.toml -o out --quiet --threads 1", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(cli_test::slurp(dir / "out" / "summary.json").find("\"status\": \"ok\""), std::string::npos)
      << cli_test::slurp(dir / "out" / "summary.json");

  // gauges.csv: time,gauge,x,y,elevation; the elevation above frame 0's reading.
  const std::vector<std::string> gauges = lines_of(dir / "out" / "gauges.csv");
  ASSERT_EQ(gauges.size(), 4u);
  EXPECT_EQ(gauges[0], "time,gauge,x,y,elevation");
  EXPECT_EQ(gauges[1], "0,g1,0.3,0.12,0");
  for (std::size_t k = 2; k < 4; ++k) {
    EXPECT_EQ(gauges[k].find(",g1,0.3,0.12,"), gauges[k].find(',')) << gauges[k];
    EXPECT_LT(std::abs(last_number(gauges[k])), 0.04) << gauges[k];  // still water: under a spacing
  }

  // probes.csv: time,probe,x,y,z,pressure, at the probe moved up a kernel
  // support (2 x 1.4 x 0.04 = 0.112 m: still water's h = 1.4 dx,
  // scene_numerics.hpp) off the floor; about rho g (0.25 - 0.112) = 1.35 kPa
  // (the start's pressure wave swings it).
  EXPECT_NE(r.err.find("probe 'p1': moved from [0.3, 0.12, 0.1] to [0.3, 0.12, 0.112]"), std::string::npos)
      << r.err;
  const std::vector<std::string> probes = lines_of(dir / "out" / "probes.csv");
  ASSERT_EQ(probes.size(), 4u);
  EXPECT_EQ(probes[0], "time,probe,x,y,z,pressure");
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_EQ(probes[k].find(",p1,0.3,0.12,0.112,"), probes[k].find(',')) << probes[k];
    EXPECT_GT(last_number(probes[k]), 700.0) << probes[k];
    EXPECT_LT(last_number(probes[k]), 2100.0) << probes[k];
  }
  EXPECT_NEAR(last_number(probes[1]), 1000 * 9.81 * (0.25 - 0.112), 0.1 * 1354);  // t = 0: hydrostatic

  // run.h5: the sites in 3D and the series of the CSV files.
  const flotsam::record::RunReader run(dir / "out" / "run.h5");
  ASSERT_EQ(run.info().dimension, 3);
  ASSERT_EQ(run.info().gauges.size(), 1u);
  EXPECT_EQ(run.info().gauges[0].x, 0.3);
  EXPECT_EQ(run.info().gauges[0].y, 0.12);
  ASSERT_EQ(run.info().probes.size(), 1u);
  EXPECT_EQ(run.info().probes[0].x, 0.3);
  EXPECT_EQ(run.info().probes[0].y, 0.12);
  EXPECT_NEAR(run.info().probes[0].z, 0.112, 1e-12);
  const std::vector<double> elevation = run.gauge_series(0), pressure = run.probe_series(0);
  ASSERT_EQ(elevation.size(), 3u);
  ASSERT_EQ(pressure.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(elevation[k], last_number(gauges[k + 1]), 1e-8);
    EXPECT_NEAR(pressure[k], last_number(probes[k + 1]), 1e-6 * pressure[k]);
  }
}
