// --set overrides: values of every kind, bodies by name, blocks by index, errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/case_file.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

Scene with_sets(const std::vector<std::string>& sets) {
  return load_case_string(test::every_key_case, "every.toml", sets);
}

TEST(SceneOverrides, Number) {
  const Scene s = with_sets({"fluid.spacing=0.005", "case.end_time=7"});
  EXPECT_EQ(s.fluid.spacing, 0.005);
  EXPECT_EQ(s.case_settings.end_time, 7.0);
}

TEST(SceneOverrides, Array) {
  const Scene s = with_sets({"fluid.gravity=[0.0, -10.0]", "tank.periodic=[]"});
  EXPECT_EQ(s.fluid.gravity, (Vec3d{0.0, -10.0, 0.0}));
  EXPECT_EQ(s.tank.periodic, (std::array<bool, 3>{false, false, false}));
}

TEST(SceneOverrides, StringsQuotedOrBare) {
  EXPECT_EQ(with_sets({"case.name=foo"}).case_settings.name, "foo");
  EXPECT_EQ(with_sets({"case.name=two words"}).case_settings.name, "two words");
  EXPECT_EQ(with_sets({"case.name=\"quoted\""}).case_settings.name, "quoted");
  EXPECT_EQ(with_sets({"case.name=2024"}).case_settings.name, "2024");  // a string key takes the text
  EXPECT_EQ(with_sets({"fluid.kernel=wendland"}).fluid.kernel, KernelType::wendland);
  EXPECT_FALSE(with_sets({"body.wedge.dofs=[\"x\"]"}).bodies[0].dofs[1]);
}

TEST(SceneOverrides, BodyByName) {
  const Scene s = with_sets({"body.wedge.mass=241", "body.cyl.shape.diameter=0.4"});
  EXPECT_EQ(s.bodies[0].mass, 241.0);
  EXPECT_EQ(s.bodies[2].shape.diameter, 0.4);
  EXPECT_EQ(s.bodies[1].shape.size, (Vec3d{0.3, 0.2, 0.0}));  // others untouched
}

TEST(SceneOverrides, ByIndex) {
  const Scene s = with_sets({"water.0.max=[0.6, 1.4]", "body[1].angle_deg=10", "gauge.0.x=1.25"});
  EXPECT_EQ(s.water[0].max, (Vec3d{0.6, 1.4, 0.0}));
  EXPECT_EQ(s.bodies[1].angle_deg, 10.0);
  EXPECT_EQ(s.gauges[0].x, 1.25);
}

TEST(SceneOverrides, InlineTableKeyOrWholeTable) {
  EXPECT_EQ(with_sets({"fluid.viscosity.nu=3e-6"}).fluid.viscosity.nu, 3e-6);
  const Scene s = with_sets({"fluid.viscosity={ model = \"artificial\", alpha = 0.05 }"});
  EXPECT_EQ(s.fluid.viscosity.model, ViscosityModel::artificial);
  EXPECT_EQ(s.fluid.viscosity.alpha, 0.05);
  // A missing inline table is created.
  const Scene m = load_case_string(test::minimal_case, "m.toml", {"fluid.viscosity.alpha=0.2"});
  EXPECT_EQ(m.fluid.viscosity.alpha, 0.2);
}

TEST(SceneOverrides, ReplaceAWholeShape) {
  const Scene s = with_sets({"body.cyl.shape={ type = \"box\", size = [0.2, 0.1] }"});
  EXPECT_EQ(s.bodies[2].shape.type, ShapeType::box);
  EXPECT_EQ(s.bodies[2].shape.size, (Vec3d{0.2, 0.1, 0.0}));
  EXPECT_EQ(s.bodies[2].shape.diameter, ShapeSpec{}.diameter);
}

TEST(SceneOverrides, NoSuchArrayElement) {
  const CaseError e = test::load_error(test::minimal_case, {"body.wedge.mass=1"});
  EXPECT_EQ(e.message, "the case has no named [[body]] to set");
}

TEST(SceneOverrides, CreatesMissingTables) {
  const Scene s = load_case_string(test::minimal_case, "m.toml", {"beach.toe_x=1.5", "case.name=x"});
  ASSERT_TRUE(s.beach.has_value());
  EXPECT_EQ(s.beach->toe_x, 1.5);
  EXPECT_EQ(s.case_settings.name, "x");
}

TEST(SceneOverrides, AppliedInOrder) {
  const Scene s = with_sets({"body.wedge.name=w2", "body.w2.angle_deg=3", "fluid.cfl=0.1", "fluid.cfl=0.25"});
  EXPECT_EQ(s.bodies[0].name, "w2");
  EXPECT_EQ(s.bodies[0].angle_deg, 3.0);
  EXPECT_EQ(s.fluid.cfl, 0.25);
}

TEST(SceneOverrides, SourceTextIsTheFileAsRead) {
  EXPECT_EQ(with_sets({"fluid.cfl=0.1"}).source_text, test::every_key_case);
}

