#include "run_recording.hpp"

#include <exception>
#include <string>
#include <utility>

#include <fstream>
#include <stdexcept>

#include "bodies_csv.hpp"
#include "frame_writer_hdf5.hpp"
#include "gauges_csv.hpp"
#include "probes_csv.hpp"
#include "scene/case_file.hpp"

namespace flotsam::studio {

namespace fs = std::filesystem;

RunRecording::RunRecording(fs::path dir) : dir_(std::move(dir)) {}
RunRecording::~RunRecording() = default;

fs::path RunRecording::free_dir(const fs::path& dir) {
  fs::path d = dir;
  for (int k = 2; fs::exists(d / "run.h5"); ++k) d = dir.string() + "-" + std::to_string(k);
  return d;
}

void RunRecording::begin(const Model& model, const Scene& scene, const Snapshot& first) {
  try {
    fs::create_directories(dir_);
    // The case as the studio runs it (edited and steered), as flotsam run keeps its case
    const std::string text = save_case(scene);
    std::ofstream out(dir_ / "case.toml", std::ios::binary);
    if (!(out << text)) throw std::runtime_error("cannot write " + (dir_ / "case.toml").string());
    writers_ = std::make_unique<cli::FrameWriters>();
    if (!model.bodies.empty()) writers_->add(std::make_unique<cli::BodiesCsvWriter>(dir_, nullptr, model.dimension, model.ptos, model.hinges));
    if (!model.gauges.empty()) writers_->add(std::make_unique<cli::GaugesCsvWriter>(dir_, model));
    if (!model.probes.empty()) writers_->add(std::make_unique<cli::ProbesCsvWriter>(dir_, model));
    writers_->add(std::make_unique<cli::Hdf5FrameWriter>(path(), model, text, text));
    writers_->write(first);
  } catch (...) {
    state_.store(State::ended, std::memory_order_release);
    throw;
  }
  state_.store(State::recording, std::memory_order_release);
}

void RunRecording::frame(const Snapshot& snapshot) {
  try {
    writers_->write(snapshot);
  } catch (...) {
    state_.store(State::ended, std::memory_order_release);
    throw;
  }
}

void RunRecording::finish(std::string_view status) {
  state_.store(State::ended, std::memory_order_release);
  writers_->finish(status);
}

}  // namespace flotsam::studio
