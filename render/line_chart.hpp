// A line chart drawn in software into an RGB image (no GL): axes with tick
// labels in the built-in bitmap font, one polyline or set of markers per
// series, a legend. What `flotsam validate` draws its comparison plots with
// (studio/cli/validate_command.cpp), written with write_png (image.hpp).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "image.hpp"

namespace flotsam::render {

struct ChartSeries {
  std::string label;
  Rgb colour;
  std::vector<std::pair<double, double>> points;  // (x, y), in the order drawn
  bool markers = false;                           // hollow squares at the points (measured data), else a line
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  int width = 960, height = 600;  // pixels
  double y_min = NAN, y_max = NAN;  // the y axis's span where set (what lies beyond is cut off)
  bool legend_right = false;        // the legend in the top right corner, else the top left
};

// The chart's picture; the axes span the series' finite points (a little
// wider) unless set, with about five ticks each.
Image draw_chart(const Chart& chart);

}  // namespace flotsam::render
