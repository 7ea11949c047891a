// `flotsam run CASE.toml [-o OUTDIR] [--set KEY=VALUE]... [--threads N] [--quiet]
//  [--frames DIR] [--field velocity|pressure|density] [--size WxH] [--no-png]`:
// load, compile, step to the end time, write case.toml, summary.json, CSV
// frames, run.h5 and PNG frames.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "frame_layers.hpp"
#include "interrupt.hpp"

namespace CLI {
class App;
}

namespace flotsam::cli {

struct RunOptions {
  std::string case_path;
  std::string out_dir;                 // "" = out/<case name>
  std::vector<std::string> overrides;  // "KEY=VALUE", dotted case keys
  int threads = 0;                     // OpenMP threads; 0 = the OpenMP default (all cores)
  bool quiet = false;                  // no progress lines
  // PNG frames rendered while it runs (when built with record and render)
  std::string frames_dir;              // "" = OUTDIR/frames
  std::string field = "velocity";      // velocity | pressure | density
  std::string size = "1280x720";       // WxH
  bool no_png = false;                 // no PNG frames
  // Checkpoints and restart (run_restart.hpp), video (video.hpp)
  std::string restart_path;            // --restart RUN.h5: continue that run ("" = a new run from CASE)
  int checkpoint_every = 1;            // checkpoint at every N-th output frame (and at the end); 0 = none
  std::string video;                   // --video OUT.mp4: join the PNG frames with ffmpeg ("" = no video)
  FrameLayers layers;                  // --smooth, --vectors, --vector-speed, --no-outlines (PNG frames)
  std::vector<std::string> view;       // --view KEY=VALUE as "view.KEY=VALUE", applied after the --set ones
};

// Register the `run` subcommand on `app`, parsing into `options`.
CLI::App* add_run_subcommand(CLI::App& app, RunOptions& options);

// Run the case. Messages and progress go to `log`; `log_is_tty` redraws the
// progress line in place. `stop` is polled between steps: when it returns a
// signal number the run records its state, closes its files with status
// "interrupted" and returns 128 + that number. Returns an exit code (exit_codes.hpp).
int run_case(const RunOptions& options, std::ostream& log, bool log_is_tty, const StopCheck& stop = {});

}  // namespace flotsam::cli
