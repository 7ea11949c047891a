// Input errors: each names file, line, column and key and says what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scene/case_file.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

using test::load_error;
using test::with_minimal;

bool contains(const std::string& text, std::string_view part) {
  return text.find(part) != std::string::npos;
}

// The error's position and key, and that what() is the full message.
void expect_at(const CaseError& e, int line, int column, const std::string& key) {
  EXPECT_EQ(e.file, "case.toml") << e.what();
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.column, column) << e.what();
  EXPECT_EQ(e.key, key) << e.what();
  const std::string prefix = "case.toml:" + std::to_string(line) + ":" + std::to_string(column) +
                             ": " + (key.empty() ? "" : "key '" + key + "': ");
  EXPECT_EQ(std::string(e.what()), prefix + e.message);
}

TEST(SceneErrors, TomlSyntax) {
  const CaseError e = load_error("[fluid]\nspacing = = 0.1\n");
  expect_at(e, 2, 11, "");
  EXPECT_FALSE(e.message.empty());
}

TEST(SceneErrors, UnknownKeySuggestsNearest) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\nspacng = 0.1\n");
  expect_at(e, 3, 1, "fluid.spacng");
  EXPECT_EQ(e.message, "unknown key 'fluid.spacng'; did you mean 'spacing'?");
}

TEST(SceneErrors, UnknownKeyWithNothingCloseListsKeys) {
  const CaseError e = load_error("[case]\nzzzzzzzz = 1\n");
  expect_at(e, 2, 1, "case.zzzzzzzz");
  EXPECT_TRUE(contains(e.message, "expected one of: name, end_time, output_interval")) << e.what();
}

TEST(SceneErrors, KeyInTheWrongTableSaysWhere) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\nwater_depth = 1.0\n");
  expect_at(e, 3, 1, "fluid.water_depth");
  EXPECT_TRUE(contains(e.message, "'water_depth' belongs in [tank]")) << e.what();
}

TEST(SceneErrors, UnknownTable) {
  const CaseError e = load_error(with_minimal("[[bodys]]\nname = \"a\"\n"));
  expect_at(e, 8, 3, "bodys");  // the table's name in [[bodys]]
  EXPECT_EQ(e.message, "unknown table 'bodys'; did you mean 'body'?");
}

TEST(SceneErrors, KeyOutsideAnyTable) {
  const CaseError e = load_error("spacing = 0.1\n");
  expect_at(e, 1, 1, "spacing");
  EXPECT_TRUE(contains(e.message, "'spacing' belongs in [fluid]")) << e.what();
}

TEST(SceneErrors, UnknownKeyInInlineTable) {
  const CaseError e = load_error(with_minimal(R"([[body]]
name = "c"
shape = { type = "cylinder", diamter = 0.5 }
)"));
  expect_at(e, 10, 30, "body.c.shape.diamter");
  EXPECT_TRUE(contains(e.message, "did you mean 'diameter'?")) << e.what();
}

TEST(SceneErrors, KeyOfAnotherShapeType) {
  const CaseError e = load_error(with_minimal(R"([[body]]
name = "b"
shape = { type = "box", size = [0.2, 0.2], diameter = 0.5 }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(e, 10, 44, "body.b.shape.diameter");
  EXPECT_EQ(e.message,
            "'diameter' does not apply when body.b.shape.type = \"box\" (it is for \"cylinder\")");
}

TEST(SceneErrors, ViscosityKeyOfTheOtherModel) {
  const CaseError e = load_error(R"([fluid]
spacing = 0.05
viscosity = { model = "laminar_sps", alpha = 0.1 }
)");
  expect_at(e, 3, 38, "fluid.viscosity.alpha");
  EXPECT_TRUE(contains(e.message, "does not apply when fluid.viscosity.model = \"laminar_sps\""));
}

TEST(SceneErrors, WrongType) {
  const CaseError e = load_error("[fluid]\nspacing = \"0.02\"\n");
  expect_at(e, 2, 11, "fluid.spacing");
  EXPECT_EQ(e.message, "expected a number, got a string");
}

TEST(SceneErrors, WrongTypes) {
  struct Case {
    std::string line;
    std::string key;
    std::string message;
  };
  const Case cases[] = {
      {"verlet_euler_interval = 2.5", "fluid.verlet_euler_interval", "expected an integer, got a number"},
      {"kernel = 3", "fluid.kernel", "expected a string, one of \"wendland\", \"cubic\", got an integer"},
      {"gravity = 9.81", "fluid.gravity", "expected an array of 2 numbers [x, y], got a number"},
      {"viscosity = \"artificial\"", "fluid.viscosity", "expected an inline table { ... }, got a string"},
      {"density = true", "fluid.density", "expected a number, got a boolean"},
      {"cfl = nan", "fluid.cfl", "expected a finite number, got nan"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    const CaseError e = load_error("[fluid]\nspacing = 0.05\n" + c.line + "\n");
    EXPECT_EQ(e.line, 3);
    EXPECT_EQ(e.key, c.key);
    EXPECT_EQ(e.message, c.message);
  }
}

TEST(SceneErrors, Vec2WrongLength) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\ngravity = [0.0, -9.81, 0.0]\n");
  expect_at(e, 3, 11, "fluid.gravity");
  EXPECT_EQ(e.message, "expected an array of 2 numbers [x, y], got an array of 3 elements");
}

TEST(SceneErrors, Vec2ElementWrongTypeIsLocated) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\ngravity = [0.0, \"down\"]\n");
  expect_at(e, 3, 17, "fluid.gravity");
  EXPECT_EQ(e.message, "expected a number, got a string");
}

TEST(SceneErrors, UnknownEnumListsChoices) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\nkernel = \"wendlnd\"\n");
  expect_at(e, 3, 10, "fluid.kernel");
  EXPECT_EQ(e.message,
            "expected one of \"wendland\", \"cubic\", got \"wendlnd\"; did you mean 'wendland'?");
}

