// `flotsam render RUN.h5 [-o DIR] [--field velocity|pressure|density] [--size WxH] [--view KEY=VALUE]...`:
// replay a recorded run into DIR/frame_00000.png, ... (default DIR:
// <folder of RUN.h5>/frames-<field>), headless through OSMesa. A frame
// rendered here is byte for byte the one `flotsam run` rendered live with the
// same field and size. Exit 1 with a message for a missing, truncated or
// damaged file.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "frame_layers.hpp"

namespace CLI {
class App;
}

namespace flotsam::cli {

struct RenderOptions {
  std::string run_path;
  std::string out_dir;  // "" = <folder of RUN.h5>/frames-<field>
  std::string field = "velocity";
  std::string size = "1280x720";
  bool quiet = false;
  FrameLayers layers;   // --smooth, --vectors, --vector-speed, --no-outlines
  std::string video;    // --video OUT.mp4: join the frames with ffmpeg ("" = none)
  std::vector<std::string> view;  // --view KEY=VALUE as "view.KEY=VALUE", on the case run.h5 records
};

CLI::App* add_render_subcommand(CLI::App& app, RenderOptions& options);
int render_command(const RenderOptions& options, std::ostream& log);

}  // namespace flotsam::cli
