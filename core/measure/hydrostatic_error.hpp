// Hydrostatic pressure error: the time-mean SPH pressure on a vertical line
// through still water against the closed form of a Tait fluid at rest. Shared
// by tests/validation/hydrostatic_test.cpp and `flotsam bench`.
//
// The level H is where the water actually stands: its volume sum_i m / rho_i
// over the tank width, averaged over the samples. The water is weakly
// compressible, so it stands rho0 g H^2 / (2 K) lower (K = rho0 c0^2) than its
// volume at rest density would; and the pressure follows the local density,
// so the exact profile is the Tait fluid's. With the Tait equation of state
// p = B ((rho/rho0)^gamma - 1) (Batchelor 1967; Monaghan 1994, J. Comput.
// Phys. 110:399; sph/tait_eos.hpp) and the hydrostatic balance
// dp/dy = -rho(p) g with p(H) = 0, integrated in closed form:
//   (1 + p/B)^((gamma-1)/gamma) = 1 + (gamma-1)/gamma rho0 g (H - y) / B.
// In 3D the line is vertical (z) at (x, y), and H is the volume over the
// tank's horizontal area. The line runs from one spacing above the floor to 3 spacings below the
// level at rest density, every spacing (the top 3 dx, where the kernel
// support is cut by the surface, are left out).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "measure/interpolation.hpp"
#include "sim/snapshot.hpp"

namespace flotsam {

// A Tait fluid at rest under gravity g (m/s^2, pointing down -y).
struct TaitColumn {
  double rest_density = 1000.0;  // rho0, kg/m^3
  double gravity = 9.81;         // g, m/s^2
  double stiffness = 0.0;        // B, Pa
  double gamma = 7.0;            // Tait exponent, -
};

// Pressure of the Tait fluid at rest at `depth` = H - y below its surface, Pa.
double tait_hydrostatic_pressure(const TaitColumn& fluid, double depth);

// Sample times: the last 0.5 s of the run every 0.01 s (several samples per
// period of a 1 m column's acoustic mode, 4 H / c0 = 0.09 s at c0 = 44 m/s,
// so the mean does not alias it); none before t = 0.
std::vector<double> hydrostatic_sample_times(double end_time);

struct HydrostaticOptions {
  double x = 0.0;           // the vertical line, m (the tank's centre line)
  double y = 0.0;           // 3D: the line's y, m
  double tank_width = 0.0;  // m
  double tank_breadth = 1.0;  // 3D: the tank's extent along y, m (2D: per metre of width)
  double spacing = 0.0;     // dx, m
  double rest_level = 0.0;  // level of the water at rest density, m (fluid count x m / rho0 / width [/ breadth])
  TaitColumn fluid;
  InterpolationOptions interpolation;
};

struct HydrostaticRow {
  double y = 0, pressure = 0, exact = 0, relative_error = 0;  // height (y in 2D, z in 3D) m, Pa, Pa, -
};

struct HydrostaticResult {
  double level = 0.0;  // H, m: mean over the samples of the water's volume over the width
  double worst = 0.0;  // max |p - p_exact| / p_exact over the line, -
  std::vector<HydrostaticRow> rows;
};

// Accumulates snapshots; result() compares their mean with the closed form.
class HydrostaticProfile {
 public:
  explicit HydrostaticProfile(const HydrostaticOptions& options);
  void add(const Snapshot& snap);
  std::size_t samples() const { return samples_; }
  HydrostaticResult result() const;  // needs at least one sample
  // The line's points (x, height, 0) in 2D, (x, y, height) in 3D.
  const std::vector<std::array<double, 3>>& points() const { return points_; }

 private:
  HydrostaticOptions o_;
  std::vector<std::array<double, 3>> points_;
  int dimension_ = 0;  // of the snapshots, from the first one
  std::vector<double> pressure_sum_;
  double level_sum_ = 0.0;
  std::size_t samples_ = 0;
};

}  // namespace flotsam