TEST(SceneErrors, UnknownSchemeListsChoices) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\nscheme = \"riemman\"\n");
  expect_at(e, 3, 10, "fluid.scheme");
  EXPECT_EQ(e.message, "expected one of \"classic\", \"riemann\", got \"riemman\"; did you mean 'riemann'?");
}

// The Riemann scheme carries its own dissipation: density diffusion on top
// (the default fourtakas, or any model named) is refused at the scheme key.
TEST(SceneErrors, RiemannSchemeRefusesDensityDiffusion) {
  for (const std::string diffusion : {"", "density_diffusion = { model = \"fourtakas\" }\n",
                                      "density_diffusion = { model = \"antuono\" }\n"}) {
    const CaseError e = load_error("[fluid]\nspacing = 0.05\nscheme = \"riemann\"\n" + diffusion +
                                   "[tank]\nsize = [2.0, 1.0]\nwater_depth = 0.5\n");
    expect_at(e, 3, 10, "fluid.scheme");
    EXPECT_EQ(e.message, "scheme = \"riemann\" brings its own dissipation (the Riemann solver's star state, "
                         "Zhang, Hu & Adams 2017): set density_diffusion = { model = \"none\" }");
  }
}

TEST(SceneErrors, UnknownFlagName) {
  const CaseError e = load_error(with_minimal(R"([[body]]
name = "c"
shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
dofs = ["x", "z"]
)"));
  expect_at(e, 13, 14, "body.c.dofs");
  EXPECT_TRUE(contains(e.message, "expected one of \"x\", \"y\", \"rotation\", got \"z\""));
}

// Out-of-range values, one key at a time, each with its range in the message.
TEST(SceneErrors, OutOfRange) {
  struct Case {
    std::string table;
    std::string line;
    std::string key;
    std::string message;
  };
  const Case cases[] = {
      {"fluid", "spacing = -0.01", "fluid.spacing", "expected a value > 0, got -0.01"},
      {"fluid", "spacing = 0", "fluid.spacing", "expected a value > 0, got 0"},
      {"fluid", "density = -1", "fluid.density", "expected a value > 0, got -1"},
      {"fluid", "smoothing = 3.5", "fluid.smoothing", "expected a value in [1, 3], got 3.5"},
      {"fluid", "smoothing = 0.9", "fluid.smoothing", "expected a value in [1, 3], got 0.9"},
      {"fluid", "cfl = 0", "fluid.cfl", "expected a value in (0, 1], got 0"},
      {"fluid", "cfl = 1.5", "fluid.cfl", "expected a value in (0, 1], got 1.5"},
      {"fluid", "sound_speed = -5", "fluid.sound_speed", "expected a value >= 0, got -5"},
      {"fluid", "viscosity = { alpha = -0.1 }", "fluid.viscosity.alpha", "expected a value >= 0, got -0.1"},
      {"fluid", "viscosity = { model = \"laminar_sps\", nu = -1e-6 }", "fluid.viscosity.nu",
       "expected a value >= 0, got -1e-06"},
      {"fluid", "density_diffusion = { delta = -1 }", "fluid.density_diffusion.delta",
       "expected a value >= 0, got -1"},
      {"fluid", "verlet_euler_interval = 0", "fluid.verlet_euler_interval",
       "expected a value >= 1, got 0"},
      {"case", "end_time = 0", "case.end_time", "expected a value > 0, got 0"},
      {"case", "output_interval = -0.02", "case.output_interval", "expected a value > 0, got -0.02"},
      {"tank", "size = [3.0, -2.5]", "tank.size", "expected a value > 0, got -2.5"},
      {"tank", "water_depth = -1", "tank.water_depth", "expected a value >= 0, got -1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.line);
    const std::string fluid = c.table == "fluid" ? c.line + "\n" : "";
    const std::string tank = c.table == "tank" ? c.line + "\n" : "";
    const std::string other = c.table == "case" ? "[case]\n" + c.line + "\n" : "";
    const std::string text = other + "[fluid]\n" + (c.key == "fluid.spacing" ? "" : "spacing = 0.05\n") +
                             fluid + "[tank]\n" + (c.key == "tank.size" ? "" : "size = [2.0, 1.0]\n") +
                             (c.key == "tank.water_depth" ? "" : "water_depth = 0.5\n") + tank;
    const CaseError e = load_error(text);
    EXPECT_EQ(e.key, c.key);
    EXPECT_EQ(e.message, c.message);
    EXPECT_GT(e.line, 0);
    EXPECT_GT(e.column, 0);
  }
}

TEST(SceneErrors, WaterDeeperThanTank) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\n[tank]\nsize = [3.0, 2.5]\nwater_depth = 3\n");
  expect_at(e, 5, 15, "tank.water_depth");
  EXPECT_EQ(e.message, "water deeper than the tank: water_depth 3 > tank height 2.5");
}

TEST(SceneErrors, NoWater) {
  const CaseError e = load_error("[fluid]\nspacing = 0.05\n[tank]\nsize = [3.0, 2.5]\n");
  expect_at(e, 3, 1, "tank.water_depth");
  EXPECT_TRUE(contains(e.message, "no water")) << e.what();
}

TEST(SceneErrors, SpacingTooCoarse) {
  const CaseError e = load_error("[fluid]\nspacing = 0.5\n[tank]\nsize = [3.0, 1.5]\nwater_depth = 1\n");
  expect_at(e, 2, 11, "fluid.spacing");
  EXPECT_EQ(e.message,
            "spacing 0.5 is too coarse for the tank: height 1.5 m is only 3 spacings (need at least 4)");
}

TEST(SceneErrors, WaterBlockMinNotBelowMax) {
  const CaseError e = load_error(with_minimal("[[water]]\nmin = [0.5, 0.0]\nmax = [0.2, 0.5]\n"));
  expect_at(e, 10, 7, "water[0].max");
  EXPECT_TRUE(contains(e.message, "max must be greater than min")) << e.what();
}

TEST(SceneErrors, WaterBlockOutsideTank) {
  const CaseError e = load_error(with_minimal(
      "[[water]]\nmin = [0.0, 0.0]\nmax = [0.5, 0.5]\n[[water]]\nmin = [1.0, 0.0]\nmax = [2.5, 0.5]\n"));
  expect_at(e, 13, 7, "water[1].max");
  EXPECT_EQ(e.message, "max [2.5, 0.5] is outside the tank [0, 2] x [0, 1]");
}

TEST(SceneErrors, RequiredKeys) {
  {
    const CaseError e = load_error("[fluid]\ndensity = 1000\n[tank]\nsize = [1, 1]\nwater_depth = 0.5\n");
    expect_at(e, 1, 1, "fluid.spacing");
    EXPECT_TRUE(contains(e.message, "missing required key 'spacing' in [fluid]")) << e.what();
  }
  {
    // No [tank] at all: there is no line to point at.
    const CaseError e = load_error("[fluid]\nspacing = 0.05\n");
    EXPECT_EQ(e.line, 0);
    EXPECT_EQ(e.key, "tank.size");
    EXPECT_EQ(std::string(e.what()).rfind("case.toml: key 'tank.size': missing required key 'size'", 0), 0u)
        << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[[body]]\nname = \"c\"\nposition = [1.0, 0.5]\n"));
    expect_at(e, 8, 1, "body.c.shape");
    EXPECT_EQ(e.message, "missing required key 'shape' in [[body]]");
  }
  {
    const CaseError e = load_error(with_minimal(
        "[[body]]\nname = \"c\"\nshape = { type = \"wedge\", breadth = 0.3, height = 0.2 }\n"));
    expect_at(e, 10, 9, "body.c.shape.deadrise_deg");
    EXPECT_TRUE(contains(e.message, "missing required key 'deadrise_deg'")) << e.what();
  }
}

