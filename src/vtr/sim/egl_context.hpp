#pragma once
// A headless OpenGL 3.3 core context through EGL on Mesa, with no display and
// no window (EGL_MESA_platform_surfaceless). Rendering goes to framebuffer
// objects. The context is made current on construction, on the calling thread.
#include <EGL/egl.h>

namespace vtr::sim {

class EglContext {
 public:
  /// Throws std::runtime_error naming the EGL call that failed.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void makeCurrent() const;

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace vtr::sim
