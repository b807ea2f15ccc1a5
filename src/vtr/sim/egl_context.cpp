#include "vtr/sim/egl_context.hpp"

#include <EGL/eglext.h>
#include <dlfcn.h>
#include <link.h>

#include <array>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string_view>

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

// Mesa's EGL and its software driver (with LLVM) are loaded by eglInitialize and unloaded
// again by the last eglTerminate. Kept loaded for the life of the process instead: a
// renderer made after another does not load them again, and the allocations they keep
// until exit stay attributed to a loaded library, so sanitizers can tell them apart from
// vtr's (scripts/lsan.supp).
void keepDriverLoaded() {
  static std::once_flag once;
  std::call_once(once, [] {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
          const std::string_view path = info->dlpi_name ? info->dlpi_name : "";
          constexpr std::array<std::string_view, 5> kDriver = {"/dri/", "libEGL_mesa", "libgallium",
                                                               "libglapi", "libLLVM"};
          for (const std::string_view part : kDriver)
            if (path.find(part) != std::string_view::npos) {
              // Already loaded: RTLD_NOLOAD only marks it never to be unloaded.
              if (void* handle = dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE))
                dlclose(handle);
              break;
            }
          return 0;
        },
        nullptr);
  });
}

}  // namespace

EglContext::EglContext() {
  display_ = openSurfacelessDisplay();
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(display_, &major, &minor) != EGL_TRUE) fail("eglInitialize");
  keepDriverLoaded();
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
