// 3D cases: the dimension from tank.size (or case.dimension), three-component
// vectors, the 3D-only keys and shapes, defaults, save and --set; and the
// errors for mixing dimensions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/case_file.hpp"
#include "scene_compare.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

using test::load_error;

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

// Every vector key with three components, and every 3D-only key.
constexpr std::string_view three_d_case = R"([case]
name = "three-d"

[fluid]
spacing = 0.05
gravity = [0.1, 0.0, -9.0]

[tank]
size = [2.0, 1.0, 1.5]
water_depth = 0.6
periodic = ["x", "z"]

[[water]]
min = [0.0, 0.0, 0.6]
max = [0.4, 1.0, 1.2]
velocity = [0.1, 0.2, -0.3]

[[body]]
name = "ball"
shape = { type = "sphere", diameter = 0.2 }
position = [1.0, 0.5, 0.8]
orientation = [10.0, 20.0, 30.0]
density = 500.0
velocity = [0.0, 0.0, -1.0]
angular_velocity = [0.1, 0.2, 0.3]
dofs = ["x", "z", "pitch"]
centre_of_mass = [0.0, 0.0, -0.01]

[[body]]
name = "crate"
shape = { type = "box", size = [0.2, 0.3, 0.1] }
position = [0.5, 0.5, 1.0]
mass = 3.0
motion = "prescribed"
prescribed = { type = "sinusoid", amplitude = [0.0, 0.01, 0.05], period = 1.0 }

[[body]]
name = "drum"
shape = { type = "cylinder", diameter = 0.2, length = 0.4, axis = [1.0, 0.0, 0.0] }
position = [1.5, 0.5, 0.7]
density = 300.0

[[body]]
name = "keel"
shape = { type = "wedge", deadrise_deg = 30, breadth = 0.3, height = 0.2, length = 0.5 }
position = [1.0, 0.5, 1.1]
mass = 10.0
motion = "fixed"

[[body]]
name = "hull"
shape = { type = "mesh", file = "meshes/hull.stl" }
position = [1.6, 0.3, 1.0]
density = 400.0

[[mooring]]
body = "ball"
anchor = [1.0, 0.5, 0.0]
attachment = [0.0, 0.0, -0.1]
stiffness = 100.0

[[gauge]]
name = "g1"
x = 0.5
y = 0.25

[[probe]]
name = "p1"
position = [0.2, 0.3, 0.1]
)";

// The smallest 3D case.
constexpr std::string_view minimal_3d = R"([fluid]
spacing = 0.05

[tank]
size = [2.0, 1.0, 1.0]
water_depth = 0.5
)";

std::string with_minimal_3d(std::string_view extra) {
  return std::string(minimal_3d) + "\n" + std::string(extra);
}

// The error's position and key.
void expect_at(const CaseError& e, int line, int column, const std::string& key) {
  EXPECT_EQ(e.file, "case.toml") << e.what();
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.column, column) << e.what();
  EXPECT_EQ(e.key, key) << e.what();
}

