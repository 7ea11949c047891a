// Line plots drawn with ImGui's draw lists (no plotting library): a framed
// box, one polyline per series, the value range and the last values.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "imgui.h"

namespace flotsam::studio {

struct PlotSeries {
  std::string label;
  ImU32 color = 0;
  std::vector<double> values;  // one per time
};

// Draws at the cursor, `size` pixels; `marker_time`: a vertical line (e.g.
// the replay position), NaN for none. `times` is the abscissa, named
// `x_name` in `x_unit` under the plot (the time by default; e.g. the arc
// length along a body's outline).
void line_plot(const char* title, std::span<const double> times, std::span<const PlotSeries> series,
               ImVec2 size, double marker_time, const char* x_name = "t", const char* x_unit = "s");

}  // namespace flotsam::studio
