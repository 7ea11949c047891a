#include "gl_viewport.hpp"

#include <exception>

#include "image.hpp"

namespace flotsam::studio {

render::Renderer& GlViewportBackend::renderer_for(const render::FrameStyle& style) {
  if (!renderer_) renderer_ = std::make_unique<render::Renderer>(style);
  else renderer_->set_style(style);
  return *renderer_;
}

void GlViewportBackend::draw(const Snapshot& frame, const render::FrameStyle& style, int x, int y,
                             int window_height) {
  render::Renderer& r = renderer_for(style);
  r.draw(frame);
  r.blit(x, window_height - y - style.height);
  last_shown_ = true;
}

bool GlViewportBackend::show_last(int x, int y, int window_height) {
  if (!renderer_ || !last_shown_) return false;
  renderer_->blit(x, window_height - y - renderer_->style().height);
  return true;
}

bool GlViewportBackend::export_png(const Snapshot& frame, const render::FrameStyle& style,
                                   const std::filesystem::path& path, std::string& error) {
  try {
    last_shown_ = false;  // the framebuffer gets the exported image
    render::Renderer& r = renderer_for(style);
    render::write_png(path, r.render(frame));
    return true;
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
}

}  // namespace flotsam::studio
