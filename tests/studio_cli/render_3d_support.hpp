// Helpers of the 3D frame tests (test_cli_render_3d.cpp, test_cli_view_3d.cpp):
// running flotsam, a file's bytes, and whether a pixel is a colour-table entry shaded by a
// diffuse factor in [ambient, 1] (the spheres' and the surface's light).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_support.hpp"
#include "colormap.hpp"
#include "scene_3d.hpp"

namespace render_3d_test {

// The frames' size, and `flotsam run` of cases/hydrostatic-3d.toml, coarse
// (dx 0.03 m) and short (to end_time, a frame every 0.02 s), pressure, into out/
inline constexpr std::array<int, 2> kSize{480, 300};
inline std::string hydrostatic_run(const std::string& end_time) {
  return std::string("run ") + FLOTSAM_SOURCE_DIR + "/cases/hydrostatic-3d.toml -o out --set case.end_time=" + end_time +
         " --set case.output_interval=0.02 --set fluid.spacing=0.03 --field pressure --size 480x300 --quiet --threads 1";
}

// `flotsam ARGS` in `cwd` (FLOTSAM_EXE: the binary, from CMake)
inline cli_test::CliResult run_flotsam(const std::string& args, const std::filesystem::path& cwd) {
  return cli_test::run_in(FLOTSAM_EXE, args, cwd);
}

inline std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Within 2.5 per channel of k c for an entry c and k in [ambient, 1]
inline bool shaded_entry(const flotsam::render::ColorTable& table, flotsam::render::Rgb px) {
  for (const flotsam::render::Rgb& c : table) {
    const double cc = 1.0 * c.r * c.r + 1.0 * c.g * c.g + 1.0 * c.b * c.b;
    if (cc <= 0.0) continue;
    const double k = (1.0 * px.r * c.r + 1.0 * px.g * c.g + 1.0 * px.b * c.b) / cc;
    if (k < flotsam::render::kAmbient - 0.01 || k > 1.01) continue;
    if (std::max({std::abs(px.r - k * c.r), std::abs(px.g - k * c.g), std::abs(px.b - k * c.b)}) < 2.5) return true;
  }
  return false;
}

}  // namespace render_3d_test
