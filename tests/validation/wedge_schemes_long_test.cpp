// Issue 17, quiet pressure: the density-diffusion schemes measured against
// each other on the constant-speed wedges at the CI test's spacing (dx 0.01),
// one after the other in one process (wedge_noise_support.hpp). Prints the
// table that docs/validation.md records and writes it to
// build/validation/wedge_schemes.csv. Asserts that each scheme's mean Cs over
// V t / z_k in [0.2, 0.8] lies between von Karman's pi cot(beta) and
// Wagner's (pi^3/4) cot(beta) (the bounds of wedge_constant_speed_test.cpp);
// the noise criterion is wedge_quiet_pressure_long_test.cpp's.
// Label "long": twelve runs, some 5 minutes on the loaded machine.
// FLOTSAM_WEDGE_SCHEMES=riemann,fourtakas (names, comma-separated) runs only
// those rows (to measure a new scheme beside one old one in one sitting).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <numbers>

#include "validation_support.hpp"
#include "wedge_noise_support.hpp"

namespace flotsam {
namespace {

TEST(WedgeSchemes, EverySchemeMeasuredOnBothWedges) {
  std::vector<std::vector<double>> rows;
  std::printf("%-18s %4s %8s %8s %8s %8s %7s\n", "scheme", "deg", "mean Cs", "std Cs", "std/mean", "wall s",
              "steps");
  const auto schemes = validation::diffusion_schemes();
  const char* only = std::getenv("FLOTSAM_WEDGE_SCHEMES");
  const std::string wanted = only ? "," + std::string(only) + "," : "";
  for (std::size_t k = 0; k < schemes.size(); ++k) {
    if (only && wanted.find("," + schemes[k].name + ",") == std::string::npos) continue;
    for (int deg : {30, 45}) {
      const validation::WedgeNoise w = validation::measure_wedge_noise(deg, 0.01, schemes[k]);
      std::printf("%-18s %4d %8.3f %8.3f %7.1f%% %8.1f %7lld\n", schemes[k].name.c_str(), deg, w.cs.mean,
                  w.cs.std_dev, 100 * w.cs.relative, w.wall_seconds, w.steps);
      std::fflush(stdout);
      rows.push_back({double(k), double(deg), w.cs.mean, w.cs.std_dev, w.cs.relative, w.wall_seconds,
                      double(w.steps)});
      const double cot = 1.0 / std::tan(deg * std::numbers::pi / 180.0);
      EXPECT_GT(w.cs.mean, std::numbers::pi * cot) << schemes[k].name << " at " << deg << " deg";
      EXPECT_LT(w.cs.mean, std::pow(std::numbers::pi, 3) / 4 * cot) << schemes[k].name << " at " << deg << " deg";
    }
  }
  validation::write_csv("wedge_schemes.csv", "scheme_index,deadrise_deg,mean_cs,std_cs,relative,wall_s,steps", rows);
}

}  // namespace
}  // namespace flotsam