TEST(Scene3D, EveryKeyReachesItsField) {
  const Scene s = load_case_string(three_d_case, "cases/three_d.toml");
  EXPECT_EQ(s.dimension(), 3);
  EXPECT_EQ(s.fluid.gravity, (Vec3d{0.1, 0.0, -9.0}));
  EXPECT_EQ(s.tank.size, (Vec3d{2.0, 1.0, 1.5}));
  EXPECT_EQ(s.tank.periodic, (std::array<bool, 3>{true, false, true}));
  ASSERT_EQ(s.water.size(), 1u);
  EXPECT_EQ(s.water[0].min, (Vec3d{0.0, 0.0, 0.6}));
  EXPECT_EQ(s.water[0].max, (Vec3d{0.4, 1.0, 1.2}));
  EXPECT_EQ(s.water[0].velocity, (Vec3d{0.1, 0.2, -0.3}));

  ASSERT_EQ(s.bodies.size(), 5u);
  const BodySpec& ball = s.bodies[0];
  EXPECT_EQ(ball.shape.type, ShapeType::sphere);
  EXPECT_EQ(ball.shape.diameter, 0.2);
  EXPECT_EQ(ball.position, (Vec3d{1.0, 0.5, 0.8}));
  EXPECT_EQ(ball.orientation, (Vec3d{10.0, 20.0, 30.0}));
  EXPECT_EQ(ball.velocity, (Vec3d{0.0, 0.0, -1.0}));
  EXPECT_EQ(ball.angular_velocity_3d, (Vec3d{0.1, 0.2, 0.3}));
  EXPECT_EQ(ball.angular_velocity, 0.0);  // the 2D field is untouched
  EXPECT_EQ(ball.dofs_3d, (std::array<bool, 6>{true, false, true, false, true, false}));
  EXPECT_EQ(ball.centre_of_mass, (Vec3d{0.0, 0.0, -0.01}));

  const BodySpec& crate = s.bodies[1];
  EXPECT_EQ(crate.shape.size, (Vec3d{0.2, 0.3, 0.1}));
  EXPECT_EQ(crate.prescribed.amplitude, (Vec3d{0.0, 0.01, 0.05}));
  EXPECT_EQ(crate.dofs_3d, (std::array<bool, 6>{true, true, true, true, true, true}));  // default

  const BodySpec& drum = s.bodies[2];
  EXPECT_EQ(drum.shape.length, 0.4);
  EXPECT_EQ(drum.shape.axis, (Vec3d{1.0, 0.0, 0.0}));

  const BodySpec& keel = s.bodies[3];
  EXPECT_EQ(keel.shape.type, ShapeType::wedge);
  EXPECT_EQ(keel.shape.length, 0.5);
  EXPECT_EQ(keel.shape.axis, (Vec3d{0.0, 1.0, 0.0}));  // default (not a cylinder)

  const BodySpec& hull = s.bodies[4];
  EXPECT_EQ(hull.shape.type, ShapeType::mesh);
  EXPECT_EQ(hull.shape.file, "meshes/hull.stl");
  EXPECT_EQ(hull.shape.resolved_file, "cases/meshes/hull.stl");

  ASSERT_EQ(s.moorings.size(), 1u);
  EXPECT_EQ(s.moorings[0].anchor, (Vec3d{1.0, 0.5, 0.0}));
  EXPECT_EQ(s.moorings[0].attachment, (Vec3d{0.0, 0.0, -0.1}));
  ASSERT_EQ(s.gauges.size(), 1u);
  EXPECT_EQ(s.gauges[0].x, 0.5);
  EXPECT_EQ(s.gauges[0].y, 0.25);
  ASSERT_EQ(s.probes.size(), 1u);
  EXPECT_EQ(s.probes[0].position, (Vec3d{0.2, 0.3, 0.1}));
}

// z is up in 3D: gravity defaults along -z there, along -y in 2D.
TEST(Scene3D, DefaultGravityFollowsTheDimension) {
  EXPECT_EQ(load_case_string(minimal_3d, "m.toml").fluid.gravity, (Vec3d{0.0, 0.0, -9.81}));
  EXPECT_EQ(load_case_string(test::minimal_case, "m.toml").fluid.gravity, (Vec3d{0.0, -9.81, 0.0}));
  EXPECT_EQ(make_scene(3).fluid.gravity, (Vec3d{0.0, 0.0, -9.81}));
  EXPECT_EQ(make_scene(3).dimension(), 3);
  EXPECT_EQ(make_scene(2).fluid.gravity, Scene{}.fluid.gravity);
  EXPECT_EQ(Scene{}.dimension(), 2);
}

// case.dimension may say it; it must agree with tank.size.
TEST(Scene3D, CaseDimensionKey) {
  EXPECT_EQ(load_case_string("[case]\ndimension = 3\n" + std::string(minimal_3d), "m.toml").dimension(), 3);
  EXPECT_EQ(load_case_string("[case]\ndimension = 2\n" + std::string(test::minimal_case), "m.toml").dimension(), 2);
  const CaseError e = load_error("[case]\ndimension = 4\n" + std::string(test::minimal_case));
  expect_at(e, 2, 13, "case.dimension");
  EXPECT_EQ(e.message, "expected a value in [2, 3], got 4");
}

