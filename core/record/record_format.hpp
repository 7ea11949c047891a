// The layout of run.h5 (docs/record-format.md): names shared by the recorder,
// the reader and the XDMF sidecar.
#pragma once

#include <array>
#include <span>
#include <string_view>

namespace flotsam::record {

inline constexpr std::string_view kFormatName = "flotsam-run";
inline constexpr int kFormatVersion = 1;

// A per-frame particle field: float32 [frames, particles] (components 1) or
// [frames, particles, 3] (components 3: x, y, z), rows by particle id
struct FrameField {
  std::string_view name;
  int components = 1;
};

// The fields of a 2D run (the layout before 3D existed) ...
inline constexpr std::array<FrameField, 6> kFrameFields2d = {{
    {"x", 1}, {"y", 1}, {"vx", 1}, {"vy", 1}, {"pressure", 1}, {"density", 1}}};
// ... and of a 3D run (root attribute dimension = 3): vectors of 3 components
inline constexpr std::array<FrameField, 4> kFrameFields3d = {{
    {"position", 3}, {"velocity", 3}, {"pressure", 1}, {"density", 1}}};

// The frame fields of a run of `dimension` 2 or 3
inline std::span<const FrameField> frame_fields(int dimension) {
  if (dimension == 3) return kFrameFields3d;
  return kFrameFields2d;
}

// Per-body time series: float64 [frames], one dataset per column
inline constexpr std::array<std::string_view, 11> kBodyColumns = {
    "x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "torque", "mooring_fx", "mooring_fy"};

}  // namespace flotsam::record
