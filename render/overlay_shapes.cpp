#include "overlay_shapes.hpp"

#include <algorithm>
#include <cmath>

#include "field_splat.hpp"

namespace flotsam::render {

namespace {

const BodyFrame* pose_of(const Snapshot& frame, const std::string& name) {
  for (const BodyFrame& b : frame.bodies)
    if (b.name == name) return &b;
  return nullptr;
}

// A body-frame point (about the centre of mass) in the world at the body's pose
std::array<double, 2> world_point(const BodyFrame& b, std::array<double, 2> p) {
  const double c = std::cos(b.angle), s = std::sin(b.angle);
  return {b.x + c * p[0] - s * p[1], b.y + s * p[0] + c * p[1]};
}

int line_width(const FrameLayout& l) { return l.text_scale; }

}  // namespace

void TriangleBatch::segment(std::array<double, 2> a, std::array<double, 2> b, double width) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  if (!(len > 0.0)) return;
  const double nx = -dy / len * 0.5 * width, ny = dx / len * 0.5 * width;
  // Extend by half a width at both ends so polygon corners close
  const double ex = dx / len * 0.5 * width, ey = dy / len * 0.5 * width;
  const std::array<double, 2> p0{a[0] - ex + nx, a[1] - ey + ny}, p1{a[0] - ex - nx, a[1] - ey - ny};
  const std::array<double, 2> p2{b[0] + ex - nx, b[1] + ey - ny}, p3{b[0] + ex + nx, b[1] + ey + ny};
  triangle(p0, p1, p2);
  triangle(p0, p2, p3);
}

std::array<double, 2> to_pixel(const FrameStyle& style, const FrameLayout& layout, std::array<double, 2> w) {
  const double ppm = layout.pixels_per_metre;
  return {layout.origin[0] + (w[0] - style.world_min[0]) * ppm, layout.origin[1] - (w[1] - style.world_min[1]) * ppm};
}

void add_body_outlines(TriangleBatch& bodies, TriangleBatch& paddles, const Snapshot& frame,
                       const FrameStyle& style, const FrameLayout& layout) {
  for (const BodyOutline& o : style.overlay.bodies) {
    const BodyFrame* pose = pose_of(frame, o.name);
    if (!pose || o.outline.size() < 2) continue;
    TriangleBatch& b = o.paddle ? paddles : bodies;
    for (std::size_t k = 0; k < o.outline.size(); ++k) {
      const auto a = to_pixel(style, layout, world_point(*pose, o.outline[k]));
      const auto c = to_pixel(style, layout, world_point(*pose, o.outline[(k + 1) % o.outline.size()]));
      b.segment(a, c, line_width(layout));
    }
  }
}

void add_moorings(TriangleBatch& lines, const Snapshot& frame, const FrameStyle& style, const FrameLayout& layout) {
  const int w = line_width(layout);
  for (const MooringLine& m : style.overlay.moorings) {
    const BodyFrame* pose = pose_of(frame, m.body);
    if (!pose) continue;
    const auto anchor = to_pixel(style, layout, {m.anchor[0], m.anchor[1]});
    lines.segment(anchor, to_pixel(style, layout, world_point(*pose, {m.attachment[0], m.attachment[1]})), w);
    const double r = 2.5 * w;
    lines.add(static_cast<float>(anchor[0] - r), static_cast<float>(anchor[1] - r), static_cast<float>(anchor[0] + r),
              static_cast<float>(anchor[1] + r), 0, 0, 0, 0);
  }
}

void add_gauges(TriangleBatch& lines, const FrameStyle& style, const FrameLayout& layout) {
  const int w = line_width(layout), dash = 6 * w;
  for (const GaugeLine& g : style.overlay.gauges) {
    const double x = std::floor(to_pixel(style, layout, {g.x, 0.0})[0]);
    for (int y = layout.plot[1]; y < layout.plot[3]; y += 2 * dash)
      lines.rect(static_cast<int>(x), y, static_cast<int>(x) + w, std::min(y + dash, layout.plot[3]));
  }
}

void add_arrow(TriangleBatch& b, std::array<double, 2> tail, std::array<double, 2> tip, double width) {
  const double dx = tip[0] - tail[0], dy = tip[1] - tail[1];
  const double len = std::hypot(dx, dy);
  if (!(len >= 1.0)) return;  // shorter than a pixel: nothing to see
  const double head = std::min(len, std::max(3.0 * width, 0.3 * len));
  const double ux = dx / len, uy = dy / len;
  const std::array<double, 2> base{tip[0] - ux * head, tip[1] - uy * head};
  if (len > head) b.segment(tail, base, width);
  const double hw = 0.45 * head;
  b.triangle(tip, {base[0] - uy * hw, base[1] + ux * hw}, {base[0] + uy * hw, base[1] - ux * hw});
}

int vector_pitch(const FrameStyle& style, const FrameLayout& layout) {
  if (style.vector_pitch > 0) return style.vector_pitch;
  return std::max(12, (layout.plot[3] - layout.plot[1]) / 32);
}

double nice_ceil(double v) {
  const double e = std::pow(10.0, std::floor(std::log10(v)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= v * (1.0 - 1e-12)) return m * e;
  return 10.0 * e;
}

double add_velocity_arrows(TriangleBatch& arrows, const Snapshot& frame, const FrameStyle& style,
                           const FrameLayout& layout) {
  const int pitch = vector_pitch(style, layout);
  PointGrid grid;
  grid.step = pitch;
  grid.x0 = layout.plot[0] + 0.5 * pitch;
  grid.y0 = layout.plot[1] + 0.5 * pitch;
  grid.nx = std::max(0, (layout.plot[2] - layout.plot[0]) / pitch);
  grid.ny = std::max(0, (layout.plot[3] - layout.plot[1]) / pitch);
  const Splat<2> v = splat_fluid<2>(frame, style, layout, grid, [&](std::size_t i) {
    return std::array<double, 2>{frame.vx[i], frame.vy[i]};
  });
  // The speed one pitch stands for: as asked, else the fastest arrow, rounded up
  double speed = style.vector_speed;
  if (!(speed > 0.0)) {
    double top = 0.0;
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (v.kernel_sum[k] >= 0.5) top = std::max(top, std::hypot(v.value[0][k], v.value[1][k]));
    speed = top > 0.0 ? nice_ceil(top) : 1.0;
  }
  const double scale = pitch / speed;  // pixels per m/s
  for (int j = 0; j < grid.ny; ++j)
    for (int i = 0; i < grid.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) + static_cast<std::size_t>(i);
      if (!(v.kernel_sum[k] >= 0.5)) continue;
      const std::array<double, 2> tail{grid.x0 + i * grid.step, grid.y0 + j * grid.step};
      add_arrow(arrows, tail, {tail[0] + scale * v.value[0][k], tail[1] - scale * v.value[1][k]}, line_width(layout));
    }
  return speed;
}

}  // namespace flotsam::render