TEST(Scene3D, CaseDimensionDisagreeingWithTankSize) {
  const CaseError e = load_error("[case]\ndimension = 3\n" + std::string(test::minimal_case));
  expect_at(e, 7, 8, "tank.size");
  EXPECT_TRUE(contains(e.message, "tank.size has 2 components")) << e.what();
  EXPECT_TRUE(contains(e.message, "case.dimension = 3")) << e.what();
}

TEST(Scene3D, PtoTakesA3DDof) {
  const std::string text = std::string(three_d_case) + "\n[[pto]]\nbody = \"ball\"\ndof = \"pitch\"\ndamping = 3.0\nstiffness = 20.0\n";
  const Scene s = load_case_string(text, "three_d.toml");
  ASSERT_EQ(s.ptos.size(), 1u);
  EXPECT_EQ(s.ptos[0].body, "ball");
  EXPECT_EQ(s.ptos[0].dof_3d, PtoDof3D::pitch);
  EXPECT_EQ(s.ptos[0].damping, 3.0);
  EXPECT_EQ(s.ptos[0].stiffness, 20.0);
  // "rotation" is a 2D dof; "roll" is not free on the ball
  const std::string from = "dof = \"pitch\"";
  for (const auto& [dof, expect] : {std::pair{"dof = \"rotation\"", "\"roll\", \"pitch\", \"yaw\""},
                                    std::pair{"dof = \"roll\"", "dof \"roll\" is not free on body 'ball'"}}) {
    std::string bad = text;
    bad.replace(bad.find(from), from.size(), dof);
    const CaseError e = test::load_error(bad);
    EXPECT_EQ(e.key, "pto[0].dof") << e.what();
    EXPECT_TRUE(contains(e.message, expect)) << e.what();
  }
}

TEST(Scene3D, HingesAre2DOnly) {
  const std::string text = std::string(three_d_case) + "\n[[hinge]]\nbody = \"ball\"\npoint = [1.0, 0.5, 0.3]\n";
  const CaseError e = test::load_error(text);
  EXPECT_EQ(e.key, "hinge[0].body") << e.what();
  EXPECT_TRUE(contains(e.message, "hinges are 2D only for now")) << e.what();
}

TEST(Scene3D, RoundTripIsExact) {
  const Scene s = load_case_string(three_d_case, "three_d.toml");
  const std::string saved = save_case(s);
  const Scene back = load_case_string(saved, "saved.toml");
  EXPECT_TRUE(test::same_scene(s, back)) << saved;
  EXPECT_EQ(save_case(back), saved);  // saving is stable
  EXPECT_EQ(back.dimension(), 3);
  {
    const Scene p = load_case_string(std::string(three_d_case) + "\n[[pto]]\nbody = \"ball\"\ndof = \"pitch\"\ndamping = 3.0\n", "p.toml");
    const Scene q = load_case_string(save_case(p), "saved.toml");
    EXPECT_TRUE(test::same_scene(p, q));
    EXPECT_EQ(q.ptos.at(0).dof_3d, PtoDof3D::pitch);
  }
  EXPECT_TRUE(contains(saved, "z up, 3D")) << saved;
  EXPECT_TRUE(contains(saved, "size = [2.0, 1.0, 1.5]")) << saved;
  EXPECT_TRUE(contains(saved, "dofs = [\"x\", \"z\", \"pitch\"]")) << saved;
  EXPECT_TRUE(contains(saved, "angular_velocity = [0.1, 0.2, 0.3]")) << saved;
  EXPECT_TRUE(contains(saved, "file = \"meshes/hull.stl\"")) << saved;
  EXPECT_FALSE(contains(saved, "angle_deg")) << saved;  // 2D keys are not written
}

