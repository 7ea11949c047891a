#include "probes_csv.hpp"

#include <cmath>
#include <stdexcept>

#include "frame_writer_resume.hpp"
#include "measure/probe_pressure.hpp"

namespace flotsam::cli {

ProbesCsvWriter::ProbesCsvWriter(const std::filesystem::path& out_dir, const Model& model, const ResumePoint* resume)
    : model_(model), path_(out_dir / "probes.csv") {
  if (resume) {
    keep_first_lines(path_, 1 + resume->frames * model_.probes.size());
    frames_ = resume->frames;
    out_.open(path_, std::ios::app);
  } else {
    out_.open(path_, std::ios::trunc);
    if (out_) out_ << (model_.dimension == 3 ? "time,probe,x,y,z,pressure\n" : "time,probe,x,y,pressure\n");
  }
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  out_.precision(9);
  out_.flush();
}

void ProbesCsvWriter::write(const Snapshot& frame) {
  const std::vector<double> pressure = probe_pressures(model_, frame);
  for (std::size_t k = 0; k < model_.probes.size(); ++k) {
    const ProbeSpec& p = model_.probes[k];
    out_ << frame.time << ',' << p.name << ',' << p.position[0] << ',' << p.position[1] << ',';
    if (model_.dimension == 3) out_ << p.position[2] << ',';
    if (std::isnan(pressure[k])) out_ << "nan";
    else out_ << pressure[k];
    out_ << '\n';
  }
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  ++frames_;
}

}  // namespace flotsam::cli
