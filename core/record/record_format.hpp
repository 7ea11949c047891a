// The layout of run.h5 (docs/record-format.md): names shared by the recorder,
// the reader and the XDMF sidecar.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "sim/snapshot.hpp"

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
// The same in a 3D run (the columns of its bodies.csv, design.md "3D"; whole-body loads)
inline constexpr std::array<std::string_view, 25> kBodyColumns3d = {
    "x",  "y",  "z",  "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "vx", "vy", "vz",
    "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty", "tz", "mooring_fx", "mooring_fy", "mooring_fz"};

// The BodyFrame member of each column, in the order of kBodyColumns / kBodyColumns3d
inline constexpr std::array<double BodyFrame::*, kBodyColumns.size()> kBodyMembers = {
    &BodyFrame::x,  &BodyFrame::y,     &BodyFrame::angle, &BodyFrame::vx,
    &BodyFrame::vy, &BodyFrame::omega, &BodyFrame::fx,    &BodyFrame::fy,
    &BodyFrame::torque, &BodyFrame::mooring_fx, &BodyFrame::mooring_fy};
inline constexpr std::array<double BodyFrame::*, kBodyColumns3d.size()> kBodyMembers3d = {
    &BodyFrame::x,  &BodyFrame::y,  &BodyFrame::z,  &BodyFrame::qw, &BodyFrame::qx,   &BodyFrame::qy,
    &BodyFrame::qz, &BodyFrame::roll, &BodyFrame::pitch, &BodyFrame::yaw, &BodyFrame::vx, &BodyFrame::vy,
    &BodyFrame::vz, &BodyFrame::wx, &BodyFrame::wy, &BodyFrame::wz, &BodyFrame::fx,   &BodyFrame::fy,
    &BodyFrame::fz, &BodyFrame::tx, &BodyFrame::ty, &BodyFrame::tz, &BodyFrame::mooring_fx,
    &BodyFrame::mooring_fy, &BodyFrame::mooring_fz};

// The body columns of a run of `dimension` 2 or 3, and their members
inline std::span<const std::string_view> body_columns(int dimension) {
  if (dimension == 3) return kBodyColumns3d;
  return kBodyColumns;
}
inline std::span<double BodyFrame::* const> body_members(int dimension) {
  if (dimension == 3) return kBodyMembers3d;
  return kBodyMembers;
}

}  // namespace flotsam::record
