// The boundary between the studio's UI and the GPU: the UI says what to show
// (a snapshot in a style, at a place in the window); a backend draws it. The
// GL backend uses render/'s Renderer; the null backend (tests) draws nothing.
#pragma once

#include <filesystem>
#include <string>

#include "frame_style.hpp"
#include "sim/snapshot.hpp"

namespace flotsam::studio {

class ViewportBackend {
 public:
  virtual ~ViewportBackend() = default;
  // Draw `frame` into the window's framebuffer with the image's top left at
  // window pixel (x, y); `window_height` in framebuffer pixels.
  virtual void draw(const Snapshot& frame, const render::FrameStyle& style, int x, int y, int window_height) = 0;
  // Show the image the last draw() made again at (x, y), without drawing
  // (the same snapshot in the same style); false when there is none to show.
  virtual bool show_last(int x, int y, int window_height) = 0;
  // Render `frame` offscreen and write it as PNG; false with `error` set on failure.
  virtual bool export_png(const Snapshot& frame, const render::FrameStyle& style,
                          const std::filesystem::path& path, std::string& error) = 0;
};

class NullViewportBackend final : public ViewportBackend {
 public:
  int draws = 0;
  int shown_again = 0;
  void draw(const Snapshot&, const render::FrameStyle&, int, int, int) override { ++draws; }
  bool show_last(int, int, int) override {
    ++shown_again;
    return draws > 0;
  }
  bool export_png(const Snapshot&, const render::FrameStyle&, const std::filesystem::path&,
                  std::string& error) override {
    error = "no renderer in the null backend";
    return false;
  }
};

}  // namespace flotsam::studio
