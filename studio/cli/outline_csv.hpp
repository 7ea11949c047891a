// outline_<body>.csv (docs/bodies.md "Pressure along a body"): time,s,x,y,pressure,
// one row per outer-layer particle of the body per output frame, in order
// of arc length s (m, counter-clockwise from the outline's start); x, y the
// particle's position (m), pressure its Adami-extrapolated pressure (Pa), as
// measure/body_outline.hpp reads them. Written for each [[body]] with
// outline_pressure = true (2D); flushed after every frame.
#pragma once

#include <filesystem>
#include <fstream>

#include "frame_writer.hpp"
#include "measure/body_outline.hpp"
#include "sim/model.hpp"

namespace flotsam::cli {

class OutlineCsvWriter final : public FrameWriter {
 public:
  // Body `body` of the model (its index in Model::bodies). With `resume`:
  // keeps the rows of the frames before it. Throws std::runtime_error.
  OutlineCsvWriter(const std::filesystem::path& out_dir, const Model& model, std::size_t body,
                   const ResumePoint* resume = nullptr);
  void write(const Snapshot& frame) override;
  std::size_t frames_written() const override { return frames_; }

 private:
  BodyOutline outline_;
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t frames_ = 0;
};

}  // namespace flotsam::cli
