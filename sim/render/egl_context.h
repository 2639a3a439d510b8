#pragma once

#include <memory>
#include <stdexcept>
#include <string>

/// A headless OpenGL context through EGL, for MuJoCo's offscreen renderer. No window system or
/// display is needed: the surfaceless Mesa platform (software llvmpipe, or a DRM GPU) is tried
/// first, then every EGL device (NVIDIA headless, GPU selection). The context has no surface;
/// MuJoCo renders into its own framebuffer object.
namespace dve {

/// An EGL call that failed. what() names the call, the EGL error code in hex and what to install
/// or set to fix it.
class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "EGL_BAD_ALLOC (0x3003)" for an EGL error code (eglGetError()); unknown codes in hex.
std::string EglErrorName(int code);

class EglContext {
 public:
  /// Creates the context and makes it current on this thread. Throws EglError.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread (cheap when it already is).
  void MakeCurrent();

  /// Which EGL path succeeded: "surfaceless Mesa" or "EGL device <index>".
  const std::string& platform() const { return platform_; }
  /// glGetString(GL_RENDERER), e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
  std::string platform_;
  std::string renderer_;
};

}  // namespace dve
