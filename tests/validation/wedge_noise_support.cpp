#include "wedge_noise_support.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "validation_support.hpp"

namespace flotsam::validation {

std::vector<DiffusionScheme> diffusion_schemes() {
  const std::string model = "fluid.density_diffusion.model=";
  return {{"none", {model + "none"}},
          {"molteni", {model + "molteni"}},
          {"fourtakas", {model + "fourtakas"}},
          {"antuono", {model + "antuono"}},
          {"antuono+sun_2017", {model + "antuono", "fluid.shifting.model=sun_2017"}},
          // Zhang, Hu & Adams 2017: the Riemann solver's dissipation alone (no
          // density diffusion, no artificial viscosity), as the paper runs it.
          {"riemann", {"fluid.scheme=riemann", model + "none", "fluid.viscosity.alpha=0"}}};
}

WedgeNoise measure_wedge_noise(int deadrise_deg, double spacing, const DiffusionScheme& scheme) {
  const std::string name = "wedge-constant-speed-" + std::to_string(deadrise_deg);
  std::vector<std::string> overrides = scheme.overrides;
  overrides.push_back("fluid.spacing=" + std::to_string(spacing));
  const auto start = std::chrono::steady_clock::now();
  Compiled c = load_case_touching_surface(name, "wedge", overrides);
  constexpr double pi = std::numbers::pi;
  const double rho = 1000.0, speed = 2.0, breadth = 0.5;  // the cases' values
  const double beta = deadrise_deg * pi / 180.0, cot = 1.0 / std::tan(beta);
  const double knuckle_depth = 0.5 * breadth * std::tan(beta);  // z_k
  std::vector<double> depth, cs;
  std::vector<std::vector<double>> rows;
  run_to(c, sample_times(2.5e-4, c.model.end_time), [&](double t, const Snapshot& s) {
    depth.push_back(speed * t / knuckle_depth);
    cs.push_back(s.bodies[0].fy / (rho * speed * speed * speed * t * cot));
    rows.push_back({t, depth.back(), cs.back()});
  });
  WedgeNoise r;
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.steps = static_cast<long long>(c.state.step);
  r.cs = signal_spread(depth, cs, 0.2, 0.8);
  write_csv("wedge_noise_" + std::to_string(deadrise_deg) + "_" + scheme.name + ".csv",
            "time,depth_over_knuckle,cs", rows);
  return r;
}

}  // namespace flotsam::validation
