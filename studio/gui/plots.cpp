#include "plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flotsam::studio {

void line_plot(const char* title, std::span<const double> times, std::span<const PlotSeries> series,
               ImVec2 size, double marker_time, const char* x_name, const char* x_unit) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  ImGui::InvisibleButton(title, size);
  dl->AddRectFilled(p0, p1, IM_COL32(22, 22, 26, 255));
  dl->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));
  const float line_h = ImGui::GetTextLineHeight();
  dl->AddText(ImVec2(p0.x + 4, p0.y + 2), IM_COL32(220, 220, 220, 255), title);

  double lo = INFINITY, hi = -INFINITY;
  for (const PlotSeries& s : series)
    for (const double v : s.values)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (times.size() < 2 || !std::isfinite(lo)) {
    dl->AddText(ImVec2(p0.x + 4, p0.y + 4 + line_h), IM_COL32(150, 150, 150, 255), "no data yet");
    return;
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    hi += 0.5 * std::max(1e-9, std::abs(hi) * 0.1);
    lo -= 0.5 * std::max(1e-9, std::abs(lo) * 0.1);
  }
  const double t0 = times.front(), t1 = std::max(times.back(), t0 + 1e-12);
  const float x0 = p0.x + 4, x1 = p1.x - 4, y0 = p0.y + 2 * line_h + 4, y1 = p1.y - line_h - 4;
  auto px = [&](double t) { return x0 + static_cast<float>((t - t0) / (t1 - t0)) * (x1 - x0); };
  auto py = [&](double v) { return y1 - static_cast<float>((v - lo) / (hi - lo)) * (y1 - y0); };
  if (lo < 0 && hi > 0) dl->AddLine(ImVec2(x0, py(0)), ImVec2(x1, py(0)), IM_COL32(70, 70, 80, 255));
  std::vector<ImVec2> pts;
  float legend_x = p0.x + 8 + ImGui::CalcTextSize(title).x;
  for (const PlotSeries& s : series) {
    pts.clear();
    const std::size_t n = std::min(times.size(), s.values.size());
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(s.values[k])) pts.emplace_back(px(times[k]), py(s.values[k]));
    if (pts.size() >= 2) dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.color, 0, 1.5f);
    char buf[96];
    std::snprintf(buf, sizeof buf, "  %s %.4g", s.label.c_str(), n ? s.values[n - 1] : 0.0);
    dl->AddText(ImVec2(legend_x, p0.y + 2), s.color, buf);
    legend_x += ImGui::CalcTextSize(buf).x;
  }
  if (std::isfinite(marker_time) && marker_time >= t0 && marker_time <= t1)
    dl->AddLine(ImVec2(px(marker_time), y0), ImVec2(px(marker_time), y1), IM_COL32(255, 255, 255, 160));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.4g", hi);
  dl->AddText(ImVec2(x0, p0.y + 2 + line_h), IM_COL32(160, 160, 160, 255), buf);
  std::snprintf(buf, sizeof buf, "%.4g   %s = %.3g .. %.3g %s", lo, x_name, t0, t1, x_unit);
  dl->AddText(ImVec2(x0, y1 + 2), IM_COL32(160, 160, 160, 255), buf);
}

}  // namespace flotsam::studio
