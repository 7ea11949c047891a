// compile() for the wave flume: the beach as a fixed sloping wall of boundary
// particles, and pressure probes placed away from the walls (sensors on them).
#pragma once

#include "scene/scene.hpp"
#include "sim/model.hpp"
#include "sim/sampling.hpp"
#include "sim/state.hpp"

namespace flotsam {

// [beach]: the surface rises at `slope` from (toe_x, 0) to the end of the
// tank (3D: a plane z = slope (x - toe_x) across the tank's whole width y).
// Wall particles (dynamic boundary, as the tank walls) in `layers` lines
// parallel to it at (k + 1/2) dx below it, dx apart along it, inside the
// tank (3D: that section repeated at the floor's rows y = (i + 1/2) dx); the
// water below it or within half a spacing above it is removed (so the water
// meets the true surface, as at bodies) and ids renumbered.
void add_beach(const Scene& scene, double spacing, int layers, ParticleArrays& particles);

// Depth of the still water as sampled: the top of the last lattice row below
// tank.water_depth (rows at (j + 1/2) row), e.g. 0.977 m for 1 m at dx 0.05.
double still_water_depth(const Scene& scene, const WaterLattice& lattice);

// Height of the beach surface at x (0 before the toe; no beach: 0).
double beach_height(const Scene& scene, double x);

// [[probe]]s into m.probes: a probe closer than a kernel support 2h to the
// floor, the walls at x = 0 and x = lx (3D: also y = 0 and y = ly, unless y
// is periodic), the beach or a paddle's face at its furthest stroke is moved
// straight away from it (along the wall's normal) to a support's distance,
// with a warning in m.warnings naming the probe. Needs m.support_radius and
// the paddles in m.bodies. A sensor (on = "wall") is not moved off its wall:
// it is put on the face of the nearest tank wall (scene/tank_wall.hpp) at
// the foot of its position, with the face's normal into the water in
// ProbeSpec::normal.
void place_probes(const Scene& scene, Model& m);

}  // namespace flotsam
