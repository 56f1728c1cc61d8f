#include "render/context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "render/gl.h"
#include "render/gl_object.h"

namespace render {
namespace {

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: {
      std::ostringstream s;
      s << "EGL error 0x" << std::hex << e;
      return s.str();
    }
  }
}

// PILSIM_EGL_IGNORE_EXTENSIONS: EGL extensions to treat as missing (spaces or commas between),
// to try the paths taken on drivers without them
bool ignored(const char* name) {
  const char* env = std::getenv("PILSIM_EGL_IGNORE_EXTENSIONS");
  if (!env) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = env; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == env || p[-1] == ' ' || p[-1] == ',') && (p[n] == ' ' || p[n] == ',' || p[n] == '\0'))
      return true;
  return false;
}

bool has_extension(const char* list, const char* name) {
  if (!list || ignored(name)) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

template <typename F>
F proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// initialises `d` and makes a 4.x core context current; "" on success, else why not. Without
// EGL_KHR_no_config_context the context gets a config that can render OpenGL (no surface is
// ever made: it draws into framebuffer objects)
std::string try_display(EGLDisplay d, EGLContext* out, std::string* config_note) {
  if (d == EGL_NO_DISPLAY) return "no display (" + egl_error_name(eglGetError()) + ")";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(d, &major, &minor))
    return "eglInitialize failed (" + egl_error_name(eglGetError()) + ")";
  if (!eglBindAPI(EGL_OPENGL_API)) {
    eglTerminate(d);
    return "no desktop OpenGL API (" + egl_error_name(eglGetError()) + ")";
  }
  if (!has_extension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    eglTerminate(d);
    return "no EGL_KHR_surfaceless_context";
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  config_note->clear();
  if (!has_extension(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_no_config_context")) {
    // any surface type (the default asks for windows, which a surfaceless display has none of)
    const EGLint want[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint n = 0;
    if (!eglChooseConfig(d, want, &config, 1, &n) || n < 1) {
      eglTerminate(d);
      return "no EGL_KHR_no_config_context and no config for OpenGL (" +
             egl_error_name(eglGetError()) + ")";
    }
    EGLint id = 0;
    eglGetConfigAttrib(d, config, EGL_CONFIG_ID, &id);
    *config_note = " (EGL config " + std::to_string(id) + ": no EGL_KHR_no_config_context)";
  }
  for (int minor_version : {6, 5, 3}) {
    const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                              4,
                              EGL_CONTEXT_MINOR_VERSION,
                              minor_version,
                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                              EGL_NONE};
    EGLContext c = eglCreateContext(d, config, EGL_NO_CONTEXT, attribs);
    if (c == EGL_NO_CONTEXT) continue;
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) {
      eglDestroyContext(d, c);
      continue;
    }
    *out = c;
    return "";
  }
  const std::string why = "no OpenGL 4.3+ core context (" + egl_error_name(eglGetError()) + ")";
  eglTerminate(d);
  return why;
}

}  // namespace

std::string describe_current_gl() {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + str(GL_VERSION) + " | " + str(GL_RENDERER) + " | " + str(GL_VENDOR);
}

std::unique_ptr<HeadlessContext> HeadlessContext::create() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  auto query_devices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_device_string = proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  std::vector<std::string> tried;
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext());
  std::string config_note;

  auto finish = [&](EGLDisplay d, EGLContext c, const std::string& platform,
                    const std::string& what) {
    ctx->display_ = d;
    ctx->context_ = c;
    ctx->platform_ = platform;
    ctx->renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    ctx->description_ = what + config_note + ": " + describe_current_gl();
    enable_gl_debug_output_in_debug_builds();
  };

  // 1. the device platform: GPUs first (or the device PILSIM_EGL_DEVICE names)
  const char* want = std::getenv("PILSIM_EGL_DEVICE");
  int wanted = -1;
  if (want && *want) {
    char* end = nullptr;
    const long v = std::strtol(want, &end, 10);
    if (*end != '\0' || v < 0)
      throw RenderError(std::string("PILSIM_EGL_DEVICE=") + want +
                        ": expected a device index (0, 1, ...)");
    wanted = static_cast<int>(v);
  }
  if (get_platform_display && query_devices && has_extension(client, "EGL_EXT_platform_device")) {
    EGLint n = 0;
    std::vector<EGLDeviceEXT> devices(16);
    if (!query_devices(static_cast<EGLint>(devices.size()), devices.data(), &n)) n = 0;
    if (wanted >= n)
      throw RenderError("PILSIM_EGL_DEVICE=" + std::to_string(wanted) + ": there are " +
                        std::to_string(n) + " EGL devices");
    for (int i = 0; i < n; ++i) {
      if (wanted >= 0 && i != wanted) continue;
      const char* ext = query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS)
                                            : nullptr;
      const bool software = has_extension(ext, "EGL_MESA_device_software");
      const std::string name = "EGL device " + std::to_string(i) + (software ? " (software)" : "");
      if (software && wanted < 0) {
        tried.push_back(name + ": skipped, not a GPU");
        continue;
      }
      EGLDisplay d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
      EGLContext c = EGL_NO_CONTEXT;
      const std::string why = try_display(d, &c, &config_note);
      if (why.empty()) {
        finish(d, c, "device", name);
        return ctx;
      }
      tried.push_back(name + ": " + why);
    }
  } else {
    tried.push_back("device platform: EGL_EXT_platform_device missing");
  }
  // 2. Mesa's surfaceless platform (llvmpipe when there is no GPU)
  if (wanted < 0) {
    if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                          nullptr);
      EGLContext c = EGL_NO_CONTEXT;
      const std::string why = try_display(d, &c, &config_note);
      if (why.empty()) {
        finish(d, c, "surfaceless", "Mesa surfaceless");
        return ctx;
      }
      tried.push_back("Mesa surfaceless: " + why);
    } else {
      tried.push_back("Mesa surfaceless: EGL_MESA_platform_surfaceless missing");
    }
  }
  std::string msg = "no headless OpenGL 4.3+ context; tried: ";
  for (std::size_t i = 0; i < tried.size(); ++i) msg += (i ? "; " : "") + tried[i];
  msg +=
      ". Fix: install Mesa's EGL and drivers (sudo bash tools/setup.sh installs libegl-mesa0 "
      "libgl1-mesa-dri), or the GPU vendor's EGL driver, or pick a device with "
      "PILSIM_EGL_DEVICE=<index>";
  throw RenderError(msg);
}

void HeadlessContext::make_current() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, static_cast<EGLContext>(context_));
}

HeadlessContext::~HeadlessContext() {
  if (display_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, static_cast<EGLContext>(context_));
    // no eglTerminate: EGL hands out one display per device, which another context may share

  }
}

}  // namespace render
