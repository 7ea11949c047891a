// libOSMesa, opened at run time (dlopen) the first time a headless context is
// made, instead of linked: OSMesa pulls in libLLVM (llvmpipe), whose load
// alone (relocations, static constructors) costs a process about 45 MB of
// resident memory. A `flotsam run --no-png`, `flotsam bench` or `flotsam
// info` never opens it (docs/performance.md, "Peak memory").
#pragma once

#include <GL/osmesa.h>

namespace flotsam::render {

// The four OSMesa entry points the offscreen context uses.
struct OsmesaLibrary {
  OSMesaContext (*create_context_attribs)(const int* attribs, OSMesaContext share) = nullptr;
  GLboolean (*make_current)(OSMesaContext, void* buffer, GLenum type, GLsizei width, GLsizei height) = nullptr;
  void (*destroy_context)(OSMesaContext) = nullptr;
  OSMESAproc (*get_proc_address)(const char* name) = nullptr;
};

// Opens libOSMesa once per process (kept open: LLVM does not unload cleanly)
// and returns its entry points; throws ContextError (offscreen_context.hpp)
// naming the library when it is missing or lacks one of them.
const OsmesaLibrary& osmesa_library();

}  // namespace flotsam::render
