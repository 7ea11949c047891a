// Wave gauge: still water sampled as compile() samples it reads its depth; in
// 3D a hand-made sloping surface is read at the gauge's (x, y).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <utility>

#include "measure/wave_gauge.hpp"
#include "sim/simulation.hpp"

namespace flotsam {
namespace {

TEST(WaveGauge, StillWaterReadsItsDepth) {
  for (const double dx : {0.05, 0.02}) {
    Scene s;
    s.fluid.spacing = dx;
    s.tank.size = {2.0, 1.5};
    s.tank.water_depth = 0.8;
    s.fluid.gravity = {0.0, 0.0};  // no compression: the lattice as sampled
    s.fluid.sound_speed = 20.0;
    const Compiled c = compile(s);
    const Snapshot snap = make_snapshot(c.model, c.state);
    const InterpolationOptions o{c.model.kernel, c.model.smoothing_length, c.model.particle_mass};
    // The sampled water ends where its volume says: count x area / width.
    const double level = static_cast<double>(c.model.initial_fluid) * c.model.particle_mass / 1000.0 / 2.0;
    for (const double x : {0.5, 1.0, 1.37}) {
      EXPECT_NEAR(surface_height(snap, x, o, dx), level, 0.25 * dx) << "dx " << dx << " x " << x;
    }
    EXPECT_TRUE(std::isinf(surface_height(snap, 5.0, o, dx)));  // no water there
  }
}

// 3D: water under the plane z = 0.3 + 0.05 x + 0.1 y at rest density, in
// columns dx x dx of cubic cells hung from the plane (each column's top cell
// ends at the plane's height at the column's centre, so the particles' volume
// ends at the plane, as compile()'s water ends where its volume says); the
// gauge reads the plane's height at (x, y) within a twentieth of a spacing
// (1 mm), and the two points differ by 1.5 dx.
TEST(WaveGauge3d, SlopingSurfaceReadAtItsHeightAtTwoPoints) {
  const double dx = 0.02;
  const auto surface = [](double x, double y) { return 0.3 + 0.05 * x + 0.1 * y; };
  Snapshot snap;
  snap.dimension = 3;
  for (int i = 0; (i + 0.5) * dx < 1.0; ++i) {
    for (int j = 0; (j + 0.5) * dx < 0.6; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      for (int k = 0; surface(x, y) - (k + 0.5) * dx > 0; ++k) {
        snap.x.push_back(static_cast<float>(x));
        snap.y.push_back(static_cast<float>(y));
        snap.z.push_back(static_cast<float>(surface(x, y) - (k + 0.5) * dx));
        snap.density.push_back(1000.0f);
        snap.pressure.push_back(0.0f);
        snap.kind.push_back(0);
        snap.id.push_back(static_cast<std::uint32_t>(snap.id.size()));
      }
    }
  }
  const InterpolationOptions o{KernelType::wendland, 1.3 * dx, 1000.0 * dx * dx * dx};
  for (const auto& [x, y] : {std::pair{0.4, 0.25}, std::pair{0.7, 0.4}}) {
    // (0.34494 and 0.37496 m against 0.345 and 0.375 m when written)
    EXPECT_NEAR(surface_height_xy(snap, x, y, o, dx), surface(x, y), 0.05 * dx) << "x " << x << " y " << y;
  }
  EXPECT_TRUE(std::isinf(surface_height_xy(snap, 0.4, 2.0, o, dx)));  // no water there
}

}  // namespace
}  // namespace flotsam
