// The studio's editing model without a window: add, pick, move, rotate and
// delete objects; save, reload, same case; problems in the loader's words.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "../scene/scene_compare.hpp"
#include "scene/case_file.hpp"
#include "session/scene_editor.hpp"
#include "sim/simulation.hpp"

namespace flotsam::session {
namespace {

namespace fs = std::filesystem;

Scene small_tank() {
  Scene s;
  s.case_settings.name = "edit";
  s.fluid.spacing = 0.05;
  s.tank.size = {2.0, 1.2};
  s.tank.water_depth = 0.6;
  return s;
}

fs::path temp_file(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("flotsam-editor-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(SceneEditor, AddsBodiesWithUniqueNamesAndSelectsThem) {
  SceneEditor e(small_tank());
  EXPECT_FALSE(e.dirty());
  const auto a = e.add_body(ShapeType::cylinder, {0.5, 0.6});
  const auto b = e.add_body(ShapeType::cylinder, {1.5, 0.6});
  const auto c = e.add_body(ShapeType::box, {1.0, 0.9});
  EXPECT_TRUE(e.dirty());
  ASSERT_EQ(e.scene().bodies.size(), 3u);
  EXPECT_EQ(e.scene().bodies[a].name, "cylinder");
  EXPECT_EQ(e.scene().bodies[b].name, "cylinder-2");
  EXPECT_EQ(e.scene().bodies[c].name, "box");
  ASSERT_TRUE(e.selection());
  EXPECT_EQ(*e.selection(), (Selection{ObjectKind::body, c}));
  EXPECT_EQ(e.problems(), "");
}

TEST(SceneEditor, PicksTheBodyUnderAPointAndNothingElsewhere) {
  SceneEditor e(small_tank());
  e.add_body(ShapeType::cylinder, {0.5, 0.6});  // diameter 0.3
  e.add_body(ShapeType::wedge, {1.5, 0.7});     // apex at (1.5, 0.7), opening upwards, 0.3 wide
  e.add_gauge(1.0);
  auto p = e.pick({0.55, 0.62}, 0.0);
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, (Selection{ObjectKind::body, 0}));
  p = e.pick({1.5, 0.78}, 0.0);  // inside the wedge above its apex
  ASSERT_TRUE(p);
  EXPECT_EQ(*p, (Selection{ObjectKind::body, 1}));
  EXPECT_FALSE(e.pick({1.5, 0.65}, 0.0));  // below the apex
  p = e.pick({1.01, 0.2}, 0.02);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->kind, ObjectKind::gauge);
  EXPECT_FALSE(e.pick({0.1, 1.1}, 0.02));
}

TEST(SceneEditor, MovesRotatesAndDeletesTheSelection) {
  Scene s = small_tank();
  SceneEditor e(s);
  e.add_body(ShapeType::box, {1.0, 0.8});
  const auto before = e.revision();
  EXPECT_TRUE(e.move_selected({0.1, -0.05}));
  EXPECT_GT(e.revision(), before);
  EXPECT_DOUBLE_EQ(e.scene().bodies[0].position[0], 1.1);
  EXPECT_DOUBLE_EQ(e.scene().bodies[0].position[1], 0.75);
  EXPECT_TRUE(e.rotate_selected(15.0));
  EXPECT_DOUBLE_EQ(e.scene().bodies[0].angle_deg, 15.0);
  // The picked body follows its new place
  EXPECT_TRUE(e.pick({1.1, 0.75}, 0.0));
  // A mooring on the body goes with it
  MooringSpec m;
  m.body = e.scene().bodies[0].name;
  m.anchor = {1.1, 0.0};
  m.stiffness = 100.0;
  e.edit().moorings.push_back(m);
  // and so does its PTO
  PtoSpec pto;
  pto.body = m.body;
  pto.damping = 10.0;
  e.edit().ptos.push_back(pto);
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().bodies.empty());
  EXPECT_TRUE(e.scene().moorings.empty());
  EXPECT_TRUE(e.scene().ptos.empty());
  EXPECT_FALSE(e.selection());
  EXPECT_FALSE(e.move_selected({1.0, 0.0}));
  EXPECT_FALSE(e.delete_selected());
}

