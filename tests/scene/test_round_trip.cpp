// save_case -> load_case_string gives the same Scene.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/case_file.hpp"
#include "scene_compare.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

Scene reload(const Scene& s) { return load_case_string(save_case(s), "saved.toml"); }

TEST(SceneRoundTrip, EveryKeyCase) {
  const Scene s = load_case_string(test::every_key_case, "every.toml");
  const std::string saved = save_case(s);
  const Scene back = load_case_string(saved, "saved.toml");
  EXPECT_TRUE(test::same_scene(s, back)) << saved;
  EXPECT_EQ(save_case(back), saved);  // saving is stable
}

TEST(SceneRoundTrip, DesignExample) {
  const Scene s = load_case_string(test::design_example, "d.toml", {"tank.size=[8.0, 2.5]"});
  EXPECT_TRUE(test::same_scene(s, reload(s)));
}

TEST(SceneRoundTrip, MinimalCaseWritesDefaultsExplicitly) {
  const Scene s = load_case_string(test::minimal_case, "m.toml");
  const std::string saved = save_case(s);
  // still water's numerical defaults (scene_numerics.hpp), written out
  EXPECT_NE(saved.find("smoothing = 1.4"), std::string::npos) << saved;
  EXPECT_NE(saved.find("viscosity = { model = \"artificial\", alpha = 0.03 }"), std::string::npos) << saved;
  EXPECT_EQ(saved.find("[beach]"), std::string::npos) << saved;
  EXPECT_TRUE(test::same_scene(s, reload(s)));
}

// A [[hinge]] comes back with its body and point; `to` (not given) is not written.
TEST(SceneRoundTrip, Hinge) {
  const Scene s = load_case_string(std::string(test::minimal_case) + R"(
[[body]]
name = "flap"
shape = { type = "box", size = [0.1, 0.4] }
position = [1.0, 0.4]
density = 500.0
[[hinge]]
body = "flap"
point = [1.0, 0.2]
[[pto]]
body = "flap"
dof = "rotation"
damping = 3.0
)", "hinge.toml");
  const std::string saved = save_case(s);
  const Scene back = load_case_string(saved, "saved.toml");
  EXPECT_TRUE(test::same_scene(s, back)) << saved;
  ASSERT_EQ(back.hinges.size(), 1u);
  EXPECT_EQ(back.hinges[0].body, "flap");
  EXPECT_EQ(back.hinges[0].point, (Vec3d{1.0, 0.2, 0.0}));
  EXPECT_NE(saved.find("[[hinge]]\nbody = \"flap\""), std::string::npos) << saved;
  EXPECT_EQ(saved.find("\nto = "), std::string::npos) << saved;
  EXPECT_EQ(save_case(back), saved);
}

// Numbers that need all 17 digits, awkward strings, values built in code.
TEST(SceneRoundTrip, ExactNumbersAndEscapedStrings) {
  Scene s;
  s.case_settings.name = "quote \" backslash \\ tab \t newline \n unicode \xC3\xA9";
  s.case_settings.end_time = 0.1 + 0.2;
  s.fluid.spacing = 1.0 / 300.0;
  s.fluid.gravity = {-0.0, -9.80665};
  s.fluid.sound_speed = 1e-300 * 1e300 * 12.345678901234567;
  s.tank.size = {std::sqrt(2.0), 1e3};
  s.tank.water_depth = 1.0 / 3.0;
  BodySpec b;
  b.name = "poly \"one\"";
  b.shape.type = ShapeType::polygon;
  b.shape.points = {{0.0, 0.0}, {0.1, 0.0}, {0.05, 0.1 / 3.0}};
  b.position = {0.7, 0.4};
  b.mass = 1.0 / 7.0;
  b.dofs = {true, false, true};
  s.bodies.push_back(b);
  GaugeSpec g;
  g.name = "g";
  g.x = 0.123456789012345678;
  s.gauges.push_back(g);
  const std::string saved = save_case(s);
  const Scene back = load_case_string(saved, "saved.toml");
  EXPECT_TRUE(test::same_scene(s, back)) << saved;
  EXPECT_TRUE(std::signbit(back.fluid.gravity[0]));
}

// Paddles with an irregular sea (a random one, a focused group) and a regular one (absorbing).
TEST(SceneRoundTrip, IrregularSeas) {
  const Scene s = load_case_string(test::with_minimal(R"([[paddle]]
x = 0.2
waves = { spectrum = "jonswap", hs = 0.05, tp = 1.25, gamma = 2.0, seed = 42, components = 100 }
[[paddle]]
type = "flap"
x = 0.3
waves = { spectrum = "pierson_moskowitz", focused = true, amplitude = 0.04, focus_x = 1.5, focus_time = 12.5, tp = 1.1 }
[[paddle]]
x = 0.4
wave_height = 0.05
period = 1.2
absorption = true
)"), "irregular.toml");
  ASSERT_EQ(s.paddles.size(), 3u);
  EXPECT_EQ(s.paddles[0].waves.spectrum, SeaSpectrum::jonswap);
  EXPECT_EQ(s.paddles[0].waves.seed, 42);
  EXPECT_FALSE(s.paddles[0].wave_height.has_value());
  EXPECT_TRUE(s.paddles[1].waves.focused);
  EXPECT_EQ(s.paddles[1].waves.focus_time, 12.5);
  EXPECT_EQ(s.paddles[2].waves.spectrum, SeaSpectrum::regular);
  EXPECT_FALSE(s.paddles[0].absorption);  // the default
  EXPECT_TRUE(s.paddles[2].absorption);
  const std::string saved = save_case(s);
  const Scene back = load_case_string(saved, "saved.toml");
  EXPECT_TRUE(test::same_scene(s, back)) << saved;
  EXPECT_EQ(save_case(back), saved);
}

// Keys for other shape types or models are not written (they would not load).
TEST(SceneRoundTrip, OnlyKeysThatApplyAreWritten) {
  const Scene s = load_case_string(test::every_key_case, "every.toml");
  const std::string saved = save_case(s);
  EXPECT_NE(saved.find("shape = { type = \"box\", size = [0.3, 0.2] }"), std::string::npos) << saved;
  EXPECT_NE(saved.find("viscosity = { model = \"laminar_sps\", nu = 2e-06 }"), std::string::npos) << saved;
  EXPECT_EQ(saved.find("alpha"), std::string::npos) << saved;
  EXPECT_NE(saved.find("mass = 120.0"), std::string::npos) << saved;
  EXPECT_NE(saved.find("dofs = []"), std::string::npos) << saved;
}

}  // namespace
}  // namespace flotsam
