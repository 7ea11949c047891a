#include "line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "font5x7.hpp"

namespace flotsam::render {

namespace {

constexpr Rgb kBlack{20, 20, 20}, kGrid{225, 225, 225};

struct Canvas {
  Image& im;
  int clip_x0 = 0, clip_y0 = 0, clip_x1 = 1 << 30, clip_y1 = 1 << 30;  // drawn only within (the plot area for the series)
  void set(int x, int y, Rgb c) const {
    if (x < 0 || y < 0 || x >= im.width || y >= im.height || x < clip_x0 || y < clip_y0 || x > clip_x1 || y > clip_y1) return;
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) + static_cast<std::size_t>(x)) * 3;
    im.rgb[i] = c.r;
    im.rgb[i + 1] = c.g;
    im.rgb[i + 2] = c.b;
  }
  void dot(int x, int y, Rgb c, int r) const {
    for (int a = -r; a <= r; ++a)
      for (int b = -r; b <= r; ++b) set(x + a, y + b, c);
  }
  // Bresenham's line, `r` pixels either side
  void line(int x0, int y0, int x1, int y1, Rgb c, int r) const {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int guard = 0; guard < 100000; ++guard) {
      dot(x0, y0, c, r);
      if (x0 == x1 && y0 == y1) return;
      const int e2 = 2 * err;
      if (e2 >= dy) { err += dy; x0 += sx; }
      if (e2 <= dx) { err += dx; y0 += sy; }
    }
  }
  void square(int x, int y, int half, Rgb c) const {
    line(x - half, y - half, x + half, y - half, c, 0);
    line(x + half, y - half, x + half, y + half, c, 0);
    line(x + half, y + half, x - half, y + half, c, 0);
    line(x - half, y + half, x - half, y - half, c, 0);
  }
  // Text at (x, y) top left, glyphs scaled by `s`; vertical: turned a quarter
  // counter-clockwise, reading upwards from (x, y) at the bottom
  void text(int x, int y, const std::string& t, Rgb c, int s, bool vertical = false) const {
    for (std::size_t k = 0; k < t.size(); ++k)
      for (int col = 0; col < kGlyphWidth; ++col)
        for (int row = 0; row < kGlyphHeight; ++row) {
          if (!glyph_pixel(t[k], col, row)) continue;
          const int u = static_cast<int>(k) * (kGlyphWidth + 1) * s + col * s, v = row * s;
          for (int a = 0; a < s; ++a)
            for (int b = 0; b < s; ++b) {
              if (vertical) set(x + v + b, y - u - a, c);
              else set(x + u + a, y + v + b, c);
            }
        }
  }
};

int text_width(const std::string& t, int s) { return static_cast<int>(t.size()) * (kGlyphWidth + 1) * s; }

// About five round ticks over [lo, hi]
std::vector<double> ticks(double lo, double hi) {
  const double raw = (hi - lo) / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw / mag < 1.5 ? mag : raw / mag < 3.5 ? 2 * mag : raw / mag < 7.5 ? 5 * mag : 10 * mag;
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

Image draw_chart(const Chart& chart) {
  Image im;
  im.width = chart.width;
  im.height = chart.height;
  im.rgb.assign(static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height) * 3, 255);
  const Canvas cv{im};
  // The data's range, a twentieth wider each way
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const ChartSeries& s : chart.series)
    for (const auto& [x, y] : s.points)
      if (std::isfinite(x) && std::isfinite(y)) {
        x0 = std::min(x0, x); x1 = std::max(x1, x);
        y0 = std::min(y0, y); y1 = std::max(y1, y);
      }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 - x0 <= 0) { x0 -= 0.5; x1 += 0.5; }
  if (y1 - y0 <= 0) { y0 -= 0.5 * std::max(1.0, std::abs(y0)); y1 += 0.5 * std::max(1.0, std::abs(y1)); }
  const double px = 0.05 * (x1 - x0), py = 0.05 * (y1 - y0);
  x0 -= px; x1 += px; y0 -= py; y1 += py;
  if (std::isfinite(chart.y_min)) y0 = chart.y_min;
  if (std::isfinite(chart.y_max)) y1 = chart.y_max;
  // The plot area
  const int s = 2, left = 110, right = im.width - 30, top = 50, bottom = im.height - 70;
  const auto X = [&](double x) { return left + static_cast<int>(std::lround((x - x0) / (x1 - x0) * (right - left))); };
  const auto Y = [&](double y) { return bottom - static_cast<int>(std::lround((y - y0) / (y1 - y0) * (bottom - top))); };
  for (const double t : ticks(x0, x1)) {
    cv.line(X(t), top, X(t), bottom, kGrid, 0);
    const std::string n = number(t);
    cv.text(X(t) - text_width(n, s) / 2, bottom + 8, n, kBlack, s);
  }
  for (const double t : ticks(y0, y1)) {
    cv.line(left, Y(t), right, Y(t), kGrid, 0);
    const std::string n = number(t);
    cv.text(left - 8 - text_width(n, s), Y(t) - kGlyphHeight * s / 2, n, kBlack, s);
  }
  cv.line(left, top, left, bottom, kBlack, 0);
  cv.line(left, bottom, right, bottom, kBlack, 0);
  cv.line(right, top, right, bottom, kBlack, 0);
  cv.line(left, top, right, top, kBlack, 0);
  cv.text(left, 14, chart.title, kBlack, s);
  cv.text(left + (right - left - text_width(chart.x_label, s)) / 2, im.height - 30, chart.x_label, kBlack, s);
  cv.text(14, top + (bottom - top + text_width(chart.y_label, s)) / 2, chart.y_label, kBlack, s, true);
  // The series within the plot area, then the legend in its corner
  const Canvas area{im, left, top, right, bottom};
  for (const ChartSeries& ser : chart.series) {
    bool have = false;
    int lx = 0, ly = 0;
    for (const auto& [x, y] : ser.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) { have = false; continue; }
      const int u = X(x), v = Y(y);
      if (ser.markers) area.square(u, v, 4, ser.colour);
      else if (have) area.line(lx, ly, u, v, ser.colour, 1);
      have = true;
      lx = u;
      ly = v;
    }
  }
  std::size_t widest = 0;
  for (const ChartSeries& ser : chart.series) widest = std::max(widest, ser.label.size());
  const int lx0 = chart.legend_right ? right - 60 - text_width(std::string(widest, ' '), s) : left;
  int ly = top + 12;
  for (const ChartSeries& ser : chart.series) {
    if (ser.markers) cv.square(lx0 + 24, ly + 7, 4, ser.colour);
    else cv.line(lx0 + 12, ly + 7, lx0 + 36, ly + 7, ser.colour, 1);
    cv.text(lx0 + 46, ly, ser.label, kBlack, s);
    ly += 22;
  }
  return im;
}

}  // namespace flotsam::render