TEST(SceneEditor, AddsPicksMovesAndDeletesPaddlesMooringsGaugesAndProbes) {
  SceneEditor e(small_tank());
  const auto body = e.add_body(ShapeType::cylinder, {1.2, 0.6});  // diameter 0.3
  const auto paddle = e.add_paddle(0.2);
  EXPECT_EQ(*e.selection(), (Selection{ObjectKind::paddle, paddle}));
  // kh = pi/2 in 0.6 m of water: omega^2 = g k tanh(kh)
  const double k = 0.5 * std::numbers::pi / 0.6;
  EXPECT_NEAR(e.scene().paddles[0].period.value(), 2.0 * std::numbers::pi / std::sqrt(9.81 * k * std::tanh(k * 0.6)), 1e-12);
  EXPECT_DOUBLE_EQ(e.scene().paddles[0].wave_height.value(), 0.06);
  const auto mooring = e.add_mooring(body, {1.2, 0.0});
  const MooringSpec& m = e.scene().moorings[mooring];
  EXPECT_EQ(m.body, "cylinder");
  EXPECT_NEAR(m.attachment[0], 0.0, 1e-12);  // the bottom of the cylinder, nearest the anchor
  EXPECT_NEAR(m.attachment[1], -0.15, 1e-12);
  EXPECT_NEAR(m.stiffness, 1000.0 * 9.81 * 0.3, 1e-9);
  const auto gauge = e.add_gauge(1.6);
  const auto probe = e.add_probe({0.8, 0.3});
  EXPECT_EQ(e.problems().find("paddle"), std::string::npos) << e.problems();

  // Each is picked where it is drawn
  EXPECT_EQ(*e.pick({0.19, 0.9}, 0.01), (Selection{ObjectKind::paddle, paddle}));  // on the paddle's wall
  EXPECT_EQ(*e.pick({1.205, 0.005}, 0.01), (Selection{ObjectKind::mooring, mooring}));  // its anchor
  EXPECT_EQ(*e.pick({1.2, 0.6}, 0.01), (Selection{ObjectKind::body, body}));
  EXPECT_EQ(*e.pick({1.6, 0.2}, 0.01), (Selection{ObjectKind::gauge, gauge}));
  EXPECT_EQ(*e.pick({0.8, 0.305}, 0.01), (Selection{ObjectKind::probe, probe}));
  EXPECT_FALSE(e.pick({0.5, 1.0}, 0.01));

  // Paddles and gauges move along x, anchors and probes in the plane
  e.select(Selection{ObjectKind::paddle, paddle});
  EXPECT_TRUE(e.move_selected({0.1, 0.3}));
  EXPECT_DOUBLE_EQ(e.scene().paddles[0].x, 0.3);
  e.select(e.pick({1.2, 0.0}, 0.01));
  EXPECT_TRUE(e.move_selected({0.2, 0.05}));
  EXPECT_DOUBLE_EQ(e.scene().moorings[0].anchor[0], 1.4);
  EXPECT_DOUBLE_EQ(e.scene().moorings[0].anchor[1], 0.05);
  e.select(Selection{ObjectKind::gauge, gauge});
  EXPECT_TRUE(e.move_selected({-0.1, 0.5}));
  EXPECT_DOUBLE_EQ(e.scene().gauges[0].x, 1.5);
  EXPECT_FALSE(e.rotate_selected(10.0));  // only bodies turn

  // Delete each kind; the others stay
  e.select(Selection{ObjectKind::mooring, mooring});
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().moorings.empty());
  EXPECT_EQ(e.scene().bodies.size(), 1u);
  e.select(Selection{ObjectKind::paddle, paddle});
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().paddles.empty());
  e.select(Selection{ObjectKind::probe, probe});
  EXPECT_TRUE(e.delete_selected());
  e.select(Selection{ObjectKind::gauge, gauge});
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().probes.empty());
  EXPECT_TRUE(e.scene().gauges.empty());
  e.select(Selection{ObjectKind::paddle, 0});  // no such paddle now
  EXPECT_FALSE(e.selection());
}

