#include "measure/body_outline.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace flotsam {

BodyOutline body_outline(const Model& model, std::size_t body) {
  if (model.dimension != 2) throw std::invalid_argument("the pressure along a body's outline is 2D only so far");
  const BodyModel& b = model.bodies.at(body);
  BodyOutline out;
  out.body = body;
  out.length = outline_length(b.shape);
  // The outer layer: particles within a spacing of the outline (layer 0 lies
  // half a spacing inside it, layer 1 one and a half).
  std::vector<std::uint32_t> ids;
  std::vector<double> s;
  for (std::size_t k = 0; k < b.offsets.size(); ++k) {
    const Vec2d p{b.offsets[k][0] + b.centre_of_mass[0], b.offsets[k][1] + b.centre_of_mass[1]};
    if (signed_distance(b.shape, p) <= -model.spacing) continue;
    ids.push_back(b.first_id + static_cast<std::uint32_t>(k));
    s.push_back(arc_length_at(b.shape, p));
  }
  // In order of arc length (ties by id: a stable order from run to run)
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return s[a] < s[c]; });
  for (const std::size_t k : order) {
    out.ids.push_back(ids[k]);
    out.s.push_back(s[k]);
  }
  return out;
}

std::vector<OutlineSample> outline_pressure(const BodyOutline& outline, const Snapshot& frame) {
  std::vector<OutlineSample> out;
  out.reserve(outline.ids.size());
  for (std::size_t k = 0; k < outline.ids.size(); ++k) {
    // The frame is ordered by id (sim/snapshot.hpp)
    const auto it = std::lower_bound(frame.id.begin(), frame.id.end(), outline.ids[k]);
    if (it == frame.id.end() || *it != outline.ids[k])
      throw std::out_of_range("body particle " + std::to_string(outline.ids[k]) + " is not in the frame");
    const auto j = static_cast<std::size_t>(it - frame.id.begin());
    out.push_back({outline.s[k], frame.x[j], frame.y[j], frame.pressure[j]});
  }
  return out;
}

}  // namespace flotsam
