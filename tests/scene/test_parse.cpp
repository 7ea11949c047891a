// Parsing: every key reaches its field; the design.md example; files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "scene/case_file.hpp"
#include "scene_compare.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

// [fluid] scheme: classic by default; riemann with density diffusion off.
TEST(SceneParse, PressureScheme) {
  EXPECT_EQ(load_case_string(test::minimal_case, "case.toml").fluid.scheme, PressureScheme::classic);
  const Scene s = load_case_string("[fluid]\nspacing = 0.05\nscheme = \"riemann\"\n"
                                   "density_diffusion = { model = \"none\" }\n"
                                   "[tank]\nsize = [2.0, 1.0]\nwater_depth = 0.5\n",
                                   "case.toml");
  EXPECT_EQ(s.fluid.scheme, PressureScheme::riemann);
  EXPECT_EQ(s.fluid.density_diffusion.model, DiffusionModel::none);
}

// Every key of every table, each checked against the value written.
TEST(SceneParse, EveryKeyReachesItsField) {
  const Scene s = load_case_string(test::every_key_case, "every.toml");
  EXPECT_EQ(s.case_settings.name, "every-key");
  ASSERT_EQ(s.ptos.size(), 1u);
  EXPECT_EQ(s.ptos[0].body, "box");
  EXPECT_EQ(s.ptos[0].dof, PtoDof::rotation);
  EXPECT_EQ(s.ptos[0].damping, 12.5);
  EXPECT_EQ(s.ptos[0].stiffness, 40.0);
  EXPECT_EQ(s.ptos[0].friction, 1.5);
  EXPECT_EQ(s.ptos[0].friction_velocity, 0.002);
  EXPECT_EQ(s.ptos[0].window, (Vec2d{0.5, 1.5}));
  EXPECT_EQ(s.case_settings.end_time, 2.5);
  EXPECT_EQ(s.case_settings.output_interval, 0.05);

  EXPECT_EQ(s.fluid.spacing, 0.01);
  EXPECT_EQ(s.fluid.density, 1025.0);
  EXPECT_EQ(s.fluid.gravity, (Vec3d{0.5, -9.0, 0.0}));
  EXPECT_EQ(s.fluid.kernel, KernelType::cubic);
  EXPECT_EQ(s.fluid.smoothing, 1.5);
  EXPECT_EQ(s.fluid.sound_speed, 40.0);  // an integer where a number is expected
  EXPECT_EQ(s.fluid.viscosity.model, ViscosityModel::laminar_sps);
  EXPECT_EQ(s.fluid.viscosity.nu, 2.0e-6);
  EXPECT_EQ(s.fluid.density_diffusion.model, DiffusionModel::molteni);
  EXPECT_EQ(s.fluid.density_diffusion.delta, 0.2);
  EXPECT_EQ(s.fluid.walls, WallModel::adami_2012);
  EXPECT_EQ(s.fluid.integrator, IntegratorType::verlet);
  EXPECT_EQ(s.fluid.verlet_euler_interval, 25);
  EXPECT_EQ(s.fluid.cfl, 0.3);

  EXPECT_EQ(s.tank.size, (Vec3d{4.0, 2.0, 0.0}));
  EXPECT_EQ(s.tank.water_depth, 1.0);
  EXPECT_EQ(s.tank.periodic, (std::array<bool, 3>{true, false, false}));

  ASSERT_EQ(s.water.size(), 1u);
  EXPECT_EQ(s.water[0].min, (Vec3d{0.0, 1.0, 0.0}));
  EXPECT_EQ(s.water[0].max, (Vec3d{0.5, 1.5, 0.0}));
  EXPECT_EQ(s.water[0].velocity, (Vec3d{0.1, -0.2, 0.0}));

  EXPECT_EQ(s.initial_flow.type, InitialFlowType::taylor_green);
  EXPECT_EQ(s.initial_flow.speed, 0.5);

  ASSERT_EQ(s.bodies.size(), 4u);
  const BodySpec& w = s.bodies[0];
  EXPECT_EQ(w.name, "wedge");
  EXPECT_EQ(w.shape.type, ShapeType::wedge);
  EXPECT_EQ(w.shape.deadrise_deg, 25.0);
  EXPECT_EQ(w.shape.breadth, 0.4);
  EXPECT_EQ(w.shape.height, 0.25);
  EXPECT_EQ(w.position, (Vec3d{2.0, 1.2, 0.0}));
  EXPECT_EQ(w.angle_deg, 5.0);
  EXPECT_EQ(w.mass, 120.0);
  EXPECT_FALSE(w.density.has_value());
  EXPECT_EQ(w.motion, MotionType::prescribed);
  EXPECT_EQ(w.velocity, (Vec3d{0.0, -6.15, 0.0}));
  EXPECT_EQ(w.angular_velocity, 0.1);
  EXPECT_EQ(w.dofs, (std::array<bool, 3>{false, true, false}));
  EXPECT_EQ(w.centre_of_mass, (Vec3d{0.0, 0.1, 0.0}));
  EXPECT_EQ(w.moment_of_inertia, 3.5);
  EXPECT_EQ(w.source_location, "every.toml:34:1");

  EXPECT_EQ(s.bodies[1].shape.type, ShapeType::box);
  EXPECT_EQ(s.bodies[1].shape.size, (Vec3d{0.3, 0.2, 0.0}));
  EXPECT_EQ(s.bodies[1].density, 500.0);
  EXPECT_EQ(s.bodies[2].shape.type, ShapeType::cylinder);
  EXPECT_EQ(s.bodies[2].shape.diameter, 0.3);
  EXPECT_EQ(s.bodies[2].motion, MotionType::fixed);
  EXPECT_EQ(s.bodies[3].shape.type, ShapeType::polygon);
  EXPECT_EQ(s.bodies[3].shape.points,
            (std::vector<Vec2d>{{0.0, 0.0}, {0.2, 0.0}, {0.1, 0.15}}));
  EXPECT_EQ(s.bodies[3].dofs, (std::array<bool, 3>{false, false, false}));

  ASSERT_EQ(s.moorings.size(), 1u);
  const MooringSpec& m = s.moorings[0];
  EXPECT_EQ(m.body, "cyl");
  EXPECT_EQ(m.anchor, (Vec3d{3.0, 0.0, 0.0}));
  EXPECT_EQ(m.attachment, (Vec3d{0.0, -0.15, 0.0}));
  EXPECT_EQ(m.slack, 0.05);
  EXPECT_EQ(m.stiffness, 1.5e4);
  EXPECT_EQ(m.damping, 10.0);
  EXPECT_EQ(m.source_location, "every.toml:67:1");

  ASSERT_EQ(s.paddles.size(), 1u);
  const PaddleSpec& p = s.paddles[0];
  EXPECT_EQ(p.type, PaddleType::flap);
  EXPECT_EQ(p.x, 0.3);
  EXPECT_EQ(p.wave_height, 0.15);
  EXPECT_EQ(p.period, 1.5);
  EXPECT_EQ(p.ramp, 1.0);
  EXPECT_EQ(p.hinge_y, 0.2);
  EXPECT_TRUE(p.second_order);

  ASSERT_EQ(s.damping_zones.size(), 1u);
  EXPECT_EQ(s.damping_zones[0].x, (Vec2d{3.0, 4.0}));
  EXPECT_EQ(s.damping_zones[0].strength, 2.0);

  ASSERT_TRUE(s.beach.has_value());
  EXPECT_EQ(s.beach->toe_x, 2.5);
  EXPECT_EQ(s.beach->slope, 0.2);

  ASSERT_EQ(s.gauges.size(), 1u);
  EXPECT_EQ(s.gauges[0].name, "g1");
  EXPECT_EQ(s.gauges[0].x, 1.5);
  ASSERT_EQ(s.probes.size(), 2u);
  EXPECT_EQ(s.probes[1].on, ProbeMount::wall);
  EXPECT_EQ(s.probes[1].diameter, 0.004);
  EXPECT_EQ(s.probes[0].on, ProbeMount::water);
  EXPECT_EQ(s.probes[0].name, "p1");
  EXPECT_EQ(s.probes[0].position, (Vec3d{1.0, 0.5, 0.0}));
  EXPECT_EQ(s.probes[0].source_location, "every.toml:96:1");

  ASSERT_TRUE(s.reference.has_value());
  EXPECT_EQ(s.reference->kind, ReferenceKind::hydrostatic_pressure);
}

