#include "volume_splat.hpp"

#include <algorithm>
#include <cmath>

#include "sph/wendland_1995.hpp"

namespace flotsam::render {

VolumeSplat splat_volume(const VolumeSources& sources, double spacing, double h, const VolumeGrid& grid) {
  VolumeSplat out;
  out.kernel_sum.assign(grid.size(), 0.0);
  out.weighted.assign(grid.size(), 0.0);
  const WendlandC2Kernel kernel(h, 3);
  const double volume = spacing * spacing * spacing;  // V_j = dx^3 (rho0 / rho_j to within a percent)
  const double reach = WendlandC2Kernel::support_factor * h / grid.step;  // support, in grid steps
  for (std::size_t p = 0; p < sources.position.size(); ++p) {
    const std::array<double, 3>& x = sources.position[p];
    const double f = sources.value[p];
    // The particle in grid units and the box of points within its support
    std::array<double, 3> g{};
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      g[a] = (x[a] - grid.origin[a]) / grid.step;
      lo[a] = std::max(0, static_cast<int>(std::ceil(g[a] - reach)));
      hi[a] = std::min(grid.n[a] - 1, static_cast<int>(std::floor(g[a] + reach)));
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      const double dz = (k - g[2]) * grid.step;
      for (int j = lo[1]; j <= hi[1]; ++j) {
        const double dy = (j - g[1]) * grid.step;
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const double dx = (i - g[0]) * grid.step;
          const double w = kernel.value(std::sqrt(dx * dx + dy * dy + dz * dz)) * volume;
          if (w == 0.0) continue;
          const std::size_t q = grid.index(i, j, k);
          out.kernel_sum[q] += w;
          out.weighted[q] += w * f;
        }
      }
    }
  }
  return out;
}

}  // namespace flotsam::render
