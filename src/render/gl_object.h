// Owning handles for OpenGL object names (textures, framebuffers, renderbuffers): each
// deletes its name when it goes, so a constructor or a resize that throws half-way leaves
// nothing behind in the context. Move-only. The context that made the name must be current
// when the handle is destroyed, as for any GL call.
#pragma once

#include <iosfwd>
#include <utility>

#include "render/gl.h"

namespace render {

template <void (*Gen)(GLsizei, GLuint*), void (*Del)(GLsizei, const GLuint*)>
class GlName {
 public:
  GlName() = default;
  // a fresh name from glGen*
  static GlName make() {
    GlName n;
    Gen(1, &n.id_);
    return n;
  }
  ~GlName() { reset(); }
  GlName(GlName&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlName& operator=(GlName&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint get() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  // deletes the name (nothing when there is none)
  void reset() {
    if (id_) Del(1, &id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace gl_detail {
inline void gen_textures(GLsizei n, GLuint* p) { glGenTextures(n, p); }
inline void del_textures(GLsizei n, const GLuint* p) { glDeleteTextures(n, p); }
inline void gen_framebuffers(GLsizei n, GLuint* p) { glGenFramebuffers(n, p); }
inline void del_framebuffers(GLsizei n, const GLuint* p) { glDeleteFramebuffers(n, p); }
inline void gen_renderbuffers(GLsizei n, GLuint* p) { glGenRenderbuffers(n, p); }
inline void del_renderbuffers(GLsizei n, const GLuint* p) { glDeleteRenderbuffers(n, p); }
}  // namespace gl_detail

using GlTexture = GlName<gl_detail::gen_textures, gl_detail::del_textures>;
using GlFramebuffer = GlName<gl_detail::gen_framebuffers, gl_detail::del_framebuffers>;
using GlRenderbuffer = GlName<gl_detail::gen_renderbuffers, gl_detail::del_renderbuffers>;

// throws RenderError("<where>: GL_INVALID_VALUE, ...") when the context has recorded errors
// since the last check (all of them are drained)
void check_gl(const char* where);

// where the current context offers KHR_debug (core in GL 4.3), routes the driver's errors and
// warnings (not its notifications) to `sink` (std::cerr when null) as they happen; false when
// the context has no debug output. The sink must outlive the context or the next call.
bool enable_gl_debug_output(std::ostream* sink = nullptr);
// the same to std::cerr in Debug builds (NDEBUG unset); nothing in Release builds. The
// headless context and the viewer's window call it once they are current.
void enable_gl_debug_output_in_debug_builds();

}  // namespace render