// Numbers that need all 17 digits, in a scene built in code.
TEST(Scene3D, RoundTripOfASceneBuiltInCode) {
  Scene s = make_scene(3);
  s.fluid.spacing = 0.05;
  s.tank.size = {1.0 / 3.0 * 6.0, 1.1, 0.1 + 0.2 + 0.9};
  s.tank.water_depth = 0.5;
  BodySpec b;
  b.name = "b";
  b.shape.type = ShapeType::box;
  b.shape.size = {0.1, 0.2, 1.0 / 7.0};
  b.position = {1.0, 0.5, 0.1 + 0.2};
  b.orientation = {0.0, 0.0, 1.0 / 3.0};
  b.mass = 2.0;
  b.dofs_3d = {false, false, true, false, false, true};
  s.bodies.push_back(b);
  const std::string saved = save_case(s);
  EXPECT_TRUE(test::same_scene(s, load_case_string(saved, "saved.toml"))) << saved;
}

// A 2D case writes no 3D key and no z component.
TEST(Scene3D, TwoDimensionalSaveHasNo3DKeys) {
  const std::string saved = save_case(load_case_string(test::every_key_case, "every.toml"));
  EXPECT_TRUE(contains(saved, "y up, 2D")) << saved;
  EXPECT_TRUE(contains(saved, "angular_velocity = 0.1")) << saved;
  EXPECT_TRUE(contains(saved, "dimension = 2")) << saved;
  for (const std::string_view key : {"orientation =", "length =", "axis =", "\"roll\"", "\ny = "}) {
    EXPECT_FALSE(contains(saved, key)) << key << " in\n" << saved;
  }
}

TEST(Scene3D, OverridesOnVectors) {
  const Scene s = load_case_string(three_d_case, "three_d.toml",
                                   {"body.ball.position=[1.1, 0.4, 0.9]", "fluid.gravity=[0, 0, -10]",
                                    "body.ball.angular_velocity=[1, 2, 3]", "tank.periodic=[\"z\"]",
                                    "body.ball.dofs=[\"yaw\"]", "gauge.g1.y=0.75"});
  EXPECT_EQ(s.bodies[0].position, (Vec3d{1.1, 0.4, 0.9}));
  EXPECT_EQ(s.fluid.gravity, (Vec3d{0.0, 0.0, -10.0}));
  EXPECT_EQ(s.bodies[0].angular_velocity_3d, (Vec3d{1.0, 2.0, 3.0}));
  EXPECT_EQ(s.tank.periodic, (std::array<bool, 3>{false, false, true}));
  EXPECT_EQ(s.bodies[0].dofs_3d, (std::array<bool, 6>{false, false, false, false, false, true}));
  EXPECT_EQ(s.gauges[0].y, 0.75);
}

TEST(Scene3D, OverrideWithTooFewComponents) {
  const CaseError e = load_error(three_d_case, {"body.ball.position=[1.0, 0.5]"});
  EXPECT_EQ(e.file, "--set body.ball.position=[1.0, 0.5]");
  EXPECT_EQ(e.key, "body.ball.position");
  EXPECT_EQ(e.message, "body.ball.position has 2 components but this case is 3D (tank.size has 3)");
}

