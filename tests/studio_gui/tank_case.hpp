// The small case the studio's tests open: still water 0.3 m deep in a
// 1.0 x 0.6 m tank at dx = 0.05 (a few hundred particles), written to a
// fresh folder under the temporary directory, with `bodies` (TOML) after it.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace flotsam::studio::test {

inline std::filesystem::path tank_case(const std::string& name, double end_time, const std::string& bodies = "") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("flotsam-studio-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / (name + ".toml");
  std::ofstream(p) << "[case]\nname = \"" << name << "\"\nend_time = " << end_time << R"(
output_interval = 0.01
[fluid]
spacing = 0.05
[tank]
size = [1.0, 0.6]
water_depth = 0.3
)" << bodies;
  return p;
}

// The small 3D basin the studio's 3D tests open: 0.4 x 0.3 x 0.25 m (x, y,
// z up), still water 0.12 m deep, spacing `dx`, with `objects` (TOML) after it
inline std::filesystem::path basin_3d_case(const std::string& name, double dx, double end_time,
                                           const std::string& objects = "") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("flotsam-studio-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / (name + ".toml");
  std::ofstream(p) << "[case]\nname = \"" << name << "\"\nend_time = " << end_time << "\noutput_interval = 0.002\n"
                   << "[fluid]\nspacing = " << dx << R"(
gravity = [0.0, 0.0, -9.81]
[tank]
size = [0.4, 0.3, 0.25]
water_depth = 0.12
)" << objects;
  return p;
}

}  // namespace flotsam::studio::test
