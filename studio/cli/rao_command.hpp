// `flotsam rao SWEEP_DIR --body NAME [--dof y] [--from T0] [--to T1] [-o DIR]`:
// from a `flotsam sweep` over regular waves, the response amplitude operator of
// one degree of freedom of one body against wave period (first harmonic over
// whole periods, measure/response_amplitude.hpp, over the wave amplitude H / 2
// the paddle was asked for) and, where the body's summary has a mean_power
// (a power take-off), the capture width ratio P / J against the linear wave's
// energy flux J (waves/airy_energy_flux.hpp). Writes DIR/rao.csv and the plots
// DIR/rao.png (and DIR/capture_width.png).
#pragma once

#include <ostream>
#include <string>

namespace CLI {
class App;
}

namespace flotsam::cli {

struct RaoOptions {
  std::string sweep_dir;
  std::string body;
  std::string dof = "y";  // a bodies.csv column: x, y, angle (2D); x, y, z, roll, pitch, yaw (3D)
  double from = -1.0;     // window start, s (< 0: half the run's end time)
  double to = -1.0;       // window end, s (< 0: the run's end)
  std::string out_dir;    // "" = the sweep's folder
  bool plot = true;       // write the PNG plots
};

CLI::App* add_rao_subcommand(CLI::App& app, RaoOptions& options);

// Returns kExitOk, or kExitBadInput (no sweep there, no such body or column,
// no regular-wave paddle, no run with a measurable response).
int rao_command(const RaoOptions& options, std::ostream& log);

}  // namespace flotsam::cli
