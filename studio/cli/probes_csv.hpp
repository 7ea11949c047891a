// probes.csv (design.md): time,probe,x,y,pressure (3D: time,probe,x,y,z,pressure),
// one row per probe per output frame; pressure (Pa) as measure/probe_pressure.hpp
// reads it (interior probes: the kernel-sum (Shepard) corrected interpolation;
// wall sensors: the pressure on their face), "nan" where no water is within a
// kernel support (the probe is in the air). x, y (, z): where the probe is
// measured, after compile() moved an interior probe off a wall or put a
// sensor on its wall's face (model.probes).
// Flushed after every frame. Not written when the case has no probes.
#pragma once

#include <filesystem>
#include <fstream>
#include <vector>

#include "frame_writer.hpp"
#include "sim/model.hpp"

namespace flotsam::cli {

class ProbesCsvWriter final : public FrameWriter {
 public:
  // With `resume`: keeps the rows of the frames before it. Throws std::runtime_error.
  ProbesCsvWriter(const std::filesystem::path& out_dir, const Model& model, const ResumePoint* resume = nullptr);
  void write(const Snapshot& frame) override;
  std::size_t frames_written() const override { return frames_; }

 private:
  const Model& model_;
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t frames_ = 0;
};

}  // namespace flotsam::cli
