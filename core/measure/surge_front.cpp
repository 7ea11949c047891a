#include "measure/surge_front.hpp"

#include <algorithm>
#include <vector>

#include "sph/particles.hpp"

namespace flotsam {

double surge_front(const Snapshot& snap, double spacing, SurgeFrontOptions o) {
  const double band = o.band > 0 ? o.band : 3.0 * spacing;
  // Fluid particles in the floor band, furthest first (the vertical is y in
  // 2D, z in 3D; across is y in 3D).
  const bool three_d = snap.dimension == 3;
  struct Point { double x, up, across; };
  std::vector<Point> sheet;
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (snap.kind[i] != static_cast<std::uint8_t>(ParticleKind::fluid)) continue;
    const double up = three_d ? snap.z[i] : snap.y[i];
    if (up - o.floor_y > band) continue;
    sheet.push_back({snap.x[i], up, three_d ? double(snap.y[i]) : 0.0});
  }
  std::sort(sheet.begin(), sheet.end(), [](const Point& a, const Point& b) { return a.x > b.x; });
  const double r2 = (1.5 * spacing) * (1.5 * spacing);
  for (std::size_t k = 0; k < sheet.size(); ++k) {
    // Neighbours lie within 1.5 dx in x, so only a short window is searched.
    int neighbours = 0;
    for (std::size_t j = k > 64 ? k - 64 : 0; j < sheet.size() && j < k + 64; ++j) {
      if (j == k) continue;
      const double dx = sheet[j].x - sheet[k].x, dy = sheet[j].up - sheet[k].up;
      const double da = sheet[j].across - sheet[k].across;
      if (dx * dx + dy * dy + da * da <= r2) ++neighbours;
    }
    if (neighbours >= o.min_neighbours) return sheet[k].x - o.back_wall_x;
  }
  return 0.0;
}

}  // namespace flotsam
