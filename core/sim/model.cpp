#include "sim/model.hpp"

namespace flotsam {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::neighbour_grid: return "neighbour_grid";
    case Stage::fluid_forces: return "fluid_forces";
    case Stage::integrate: return "integrate";
    case Stage::absorption: return "absorption";
    case Stage::body_motion: return "body_motion";
    case Stage::damping: return "damping";
    case Stage::shifting: return "shifting";
    case Stage::remove_escaped: return "remove_escaped";
  }
  return "?";
}

}  // namespace flotsam
