#include <glad/gl.h>  // before any other GL header

#include "osmesa_library.hpp"

#include <dlfcn.h>

#include <string>

#include "offscreen_context.hpp"

namespace flotsam::render {

namespace {

// The soname of Debian's libosmesa6 first, then the development link.
void* open_osmesa() {
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
  }
  return nullptr;
}

template <class F>
void bind(void* handle, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(handle, name));
  if (f == nullptr) throw ContextError(std::string("libOSMesa has no ") + name);
}

OsmesaLibrary load() {
  void* handle = open_osmesa();
  if (handle == nullptr) {
    const char* why = dlerror();
    throw ContextError(std::string("cannot open libOSMesa.so.8 (is libosmesa6 installed?)") +
                       (why != nullptr ? std::string(": ") + why : std::string()));
  }
  OsmesaLibrary lib;
  bind(handle, "OSMesaCreateContextAttribs", lib.create_context_attribs);
  bind(handle, "OSMesaMakeCurrent", lib.make_current);
  bind(handle, "OSMesaDestroyContext", lib.destroy_context);
  bind(handle, "OSMesaGetProcAddress", lib.get_proc_address);
  return lib;
}

}  // namespace

const OsmesaLibrary& osmesa_library() {
  static const OsmesaLibrary lib = load();  // thread-safe, once; a failure is retried next time
  return lib;
}

}  // namespace flotsam::render
