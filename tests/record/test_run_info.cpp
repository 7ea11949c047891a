// make_run_info: the run information of a model and its first snapshot. In
// 3D the vectors have 3 components, the view box spans x, y and z with the
// headroom above along z (up), and the water height is measured along z; a
// 2D model's information is as before 3D (the third components 0).
#include <gtest/gtest.h>

#include <array>

#include "record/run_info.hpp"
#include "sim/model.hpp"
#include "sim/snapshot.hpp"

using namespace flotsam;
using flotsam::record::make_run_info;
using flotsam::record::RunInfo;

namespace {

// A model of spacing 0.1 in the domain [-1, 3]^3 (3D) or [-1, 3]^2 (2D)
Model model_of(int dimension) {
  Model m;
  m.case_name = "info";
  m.dimension = dimension;
  m.spacing = 0.1;
  m.gravity = dimension == 3 ? std::array<double, 3>{0.0, 0.0, -9.81} : std::array<double, 3>{0.0, -9.81, 0.0};
  m.domain_min = {-1.0, -1.0, dimension == 3 ? -1.0 : 0.0};
  m.domain_max = {3.0, 3.0, dimension == 3 ? 3.0 : 0.0};
  return m;
}

// Three particles: fluid at (0, 0, 0) and (1, 0.5, 0.25), a wall at (2, 1, 1)
// (2D: the x, y of these)
Snapshot first_of(int dimension) {
  Snapshot s;
  s.dimension = dimension;
  s.x = {0.0f, 1.0f, 2.0f};
  s.y = {0.0f, 0.5f, 1.0f};
  if (dimension == 3) s.z = {0.0f, 0.25f, 1.0f};
  s.kind = {0, 0, 1};
  s.id = {0, 1, 2};
  return s;
}

}  // namespace

TEST(RunInfo3d, ViewBoxAndWaterHeightAlongZ) {
  const RunInfo i = make_run_info(model_of(3), first_of(3), "text", "test");
  EXPECT_EQ(i.dimension, 3);
  EXPECT_EQ(i.gravity, (std::array<double, 3>{0.0, 0.0, -9.81}));
  EXPECT_EQ(i.domain_min, (std::array<double, 3>{-1.0, -1.0, -1.0}));
  EXPECT_EQ(i.water_height, 0.25);  // fluid z from 0 to 0.25 (y spans 0.5)
  // Half a spacing around every particle, a fifth of the z extent above
  EXPECT_EQ(i.view_min, (std::array<double, 3>{-0.05, -0.05, -0.05}));
  EXPECT_DOUBLE_EQ(i.view_max[0], 2.05);
  EXPECT_DOUBLE_EQ(i.view_max[1], 1.05);
  EXPECT_DOUBLE_EQ(i.view_max[2], 1.0 + 0.05 + 0.2);
  EXPECT_EQ(i.kind, (std::vector<std::uint8_t>{0, 0, 1}));
}

TEST(RunInfo3d, TwoDimensionalInformationIsAsBefore) {
  const RunInfo i = make_run_info(model_of(2), first_of(2), "text", "test");
  EXPECT_EQ(i.dimension, 2);
  EXPECT_EQ(i.water_height, 0.5);  // along y
  EXPECT_EQ(i.view_min, (std::array<double, 3>{-0.05, -0.05, 0.0}));
  EXPECT_DOUBLE_EQ(i.view_max[0], 2.05);
  EXPECT_DOUBLE_EQ(i.view_max[1], 1.0 + 0.05 + 0.2);
  EXPECT_EQ(i.view_max[2], 0.0);
}

// Series sites: a 3D gauge at (x, y), a 3D probe at (x, y, z); in 2D the
// gauge has x only and the probe (x, y), the rest 0.
TEST(RunInfo3d, GaugeAndProbeSitesCarryYAndZ) {
  Model m3 = model_of(3);
  m3.gauges = {GaugeSpec{"g1", 0.5, "", 0.25}};
  m3.probes = {ProbeSpec{"p1", {0.5, 0.25, 0.125}, ""}};
  const RunInfo i3 = make_run_info(m3, first_of(3), "text", "test");
  ASSERT_EQ(i3.gauges.size(), 1u);
  EXPECT_EQ(i3.gauges[0].name, "g1");
  EXPECT_EQ(i3.gauges[0].x, 0.5);
  EXPECT_EQ(i3.gauges[0].y, 0.25);
  ASSERT_EQ(i3.probes.size(), 1u);
  EXPECT_EQ(i3.probes[0].x, 0.5);
  EXPECT_EQ(i3.probes[0].y, 0.25);
  EXPECT_EQ(i3.probes[0].z, 0.125);

  Model m2 = model_of(2);
  m2.gauges = {GaugeSpec{"g1", 0.5, ""}};
  m2.probes = {ProbeSpec{"p1", {0.5, 0.25, 0.0}, ""}};
  const RunInfo i2 = make_run_info(m2, first_of(2), "text", "test");
  EXPECT_EQ(i2.gauges[0].x, 0.5);
  EXPECT_EQ(i2.gauges[0].y, 0.0);
  EXPECT_EQ(i2.probes[0].y, 0.25);
  EXPECT_EQ(i2.probes[0].z, 0.0);
}
