#include "bodies_csv.hpp"

#include <stdexcept>

#include "frame_writer_resume.hpp"

namespace flotsam::cli {

BodiesCsvWriter::BodiesCsvWriter(const std::filesystem::path& out_dir, const ResumePoint* resume, int dimension,
                                 bool pto_columns, bool hinge_columns)
    : path_(out_dir / "bodies.csv"), dimension_(dimension), pto_columns_(pto_columns), hinge_columns_(hinge_columns) {
  out_.precision(9);
  if (resume) {
    keep_first_lines(path_, 1 + resume->frames * resume->first.bodies.size());
    frames_ = resume->frames;
    out_.open(path_, std::ios::app);
    if (!out_) throw std::runtime_error("cannot write " + path_.string());
    return;
  }
  out_.open(path_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  if (dimension_ == 3) {
    out_ << "time,body,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,"
            "mooring_fx,mooring_fy,mooring_fz";
  } else {
    out_ << "time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy";
  }
  if (pto_columns_) out_ << ",pto_force,pto_power";
  out_ << (hinge_columns_ ? ",hinge_fx,hinge_fy\n" : "\n");
  out_.flush();
}

void BodiesCsvWriter::write(const Snapshot& frame) {
  for (const BodyFrame& b : frame.bodies) {
    if (dimension_ == 3) {
      out_ << frame.time << ',' << b.name;
      for (double v : {b.x, b.y, b.z, b.qw, b.qx, b.qy, b.qz, b.roll, b.pitch, b.yaw, b.vx, b.vy, b.vz, b.wx, b.wy,
                       b.wz, b.fx, b.fy, b.fz, b.tx, b.ty, b.tz, b.mooring_fx, b.mooring_fy, b.mooring_fz})
        out_ << ',' << v;
    } else {
      out_ << frame.time << ',' << b.name << ',' << b.x << ',' << b.y << ',' << b.angle << ',' << b.vx << ','
           << b.vy << ',' << b.omega << ',' << b.fx << ',' << b.fy << ',' << b.torque << ',' << b.mooring_fx << ','
           << b.mooring_fy;
    }
    if (pto_columns_) out_ << ',' << b.pto_force << ',' << b.pto_power;  // 0, 0 for a body without a PTO
    if (hinge_columns_) out_ << ',' << b.hinge_fx << ',' << b.hinge_fy;  // 0, 0 for a body without a hinge
    out_ << '\n';
  }
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
  ++frames_;
}

}  // namespace flotsam::cli