TEST(SceneErrors, TableOfTheWrongForm) {
  {
    const CaseError e = load_error("[[fluid]]\nspacing = 0.05\n");
    expect_at(e, 1, 1, "fluid");
    EXPECT_EQ(e.message, "expected a table [fluid], got an array");
  }
  {
    const CaseError e = load_error(with_minimal("[body]\nname = \"c\"\n"));
    expect_at(e, 8, 1, "body");
    EXPECT_EQ(e.message, "expected an array of tables ([[body]] sections), got a table");
  }
}

// A body with the given extra lines, in the minimal case (tank 2 x 1).
std::string body_case(const std::string& name, const std::string& lines) {
  return with_minimal("[[body]]\nname = \"" + name + "\"\n" + lines);
}

TEST(SceneErrors, BodyDensityXorMass) {
  {
    const CaseError e = load_error(body_case("c", R"(shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
mass = 12.0
)"));
    expect_at(e, 13, 8, "body.c.mass");
    EXPECT_EQ(e.message, "give density or mass, not both");
  }
  {
    const CaseError e = load_error(body_case("c", R"(shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
)"));
    expect_at(e, 8, 1, "body.c");
    EXPECT_TRUE(contains(e.message, "density or its mass")) << e.what();
  }
}

TEST(SceneErrors, BodyNamesUniqueAndPresent) {
  const std::string body = R"(shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
)";
  {
    const CaseError e = load_error(body_case("c", body) + "[[body]]\nname = \"c\"\n" + body);
    expect_at(e, 14, 8, "body.c.name");
    EXPECT_TRUE(contains(e.message, "two bodies are named 'c'")) << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[[body]]\n" + body));
    expect_at(e, 8, 1, "body[0].name");
    EXPECT_TRUE(contains(e.message, "missing required key 'name'")) << e.what();
  }
}

TEST(SceneErrors, BodySizesPositive) {
  const CaseError e = load_error(body_case("c", R"(shape = { type = "cylinder", diameter = -0.2 }
)"));
  expect_at(e, 10, 41, "body.c.shape.diameter");
  EXPECT_EQ(e.message, "expected a value > 0, got -0.2");
}

TEST(SceneErrors, BodyOutsideTank) {
  const CaseError e = load_error(body_case("c", R"(shape = { type = "cylinder", diameter = 0.5 }
position = [1.9, 0.5]
density = 500.0
)"));
  expect_at(e, 11, 12, "body.c.position");
  EXPECT_EQ(e.message,
            "body 'c' does not fit in the tank: it spans [1.65, 2.15] x [0.25, 0.75], the tank is "
            "[0, 2] x [0, 1]");
}

TEST(SceneErrors, RotatedBoxOutsideTank) {
  // A 1.0 x 0.1 box fits at angle 0 but not standing up (angle 90) in a 1 m tall tank.
  const std::string box = R"(shape = { type = "box", size = [1.0, 0.1] }
position = [1.0, 0.5]
density = 500.0
)";
  EXPECT_NO_THROW(load_case_string(body_case("b", box), "case.toml"));
  const CaseError e = load_error(body_case("b", box + "angle_deg = 100\n"));
  EXPECT_EQ(e.key, "body.b.position");
}

TEST(SceneErrors, PolygonNeedsThreePoints) {
  const CaseError e = load_error(body_case("p", R"(shape = { type = "polygon", points = [[0, 0], [0.1, 0]] }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(e, 10, 38, "body.p.shape.points");
  EXPECT_EQ(e.message, "a polygon needs at least 3 points, got 2");
}

TEST(SceneErrors, WedgeLowerThanItsKnucklesIsImpossible) {
  const CaseError e = load_error(body_case("w", R"(shape = { type = "wedge", deadrise_deg = 45, breadth = 0.4, height = 0.1 }
position = [1.0, 0.5]
density = 500.0
)"));
  expect_at(e, 10, 70, "body.w.shape.height");
  EXPECT_EQ(e.message, "a wedge must be at least as high as its knuckles, breadth/2 tan(deadrise) = 0.2 m, got 0.1");
}

TEST(SceneErrors, MooringNamesAnExistingBody) {
  const CaseError e = load_error(body_case("cylinder", R"(shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
[[mooring]]
body = "cylindr"
anchor = [1.0, 0.0]
stiffness = 100
)"));
  expect_at(e, 14, 8, "mooring[0].body");
  EXPECT_EQ(e.message, "no body named 'cylindr'; did you mean 'cylinder'?");
}

TEST(SceneErrors, GaugesAndProbesInsideTank) {
  {
    const CaseError e = load_error(with_minimal("[[gauge]]\nname = \"g\"\nx = 2.5\n"));
    expect_at(e, 10, 5, "gauge.g.x");
    EXPECT_EQ(e.message, "x = 2.5 is outside the tank [0, 2]");
  }
  {
    const CaseError e = load_error(with_minimal("[[probe]]\nname = \"p\"\nposition = [1.0, -0.1]\n"));
    expect_at(e, 10, 12, "probe.p.position");
    EXPECT_EQ(e.message, "position [1, -0.1] is outside the tank [0, 2] x [0, 1]");
  }
}

// Wall sensors (on = "wall"): on a wall's face (within a spacing), a
// diameter only for a sensor and one that fits on its wall, `on` one of its names.
TEST(SceneErrors, WallSensorsOnAWall) {
  {
    const CaseError e = load_error(with_minimal("[[probe]]\nname = \"s\"\nposition = [1.0, 0.5]\non = \"wall\"\n"));
    expect_at(e, 10, 12, "probe.s.position");
    EXPECT_TRUE(contains(e.message, "a wall sensor must lie on a tank wall")) << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[[probe]]\nname = \"p\"\nposition = [1.0, 0.5]\ndiameter = 0.01\n"));
    expect_at(e, 11, 12, "probe.p.diameter");
    EXPECT_EQ(e.message, "diameter is the face of a wall sensor: it needs on = \"wall\"");
  }
  {
    const CaseError e = load_error(
        with_minimal("[[probe]]\nname = \"s\"\nposition = [2.0, 0.005]\non = \"wall\"\ndiameter = 0.02\n"));
    expect_at(e, 12, 12, "probe.s.diameter");
    EXPECT_TRUE(contains(e.message, "reaches past the end of its wall")) << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[[probe]]\nname = \"s\"\nposition = [2.0, 0.5]\non = \"floor\"\n"));
    expect_at(e, 11, 6, "probe.s.on");
    EXPECT_TRUE(contains(e.message, "water")) << e.what();
  }
  {
    const CaseError e = load_error(
        with_minimal("[[probe]]\nname = \"s\"\nposition = [2.0, 0.5]\non = \"wall\"\ndiameter = -1\n"));
    expect_at(e, 12, 12, "probe.s.diameter");
  }
}

// An irregular sea (waves = {...}) replaces wave_height and period; a random
// sea takes hs, a focused group amplitude, focus_x and focus_time.
TEST(SceneErrors, IrregularSeaKeys) {
  const auto paddle = [](std::string_view keys) { return with_minimal("[[paddle]]\n" + std::string(keys)); };
  {
    const CaseError e = load_error(paddle("wave_height = 0.1\nperiod = 1\nwaves = { spectrum = \"jonswap\", hs = 0.1, tp = 1.5 }\n"));
    EXPECT_EQ(e.key, "paddle[0].wave_height") << e.what();
    EXPECT_EQ(e.line, 9) << e.what();
    EXPECT_TRUE(contains(e.message, "'wave_height' does not apply with waves.spectrum = \"jonswap\"")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"jonswap\", tp = 1.5 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.hs") << e.what();
    EXPECT_TRUE(contains(e.message, "missing required key 'hs'")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"pierson_moskowitz\", hs = 0.1 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.tp") << e.what();
    EXPECT_TRUE(contains(e.message, "missing required key 'tp'")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"pierson_moskowitz\", hs = 0.1, tp = 1.5, gamma = 2.0 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.gamma") << e.what();
    EXPECT_TRUE(contains(e.message, "'gamma' does not apply when paddle[0].waves.spectrum = \"pierson_moskowitz\"")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"jonswap\", hs = 0.1, tp = 1.5, focus_x = 1.0 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.focus_x") << e.what();
    EXPECT_TRUE(contains(e.message, "is for a focused group")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"jonswap\", focused = true, tp = 1.5, amplitude = 0.05, focus_x = 1.0 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.focus_time") << e.what();
    EXPECT_TRUE(contains(e.message, "missing required key 'focus_time'")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("x = 0.5\nwaves = { spectrum = \"jonswap\", focused = true, tp = 1.5, amplitude = 0.05, focus_x = 0.3, focus_time = 9 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.focus_x") << e.what();
    EXPECT_TRUE(contains(e.message, "beyond the paddle")) << e.what();
  }
  {
    const CaseError e = load_error(paddle("waves = { spectrum = \"jonswap\", hs = 0.1, tp = 1.5, gamma = 0.5 }\n"));
    EXPECT_EQ(e.key, "paddle[0].waves.gamma") << e.what();
  }
  {
    const CaseError e = load_error(paddle("second_order = true\nwaves = { spectrum = \"jonswap\", hs = 0.1, tp = 1.5 }\n"));
    EXPECT_EQ(e.key, "paddle[0].second_order") << e.what();
  }
}

TEST(SceneErrors, WaveMakersAndBeachAlongTheTank) {
  {
    const CaseError e = load_error(with_minimal("[[paddle]]\nx = -0.1\nwave_height = 0.1\nperiod = 1\n"));
    expect_at(e, 9, 5, "paddle[0].x");
    EXPECT_EQ(e.message, "x = -0.1 is outside the tank [0, 2]");
  }
  {
    const CaseError e = load_error(with_minimal("[[paddle]]\nwave_height = 0.1\n"));
    expect_at(e, 8, 1, "paddle[0].period");
    EXPECT_TRUE(contains(e.message, "missing required key 'period' in [[paddle]]")) << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[[damping_zone]]\nx = [1.5, 1.5]\n"));
    expect_at(e, 9, 5, "damping_zone[0].x");
    EXPECT_EQ(e.message, "x[0] and x[1] must differ, got [1.5, 1.5]");
  }
  {
    const CaseError e = load_error(with_minimal("[beach]\ntoe_x = 2.0\n"));
    expect_at(e, 9, 9, "beach.toe_x");
  }
  {
    // hinge_y is a flap's: a piston (the default type) does not take it.
    const CaseError e = load_error(with_minimal("[[paddle]]\nwave_height = 0.1\nperiod = 1\nhinge_y = 0.1\n"));
    expect_at(e, 11, 1, "paddle[0].hinge_y");
    EXPECT_EQ(e.message, "'hinge_y' does not apply when paddle[0].type = \"piston\" (it is for \"flap\")");
  }
  {
    // Active absorption is a piston's: a flap refuses it, at the key.
    const CaseError e =
        load_error(with_minimal("[[paddle]]\ntype = \"flap\"\nwave_height = 0.1\nperiod = 1\nabsorption = true\n"));
    expect_at(e, 12, 1, "paddle[0].absorption");
    EXPECT_EQ(e.message, "'absorption' does not apply when paddle[0].type = \"flap\" (it is for \"piston\")");
  }
  {
    const CaseError e = load_error(with_minimal("[[paddle]]\nwave_height = 0.1\nperiod = 1\nabsorption = 1\n"));
    expect_at(e, 11, 14, "paddle[0].absorption");
    EXPECT_EQ(e.message, "expected true or false, got an integer");
  }
}

// A progressive wave spans the tank periodic in x, over still water, below the tank top.
TEST(SceneErrors, ProgressiveWaveNeedsAPeriodicTankAndAnAmplitudeThatFits) {
  {
    const CaseError e = load_error(with_minimal("[initial_flow]\ntype = \"progressive_wave\"\n"));
    expect_at(e, 9, 8, "initial_flow.type");
    EXPECT_EQ(e.message, "a progressive wave needs a tank periodic in x: tank.periodic = [\"x\"]");
  }
  {
    const CaseError e = load_error(
        "[fluid]\nspacing = 0.05\n\n[tank]\nsize = [2.0, 1.0]\nwater_depth = 0.5\nperiodic = [\"x\"]\n\n"
        "[initial_flow]\ntype = \"progressive_wave\"\namplitude = 0.3\n");
    expect_at(e, 11, 13, "initial_flow.amplitude");
    EXPECT_EQ(e.message, "amplitude 0.3 must be under half the water depth 0.5 and its crest under the tank top 1");
  }
  {
    const CaseError e = load_error(
        "[fluid]\nspacing = 0.05\ngravity = [0.5, -9.81]\n\n[tank]\nsize = [2.0, 1.0]\nwater_depth = 0.5\n"
        "periodic = [\"x\"]\n\n[initial_flow]\ntype = \"progressive_wave\"\n");
    expect_at(e, 11, 8, "initial_flow.type");
    EXPECT_EQ(e.message, "a progressive wave needs gravity straight down: fluid.gravity = [0, -g], got [0.5, -9.81]");
  }
}

// [reference] kind names a measure; the case must have what that measure needs.
TEST(SceneErrors, ReferenceKindAndWhatItNeeds) {
  {
    const CaseError e = load_error(with_minimal("[reference]\nkind = \"front\"\n"));
    expect_at(e, 9, 8, "reference.kind");
    EXPECT_TRUE(contains(e.message, "dam_break_front")) << e.what();
  }
  {
    const CaseError e = load_error(with_minimal("[reference]\nkind = \"floating_equilibrium\"\n"));
    expect_at(e, 9, 8, "reference.kind");
    EXPECT_EQ(e.message, "this reference needs exactly one [[body]], with motion = \"free\"");
  }
  {
    const CaseError e = load_error(with_minimal("[reference]\nkind = \"taylor_green_decay\"\n"));
    EXPECT_EQ(e.message, "this reference needs [initial_flow] type = \"taylor_green\"");
  }
  {
    const CaseError e = load_error(with_minimal("[reference]\nkind = \"dam_break_front\"\n"));
    EXPECT_EQ(e.message, "this reference needs exactly one [[water]] block (the dam-break column)");
  }
  {
    // The 3D dam break against an obstacle needs a 3D case (the minimal case is 2D)
    const CaseError e = load_error(with_minimal("[reference]\nkind = \"dam_break_3d\"\n"));
    expect_at(e, 9, 8, "reference.kind");
    EXPECT_EQ(e.message, "this reference needs a 3D case (tank.size with three components)");
  }
  const Scene s = load_case_string(with_minimal("[reference]\nkind = \"hydrostatic_pressure\"\n"), "m.toml");
  ASSERT_TRUE(s.reference.has_value());
  EXPECT_EQ(s.reference->kind, ReferenceKind::hydrostatic_pressure);
}

TEST(SceneErrors, MissingFile) {
  const std::string path = "/nonexistent/flotsam/case.toml";
  try {
    load_case_file(path);
    FAIL() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.file, path);
    EXPECT_EQ(e.line, 0);
    EXPECT_TRUE(contains(e.message, "cannot open case file '" + path + "'")) << e.what();
  }
  const std::string dir = std::filesystem::temp_directory_path().string();
  try {
    load_case_file(dir);
    FAIL() << "expected a CaseError";
  } catch (const CaseError& e) {
    EXPECT_TRUE(contains(e.message, "cannot open case file")) << e.what();
  }
}

// [[pto]]: a buoy free in heave (lines 8-13), its PTO from line 14.
std::string pto_case(const std::string& pto_lines, const std::string& motion = "free") {
  return body_case("buoy", R"(shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
dofs = ["y"]
motion = ")" + motion + "\"\n[[pto]]\n" + pto_lines);
}

TEST(SceneErrors, PtoNamesAnExistingBody) {
  const CaseError e = load_error(pto_case("body = \"boy\"\ndof = \"y\"\ndamping = 10.0\n"));
  expect_at(e, 16, 8, "pto[0].body");
  EXPECT_EQ(e.message, "no body named 'boy'; did you mean 'buoy'?");
}

TEST(SceneErrors, PtoDofMustBeFreeOnItsBody) {
  const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"x\"\ndamping = 10.0\n"));
  expect_at(e, 17, 7, "pto[0].dof");
  EXPECT_EQ(e.message, "dof \"x\" is not free on body 'buoy': add it to the body's dofs or choose one of its free dofs");
}