// A [[pto]] by its index (it has no name).
TEST(SceneOverrides, PtoByIndex) {
  const Scene s = with_sets({"pto[0].damping=99", "pto.0.window=[1.0, 2.0]", "pto.0.dof=y"});
  ASSERT_EQ(s.ptos.size(), 1u);
  EXPECT_EQ(s.ptos[0].damping, 99.0);
  EXPECT_EQ(s.ptos[0].window, (Vec2d{1.0, 2.0}));
  EXPECT_EQ(s.ptos[0].dof, PtoDof::y);
}

// The error for one --set argument, which must name it.
CaseError set_error(const std::string& set) {
  const CaseError e = test::load_error(test::every_key_case, {set});
  EXPECT_EQ(e.file, "--set " + set);
  EXPECT_EQ(e.line, 0);
  EXPECT_EQ(e.column, 0);
  return e;
}

TEST(SceneOverrides, BadPathSuggestsNearestKey) {
  const CaseError e = set_error("fluid.spacng=0.01");
  EXPECT_EQ(e.key, "fluid.spacng");
  EXPECT_EQ(std::string(e.what()),
            "--set fluid.spacng=0.01: key 'fluid.spacng': unknown key 'fluid.spacng'; did you mean 'spacing'?");
}

TEST(SceneOverrides, BadPaths) {
  struct Case {
    std::string set;
    std::string message;
  };
  const Case cases[] = {
      {"flud.spacing=1", "unknown table 'flud'; did you mean 'fluid'?"},
      {"body.wedg.mass=1", "no [[body]] named 'wedg'; did you mean 'wedge'?"},
      {"water.3.max=[1, 1]", "there is no [[water]] number 3 (the case has 1, counting from 0)"},
      {"water.first.max=[1, 1]", "[[water]] tables are picked by index, e.g. water.0.KEY"},
      {"fluid=1", "expected a key after 'fluid'"},
      {"body.wedge.shape.diamter=1", "unknown key 'body.wedge.shape.diamter'; did you mean 'shape.diameter'?"},
      {"fluid..spacing=1", "malformed key; expected a dotted path such as fluid.spacing"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.set);
    EXPECT_EQ(set_error(c.set).message, c.message);
  }
}

TEST(SceneOverrides, MalformedArgument) {
  const CaseError e = set_error("fluid.spacing");
  EXPECT_EQ(e.key, "");
  EXPECT_EQ(std::string(e.what()), "--set fluid.spacing: expected KEY=VALUE, e.g. fluid.spacing=0.01");
  EXPECT_EQ(set_error("=3").message, "expected KEY=VALUE, e.g. fluid.spacing=0.01");
}

// Found by fuzz_case_parser (tests/fuzz/regressions/fuzz_case_parser/):
// a name given by --set as bytes that are not UTF-8 was taken as plain text,
// and save_case then wrote a case that does not load ("invalid utf-8").
TEST(SceneOverrides, ValuesThatAreNotUtf8AreRefused) {
  const CaseError e = set_error("case.name=\"\xef\xbf\xbf\xf8\"");
  EXPECT_EQ(e.key, "case.name");
  EXPECT_EQ(e.message, "not valid UTF-8 text");
  EXPECT_EQ(set_error("case.name=caf\xc3").message, "not valid UTF-8 text");  // cut short
  EXPECT_EQ(with_sets({"case.name=caf\xc3\xa9 \xe2\x82\xac"}).case_settings.name, "caf\xc3\xa9 \xe2\x82\xac");
}

// Found by fuzz_case_parser: an index too long for a size_t escaped as
// std::out_of_range from std::stoul (flotsam run said "flotsam: error: stoul").
TEST(SceneOverrides, HugeIndexIsNoSuchElement) {
  const CaseError e = set_error("water.99999999999999999999999.max=[0.2, 0.3]");
  EXPECT_EQ(e.key, "water.99999999999999999999999.max");
  EXPECT_EQ(e.message, "there is no [[water]] number 99999999999999999999999 (the case has 1, counting from 0)");
}

// Bad values are reported at the --set argument, not at the file's line.
TEST(SceneOverrides, BadValuesNameTheArgument) {
  {
    const CaseError e = set_error("fluid.spacing=-1");
    EXPECT_EQ(std::string(e.what()),
              "--set fluid.spacing=-1: key 'fluid.spacing': expected a value > 0, got -1");
  }
  EXPECT_EQ(set_error("fluid.spacing=abc").message, "expected a number, got a string");
  EXPECT_EQ(set_error("fluid.kernel=cubc").message,
            "expected one of \"wendland\", \"cubic\", got \"cubc\"; did you mean 'cubic'?");
  {
    const CaseError e = set_error("tank.water_depth=3");
    EXPECT_EQ(e.key, "tank.water_depth");
    EXPECT_EQ(e.message, "water deeper than the tank: water_depth 3 > tank height 2");
  }
  {
    const CaseError e = set_error("fluid.viscosity={ model = \"artificial\", alpah = 1 }");
    EXPECT_EQ(e.key, "fluid.viscosity.alpah");
  }
}

}  // namespace
}  // namespace flotsam
