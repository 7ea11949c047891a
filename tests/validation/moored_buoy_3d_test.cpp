// The moored buoy in a 3D flume section against the 2D case (issue 18,
// validation 6), CI-sized: cases/moored-buoy-3d.toml and
// cases/moored-buoy-waves.toml with the same overrides, so that both are one
// shorter flume at a coarser spacing:
// - dx 0.1 (h = 2 dx, 10 particles over the depth, D / dx = 5);
// - the flume 3.7 m long: the buoy 1.25 m from the piston (x = 1.45 m), the
//   beach's toe and a damping zone from x = 2.45 m to the far wall;
// - the paddle's ramp 1 s (the case: 2 s), to t = 6 s;
// - the buoy at z = 1.008 m: the still-water level as sampled at dx 0.1
//   (11 hexagonal rows 0.0919 m apart: 1.0098 m, printed) less about 2 mm
//   of compression under the water's weight;
// - the 3D section 0.8 m wide, periodic in y: 2 neighbour cells of 2 h =
//   0.4 m (the least the periodic grid takes, sph/neighbour_grid.hpp), 8
//   particles across; the buoy 0.8 m long, spanning the period; the line's
//   stiffness 2e4 N/m per metre x 0.8 m = 1.6e4 N/m.
// Asserted: the amplitude per metre of the horizontal wave force (3D:
// whole-body force / 0.8 m) within 10% of the 2D one. Amplitude: the first
// harmonic at the paddle's period T = 2 s, least squares over the two whole
// periods 2-6 s (the wave reaches the buoy at about 1 s and the ramp ends at
// 1 s). Not the zero up-crossings of the long test: at dx 0.1 the force's
// pressure noise (tens of N/m from frame to frame) makes extra crossings in
// the 2D record, where the 3D force, a sum over 8 slices, is smoother.
// Measured (docs/validation.md): 2D 98.4 N/m, 3D 95.5 N/m (-2.9%); about
// 400 CPU-s for the pair (5,736 3D particles, about 6,900 steps).
// The full case at dx 0.05 is moored_buoy_3d_long_test.cpp (label long).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "measure/wave_record.hpp"
#include "validation_support.hpp"
#include "waves_support.hpp"

namespace flotsam::validation {
namespace {

constexpr double kWidth = 0.8;                     // m, the 3D section's period in y
constexpr double kPeriod = 2.0;                    // s, the paddle's
constexpr double kFrom = 2.0, kTo = 6.0;           // s, the fit's window: two periods
constexpr double kStiffnessPerMetre = 2.0e4;       // N/m per metre, the 2D line's

// First-harmonic amplitude of fx / per over [kFrom, kTo], N/m.
double amplitude(const BodyRecord& b, double per) {
  WaveRecord fx{b.time, b.fx};
  for (double& f : fx.elevation) f /= per;
  return std::abs(harmonic_amplitudes(fx, 2 * std::numbers::pi / kPeriod, kFrom, kTo, 2).front());
}

TEST(MooredBuoy3D, HorizontalForceAmplitudePerMetreMatchesTheTwoDimensionalCase) {
  const std::vector<std::string> common{
      "fluid.spacing=0.1", "case.end_time=6.0", "paddle.0.ramp=1.0", "beach.toe_x=2.45",
      "damping_zone.0.x=[2.45, 3.7]", "gauge.0.x=0.45"};
  std::vector<std::string> flat_set = common, section_set = common;
  for (const char* s : {"tank.size=[3.7, 1.6]", "body.0.position=[1.45, 1.008]", "mooring.0.anchor=[1.45, 0.0]",
                        "probe.0.position=[1.85, 0.4]"})
    flat_set.push_back(s);
  for (const char* s : {"tank.size=[3.7, 0.8, 1.6]", "body.0.position=[1.45, 0.4, 1.008]", "body.0.shape.length=0.8",
                        "mooring.0.anchor=[1.45, 0.4, 0.0]", "gauge.0.y=0.4", "probe.0.position=[1.85, 0.4, 0.4]"})
    section_set.push_back(s);
  section_set.push_back("mooring.0.stiffness=" + std::to_string(kStiffnessPerMetre * kWidth));

  const WaveRun flat = run_waves("moored-buoy-waves", flat_set, "moored_buoy_2d_short_gauges.csv");
  const WaveRun slab = run_waves("moored-buoy-3d", section_set, "moored_buoy_3d_short_gauges.csv");
  ASSERT_EQ(flat.bodies.size(), 1u);
  ASSERT_EQ(slab.bodies.size(), 1u);
  EXPECT_NEAR(slab.still_water_depth, flat.still_water_depth, 1e-12);  // one lattice
  std::printf("moored buoy (CI-sized): still-water level as sampled %.4f m (2D), %.4f m (3D)\n",
              flat.still_water_surface, slab.still_water_surface);

  // Both records, per metre, for docs/validation.md and a look.
  std::vector<std::vector<double>> rows;
  const BodyRecord &b2 = flat.bodies[0], &b3 = slab.bodies[0];
  ASSERT_EQ(b2.time.size(), b3.time.size());
  for (std::size_t i = 0; i < b2.time.size(); ++i)
    rows.push_back({b2.time[i], b2.fx[i], b3.fx[i] / kWidth, b2.x[i], b3.x[i], b2.y[i], b3.y[i]});
  write_csv("moored_buoy_3d_short.csv", "time,fx_2d,fx_3d_per_m,x_2d,x_3d,z_2d,z_3d", rows);

  const double a2 = amplitude(b2, 1.0), a3 = amplitude(b3, kWidth);
  std::printf("moored buoy (CI-sized), horizontal force amplitude (first harmonic, %.0f-%.0f s): 2D %.1f N/m, "
              "3D section %.1f N/m (%+.1f%%)\n",
              kFrom, kTo, a2, a3, 100 * (a3 / a2 - 1));
  RecordProperty("amplitude_2d", std::to_string(a2));
  RecordProperty("amplitude_3d", std::to_string(a3));
  EXPECT_GT(a2, 30.0);  // the waves do reach the buoy
  EXPECT_LT(std::abs(a3 / a2 - 1), 0.10);
}

}  // namespace
}  // namespace flotsam::validation
