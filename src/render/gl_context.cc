#include "render/gl_context.h"

#include <string>

#include "core/error.h"

// libOSMesa keeps the framebuffer objects OSMesaMakeCurrent creates until exit (Mesa's leak,
// not ours). In sanitizer builds (DLMSIM_SANITIZE) LeakSanitizer would turn every render into
// exit 1; this hook, read only by the sanitizer runtime, scopes the exemption to that library.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
// ... quietly: the suppression report would add lines to our one-line error messages.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

namespace dlmsim::render {

OsMesaContext::OsMesaContext(int width, int height)
    : buffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
  // A compatibility context: MuJoCo 2.2.2 renders with fixed-function GL and display lists.
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) throw RuntimeError("OSMesa: cannot create an OpenGL context (is libosmesa6 installed?)");
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw RuntimeError("OSMesa: cannot make the context current on a " + std::to_string(width) + "x" +
                       std::to_string(height) + " buffer");
  }
}

OsMesaContext::~OsMesaContext() {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbind first: no dangling current context
  OSMesaDestroyContext(context_);
}

MjrContext::MjrContext(const mjModel* m, int font_scale) {
  mjr_defaultContext(&con_);
  mjr_makeContext(m, &con_, font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    throw RuntimeError("MuJoCo: the offscreen framebuffer is not available on this OpenGL context");
  }
}

MjrContext::~MjrContext() { mjr_freeContext(&con_); }

}  // namespace dlmsim::render
