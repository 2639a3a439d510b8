#include "sim/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <vector>

namespace dve {
namespace {

constexpr const char* kHowToFix =
    "Install Mesa's EGL and DRI drivers (Debian: libegl-mesa0 libgl1-mesa-dri, see tools/setup); "
    "with an NVIDIA GPU, /usr/share/glvnd/egl_vendor.d/10_nvidia.json must exist. If "
    "__EGL_VENDOR_LIBRARY_FILENAMES is set it must name existing vendor files (unset it to use "
    "the defaults), and /dev/dri/renderD* must be readable if present (render group).";

std::string Failure(const std::string& call) {
  return call + " failed with " + EglErrorName(eglGetError());
}

// Initialises `display` and creates a surfaceless desktop-GL context on it; returns "" on
// success, else the failing call and its error code.
std::string TryStart(EGLDisplay display, EGLContext& context) {
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY) return Failure("eglGetPlatformDisplayEXT");
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return Failure("eglInitialize");
  // MuJoCo's offscreen renderer needs RGBA8 with a 24-bit depth buffer (its sample/record.cc).
  const EGLint attributes[] = {EGL_RED_SIZE,         8,
                               EGL_GREEN_SIZE,       8,
                               EGL_BLUE_SIZE,        8,
                               EGL_ALPHA_SIZE,       8,
                               EGL_DEPTH_SIZE,       24,
                               EGL_STENCIL_SIZE,     8,
                               EGL_COLOR_BUFFER_TYPE, EGL_RGB_BUFFER,
                               EGL_SURFACE_TYPE,     EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,  EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE) {
    return Failure("eglChooseConfig");
  }
  if (count < 1) return "eglChooseConfig found no RGBA8 + depth24 OpenGL config";
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return Failure("eglBindAPI(EGL_OPENGL_API)");
  context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) return Failure("eglCreateContext");
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    const std::string failure = Failure("eglMakeCurrent (surfaceless)");
    eglDestroyContext(display, context);
    context = EGL_NO_CONTEXT;
    return failure;
  }
  return "";
}

}  // namespace

std::string EglErrorName(int code) {
  static const std::pair<int, const char*> kNames[] = {
      {EGL_SUCCESS, "EGL_SUCCESS"},
      {EGL_NOT_INITIALIZED, "EGL_NOT_INITIALIZED"},
      {EGL_BAD_ACCESS, "EGL_BAD_ACCESS"},
      {EGL_BAD_ALLOC, "EGL_BAD_ALLOC"},
      {EGL_BAD_ATTRIBUTE, "EGL_BAD_ATTRIBUTE"},
      {EGL_BAD_CONFIG, "EGL_BAD_CONFIG"},
      {EGL_BAD_CONTEXT, "EGL_BAD_CONTEXT"},
      {EGL_BAD_CURRENT_SURFACE, "EGL_BAD_CURRENT_SURFACE"},
      {EGL_BAD_DISPLAY, "EGL_BAD_DISPLAY"},
      {EGL_BAD_MATCH, "EGL_BAD_MATCH"},
      {EGL_BAD_NATIVE_PIXMAP, "EGL_BAD_NATIVE_PIXMAP"},
      {EGL_BAD_NATIVE_WINDOW, "EGL_BAD_NATIVE_WINDOW"},
      {EGL_BAD_PARAMETER, "EGL_BAD_PARAMETER"},
      {EGL_BAD_SURFACE, "EGL_BAD_SURFACE"},
      {EGL_CONTEXT_LOST, "EGL_CONTEXT_LOST"},
  };
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(code));
  for (const auto& [value, name] : kNames) {
    if (value == code) return std::string(name) + " (" + hex + ")";
  }
  return std::string("unknown EGL error (") + hex + ")";
}

struct EglContext::Handles {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

EglContext::EglContext() : handles_(new Handles) {
  std::string problems;
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    throw EglError("EGL: eglGetProcAddress(\"eglGetPlatformDisplayEXT\") failed with " +
                   EglErrorName(eglGetError()) + ": no EGL vendor library provides platform "
                   "displays. " + kHowToFix);
  }

  // 1) Surfaceless Mesa: needs neither a display server nor a GPU.
  EGLDisplay display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  std::string failure = TryStart(display, handles_->context);
  if (failure.empty()) {
    handles_->display = display;
    platform_ = "surfaceless Mesa";
  } else {
    problems += "surfaceless Mesa: " + failure;
    if (display != EGL_NO_DISPLAY) eglTerminate(display);
    // 2) EGL devices.
    const auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLint device_count = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (query_devices == nullptr) {
      problems += "; EGL device: eglQueryDevicesEXT is not available";
    } else if (query_devices(16, devices.data(), &device_count) != EGL_TRUE) {
      problems += "; EGL device: " + Failure("eglQueryDevicesEXT");
    } else if (device_count == 0) {
      problems += "; EGL device: eglQueryDevicesEXT found no device";
    }
    for (EGLint i = 0; i < device_count && platform_.empty(); ++i) {
      display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      failure = TryStart(display, handles_->context);
      if (failure.empty()) {
        handles_->display = display;
        platform_ = "EGL device " + std::to_string(i);
      } else {
        problems += "; EGL device " + std::to_string(i) + ": " + failure;
        if (display != EGL_NO_DISPLAY) eglTerminate(display);
      }
    }
  }
  if (platform_.empty()) {
    throw EglError("EGL: cannot create a headless OpenGL context (" + problems + "). " +
                   kHowToFix);
  }
  const GLubyte* renderer = glGetString(GL_RENDERER);
  renderer_ = renderer != nullptr ? reinterpret_cast<const char*>(renderer) : "unknown";
}

EglContext::~EglContext() {
  if (handles_->display == EGL_NO_DISPLAY) return;
  if (eglGetCurrentContext() == handles_->context) {
    eglMakeCurrent(handles_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(handles_->display, handles_->context);
  // The display is left initialised: EGL displays are shared per process, and terminating one
  // would invalidate other contexts on it.
}

void EglContext::MakeCurrent() {
  if (eglGetCurrentContext() == handles_->context) return;
  if (eglMakeCurrent(handles_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, handles_->context) !=
      EGL_TRUE) {
    throw EglError("EGL: " + Failure("eglMakeCurrent") + ". " + kHowToFix);
  }
}

}  // namespace dve