TEST(SceneErrors, PtoOnlyOnAFreeBody) {
  const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = 10.0\n", "fixed"));
  expect_at(e, 16, 8, "pto[0].body");
  EXPECT_TRUE(contains(e.message, "body 'buoy' is not free")) << e.what();
}

TEST(SceneErrors, PtoDampingIsANonNegativeNumberAndRequired) {
  {
    const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = -5.0\n"));
    expect_at(e, 18, 11, "pto[0].damping");
    EXPECT_TRUE(contains(e.message, ">= 0")) << e.what();
  }
  {
    const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = \"strong\"\n"));
    expect_at(e, 18, 11, "pto[0].damping");
    EXPECT_TRUE(contains(e.message, "number")) << e.what();
  }
  {
    const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\n"));
    EXPECT_EQ(e.key, "pto[0].damping") << e.what();
    EXPECT_TRUE(contains(e.message, "missing required key 'damping'")) << e.what();
  }
  {
    const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = 1.0\nfriction = -1.0\n"));
    expect_at(e, 19, 12, "pto[0].friction");
  }
}

TEST(SceneErrors, PtoDofNamesOfTheCasesDimension) {
  // "z" and "pitch" are 3D dofs; a 2D PTO takes x, y or rotation
  const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"pitch\"\ndamping = 10.0\n"));
  expect_at(e, 17, 7, "pto[0].dof");
  EXPECT_TRUE(contains(e.message, "rotation")) << e.what();
}

