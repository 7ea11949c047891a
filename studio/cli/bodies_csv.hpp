// bodies.csv (design.md): one row per body per output frame,
//   time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy
// in 2D (per metre of width), and in 3D (design.md "3D"; whole-body loads, N
// and N m; roll, pitch, yaw in degrees, orientation_3d.hpp)
//   time,body,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,mooring_fx,mooring_fy,mooring_fz
// flushed after every frame. Not written when the case has no bodies. A case
// with a [[pto]] adds the columns pto_force,pto_power (the PTO's load on its
// dof, N/m or N in 2D, N or N m in 3D, and its absorbed power -F v, W/m in 2D,
// W in 3D; 0,0 on the rows of bodies without a PTO). A case with a [[hinge]]
// (2D) then adds hinge_fx,hinge_fy: the pin's force on the body, N/m (0,0 on
// the rows of bodies without a hinge).
#pragma once

#include <filesystem>
#include <fstream>

#include "frame_writer.hpp"

namespace flotsam::cli {

class BodiesCsvWriter final : public FrameWriter {
 public:
  // Creates (truncates) DIR/bodies.csv with its header; with `resume`, keeps
  // its rows of the frames before it. Throws std::runtime_error.
  // `dimension`: the run's, 2 or 3 (the columns).
  explicit BodiesCsvWriter(const std::filesystem::path& out_dir, const ResumePoint* resume = nullptr,
                           int dimension = 2, bool pto_columns = false, bool hinge_columns = false);
  void write(const Snapshot& frame) override;
  std::size_t frames_written() const override { return frames_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t frames_ = 0;
  int dimension_ = 2;
  bool pto_columns_ = false;
  bool hinge_columns_ = false;
};

}  // namespace flotsam::cli
