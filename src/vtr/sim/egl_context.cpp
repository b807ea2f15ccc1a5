#include "vtr/sim/egl_context.hpp"

#include <EGL/eglext.h>

#include <sstream>
#include <stdexcept>

namespace vtr::sim {
namespace {

[[noreturn]] void fail(const char* what) {
  std::ostringstream os;
  os << "headless OpenGL: " << what << " failed (EGL error 0x" << std::hex << eglGetError()
     << "); is Mesa's EGL (libegl1-mesa, libgl1-mesa-dri) installed?";
  throw std::runtime_error(os.str());
}

EGLDisplay openSurfacelessDisplay() {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(surfaceless)");
  return display;
}

}  // namespace

EglContext::EglContext() {
  display_ = openSurfacelessDisplay();
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display_, &major, &minor) != EGL_TRUE) fail("eglInitialize");
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) fail("eglBindAPI(OpenGL)");
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 3.3 core)");
  makeCurrent();
}

EglContext::~EglContext() {
  if (display_ == EGL_NO_DISPLAY) return;
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  eglTerminate(display_);
}

void EglContext::makeCurrent() const {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE)
    fail("eglMakeCurrent(surfaceless)");
}

}  // namespace vtr::sim
