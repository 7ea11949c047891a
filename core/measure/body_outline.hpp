// The pressure along a rigid body's outline (2D), what a slamming study plots
// as the pressure coefficient against position: read from the body's outer
// layer of boundary particles, half a spacing inside the outline
// (bodies/body_shape.hpp), whose pressure the Adami, Hu & Adams 2012
// extrapolation (sph/adami_2012_boundary_pressure.hpp, eq. 27) carries from
// the water to them at every step (a body's particles always take it, with
// or without fluid.walls = "adami_2012"). A particle with no water within a
// kernel support reads the background pressure (0 unless set): the air's.
// Each point's arc length s is that of the outline point nearest it,
// counter-clockwise from the outline's start (body_shape.hpp arc_length_at:
// a wedge's keel apex, a box's lower left corner, a circle's lowest point).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/model.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

// A body's outline sites: the ids of its outer-layer particles in order of
// arc length, and that arc length (m, in [0, outline length)).
struct BodyOutline {
  std::size_t body = 0;            // index into Model::bodies
  std::vector<std::uint32_t> ids;  // [sites] particle ids
  std::vector<double> s;           // [sites] m, ascending
  double length = 0.0;             // the outline's length, m
};

// Throws std::invalid_argument for a 3D model (2D only so far).
BodyOutline body_outline(const Model& model, std::size_t body);

struct OutlineSample {
  double s = 0.0;         // arc length, m
  double x = 0.0, y = 0.0;  // the particle's position in the frame, m
  double pressure = 0.0;  // Pa
};

// The outline's samples in a frame, in arc-length order. Throws
// std::out_of_range if a site's particle is not in the frame.
std::vector<OutlineSample> outline_pressure(const BodyOutline& outline, const Snapshot& frame);

}  // namespace flotsam