// A vector key with the other dimension's number of components.
TEST(Scene3D, MixedDimensions) {
  const CaseError e = load_error(with_minimal_3d(R"([[body]]
name = "b"
shape = { type = "sphere", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(e, 11, 12, "body.b.position");
  EXPECT_EQ(e.message, "body.b.position has 2 components but this case is 3D (tank.size has 3)");

  const CaseError f = load_error(test::with_minimal("[[probe]]\nname = \"p\"\nposition = [1.0, 0.5, 0.2]\n"));
  expect_at(f, 10, 12, "probe.p.position");
  EXPECT_EQ(f.message, "probe.p.position has 3 components but this case is 2D (tank.size has 2)");

  // Before the tank: the dimension is known from tank.size all the same
  const CaseError g = load_error("[fluid]\nspacing = 0.05\ngravity = [0.0, -9.81]\n[tank]\nsize = [2.0, 1.0, 1.0]\n");
  expect_at(g, 3, 11, "fluid.gravity");
  EXPECT_EQ(g.message, "fluid.gravity has 2 components but this case is 3D (tank.size has 3)");

  const CaseError h = load_error("[case]\ndimension = 3\n" + with_minimal_3d("[[water]]\nmin = [0.0, 0.0]\nmax = [1, 1, 1]\n"));
  EXPECT_EQ(h.key, "water[0].min");
  EXPECT_EQ(h.message, "water[0].min has 2 components but this case is 3D (case.dimension = 3)");

  const CaseError i = load_error(with_minimal_3d("[[water]]\nmin = [0.0]\nmax = [1, 1, 1]\n"));
  EXPECT_EQ(i.message, "expected an array of 3 numbers [x, y, z], got an array of 1 element");
}

TEST(Scene3D, MooringPointsTakeThreeComponents) {
  const std::string body = R"([[body]]
name = "b"
shape = { type = "sphere", diameter = 0.2 }
position = [1.0, 0.5, 0.5]
density = 500.0

[[mooring]]
body = "b"
)";
  const Scene s = load_case_string(with_minimal_3d(body + "anchor = [1.0, 0.5, 0.0]\nattachment = [0.0, 0.0, -0.1]\n"
                                                          "stiffness = 100.0\n"),
                                   "case.toml");
  ASSERT_EQ(s.moorings.size(), 1u);
  EXPECT_EQ(s.moorings[0].anchor, (Vec3d{1.0, 0.5, 0.0}));
  EXPECT_EQ(s.moorings[0].attachment, (Vec3d{0.0, 0.0, -0.1}));

  const CaseError e = load_error(with_minimal_3d(body + "anchor = [1.0, 0.0]\nstiffness = 100.0\n"));
  expect_at(e, 16, 10, "mooring[0].anchor");
  EXPECT_EQ(e.message, "mooring[0].anchor has 2 components but this case is 3D (tank.size has 3)");
  const CaseError f =
      load_error(with_minimal_3d(body + "anchor = [1.0, 0.5, 0.0]\nattachment = [0, 0, 0, 1]\nstiffness = 100.0\n"));
  expect_at(f, 17, 14, "mooring[0].attachment");
  EXPECT_EQ(f.message, "expected an array of 3 numbers [x, y, z], got an array of 4 elements");
}

TEST(Scene3D, TwoDimensionalKeyInA3DCase) {
  const CaseError e = load_error(with_minimal_3d(R"([[body]]
name = "b"
shape = { type = "sphere", diameter = 0.2 }
position = [1.0, 0.5, 0.5]
angle_deg = 10.0
density = 500.0
)"));
  expect_at(e, 12, 1, "body.b.angle_deg");
  EXPECT_EQ(e.message, "'angle_deg' is a 2D key, but this case is 3D (tank.size has 3); "
                       "a 3D body takes orientation = [roll, pitch, yaw] (deg)");
}

// A 3D paddle takes the 2D paddle's keys, but not the flap's hinge height
// (the 2D y; a 3D flap is hinged on the floor), and its x is one number.
TEST(Scene3D, PaddleKeysInA3DCase) {
  const Scene s = load_case_string(with_minimal_3d("[[paddle]]\ntype = \"flap\"\nx = 0.2\nwave_height = 0.1\n"
                                                   "period = 1.5\nramp = 1.0\n"),
                                   "case.toml");
  ASSERT_EQ(s.paddles.size(), 1u);
  EXPECT_EQ(s.paddles[0].type, PaddleType::flap);
  EXPECT_EQ(s.paddles[0].period, 1.5);
  const CaseError e = load_error(with_minimal_3d("[[paddle]]\ntype = \"flap\"\nwave_height = 0.1\nperiod = 1\n"
                                                 "hinge_y = 0.0\n"));
  expect_at(e, 12, 1, "paddle[0].hinge_y");
  EXPECT_EQ(e.message, "'hinge_y' is a 2D key, but this case is 3D (tank.size has 3); "
                       "a 3D flap is hinged on the floor, its hinge line along y");
  const CaseError x = load_error(with_minimal_3d("[[paddle]]\nx = [0.2, 0.0, 0.0]\nwave_height = 0.1\nperiod = 1\n"));
  EXPECT_EQ(x.key, "paddle[0].x") << x.what();
  EXPECT_EQ(x.line, 9) << x.what();
}

TEST(Scene3D, ThreeDimensionalKeysInA2DCase) {
  const CaseError e = load_error(test::with_minimal(R"([[body]]
name = "b"
shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
orientation = [0.0, 0.0, 10.0]
density = 500.0
)"));
  expect_at(e, 12, 1, "body.b.orientation");
  EXPECT_EQ(e.message, "'orientation' is a 3D key, but this case is 2D (tank.size has 2); a 2D body takes angle_deg (deg)");

  const CaseError f = load_error(test::with_minimal(R"([[body]]
name = "b"
shape = { type = "cylinder", diameter = 0.2, length = 1.0 }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(f, 10, 46, "body.b.shape.length");
  EXPECT_TRUE(contains(f.message, "'shape.length' is a 3D key, but this case is 2D")) << f.what();

  const CaseError g = load_error(test::with_minimal("[[gauge]]\nname = \"g\"\nx = 1.0\ny = 0.5\n"));
  expect_at(g, 11, 1, "gauge.g.y");
  EXPECT_TRUE(contains(g.message, "'y' is a 3D key, but this case is 2D")) << g.what();
}

// The same key in both dimensions with different values: dofs, angular_velocity.
TEST(Scene3D, KeysOfBothDimensionsTakeTheirOwnValues) {
  const std::string body = "[[body]]\nname = \"b\"\nshape = { type = \"box\", size = [0.2, 0.2, 0.2] }\n"
                           "position = [1.0, 0.5, 0.5]\ndensity = 500.0\n";
  const CaseError e = load_error(with_minimal_3d(body + "dofs = [\"x\", \"rotation\"]\n"));
  EXPECT_EQ(e.key, "body.b.dofs");
  EXPECT_TRUE(contains(e.message, "expected one of \"x\", \"y\", \"z\", \"roll\", \"pitch\", \"yaw\", got \"rotation\""))
      << e.what();
  const CaseError f = load_error(with_minimal_3d(body + "angular_velocity = 0.5\n"));
  EXPECT_EQ(f.key, "body.b.angular_velocity");
  EXPECT_EQ(f.message, "expected an array of 3 numbers [x, y, z], got a number");
  const CaseError g = load_error(test::with_minimal(
      "[[body]]\nname = \"b\"\nshape = { type = \"box\", size = [0.2, 0.2] }\nposition = [1.0, 0.5]\n"
      "density = 500.0\ndofs = [\"x\", \"roll\"]\n"));
  EXPECT_TRUE(contains(g.message, "expected one of \"x\", \"y\", \"rotation\", got \"roll\"")) << g.what();
}

TEST(Scene3D, PeriodicZIn2D) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\n[tank]\nsize = [2.0, 1.0]\nwater_depth = 0.5\n"
                                 "periodic = [\"x\", \"z\"]\n");
  expect_at(e, 6, 18, "tank.periodic");
  EXPECT_EQ(e.message, "\"z\" is for 3D cases only, but this case is 2D (tank.size has 2); expected one of \"x\", \"y\"");
}

TEST(Scene3D, SphereIn2DAndPolygonIn3D) {
  const CaseError e = load_error(test::with_minimal(R"([[body]]
name = "b"
shape = { type = "sphere", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(e, 10, 18, "body.b.shape.type");
  EXPECT_EQ(e.message, "\"sphere\" is for 3D cases only, but this case is 2D (tank.size has 2); "
                       "expected one of \"wedge\", \"cylinder\", \"box\", \"polygon\"");
  const CaseError f = load_error(with_minimal_3d(R"([[body]]
name = "b"
shape = { type = "polygon", points = [[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]] }
position = [1.0, 0.5, 0.5]
density = 500.0
)"));
  expect_at(f, 10, 18, "body.b.shape.type");
  EXPECT_EQ(f.message, "\"polygon\" is for 2D cases only, but this case is 3D (tank.size has 3); "
                       "expected one of \"wedge\", \"cylinder\", \"box\", \"sphere\", \"mesh\"");
}

TEST(Scene3D, RequiredKeysOf3D) {
  const CaseError e = load_error(with_minimal_3d("[[gauge]]\nname = \"g\"\nx = 1.0\n"));
  EXPECT_EQ(e.key, "gauge.g.y");
  EXPECT_TRUE(contains(e.message, "missing required key 'y' in [[gauge]]")) << e.what();
  const CaseError f = load_error(with_minimal_3d(
      "[[body]]\nname = \"b\"\nshape = { type = \"cylinder\", diameter = 0.2 }\nposition = [1.0, 0.5, 0.5]\n"
      "density = 500.0\n"));
  EXPECT_EQ(f.key, "body.b.shape.length");
  const CaseError g = load_error(with_minimal_3d(
      "[[body]]\nname = \"b\"\nshape = { type = \"mesh\" }\nposition = [1.0, 0.5, 0.5]\ndensity = 500.0\n"));
  EXPECT_EQ(g.key, "body.b.shape.file");
}

// Validation in 3D: the tank's height is its z side; bodies must fit.
TEST(Scene3D, ValidationUsesTheThirdAxis) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\n[tank]\nsize = [2.0, 3.0, 1.0]\nwater_depth = 1.5\n");
  EXPECT_EQ(e.key, "tank.water_depth");
  EXPECT_TRUE(contains(e.message, "tank height 1")) << e.what();
  const CaseError f = load_error(with_minimal_3d(
      "[[body]]\nname = \"b\"\nshape = { type = \"box\", size = [0.2, 0.2, 0.4] }\nposition = [1.0, 0.5, 0.9]\n"
      "density = 500.0\n"));
  EXPECT_EQ(f.key, "body.b.position");
  EXPECT_TRUE(contains(f.message, "does not fit in the tank")) << f.what();
  const CaseError g = load_error(with_minimal_3d("[[probe]]\nname = \"p\"\nposition = [1.0, 0.5, 1.5]\n"));
  EXPECT_EQ(g.key, "probe.p.position");
  EXPECT_TRUE(contains(g.message, "[1, 0.5, 1.5] is outside the tank [0, 2] x [0, 1] x [0, 1]")) << g.what();
}

}  // namespace
}  // namespace flotsam

namespace flotsam {
namespace {

// [view] (3D): the camera's keys reach the scene, save and load back; unset
// keys stay unset (framed by the renderer)
TEST(Scene3D, ViewKeys) {
  const Scene s = load_case_string(with_minimal_3d("[view]\nprojection = \"orthographic\"\nposition = [1.0, -3.0, 2.0]\n"
                                                   "up = [0.0, 0.1, 1.0]\nheight = 1.5\n"),
                                   "case.toml");
  ASSERT_TRUE(s.view.has_value());
  EXPECT_EQ(s.view->projection, ProjectionType::orthographic);
  EXPECT_EQ(s.view->position, (Vec3d{1.0, -3.0, 2.0}));
  EXPECT_FALSE(s.view->target.has_value());
  EXPECT_EQ(s.view->up, (Vec3d{0.0, 0.1, 1.0}));
  EXPECT_FALSE(s.view->target.has_value());
  EXPECT_EQ(s.view->height, 1.5);
  const Scene back = load_case_string(save_case(s), "saved.toml");
  ASSERT_TRUE(back.view.has_value());
  EXPECT_EQ(back.view->position, s.view->position);
  EXPECT_EQ(back.view->height, s.view->height);
  EXPECT_EQ(back.view->fov_deg, 30.0);
  EXPECT_FALSE(load_case_string(with_minimal_3d(""), "case.toml").view.has_value());
  // --set makes the table
  const Scene o = load_case_string(with_minimal_3d(""), "case.toml", {"view.fov_deg=45"});
  ASSERT_TRUE(o.view.has_value());
  EXPECT_EQ(o.view->fov_deg, 45.0);
}

// A camera that cannot look, a perspective height, a field of view out of
// range, a 2D [view]: errors at the key, file:line:column
TEST(Scene3D, ViewErrors) {
  const CaseError up = load_error(with_minimal_3d("[view]\nup = [0.0, 0.0, 0.0]\n"));
  expect_at(up, 9, 6, "view.up");
  EXPECT_EQ(up.message, "up must not be [0, 0, 0]");
  const CaseError along = load_error(with_minimal_3d("[view]\nposition = [1.0, 0.5, 4.0]\ntarget = [1.0, 0.5, 0.0]\n"));
  expect_at(along, 8, 1, "view.up");  // not given: where its table is
  EXPECT_NE(along.message.find("along the line of sight"), std::string::npos) << along.message;
  const CaseError same = load_error(with_minimal_3d("[view]\nposition = [1.0, 0.5, 0.5]\n"));
  expect_at(same, 9, 12, "view.position");
  EXPECT_NE(same.message.find("is at the target [1, 0.5, 0.5]"), std::string::npos) << same.message;
  const CaseError height = load_error(with_minimal_3d("[view]\nheight = 2.0\n"));
  expect_at(height, 9, 10, "view.height");
  const CaseError fov = load_error(with_minimal_3d("[view]\nfov_deg = 180.0\n"));
  expect_at(fov, 9, 11, "view.fov_deg");
  const CaseError proj = load_error(with_minimal_3d("[view]\nprojection = \"fisheye\"\n"));
  expect_at(proj, 9, 14, "view.projection");
  const CaseError two_d = load_error(test::with_minimal("[view]\nfov_deg = 40.0\n"));
  EXPECT_EQ(two_d.key, "view.fov_deg");
  EXPECT_NE(two_d.message.find("[view] is for 3D cases"), std::string::npos) << two_d.message;
}

// [view] water, surface_color and slice (render/water_3d.hpp): they reach
// the scene and save and load back; unset: the free surface coloured by the
// field, no slice; a slice outside the tank, its `at` without a normal and
// unknown names are errors at the key
TEST(Scene3D, ViewWaterAndSliceKeys) {
  const Scene s = load_case_string(
      with_minimal_3d("[view]\nwater = \"particles\"\nsurface_color = \"plain\"\nslice = { normal = \"y\", at = 0.25 }\n"),
      "case.toml");
  ASSERT_TRUE(s.view.has_value());
  EXPECT_EQ(s.view->water, WaterLook::particles);
  EXPECT_EQ(s.view->surface_color, SurfaceColor::plain);
  EXPECT_EQ(s.view->slice.normal, SliceNormal::y);
  EXPECT_EQ(s.view->slice.at, 0.25);
  const Scene back = load_case_string(save_case(s), "saved.toml");
  ASSERT_TRUE(back.view.has_value());
  EXPECT_EQ(back.view->water, WaterLook::particles);
  EXPECT_EQ(back.view->surface_color, SurfaceColor::plain);
  EXPECT_EQ(back.view->slice.normal, SliceNormal::y);
  EXPECT_EQ(back.view->slice.at, 0.25);
  const Scene d = load_case_string(with_minimal_3d("[view]\nfov_deg = 40.0\n"), "case.toml");
  EXPECT_EQ(d.view->water, WaterLook::surface);
  EXPECT_EQ(d.view->surface_color, SurfaceColor::field);
  EXPECT_EQ(d.view->slice.normal, SliceNormal::none);
  EXPECT_FALSE(d.view->slice.at.has_value());

  const CaseError out = load_error(with_minimal_3d("[view]\nslice = { normal = \"y\", at = 1.5 }\n"));
  EXPECT_EQ(out.key, "view.slice.at");
  EXPECT_EQ(out.line, 9);
  EXPECT_NE(out.message.find("the slice at 1.5 m is not inside the tank: 0 < at < 1 m along y"), std::string::npos)
      << out.message;
  const CaseError alone = load_error(with_minimal_3d("[view]\nslice = { at = 0.5 }\n"));
  EXPECT_EQ(alone.key, "view.slice.at");
  const CaseError water = load_error(with_minimal_3d("[view]\nwater = \"foam\"\n"));
  expect_at(water, 9, 9, "view.water");
  const CaseError normal = load_error(with_minimal_3d("[view]\nslice = { normal = \"w\" }\n"));
  EXPECT_EQ(normal.key, "view.slice.normal");
}

}  // namespace
}  // namespace flotsam