// design.md's example is consistent except that its damping zone and beach lie
// beyond its 3 m tank; with a longer tank it loads as written.
TEST(SceneParse, DesignExample) {
  const CaseError e = test::load_error(test::design_example);
  EXPECT_EQ(e.key, "damping_zone[0].x");
  EXPECT_EQ(e.line, 52);
  EXPECT_EQ(e.column, 5);
  EXPECT_NE(e.message.find("outside the tank [0, 3]"), std::string::npos) << e.what();

  const Scene s = load_case_string(test::design_example, "design.toml", {"tank.size=[8.0, 2.5]"});
  EXPECT_EQ(s.case_settings.name, "buoyant-cylinder");
  EXPECT_EQ(s.case_settings.end_time, 3.0);
  EXPECT_EQ(s.fluid.spacing, 0.02);
  EXPECT_EQ(s.tank.water_depth, 1.5);
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].shape.type, ShapeType::cylinder);
  EXPECT_EQ(s.bodies[0].shape.diameter, 0.5);
  EXPECT_EQ(s.bodies[0].density, 250.0);
  ASSERT_EQ(s.moorings.size(), 1u);
  EXPECT_EQ(s.moorings[0].stiffness, 2.0e4);
  ASSERT_EQ(s.paddles.size(), 1u);
  EXPECT_EQ(s.paddles[0].type, PaddleType::piston);
  ASSERT_EQ(s.damping_zones.size(), 1u);
  EXPECT_EQ(s.damping_zones[0].x, (Vec2d{4.0, 6.0}));
  ASSERT_TRUE(s.beach.has_value());
  EXPECT_EQ(s.beach->slope, 0.1);
  EXPECT_EQ(s.gauges[0].x, 2.5);
  EXPECT_EQ(s.probes[0].position, (Vec3d{1.5, 0.5, 0.0}));
}