TEST(SceneEditor, RotatesABodyByTheAngleTheDragTurnsThrough) {
  SceneEditor e(small_tank());
  e.add_body(ShapeType::box, {1.0, 0.8});  // 0.24 x 0.144
  // The handle sits above the body, beyond its outline
  const auto h = e.rotation_handle();
  ASSERT_TRUE(h);
  EXPECT_NEAR((*h)[0], 1.0, 1e-12);
  EXPECT_GT((*h)[1], 0.8 + 0.5 * 0.144);
  // Dragging it a quarter turn to the left turns the body +90 degrees
  EXPECT_TRUE(e.rotate_selected_by_drag(*h, {0.7, 0.8}));
  EXPECT_NEAR(e.scene().bodies[0].angle_deg, 90.0, 1e-9);
  const auto h2 = e.rotation_handle();
  EXPECT_NEAR((*h2)[0], 1.0 - ((*h)[1] - 0.8), 1e-9);  // the handle turned with it
  EXPECT_NEAR((*h2)[1], 0.8, 1e-9);
  // Across the -x axis the turn is the short way (-170 -> +170 is -20 degrees)
  e.edit().bodies[0].angle_deg = 0.0;
  EXPECT_TRUE(e.rotate_selected_by_drag({0.0, 0.8 - 0.1763}, {0.0, 0.8 + 0.1763}));  // from -170 deg to +170 deg about x = 1
  EXPECT_NEAR(e.scene().bodies[0].angle_deg, -20.0, 0.01);
  e.select(std::nullopt);
  EXPECT_FALSE(e.rotation_handle());
  EXPECT_FALSE(e.rotate_selected_by_drag({0, 0}, {1, 1}));
}

TEST(SceneEditor, SaveThenReloadGivesTheSameCase) {
  SceneEditor e(small_tank());
  e.add_body(ShapeType::cylinder, {0.5, 0.7});
  e.add_body(ShapeType::box, {1.4, 0.8});
  e.move_selected({0.05, 0.02});
  e.rotate_selected(10.0);
  e.add_body(ShapeType::wedge, {1.0, 0.9});
  e.delete_selected();  // the wedge
  e.add_probe({1.0, 0.3});
  e.add_gauge(0.8);
  e.add_paddle(0.15);
  e.move_selected({0.05, 0.0});
  e.add_mooring(0, {0.5, 0.0});
  e.move_selected({0.1, 0.0});
  e.edit().fluid.cfl = 0.15;
  const fs::path path = temp_file("edited.toml");
  e.save(path);
  EXPECT_FALSE(e.dirty());
  const SceneEditor back = SceneEditor::load(path);
  EXPECT_TRUE(test::same_scene(e.scene(), back.scene()));
  EXPECT_EQ(back.scene().bodies.size(), 2u);
  EXPECT_DOUBLE_EQ(back.scene().bodies[1].angle_deg, 10.0);
  ASSERT_EQ(back.scene().paddles.size(), 1u);
  EXPECT_DOUBLE_EQ(back.scene().paddles[0].x, 0.2);
  ASSERT_EQ(back.scene().moorings.size(), 1u);
  EXPECT_DOUBLE_EQ(back.scene().moorings[0].anchor[0], 0.6);
  // And the saved case compiles into a run: two bodies, the paddle (a
  // prescribed body), the mooring, the gauge, the probe
  const Compiled c = compile(back.scene());
  EXPECT_EQ(c.model.bodies.size(), 3u);
  EXPECT_EQ(c.model.moorings.size(), 1u);
  EXPECT_EQ(c.model.gauges.size(), 1u);
  EXPECT_EQ(c.model.probes.size(), 1u);
}

