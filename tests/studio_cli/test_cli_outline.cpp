// outline_<body>.csv end to end (studio/cli/outline_csv.cpp,
// docs/bodies.md "Pressure along a body"): flotsam run writes it for a body
// with outline_pressure = true, one row per site per frame in order of arc
// length, and refuses a bad value of the key with exit 1 and nothing run.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

using cli_test::run_in;
using cli_test::slurp;

std::filesystem::path test_dir() { return cli_test::fresh_test_dir("flotsam_cli_outline"); }

std::string case_text(const std::string& key_value) {
  return R"([case]
name = "outline"
end_time = 0.02
output_interval = 0.01

[fluid]
spacing = 0.04

[tank]
size = [1.0, 0.8]
water_depth = 0.6

[[body]]
name = "box"
shape = { type = "box", size = [0.24, 0.24] }
position = [0.5, 0.3]
density = 1000.0
motion = "fixed"
)" + key_value + "\n";
}

TEST(CliOutline, WritesThePressureAlongTheBodyAtEveryFrame) {
  const auto dir = test_dir();
  std::ofstream(dir / "case.toml") << case_text("outline_pressure = true");
  const cli_test::CliResult r = run_in(FLOTSAM_EXE, "run case.toml -o out --no-png --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  std::istringstream in(slurp(dir / "out" / "outline_box.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "time,s,x,y,pressure");
  // Three frames (t = 0, 0.01, 0.02) of the same sites, s ascending in each
  std::vector<double> times, s;
  while (std::getline(in, line)) {
    double t = 0, sv = 0, x = 0, y = 0, p = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &t, &sv, &x, &y, &p), 5) << line;
    times.push_back(t);
    s.push_back(sv);
    EXPECT_GE(p, 0.0) << line;
  }
  ASSERT_EQ(s.size() % 3, 0u);
  const std::size_t sites = s.size() / 3;
  EXPECT_GE(sites, 15u);  // about (4 x 0.2 m) / 0.04
  for (std::size_t f = 0; f < 3; ++f)
    for (std::size_t k = 1; k < sites; ++k) {
      EXPECT_LE(s[f * sites + k - 1], s[f * sites + k]);
      EXPECT_EQ(times[f * sites + k], times[f * sites]);
    }
  EXPECT_NEAR(times.back(), 0.02, 1e-9);
}

TEST(CliOutline, NoFileWithoutTheKeyAndBadValuesAreRefused) {
  const auto dir = test_dir();
  std::ofstream(dir / "plain.toml") << case_text("");
  ASSERT_EQ(run_in(FLOTSAM_EXE, "run plain.toml -o plain --no-png --quiet", dir).code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "plain" / "outline_box.csv"));
  std::ofstream(dir / "bad.toml") << case_text("outline_pressure = \"yes\"");
  const cli_test::CliResult r = run_in(FLOTSAM_EXE, "run bad.toml -o bad --no-png --quiet", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.toml:19:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outline_pressure"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad" / "outline_box.csv"));
}

}  // namespace
