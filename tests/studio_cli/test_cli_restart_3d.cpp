// flotsam run --restart of a 3D run with a floating body: stopped at a
// shorter end time and continued from its checkpoint, it ends bit for bit
// where the uninterrupted run ends (bodies.csv, run.h5's body series and the
// checkpoint's 3D body state), and its bodies.csv has the 3D columns. A moored
// box does too, with its lines' moorings.csv and run.h5 series.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.hpp"
#include "record/checkpoint.hpp"
#include "record/reader.hpp"

namespace fs = std::filesystem;
using namespace flotsam;

namespace {

using cli_test::slurp;

cli_test::CliResult run_flotsam(const std::string& args, const fs::path& cwd) {
  return cli_test::run_in(FLOTSAM_EXE, args, cwd);
}

// DIR/case.toml (end time 0.03 s) run straight into DIR/whole, and to 0.02 s
// into DIR/part, then continued from part/run.h5's checkpoint to 0.03 s
void run_whole_and_restarted(const fs::path& dir) {
  const std::string common = " --threads 2 --quiet --no-png";
  auto r = run_flotsam("run case.toml -o whole" + common, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_flotsam("run case.toml -o part --set case.end_time=0.02" + common, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_flotsam("run --restart part/run.h5 --set case.end_time=0.03" + common, dir);
  ASSERT_EQ(r.code, 0) << r.err;
}

TEST(CliRestart3d, FloatingBodyContinuesBitForBit) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_restart_3d");
  // A box of density 500, tilted, free in all six dofs, in a small tank
  std::ofstream(dir / "case.toml") << R"(
[case]
name = "tiny-float-3d"
end_time = 0.03
output_interval = 0.01

[fluid]
spacing = 0.025
gravity = [0.0, 0.0, -9.81]

[tank]
size = [0.3, 0.3, 0.25]
water_depth = 0.15

[[body]]
name = "box"
shape = { type = "box", size = [0.15, 0.15, 0.1] }
position = [0.15, 0.15, 0.15]
orientation = [4.0, -3.0, 10.0]
density = 500.0
motion = "free"
)";
  ASSERT_NO_FATAL_FAILURE(run_whole_and_restarted(dir));

  const std::string csv = slurp(dir / "whole" / "bodies.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "time,body,x,y,z,qw,qx,qy,qz,roll,pitch,yaw,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,"
            "mooring_fx,mooring_fy,mooring_fz");
  EXPECT_EQ(csv, slurp(dir / "part" / "bodies.csv"));
  EXPECT_FALSE(fs::exists(dir / "whole" / "moorings.csv"));  // no lines, no moorings.csv

  const record::RunReader ra(dir / "whole" / "run.h5"), rb(dir / "part" / "run.h5");
  ASSERT_EQ(ra.frames(), rb.frames());
  const std::vector<record::BodySample> sa = ra.body_series(0), sb = rb.body_series(0);
  ASSERT_EQ(sa.size(), ra.frames());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_EQ(sa[k].z, sb[k].z) << "frame " << k;
    EXPECT_EQ(sa[k].qx, sb[k].qx) << "frame " << k;
    EXPECT_EQ(sa[k].wz, sb[k].wz) << "frame " << k;
    EXPECT_EQ(sa[k].tz, sb[k].tz) << "frame " << k;
  }
  // The tilt as the case gives it, read back from run.h5's series at t = 0
  EXPECT_NEAR(sa[0].roll, 4.0, 1e-9);
  EXPECT_NEAR(sa[0].pitch, -3.0, 1e-9);
  EXPECT_NEAR(sa[0].yaw, 10.0, 1e-9);
  const auto ca = ra.checkpoint(), cb = rb.checkpoint();
  ASSERT_TRUE(ca && cb);
  EXPECT_EQ(ca->state.step, cb->state.step);
  EXPECT_EQ(ca->state.particles.z, cb->state.particles.z);
  ASSERT_EQ(ca->state.bodies.size(), 1u);
  ASSERT_EQ(cb->state.bodies.size(), 1u);
  const auto va = record::body_values_3d(ca->state.bodies[0]), vb = record::body_values_3d(cb->state.bodies[0]);
  for (std::size_t k = 0; k < va.size(); ++k) EXPECT_EQ(*va[k], *vb[k]) << "3D body value " << k;
  // The body moved: the comparison is of a live state
  EXPECT_NE(ca->state.bodies[0].three_d.velocity[2], 0.0);
}

