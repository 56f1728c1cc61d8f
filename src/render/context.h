// A headless OpenGL 4.x core context through EGL. The display is chosen by itself: an EGL
// device that is a GPU (the device platform), then Mesa's surfaceless platform (llvmpipe).
// PILSIM_EGL_DEVICE=<index> picks a device by its index in eglQueryDevicesEXT's list,
// software devices included. When nothing works the error names every attempt and the fix.
// A display without EGL_KHR_no_config_context gets a context with an OpenGL config; the
// description then names it (PILSIM_EGL_IGNORE_EXTENSIONS="EGL_KHR_no_config_context" takes that
// path anywhere). Debug builds turn on the driver's KHR_debug messages (stderr).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HeadlessContext {
 public:
  // creates the context and makes it current on the calling thread; throws RenderError
  static std::unique_ptr<HeadlessContext> create();
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  // "EGL device 0 (NVIDIA): OpenGL 4.6 ... | renderer" or "Mesa surfaceless: ..."
  const std::string& description() const { return description_; }
  const std::string& platform() const { return platform_; }  // "device" or "surfaceless"
  const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  void make_current();

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string description_, platform_, renderer_;
};

// the GL_VERSION, GL_RENDERER and GL_VENDOR of the current context, on one line
std::string describe_current_gl();

}  // namespace render
