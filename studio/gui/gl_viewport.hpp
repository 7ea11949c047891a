// The GL viewport backend: render/'s Renderer in the window's context (a
// current GL 3.3 core context with glad loaded), blitted into the window.
#pragma once

#include <memory>

#include "renderer.hpp"
#include "viewport_backend.hpp"

namespace flotsam::studio {

class GlViewportBackend final : public ViewportBackend {
 public:
  void draw(const Snapshot& frame, const render::FrameStyle& style, int x, int y, int window_height) override;
  bool show_last(int x, int y, int window_height) override;
  bool export_png(const Snapshot& frame, const render::FrameStyle& style, const std::filesystem::path& path,
                  std::string& error) override;

 private:
  render::Renderer& renderer_for(const render::FrameStyle& style);
  std::unique_ptr<render::Renderer> renderer_;
  bool last_shown_ = false;  // the renderer's framebuffer holds the last draw()'s image
};

}  // namespace flotsam::studio
