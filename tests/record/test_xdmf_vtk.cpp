// run.xdmf of a 3D run opened by a real XDMF reader: VTK's, as ParaView has
// it (vtkXdmfReader, the "XDMF Reader"), from Python
// (tests/record/xdmf_vtk_read.py). Its points are the particles, in 3D, at
// the written positions; pressure and velocity are the written ones, bit for
// bit. Skipped, saying why, only when the reader's Python module is not
// installed (Debian: python3-paraview, in scripts/setup.sh).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "record_test_dir.hpp"
#include "run_3d_fixture.hpp"

namespace fs = std::filesystem;
using record_test::frame_3d;
using record_test::test_dir;
using record_test::write_run_3d;

namespace {

struct Script {
  int code = -1;
  std::string out;
  std::map<std::string, std::vector<double>> values;  // "key [index]" -> numbers on its line
};

// /usr/bin/python3 xdmf_vtk_read.py XDMF FRAME, its output parsed
Script read_with_vtk(const fs::path& xdmf, int frame) {
  const std::string script = std::string(FLOTSAM_SOURCE_DIR) + "/tests/record/xdmf_vtk_read.py";
  const std::string cmd =
      "/usr/bin/python3 '" + script + "' '" + xdmf.string() + "' " + std::to_string(frame) + " 2>&1";
  Script s;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return s;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) s.out += buf;
  const int status = pclose(p);
  s.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  // "point 3 x y z" -> values["point 3"] = {x, y, z}; "points 5" -> values["points"] = {5}
  std::istringstream lines(s.out);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    std::vector<std::string> rest;
    while (words >> word) rest.push_back(word);
    if ((key == "point" || key == "pressure" || key == "velocity" || key == "components") && !rest.empty()) {
      key += " " + rest.front();
      rest.erase(rest.begin());
    }
    std::vector<double> numbers;
    for (const std::string& w : rest) {
      try {
        numbers.push_back(std::stod(w));
      } catch (const std::exception&) {
      }
    }
    s.values[key] = numbers;
  }
  return s;
}

// The one number of `key` (NaN when the reader did not print it)
double one(const Script& s, const std::string& key) {
  const auto it = s.values.find(key);
  return it != s.values.end() && it->second.size() == 1 ? it->second[0] : std::nan("");
}

}  // namespace

TEST(XdmfVtk, ReaderSeesTheParticlesInThreeDimensions) {
  const fs::path xdmf = fs::path(write_run_3d(test_dir(), 3)).replace_extension(".xdmf");
  Script s = read_with_vtk(xdmf, 2);
  if (s.code == 77) GTEST_SKIP() << "VTK's XDMF reader is not installed (package python3-paraview): " << s.out;
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_EQ(s.out.rfind("reader vtkXdmfReader\n", 0), 0u) << s.out;
  // Every frame, every particle (the removed one a NaN point), points of 3 coordinates
  EXPECT_EQ(one(s, "timesteps"), 3.0) << s.out;
  EXPECT_EQ(one(s, "points"), 5.0) << s.out;
  EXPECT_EQ(one(s, "point_components"), 3.0) << s.out;
  EXPECT_EQ(one(s, "nan_points"), 1.0) << s.out;
  // The z range of the written positions (frame 2: z from 3 to 7 m)
  const flotsam::Snapshot f = frame_3d(2);
  const auto [zmin, zmax] = std::minmax_element(f.z.begin(), f.z.end());
  ASSERT_EQ(s.values.count("z_range"), 1u) << s.out;
  EXPECT_EQ(s.values.at("z_range"), (std::vector<double>{*zmin, *zmax})) << s.out;
  EXPECT_GT(*zmax - *zmin, 3.0);  // points that are not in a plane
  // Particle id 4 (the 4th present in frame 2): position, pressure, velocity as written
  EXPECT_EQ(s.values["point 4"], (std::vector<double>{f.x[3], f.y[3], f.z[3]})) << s.out;
  EXPECT_EQ(one(s, "pressure 4"), f.pressure[3]) << s.out;
  EXPECT_EQ(one(s, "components velocity"), 3.0) << s.out;
  EXPECT_EQ(s.values["velocity 4"], (std::vector<double>{f.vx[3], f.vy[3], f.vz[3]})) << s.out;
  ASSERT_EQ(s.values.count("pressure 1"), 1u) << s.out;
  EXPECT_TRUE(std::isnan(one(s, "pressure 1"))) << s.out;  // removed
}