TEST(CliRestart3d, MooredBodyContinuesBitForBit) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_restart_3d_moored");
  // A box of density 300 let go deeper than it floats, held down by two taut
  // lines (no slack) to the floor: the lines carry its excess buoyancy at once
  std::ofstream(dir / "case.toml") << R"(
[case]
name = "tiny-moored-3d"
end_time = 0.03
output_interval = 0.01

[fluid]
spacing = 0.025
gravity = [0.0, 0.0, -9.81]
# Not the still-water defaults for a floating body in 3D (square lattice,
# Adami walls): on them the water settles for the first 0.05 s and the box
# sinks 2 mm before its lines bite; this test wants them taut from frame one
lattice = "hexagonal"
walls = "dynamic"

[tank]
size = [0.3, 0.3, 0.25]
water_depth = 0.15

[[body]]
name = "box"
shape = { type = "box", size = [0.15, 0.15, 0.1] }
position = [0.15, 0.15, 0.12]
orientation = [0.0, 0.0, 10.0]
density = 300.0
motion = "free"

[[mooring]]
body = "box"
anchor = [0.05, 0.15, 0.0]
attachment = [-0.075, 0.0, -0.05]
stiffness = 2000.0
damping = 5.0

[[mooring]]
body = "box"
anchor = [0.25, 0.15, 0.0]
attachment = [0.075, 0.0, -0.05]
stiffness = 2000.0
)";
  ASSERT_NO_FATAL_FAILURE(run_whole_and_restarted(dir));

  EXPECT_EQ(slurp(dir / "whole" / "bodies.csv"), slurp(dir / "part" / "bodies.csv"));
  const std::string lines = slurp(dir / "whole" / "moorings.csv");
  EXPECT_EQ(lines.substr(0, lines.find('\n')), "time,mooring,body,tension,extension");
  EXPECT_EQ(lines, slurp(dir / "part" / "moorings.csv"));

  const record::RunReader ra(dir / "whole" / "run.h5"), rb(dir / "part" / "run.h5");
  ASSERT_EQ(ra.frames(), 4u);
  ASSERT_EQ(rb.frames(), 4u);
  ASSERT_EQ(ra.info().moorings.size(), 2u);
  EXPECT_EQ(ra.info().moorings[1].anchor, (std::array<double, 3>{0.25, 0.15, 0.0}));
  for (const std::string q : {"tension", "extension"})
    for (std::size_t l = 0; l < 2; ++l) {
      const std::vector<double> a = ra.mooring_series(l, q), b = rb.mooring_series(l, q);
      ASSERT_EQ(a.size(), 4u) << q;
      EXPECT_EQ(a, b) << q << " of line " << l;
    }
  // Taut from the first step on: the box rises against its lines
  const std::vector<double> tension = ra.mooring_series(0, "tension");
  EXPECT_GT(tension.back(), 0.0);
  EXPECT_LT(ra.body_series(0).back().mooring_fz, 0.0);  // down, to the anchors on the floor
  const auto ca = ra.checkpoint(), cb = rb.checkpoint();
  ASSERT_TRUE(ca && cb);
  const auto va = record::body_values_3d(ca->state.bodies[0]), vb = record::body_values_3d(cb->state.bodies[0]);
  for (std::size_t k = 0; k < va.size(); ++k) EXPECT_EQ(*va[k], *vb[k]) << "3D body value " << k;
}

}  // namespace
