// `flotsam sweep CASE.toml --set KEY=SPEC... [-o OUTDIR] [--jobs N] [--threads N]
//  [--collect PATH]... [--rao BODY[:DOF]] [--png] [--quiet]`: run every combination of the swept
// keys (sweep_plan.hpp) as its own `flotsam run` process, several at once, and
// collect one table, OUTDIR/sweep.csv (one row per run: index, the swept
// values, status, exit code, steps, simulated and wall time, and each
// --collect PATH read from the run's summary.json).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "interrupt.hpp"

namespace CLI {
class App;
}

namespace flotsam::cli {

struct SweepOptions {
  std::string case_path;
  std::string out_dir;               // "" = out/<case file stem>-sweep
  std::vector<std::string> sets;     // KEY=a:b:n | KEY=v1,v2,... | KEY=VALUE
  std::vector<std::string> collect;  // dotted paths into summary.json, e.g. bodies.buoy.mean_power
  int jobs = 0;                      // runs at once; 0 = cores / threads
  int threads = 1;                   // OpenMP threads of each run
  bool png = false;                  // keep the runs' PNG frames (off: --no-png)
  bool quiet = false;                // no progress line
  std::string rao;                   // BODY or BODY:DOF: `flotsam rao` on the sweep when all runs are ok
  std::string flotsam_exe;           // the flotsam executable to run ("" = this process's own)
};

// Register the `sweep` subcommand on `app`, parsing into `options`.
CLI::App* add_sweep_subcommand(CLI::App& app, SweepOptions& options);

// Run the sweep. Returns kExitOk when every run ended "ok", kExitBadInput for a
// bad --set or a combination the case rejects (before any run starts),
// kExitDiverged when a run did not end ok (sweep.csv says which), and 128 +
// the signal when stopped (the runs are stopped and keep their output).
int sweep_command(const SweepOptions& options, std::ostream& log, bool log_is_tty, const StopCheck& stop = {});

}  // namespace flotsam::cli
