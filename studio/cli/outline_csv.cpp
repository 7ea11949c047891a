#include "outline_csv.hpp"

#include <stdexcept>

#include "frame_writer_resume.hpp"

namespace flotsam::cli {

OutlineCsvWriter::OutlineCsvWriter(const std::filesystem::path& out_dir, const Model& model, std::size_t body,
                                   const ResumePoint* resume)
    : outline_(body_outline(model, body)), path_(out_dir / ("outline_" + model.bodies.at(body).name + ".csv")) {
  if (resume) {
    keep_first_lines(path_, 1 + resume->frames * outline_.ids.size());
    frames_ = resume->frames;
    out_.open(path_, std::ios::app);
  } else {
    out_.open(path_, std::ios::trunc);
    if (out_) out_ << "time,s,x,y,pressure\n";
  }
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  out_.precision(9);
  out_.flush();
}

void OutlineCsvWriter::write(const Snapshot& frame) {
  for (const OutlineSample& p : outline_pressure(outline_, frame))
    out_ << frame.time << ',' << p.s << ',' << p.x << ',' << p.y << ',' << p.pressure << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  ++frames_;
}

}  // namespace flotsam::cli