TEST(SceneEditor, AddsPicksMovesAndDeletesFlapsDampingZonesAndWaterBlocks) {
  SceneEditor e(small_tank());  // 2.0 x 1.2, water 0.6
  const auto flap = e.add_paddle(0.25, PaddleType::flap);
  EXPECT_EQ(*e.selection(), (Selection{ObjectKind::paddle, flap}));
  EXPECT_EQ(e.scene().paddles[flap].type, PaddleType::flap);
  EXPECT_DOUBLE_EQ(e.scene().paddles[flap].hinge_y, 0.0);
  EXPECT_DOUBLE_EQ(e.scene().paddles[flap].wave_height.value(), 0.06);
  const auto zone = e.add_damping_zone(1.5);
  EXPECT_EQ(*e.selection(), (Selection{ObjectKind::damping_zone, zone}));
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[zone].x[0], 1.5);
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[zone].x[1], 2.0);  // to the end wall
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[zone].strength, 1.0);
  const auto short_zone = e.add_damping_zone(1.95);  // too near the wall: a fifth of the tank
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[short_zone].x[0], 1.6);
  const auto block = e.add_water_block({0.5, 0.9});
  EXPECT_EQ(*e.selection(), (Selection{ObjectKind::water, block}));
  const WaterBlock& w = e.scene().water[block];
  EXPECT_DOUBLE_EQ(w.min[0], 0.3);  // 0.4 wide, 0.48 high, centred on the click
  EXPECT_DOUBLE_EQ(w.max[0], 0.7);
  EXPECT_NEAR(w.min[1], 0.66, 1e-12);
  EXPECT_NEAR(w.max[1], 1.14, 1e-12);
  const auto edge = e.add_water_block({1.95, 1.15});  // moved inside the tank
  EXPECT_DOUBLE_EQ(e.scene().water[edge].max[0], 2.0);
  EXPECT_DOUBLE_EQ(e.scene().water[edge].max[1], 1.2);
  EXPECT_EQ(e.problems(), "") << e.problems();

  // Picked where they are drawn: the flap's wall, the block, the zone's band (floor to top)
  EXPECT_EQ(*e.pick({0.24, 0.3}, 0.01), (Selection{ObjectKind::paddle, flap}));
  EXPECT_EQ(*e.pick({0.5, 0.8}, 0.01), (Selection{ObjectKind::water, block}));
  EXPECT_EQ(*e.pick({1.55, 0.3}, 0.01), (Selection{ObjectKind::damping_zone, zone}));
  EXPECT_EQ(*e.pick({1.55, 1.1}, 0.01), (Selection{ObjectKind::damping_zone, zone}));
  EXPECT_FALSE(e.pick({1.0, 0.3}, 0.01));

  // Moved: the zone along x, the block in the plane, the flap along x
  e.select(Selection{ObjectKind::damping_zone, zone});
  EXPECT_TRUE(e.move_selected({-0.2, 0.4}));
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[zone].x[0], 1.3);
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[zone].x[1], 1.8);
  e.select(e.pick({0.5, 0.8}, 0.01));
  EXPECT_TRUE(e.move_selected({0.1, -0.2}));
  EXPECT_DOUBLE_EQ(e.scene().water[block].min[0], 0.4);
  EXPECT_NEAR(e.scene().water[block].min[1], 0.46, 1e-12);
  EXPECT_NEAR(e.scene().water[block].max[1], 0.94, 1e-12);
  e.select(Selection{ObjectKind::paddle, flap});
  EXPECT_TRUE(e.move_selected({0.05, 0.3}));
  EXPECT_DOUBLE_EQ(e.scene().paddles[flap].x, 0.3);
  // A block moved out of the tank is a problem in the loader's words, naming its key
  e.select(Selection{ObjectKind::water, edge});
  EXPECT_TRUE(e.move_selected({0.5, 0.0}));
  EXPECT_NE(e.problems().find("key 'water[1].min': min [2.1, 0.72] is outside the tank"), std::string::npos) << e.problems();
  EXPECT_TRUE(e.delete_selected());
  EXPECT_EQ(e.problems(), "") << e.problems();

  // Deleted: each goes, the others stay
  e.select(Selection{ObjectKind::damping_zone, zone});
  EXPECT_TRUE(e.delete_selected());
  ASSERT_EQ(e.scene().damping_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(e.scene().damping_zones[0].x[0], 1.6);
  e.select(Selection{ObjectKind::water, block});
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().water.empty());
  e.select(Selection{ObjectKind::paddle, flap});
  EXPECT_TRUE(e.delete_selected());
  EXPECT_TRUE(e.scene().paddles.empty());
  EXPECT_EQ(e.scene().damping_zones.size(), 1u);
  e.select(Selection{ObjectKind::water, 0});  // none left
  EXPECT_FALSE(e.selection());
}

