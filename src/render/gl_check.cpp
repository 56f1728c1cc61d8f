// GL error checks and KHR_debug output (see gl_object.h).
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "render/context.h"
#include "render/gl_object.h"

namespace render {
namespace {

const char* gl_error_name(GLenum e) {
  switch (e) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default:
      return "an unknown GL error";
  }
}

bool has_gl_extension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e =
        reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

void APIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* user) {
  (void)source;
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  auto* out = static_cast<std::ostream*>(const_cast<void*>(user));
  const char* kind = type == GL_DEBUG_TYPE_ERROR ? "error" : "warning";
  *out << "pilsim GL " << kind << " (id " << id << "): "
       << std::string(message,
                      length >= 0 ? static_cast<std::size_t>(length) : std::strlen(message))
       << "\n";
}

}  // namespace

void check_gl(const char* where) {
  std::string errors;
  for (int i = 0; i < 16; ++i) {  // a lost context may report errors for ever
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    errors += (errors.empty() ? "" : ", ") + std::string(gl_error_name(e));
  }
  if (!errors.empty()) throw RenderError(std::string(where) + ": " + errors);
}

bool enable_gl_debug_output(std::ostream* sink) {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  const bool core = major > 4 || (major == 4 && minor >= 3);
  if (!core && !has_gl_extension("GL_KHR_debug")) return false;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);  // the message comes from the call that caused it
  glDebugMessageCallback(on_debug_message, sink ? sink : &std::cerr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                        GL_FALSE);
  return glIsEnabled(GL_DEBUG_OUTPUT) == GL_TRUE;
}

void enable_gl_debug_output_in_debug_builds() {
#ifndef NDEBUG
  enable_gl_debug_output(&std::cerr);
#endif
}

}  // namespace render