// The example straight from ../shared/design.md, where that file is present.
TEST(SceneParse, DesignDocExampleIsTheOneTested) {
  const std::filesystem::path doc =
      std::filesystem::path(FLOTSAM_SOURCE_DIR) / ".." / "shared" / "design.md";
  std::ifstream in(doc);
  if (!in) GTEST_SKIP() << "no " << doc;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto section = text.find("Case files (TOML");
  ASSERT_NE(section, std::string::npos);
  const auto start = text.find("```toml\n", section);
  ASSERT_NE(start, std::string::npos);
  const auto end = text.find("```", start + 8);
  const std::string example = text.substr(start + 8, end - start - 8);
  EXPECT_EQ(example, test::design_example);
}

// Standard [fluid.viscosity] tables work as well as inline ones.
TEST(SceneParse, SubTablesAsStandardTables) {
  const Scene s = load_case_string(R"([fluid]
spacing = 0.05
[fluid.viscosity]
model = "laminar_sps"
nu = 1e-5
[tank]
size = [2, 1]
water_depth = 0.5
)",
                                   "t.toml");
  EXPECT_EQ(s.fluid.viscosity.model, ViscosityModel::laminar_sps);
  EXPECT_EQ(s.fluid.viscosity.nu, 1e-5);
  EXPECT_EQ(s.tank.size, (Vec3d{2.0, 1.0, 0.0}));  // integers in a vec2
}

// [[water]] blocks alone are enough water; periodic takes both axes.
TEST(SceneParse, WaterBlocksWithoutStillWater) {
  const Scene s = load_case_string(R"([fluid]
spacing = 0.01
[tank]
size = [1.0, 1.0]
periodic = ["x", "y"]
[[water]]
min = [0, 0]
max = [1, 1]
[initial_flow]
type = "taylor_green"
)",
                                   "tg.toml");
  EXPECT_EQ(s.tank.water_depth, 0.0);
  EXPECT_EQ(s.tank.periodic, (std::array<bool, 3>{true, true, false}));
  EXPECT_EQ(s.initial_flow.speed, 1.0);
}

// [fluid].shifting model "sun_2017" (delta-plus-SPH shifting): its coefficient
// is fixed by the paper, so `coefficient` belongs to "fickian" only.
TEST(SceneParse, ShiftingSun2017) {
  const Scene s = load_case_string(R"([fluid]
spacing = 0.05
shifting = { model = "sun_2017" }
[tank]
size = [2.0, 1.0]
water_depth = 0.5
)",
                                   "sun.toml");
  EXPECT_EQ(s.fluid.shifting.model, ShiftingModel::sun_2017);
  EXPECT_EQ(s.fluid.spacing, 0.05);
  try {
    load_case_string("[fluid]\nspacing = 0.05\nshifting = { model = \"sun_2017\", coefficient = 3.0 }\n"
                     "[tank]\nsize = [2.0, 1.0]\n", "sun.toml");
    ADD_FAILURE() << "coefficient accepted with sun_2017";
  } catch (const CaseError& e) {
    EXPECT_NE(e.message.find("does not apply when fluid.shifting.model = \"sun_2017\""), std::string::npos)
        << e.message;
  }
}

// load_case_file reads the file, records its path and text.
TEST(SceneParse, LoadsFromFile) {
  const auto path = std::filesystem::temp_directory_path() / "flotsam_scene_test_case.toml";
  {
    std::ofstream out(path);
    out << test::every_key_case;
  }
  const Scene s = load_case_file(path.string(), {"case.end_time=1.5"});
  std::filesystem::remove(path);
  EXPECT_EQ(s.source_path, path.string());
  EXPECT_EQ(s.source_text, test::every_key_case);  // the file as read, not as overridden
  EXPECT_EQ(s.case_settings.end_time, 1.5);
  EXPECT_EQ(s.bodies[0].source_location, path.string() + ":34:1");
}

}  // namespace
}  // namespace flotsam