TEST(SceneErrors, PtoWindowRunsForward) {
  const CaseError e = load_error(pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = 10.0\nwindow = [2.0, 1.0]\n"));
  expect_at(e, 19, 10, "pto[0].window");
  EXPECT_EQ(e.message, "window [2, 1] must be [t0, t1] with 0 <= t0 < t1 (s)");
}

TEST(SceneErrors, OnePtoPerBody) {
  const CaseError e = load_error(
      pto_case("body = \"buoy\"\ndof = \"y\"\ndamping = 10.0\n[[pto]]\nbody = \"buoy\"\ndof = \"y\"\ndamping = 1.0\n"));
  expect_at(e, 20, 8, "pto[1].body");
  EXPECT_EQ(e.message, "body 'buoy' already has a [[pto]]: one PTO per body");
}

// [[hinge]]: a flap (lines 8-13, then `body_lines`), its hinge after them.
std::string hinge_case(const std::string& hinge_lines, const std::string& body_lines = "",
                       const std::string& motion = "free") {
  return body_case("flap", R"(shape = { type = "box", size = [0.1, 0.4] }
position = [1.0, 0.4]
density = 500.0
motion = ")" + motion + "\"\n" + body_lines + "[[hinge]]\n" + hinge_lines);
}

TEST(SceneErrors, HingeNamesAnExistingBody) {
  const CaseError e = load_error(hinge_case("body = \"flop\"\npoint = [1.0, 0.2]\n"));
  expect_at(e, 15, 8, "hinge[0].body");
  EXPECT_EQ(e.message, "no body named 'flop'; did you mean 'flap'?");
}

TEST(SceneErrors, HingeOnlyOnAFreeBody) {
  const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n", "", "fixed"));
  expect_at(e, 15, 8, "hinge[0].body");
  EXPECT_TRUE(contains(e.message, "body 'flap' is not free")) << e.what();
}

TEST(SceneErrors, OneHingePerBody) {
  const CaseError e = load_error(
      hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n[[hinge]]\nbody = \"flap\"\npoint = [1.0, 0.6]\n"));
  expect_at(e, 18, 8, "hinge[1].body");
  EXPECT_EQ(e.message, "body 'flap' already has a [[hinge]]: one hinge per body");
}

