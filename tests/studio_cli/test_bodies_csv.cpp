// bodies.csv rows and summary.json bodies from body samples.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bodies_csv.hpp"
#include "summary_json.hpp"

namespace flotsam::cli {
namespace {

Snapshot frame_with_body(double t) {
  Snapshot s;
  s.time = t;
  BodyFrame b;
  b.name = "wedge";
  b.x = 1.5;
  b.y = 0.25 - t;
  b.vy = -1.0;
  b.fy = 120.5;
  s.bodies.push_back(b);
  return s;
}

TEST(BodiesCsv, HeaderAndOneRowPerBodyPerFrame) {
  const auto dir = std::filesystem::temp_directory_path() / "flotsam_bodies_csv_test";
  std::filesystem::create_directories(dir);
  {
    BodiesCsvWriter w(dir);
    w.write(frame_with_body(0.0));
    w.write(frame_with_body(0.1));
    EXPECT_EQ(w.frames_written(), 2u);
  }
  std::ifstream in(dir / "bodies.csv");
  std::string header, row0, row1, extra;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header, "time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy");
  EXPECT_EQ(row0, "0,wedge,1.5,0.25,0,0,-1,0,0,120.5,0,0,0");
  EXPECT_EQ(row1.substr(0, 10), "0.1,wedge,");
  EXPECT_FALSE(std::getline(in, extra));
  std::filesystem::remove_all(dir);
}

TEST(SummaryJson, BodiesByName) {
  RunSummary s;
  s.bodies = frame_with_body(0.0).bodies;
  const auto j = summary_to_json(s);
  ASSERT_TRUE(j["bodies"].contains("wedge"));
  EXPECT_DOUBLE_EQ(j["bodies"]["wedge"]["position"][0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(j["bodies"]["wedge"]["velocity"][1].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["bodies"]["wedge"]["angle"].get<double>(), 0.0);
}

// A case with a PTO: bodies.csv gains pto_force,pto_power (0,0 for a body
// without one); summary.json's body with the PTO gains mean_power, energy and
// pto_window, the other body nothing.
TEST(BodiesCsv, PtoColumnsAndSummaryKeys) {
  const auto dir = std::filesystem::temp_directory_path() / "flotsam_bodies_csv_pto_test";
  std::filesystem::create_directories(dir);
  Snapshot s = frame_with_body(0.0);
  BodyFrame f;
  f.name = "float";
  f.vy = 0.5;
  f.has_pto = true;
  f.pto_force = -250.0;
  f.pto_power = 125.0;
  f.pto_energy = 40.0;
  f.pto_mean_power = 20.0;
  f.pto_window_from = 1.0;
  f.pto_window_to = 3.0;
  s.bodies.push_back(f);
  {
    BodiesCsvWriter w(dir, nullptr, 2, true);
    w.write(s);
  }
  std::ifstream in(dir / "bodies.csv");
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header, "time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy,pto_force,pto_power");
  EXPECT_EQ(row0, "0,wedge,1.5,0.25,0,0,-1,0,0,120.5,0,0,0,0,0");
  EXPECT_EQ(row1, "0,float,0,0,0,0,0.5,0,0,0,0,0,0,-250,125");
  std::filesystem::remove_all(dir);
  RunSummary r;
  r.bodies = s.bodies;
  const auto j = summary_to_json(r);
  EXPECT_FALSE(j["bodies"]["wedge"].contains("mean_power"));
  EXPECT_DOUBLE_EQ(j["bodies"]["float"]["mean_power"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(j["bodies"]["float"]["energy"].get<double>(), 40.0);
  EXPECT_EQ(j["bodies"]["float"]["pto_window"], nlohmann::ordered_json::array({1.0, 3.0}));
}

// A case with a hinge (and a PTO): bodies.csv gains hinge_fx,hinge_fy after
// the PTO's columns (0,0 for a body without a hinge); without a hinge the
// columns are as they were.
TEST(BodiesCsv, HingeColumns) {
  const auto dir = std::filesystem::temp_directory_path() / "flotsam_bodies_csv_hinge_test";
  std::filesystem::create_directories(dir);
  Snapshot s = frame_with_body(0.0);
  BodyFrame f;
  f.name = "flap";
  f.omega = 0.25;
  f.has_pto = true;
  f.pto_force = -50.0;
  f.pto_power = 12.5;
  f.has_hinge = true;
  f.hinge_fx = -30.5;
  f.hinge_fy = 981.0;
  s.bodies.push_back(f);
  for (const bool pto : {true, false}) {
    {
      BodiesCsvWriter w(dir, nullptr, 2, pto, true);
      w.write(s);
    }
    std::ifstream in(dir / "bodies.csv");
    std::string header, row0, row1;
    std::getline(in, header);
    std::getline(in, row0);
    std::getline(in, row1);
    const std::string p = pto ? ",pto_force,pto_power" : "";
    EXPECT_EQ(header, "time,body,x,y,angle,vx,vy,omega,fx,fy,torque,mooring_fx,mooring_fy" + p + ",hinge_fx,hinge_fy");
    EXPECT_EQ(row0, std::string("0,wedge,1.5,0.25,0,0,-1,0,0,120.5,0,0,0") + (pto ? ",0,0" : "") + ",0,0");
    EXPECT_EQ(row1, std::string("0,flap,0,0,0,0,0,0.25,0,0,0,0,0") + (pto ? ",-50,12.5" : "") + ",-30.5,981");
  }
  std::filesystem::remove_all(dir);
}

// A 3D body: its bodies.csv row has the 3D columns, summary.json its 3D position, orientation and velocity.
Snapshot frame_with_body_3d() {
  Snapshot s;
  s.dimension = 3;
  s.time = 0.5;
  BodyFrame b;
  b.name = "box";
  b.x = 0.2;
  b.y = 0.3;
  b.z = 0.14;
  b.qw = 0.5;
  b.qx = 0.5;
  b.qy = 0.5;
  b.qz = 0.5;
  b.roll = 90.0;
  b.pitch = 0.0;
  b.yaw = 90.0;
  b.vz = -0.25;
  b.wy = 1.5;
  b.fz = 70.5;
  b.ty = -2.0;
  s.bodies.push_back(b);
  return s;
}

TEST(BodiesCsv, ThreeDimensionalColumns) {
  const auto dir = std::filesystem::temp_directory_path() / "flotsam_bodies_csv_3d_test";
  std::filesystem::create_directories(dir);
  {
    BodiesCsvWriter w(dir, nullptr, 3);
    w.write(frame_with_body_3d());
  }
  std::ifstream in(dir / "bodies.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header,
            "time,body,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,mooring_fx,mooring_fy,"
            "mooring_fz");
  EXPECT_EQ(row, "0.5,box,0.2,0.3,0.14,0.5,0.5,0.5,0.5,90,0,90,0,0,-0.25,0,1.5,0,0,0,70.5,0,-2,0,0,0,0");
  std::filesystem::remove_all(dir);
}

TEST(SummaryJson, ThreeDimensionalBodies) {
  RunSummary s;
  s.dimension = 3;
  s.bodies = frame_with_body_3d().bodies;
  const auto j = summary_to_json(s);
  const auto& b = j["bodies"]["box"];
  ASSERT_EQ(b["position"].size(), 3u);
  EXPECT_DOUBLE_EQ(b["position"][2].get<double>(), 0.14);
  ASSERT_EQ(b["orientation"].size(), 3u);
  EXPECT_DOUBLE_EQ(b["orientation"][0].get<double>(), 90.0);
  EXPECT_DOUBLE_EQ(b["orientation"][2].get<double>(), 90.0);
  ASSERT_EQ(b["velocity"].size(), 3u);
  EXPECT_DOUBLE_EQ(b["velocity"][2].get<double>(), -0.25);
  EXPECT_FALSE(b.contains("angle"));
}

}  // namespace
}  // namespace flotsam::cli