TEST(SceneEditor, ResizesTheTankAndSetsTheStillWaterByTheirHandles) {
  SceneEditor e(small_tank());  // 2.0 x 1.2, water 0.6, dx 0.05
  EXPECT_EQ(e.tank_handle(), (Vec2d{2.0, 1.2}));
  EXPECT_EQ(e.water_handle(), (Vec2d{2.0, 0.6}));
  // The still water as sampled: whole hexagonal rows of dx^2 / column, the
  // column dx sqrt(2 / sqrt3) fitted to the 2 m tank (37 columns)
  const double row = 0.05 * 0.05 / (2.0 / 37);
  EXPECT_NEAR(e.sampled_water_depth(), std::ceil(0.6 / row - 0.5) * row, 1e-12);
  EXPECT_NEAR(e.sampled_water_depth(), compile(e.scene()).model.still_water_depth, 1e-12);
  // Dragging the corner resizes the tank
  e.select(e.pick({2.005, 1.195}, 0.01));
  ASSERT_TRUE(e.selection());
  EXPECT_EQ(e.selection()->kind, ObjectKind::tank);
  const auto before = e.estimate_particles();
  EXPECT_TRUE(e.move_selected({1.0, 0.3}));
  EXPECT_DOUBLE_EQ(e.scene().tank.size[0], 3.0);
  EXPECT_DOUBLE_EQ(e.scene().tank.size[1], 1.5);
  EXPECT_DOUBLE_EQ(e.scene().tank.water_depth, 0.6);
  EXPECT_NEAR(static_cast<double>(e.estimate_particles().fluid), 1.5 * static_cast<double>(before.fluid), 2.0);
  EXPECT_FALSE(e.delete_selected()) << "the tank stays";
  EXPECT_DOUBLE_EQ(e.scene().tank.size[0], 3.0);
  // Lower than the water: the water fills it to the top
  e.resize_tank({3.0, 0.4});
  EXPECT_DOUBLE_EQ(e.scene().tank.water_depth, 0.4);
  EXPECT_EQ(e.problems(), "") << e.problems();
  // Never below 4 spacings
  e.resize_tank({-1.0, 0.01});
  EXPECT_DOUBLE_EQ(e.scene().tank.size[0], 0.2);
  EXPECT_DOUBLE_EQ(e.scene().tank.size[1], 0.2);
  e.resize_tank({3.0, 1.5});
  // The surface's handle on the right wall moves the water up and down, within the tank
  e.set_water_depth(0.6);
  e.select(e.pick({3.0, 0.605}, 0.01));
  ASSERT_TRUE(e.selection());
  EXPECT_EQ(e.selection()->kind, ObjectKind::still_water);
  EXPECT_TRUE(e.move_selected({0.3, 0.2}));
  EXPECT_DOUBLE_EQ(e.scene().tank.water_depth, 0.8);
  EXPECT_DOUBLE_EQ(e.scene().tank.size[0], 3.0) << "x does nothing";
  EXPECT_TRUE(e.move_selected({0.0, 5.0}));
  EXPECT_DOUBLE_EQ(e.scene().tank.water_depth, 1.5);
  EXPECT_TRUE(e.move_selected({0.0, -9.0}));
  EXPECT_DOUBLE_EQ(e.scene().tank.water_depth, 0.0);
  EXPECT_NE(e.problems().find("no water"), std::string::npos) << e.problems();
  EXPECT_FALSE(e.delete_selected());
}