TEST(SceneErrors, HingePointInsideTheTankAndAPoint) {
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [2.5, 0.2]\n"));
    expect_at(e, 16, 9, "hinge[0].point");
    EXPECT_EQ(e.message, "point [2.5, 0.2] is outside the tank [0, 2] x [0, 1]");
  }
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = \"floor\"\n"));
    expect_at(e, 16, 9, "hinge[0].point");
    EXPECT_TRUE(contains(e.message, "[x, y]")) << e.what();
  }
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\n"));
    EXPECT_EQ(e.key, "hinge[0].point") << e.what();
    EXPECT_TRUE(contains(e.message, "missing required key 'point'")) << e.what();
  }
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\naxis = [0, 1, 0]\n"));
    EXPECT_EQ(e.key, "hinge[0].axis") << e.what();
    EXPECT_TRUE(contains(e.message, "expected one of: body, point, to")) << e.what();
  }
}

TEST(SceneErrors, HingeReplacesTheBodysDofsAndVelocity) {
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n", "dofs = [\"rotation\"]\n"));
    expect_at(e, 14, 8, "body.flap.dofs");
    EXPECT_EQ(e.message, "body 'flap' has a [[hinge]], which leaves it only the turn about the hinge: leave out dofs");
  }
  {
    const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n", "velocity = [0.1, 0.0]\n"));
    expect_at(e, 14, 12, "body.flap.velocity");
    EXPECT_TRUE(contains(e.message, "give angular_velocity")) << e.what();
  }
  // The default dofs written out are no conflict, nor an initial turn rate
  const Scene s = load_case_string(
      hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n", "dofs = [\"x\", \"y\", \"rotation\"]\nangular_velocity = 0.5\n"),
      "ok.toml");
  ASSERT_EQ(s.hinges.size(), 1u);
  EXPECT_EQ(s.hinges[0].point, (Vec3d{1.0, 0.2, 0.0}));
}

TEST(SceneErrors, HingeToAnotherBodyIsNotSupportedYet) {
  const CaseError e = load_error(hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\nto = \"flap\"\n"));
  expect_at(e, 17, 6, "hinge[0].to");
  EXPECT_EQ(e.message, "a hinge between two bodies is not supported yet; leave out 'to' to pin body 'flap' to the "
                       "fixed frame at 'point'");
}

TEST(SceneErrors, HingedBodysPtoActsOnItsTurn) {
  const CaseError e = load_error(
      hinge_case("body = \"flap\"\npoint = [1.0, 0.2]\n[[pto]]\nbody = \"flap\"\ndof = \"x\"\ndamping = 5.0\n"));
  expect_at(e, 19, 7, "pto[0].dof");
  EXPECT_EQ(e.message, "body 'flap' has a [[hinge]]: its PTO acts on the turn about the hinge, dof = \"rotation\"");
}

}  // namespace
}  // namespace flotsam
