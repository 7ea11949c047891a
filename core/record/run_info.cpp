#include "record/run_info.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <limits>
#include <utility>

#include "sim/model.hpp"
#include "sim/snapshot.hpp"

namespace flotsam::record {

RunInfo make_run_info(const Model& model, const Snapshot& first, std::string case_text,
                      std::string flotsam_version) {
  RunInfo info;
  info.case_name = model.case_name;
  info.case_text = std::move(case_text);
  info.flotsam_version = std::move(flotsam_version);
  info.dimension = model.dimension;
  info.spacing = model.spacing;
  info.smoothing_length = model.smoothing_length;
  info.rest_density = model.rest_density;
  info.sound_speed = model.sound_speed;
  info.eos_stiffness = model.eos_stiffness;
  info.eos_gamma = model.eos_gamma;
  info.background_pressure = model.background_pressure;
  info.gravity = model.gravity;
  info.domain_min = model.domain_min;
  info.domain_max = model.domain_max;
  info.end_time = model.end_time;
  info.output_interval = model.output_interval;
  info.ptos = model.ptos;

  // The vertical (y in 2D, z in 3D) and the coordinates of the first snapshot
  const bool three_d = model.dimension == 3;
  const std::size_t dims = three_d ? 3 : 2;
  const std::size_t up = dims - 1;
  const std::array<const std::vector<float>*, 3> coord = {&first.x, &first.y, three_d ? &first.z : &first.y};

  // Kinds by id; ids of the first snapshot are 0 .. N-1
  std::size_t n = 0;
  for (const std::uint32_t id : first.id) n = std::max<std::size_t>(n, std::size_t{id} + 1);
  info.kind.assign(n, 0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < first.size(); ++k) {
    info.kind[first.id[k]] = first.kind[k];
    if (first.kind[k] == 0) {
      lo = std::min(lo, static_cast<double>((*coord[up])[k]));
      hi = std::max(hi, static_cast<double>((*coord[up])[k]));
    }
  }
  info.water_height = hi >= lo ? hi - lo : 0.0;

  // View: the bounding box of every particle at t = 0 (tank walls included),
  // half a spacing around it and a fifth of its height above it for splashes
  // (2D: the first two components; the third stays 0)
  const double inf = std::numeric_limits<double>::infinity();
  std::array<double, 3> bmin{inf, inf, 0.0}, bmax{-inf, -inf, 0.0};
  if (three_d) bmin[2] = inf, bmax[2] = -inf;
  for (std::size_t k = 0; k < first.size(); ++k)
    for (std::size_t d = 0; d < dims; ++d) {
      bmin[d] = std::min(bmin[d], static_cast<double>((*coord[d])[k]));
      bmax[d] = std::max(bmax[d], static_cast<double>((*coord[d])[k]));
    }
  bool spread = true;
  for (std::size_t d = 0; d < dims; ++d) spread = spread && bmax[d] > bmin[d];
  if (!spread) {
    bmin = model.domain_min;
    bmax = model.domain_max;
  }
  const double m = 0.5 * model.spacing;
  for (std::size_t d = 0; d < dims; ++d) {
    double top = bmax[d] + m;
    if (d == up) top += 0.2 * (bmax[d] - bmin[d]);
    info.view_min[d] = std::max(model.domain_min[d], bmin[d] - m);
    info.view_max[d] = std::min(model.domain_max[d], top);
  }

  // Outlines about the centre of mass (a circle as a 96-gon), moorings, gauges
  constexpr int kCircleVertices = 96;
  for (const BodyModel& b : model.bodies) info.paddles += b.paddle.has_value();
  for (const BodyModel& b : model.bodies) {
    if (model.dimension == 3) break;  // 3D bodies have no outline (a 3D renderer would want their surface)
    BodyGeometry& g = info.body_geometry.emplace_back();
    g.name = b.name;
    g.paddle = b.paddle.has_value();
    const Vec2d c = b.centre_of_mass;
    if (b.shape.circle) {
      for (int k = 0; k < kCircleVertices; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kCircleVertices;
        g.outline.push_back({b.shape.radius * std::cos(a) - c[0], b.shape.radius * std::sin(a) - c[1]});
      }
    } else {
      for (const Vec2d& p : b.shape.polygon) g.outline.push_back({p[0] - c[0], p[1] - c[1]});
    }
  }
  for (const MooringModel& l : model.moorings)
    info.moorings.push_back({model.bodies.at(l.body).name, l.anchor, l.attachment});
  // Gauges at x (3D: (x, y)), probes at (x, y) (3D: (x, y, z)); 0 where the dimension has none
  for (const GaugeSpec& g : model.gauges) info.gauges.push_back({g.name, g.x, three_d ? g.y : 0.0, 0.0});
  for (const ProbeSpec& p : model.probes)
    info.probes.push_back({p.name, p.position[0], p.position[1], three_d ? p.position[2] : 0.0});
  return info;
}

}  // namespace flotsam::record
