#include <glad/gl.h>  // before any other GL header

#include <vector>

#include "offscreen_context.hpp"
#include "osmesa_library.hpp"

namespace flotsam::render {

namespace {
// OSMesa needs a colour buffer to be current; the renderer draws into its
// own framebuffer object, so this one stays tiny.
constexpr int kBufferSize = 16;
}  // namespace

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(kBufferSize * kBufferSize * 4);
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,            0,
                         OSMESA_STENCIL_BITS,          0,
                         OSMESA_ACCUM_BITS,            0,
                         OSMESA_PROFILE,               OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  const OsmesaLibrary& osmesa = osmesa_library();
  impl_->context = osmesa.create_context_attribs(attribs, nullptr);
  if (!impl_->context)
    throw ContextError("OSMesa cannot create an OpenGL 3.3 core context (is libosmesa6 with llvmpipe installed?)");
  make_current();
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(osmesa.get_proc_address)) == 0) {
    osmesa.destroy_context(impl_->context);
    impl_->context = nullptr;
    throw ContextError("cannot load the OpenGL functions through OSMesa");
  }
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context) osmesa_library().destroy_context(impl_->context);
}

void OffscreenContext::make_current() {
  if (!osmesa_library().make_current(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize))
    throw ContextError("OSMesa cannot make its context current");
}

std::string OffscreenContext::renderer() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

std::string OffscreenContext::version() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return s ? s : "";
}

}  // namespace flotsam::render
