// The constant-speed wedges (cases/wedge-constant-speed-30.toml, -45.toml)
// run under a named density-diffusion scheme, measured for issue 17's quiet
// pressure: the raw slamming coefficient Cs = F / (rho V^3 t cot(beta)) =
// F / (0.5 rho V^2 2c), c = V t cot(beta), sampled every 0.25 ms, its mean and
// standard deviation over V t / z_k in [0.2, 0.8] (measure/signal_spread.hpp),
// and the run's wall time.
#pragma once

#include <string>
#include <vector>

#include "measure/signal_spread.hpp"

namespace flotsam::validation {

// A scheme as --set overrides of the case ([fluid] keys), with its name.
struct DiffusionScheme {
  std::string name;                    // for tables and file names, e.g. "antuono+sun_2017"
  std::vector<std::string> overrides;  // e.g. {"fluid.density_diffusion.model=antuono"}
};

// none, molteni, fourtakas, antuono, antuono + Sun 2017 shifting (delta-plus-SPH),
// riemann (Zhang, Hu & Adams 2017; fluid.scheme = "riemann").
std::vector<DiffusionScheme> diffusion_schemes();

struct WedgeNoise {
  SignalSpread cs;          // Cs over V t / z_k in [0.2, 0.8]
  double wall_seconds = 0;  // the run's wall time (steady clock)
  long long steps = 0;
};

// The wedge of `deadrise_deg` (30 or 45) at `spacing` m under `scheme`, keel
// at the sampled surface; writes build/validation/wedge_noise_DEG_SCHEME.csv
// (time, V t / z_k, Cs).
WedgeNoise measure_wedge_noise(int deadrise_deg, double spacing, const DiffusionScheme& scheme);

}  // namespace flotsam::validation