TEST(SceneEditor, SaveThenReloadWithFlapsDampingZonesWaterBlocksAndAResizedTank) {
  SceneEditor e(small_tank());
  e.select(Selection{ObjectKind::tank, 0});
  e.move_selected({0.5, 0.1});
  e.select(Selection{ObjectKind::still_water, 0});
  e.move_selected({0.0, -0.1});
  e.add_paddle(0.2, PaddleType::flap);
  e.add_damping_zone(1.8);
  e.move_selected({-0.1, 0.0});
  e.add_water_block({1.2, 0.9});
  e.move_selected({-0.1, 0.05});
  e.add_water_block({2.0, 1.0});
  e.delete_selected();
  e.add_gauge(1.0);
  const fs::path path = temp_file("edited-tools.toml");
  e.save(path);
  const SceneEditor back = SceneEditor::load(path);
  EXPECT_TRUE(test::same_scene(e.scene(), back.scene()));
  EXPECT_DOUBLE_EQ(back.scene().tank.size[0], 2.5);
  EXPECT_DOUBLE_EQ(back.scene().tank.size[1], 1.3);
  EXPECT_DOUBLE_EQ(back.scene().tank.water_depth, 0.5);
  ASSERT_EQ(back.scene().paddles.size(), 1u);
  EXPECT_EQ(back.scene().paddles[0].type, PaddleType::flap);
  ASSERT_EQ(back.scene().damping_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(back.scene().damping_zones[0].x[0], 1.7);
  EXPECT_DOUBLE_EQ(back.scene().damping_zones[0].x[1], 2.4);
  ASSERT_EQ(back.scene().water.size(), 1u);
  EXPECT_NEAR(back.scene().water[0].min[0], 0.85, 1e-12);
  // It compiles into a run: the flap (a prescribed body), the zone, the block's water above the still water
  const Compiled c = compile(back.scene());
  ASSERT_EQ(c.model.bodies.size(), 1u);
  ASSERT_TRUE(c.model.bodies[0].paddle.has_value());
  EXPECT_TRUE(c.model.bodies[0].paddle->flap);
  EXPECT_EQ(c.model.damping_zones.size(), 1u);
  std::size_t high = 0;
  for (std::size_t i = 0; i < c.state.particles.size(); ++i)
    if (c.state.particles.kind[i] == ParticleKind::fluid && c.state.particles.y[i] > 0.7) ++high;
  EXPECT_GT(high, 50u);
}

TEST(SceneEditor, ProblemsNameTheKeyAsTheLoaderDoes) {
  SceneEditor e(small_tank());
  e.add_body(ShapeType::cylinder, {0.5, 0.7});
  e.edit().bodies[0].shape.diameter = -1.0;
  const std::string p = e.problems();
  EXPECT_NE(p.find("diameter"), std::string::npos) << p;
  e.edit().bodies[0].shape.diameter = 0.3;
  EXPECT_EQ(e.problems(), "");
  e.edit().tank.water_depth = 5.0;  // deeper than the tank
  EXPECT_NE(e.problems(), "");
}

TEST(SceneEditor, EstimatesTheParticleCountFromTheSpacing) {
  SceneEditor e(small_tank());
  const auto n = e.estimate_particles();
  EXPECT_EQ(n.fluid, static_cast<std::size_t>(2.0 * 0.6 / (0.05 * 0.05)));
  const Compiled c = compile(e.scene());
  const auto real = count_particles(c.state);
  EXPECT_NEAR(static_cast<double>(n.fluid), static_cast<double>(real.fluid), 0.1 * static_cast<double>(real.fluid));
  e.edit().fluid.spacing = 0.025;
  EXPECT_NEAR(static_cast<double>(e.estimate_particles().fluid), 4.0 * static_cast<double>(n.fluid), 0.005 * 4.0 * static_cast<double>(n.fluid));
  // A paddle: no water behind it, its wall counted with the bodies
  e.edit().fluid.spacing = 0.05;
  e.add_paddle(0.4);
  const auto np = e.estimate_particles();
  const auto real_p = count_particles(compile(e.scene()).state);
  EXPECT_NEAR(static_cast<double>(np.fluid), static_cast<double>(real_p.fluid), 0.1 * static_cast<double>(real_p.fluid));
  EXPECT_NEAR(static_cast<double>(np.body), static_cast<double>(real_p.body), 0.2 * static_cast<double>(real_p.body));
}

TEST(SceneEditor, OutlinesFollowPositionAndAngle) {
  BodySpec b;
  b.shape.type = ShapeType::box;
  b.shape.size = {0.4, 0.2};
  b.position = {1.0, 1.0};
  b.angle_deg = 90.0;
  const auto o = body_outline(b);
  ASSERT_EQ(o.size(), 4u);
  double xmin = 1e9, xmax = -1e9;
  for (const auto& p : o) {
    xmin = std::min(xmin, p[0]);
    xmax = std::max(xmax, p[0]);
  }
  EXPECT_NEAR(xmax - xmin, 0.2, 1e-12);  // rotated a quarter turn
  b.shape.type = ShapeType::cylinder;
  b.shape.diameter = 0.5;
  EXPECT_EQ(body_outline(b).size(), 48u);
}

}  // namespace
}  // namespace flotsam::session
