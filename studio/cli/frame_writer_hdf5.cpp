#include "frame_writer_hdf5.hpp"

#include <utility>

#include "gauges_csv.hpp"
#include "measure/probe_pressure.hpp"
#include "record/reader.hpp"
#include "sim/simulation.hpp"

namespace flotsam::cli {

Hdf5FrameWriter::Hdf5FrameWriter(std::filesystem::path path, const Model& model, std::string case_text,
                                 std::string resolved_case, int checkpoint_every, const ResumePoint* resume)
    : path_(std::move(path)), model_(model), case_text_(std::move(case_text)),
      resolved_case_(std::move(resolved_case)), checkpoint_every_(checkpoint_every) {
  if (!resume) return;
  // Continue the file: its run information as recorded (so frames rendered
  // now look like the earlier ones), the series in the case's order
  info_ = record::RunReader(path_).info();
  info_.bodies.clear();
  for (const BodyModel& b : model_.bodies) info_.bodies.push_back(b.name);
  if (!model_.gauges.empty() && resume->frames > 0) gauge_reference_ = gauge_surface_heights(model_, resume->first);
  recorder_ = std::make_unique<record::Recorder>(path_, info_, resume->frames);
  checkpointed_frames_ = resume->frames;
}

void Hdf5FrameWriter::write(const Snapshot& frame) {
  if (!recorder_) {
    info_ = record::make_run_info(model_, frame, case_text_, FLOTSAM_VERSION);
    info_.resolved_case_text = resolved_case_;
    for (const BodyFrame& b : frame.bodies) info_.bodies.push_back(b.name);
    recorder_ = std::make_unique<record::Recorder>(path_, info_);
  }
  // Body series (the columns of bodies.csv), in the case's order; gauge
  // elevations above frame 0's surface (as gauges.csv) and probe pressures
  // (as probes.csv), in the file's order
  record::FrameSeries series;
  series.bodies = frame.bodies;
  if (!info_.gauges.empty()) {
    const std::vector<double> h = gauge_surface_heights(model_, frame);
    if (gauge_reference_.empty()) gauge_reference_ = h;
    for (const record::SeriesSite& site : info_.gauges)
      for (std::size_t k = 0; k < model_.gauges.size(); ++k)
        if (model_.gauges[k].name == site.name) series.gauge_elevation.push_back(h[k] - gauge_reference_[k]);
  }
  if (!info_.probes.empty()) {
    const std::vector<double> p = probe_pressures(model_, frame);
    for (const record::SeriesSite& site : info_.probes)
      for (std::size_t k = 0; k < model_.probes.size(); ++k)
        if (model_.probes[k].name == site.name) series.probe_pressure.push_back(p[k]);
  }
  recorder_->append(frame, series);
}

void Hdf5FrameWriter::checkpoint(const State& state, bool run_end) {
  if (!recorder_ || checkpoint_every_ <= 0) return;
  const std::size_t frames = recorder_->frames_written();
  if (frames == 0 || frames == checkpointed_frames_) return;  // nothing new since the last one
  if (!run_end && (frames - 1) % static_cast<std::size_t>(checkpoint_every_) != 0) return;
  if (!check_state(model_, state).ok) return;  // a diverged state is not one to continue from
  recorder_->write_checkpoint(state);
  checkpointed_frames_ = frames;
}

std::size_t Hdf5FrameWriter::frames_written() const {
  return recorder_ ? recorder_->frames_written() : 0;
}

void Hdf5FrameWriter::finish(std::string_view status) {
  if (recorder_) recorder_->finish(status);
}

}  // namespace flotsam::cli
