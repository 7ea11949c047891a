// SceneEditor: the editing model behind the studio's viewport and inspector,
// with no window: add, pick, move, rotate and delete objects (bodies,
// paddles (piston or flap), moorings, gauges, probes, damping zones, water
// blocks), resize the tank and set its still water by their handles, check
// the scene the way the case loader does, save and load it. The studio maps
// mouse positions to world coordinates and calls these.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace flotsam::session {

// tank: its top right corner (the resize handle); still_water: the still
// water's surface (its handle on the right wall). There is one of each; they
// move but are not deleted.
enum class ObjectKind { body, paddle, mooring, gauge, probe, damping_zone, water, tank, still_water };
const char* object_kind_name(ObjectKind k);

struct Selection {
  ObjectKind kind = ObjectKind::body;
  std::size_t index = 0;
  bool operator==(const Selection&) const = default;
};

class SceneEditor {
 public:
  explicit SceneEditor(Scene scene = {});

  const Scene& scene() const { return scene_; }
  // For the inspector's direct edits; marks the scene changed.
  Scene& edit();

  // Objects. New bodies get a unique name ("cylinder", "cylinder-2", ...) and
  // a size in proportion to the tank; they are selected.
  std::size_t add_body(ShapeType type, Vec2d position);
  // A paddle (piston, or flap hinged at the floor) with its face at x: wave
  // height a tenth of the water depth, the period of a wave four depths long
  // (kh = pi/2).
  std::size_t add_paddle(double x, PaddleType type = PaddleType::piston);
  // A mooring of body `body` anchored at `anchor` (world), attached at the
  // point of the body's outline nearest the anchor, no slack, the stiffness
  // of the body's waterline (rho g times its width, N/m per metre).
  std::size_t add_mooring(std::size_t body, Vec2d anchor);
  std::size_t add_gauge(double x);
  std::size_t add_probe(Vec2d position);
  // A damping zone from x to the end wall, growing towards it, strength 1
  // (at least a fifth of the tank long: it starts earlier when x is nearer
  // the wall than that).
  std::size_t add_damping_zone(double x);
  // A block of water a fifth of the tank wide and two fifths of its height
  // high, centred on `centre` and moved inside the tank where it reaches out.
  std::size_t add_water_block(Vec2d centre);

  // The tank: walls at x = 0 and size[0], the floor, open top up to size[1].
  // Resizing keeps each side at least 4 spacings and the still water no
  // deeper than the new height (the water depth the new tank implies).
  void resize_tank(Vec2d size);
  void set_water_depth(double depth);  // within [0, tank height]
  Vec2d tank_handle() const;           // (size[0], size[1]): drag to resize
  Vec2d water_handle() const;          // (size[0], water_depth): drag to set the depth
  // The still water as the compile samples it: tank.water_depth down to the
  // top of the last whole lattice row (sim/compile_waves.hpp), m.
  double sampled_water_depth() const;

  // The object under a world point: moorings by their anchor, probes, the
  // tank's and the still water's handles, bodies (last added on top), paddles
  // (their face and the wall behind it), gauges, water blocks, damping zones
  // (the band they cover, floor to top); within `tolerance` (m).
  std::optional<Selection> pick(Vec2d world, double tolerance) const;
  void select(std::optional<Selection> s);
  const std::optional<Selection>& selection() const { return selection_; }
  BodySpec* selected_body();

  // Act on the selection (false: nothing selected)
  // Move: a body, a probe, a mooring's anchor, a water block; paddles,
  // gauges and damping zones along x; the tank's handle resizes it, the still
  // water's handle moves the surface up or down.
  bool move_selected(Vec2d delta);        // m
  bool rotate_selected(double degrees);   // bodies
  // Rotate the selected body about its position by the angle the pointer
  // turned through, from `from` to `to` (world points), as a drag does.
  bool rotate_selected_by_drag(Vec2d from, Vec2d to);
  bool delete_selected();                 // a body takes its moorings with it; not the tank or the still water

  // Where the rotation handle of the selected body is drawn and picked
  // (world): beyond its outline, along its turned "up".
  std::optional<Vec2d> rotation_handle() const;

  // In a 3D scene (scene_editor_3d.cpp; z up, the floor at z = 0): a body
  // at `position` sized in proportion to the tank (a fifth of its smallest
  // side: a box d x d x 0.6 d, a sphere, a cylinder d across and d long, a
  // wedge d broad, 0.6 d high, d long), moved inside the tank where it
  // reaches out; a mooring of body `body` anchored at
  // `anchor`, attached at the point of the body's box (a sphere: its surface)
  // nearest the anchor, no slack, the stiffness rho g A of the body's
  // waterplane A (whole line, N/m); a gauge at (x, y); a probe at `position`.
  // They are selected, as in 2D.
  std::size_t add_body_at(ShapeType type, Vec3d position);
  std::size_t add_mooring_at(std::size_t body, Vec3d anchor);
  std::size_t add_gauge_at(double x, double y);
  std::size_t add_probe_at(Vec3d position);
  // The point of the selection a 3D drag moves (a body's position, a
  // mooring's anchor, a probe, a gauge's foot on the floor); move it by a
  // 3D `delta` (a gauge keeps to the floor, a mooring's anchor moves as given)
  std::optional<Vec3d> selected_point() const;
  bool move_selected_by(Vec3d delta);  // m; false: nothing selected that moves in 3D

  // What is wrong with the scene, in the loader's words ("" when it loads)
  std::string problems() const;
  // About how many particles the scene makes (fluid, then walls and bodies)
  struct ParticleEstimate {
    std::size_t fluid = 0, wall = 0, body = 0;
    std::size_t total() const { return fluid + wall + body; }
  };
  ParticleEstimate estimate_particles() const;

  // Files: save writes save_case(scene); load reads with the case loader
  // (throws CaseError).
  void save(const std::filesystem::path& path);
  static SceneEditor load(const std::filesystem::path& path);
  bool dirty() const { return dirty_; }
  // Bumped at every change: the studio restarts the session when it moves.
  std::uint64_t revision() const { return revision_; }

 private:
  void changed();
  std::string unique_name(const std::string& base) const;
  std::size_t count(ObjectKind k) const;

  Scene scene_;
  std::optional<Selection> selection_;
  bool dirty_ = false;
  std::uint64_t revision_ = 0;
};

// A body's outline in the world frame (closed polygon; a cylinder as 48
// points). Empty when the shape is impossible.
std::vector<Vec2d> body_outline(const BodySpec& body);
// Half a 3D body's extents along its own axes, before its orientation turns
// it (a wedge: about its middle, half its height above its keel apex; a
// mesh: 0, its size is in its file), m
Vec3d body_half_extents(const ShapeSpec& shape);

}  // namespace flotsam::session
