#include "render/targets.h"

#include "render/context.h"

namespace render {

OffscreenTarget make_offscreen_target(int width, int height, bool colour_only) {
  auto texture = [&](GLenum internal, GLenum format, GLenum type) {
    GlTexture tex = GlTexture::make();
    glBindTexture(GL_TEXTURE_2D, tex.get());
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), width, height, 0, format, type,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return tex;
  };
  // made aside and handed out once complete (a throw deletes what was made)
  OffscreenTarget t;
  t.colour_only = colour_only;
  t.colour = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
  if (!colour_only) {
    t.depth = texture(GL_R32F, GL_RED, GL_FLOAT);
    t.id = texture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT);
  }
  t.depth_rb = GlRenderbuffer::make();
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth_rb.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  t.fbo = GlFramebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour.get(), 0);
  if (!colour_only) {
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.depth.get(), 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D, t.id.get(), 0);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            t.depth_rb.get());
  // the scene program writes all three outputs; without their attachments the last two go
  // nowhere (GL discards a fragment output whose draw buffer is GL_NONE)
  const GLenum bufs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(colour_only ? 1 : 3, bufs);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("the offscreen framebuffer (" + std::to_string(width) + "x" +
                      std::to_string(height) + ") is incomplete");
  check_gl("the offscreen framebuffer");
  t.width = width;
  t.height = height;
  return t;
}

ShadowMap make_shadow_map(int size) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (size < 1 || size > max_size)
    throw RenderError("shadow_map_size " + std::to_string(size) + ": outside 1.." +
                      std::to_string(max_size) + " (this context's GL_MAX_TEXTURE_SIZE)");
  ShadowMap m;
  m.texture = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D, m.texture.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT,
               GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  m.fbo = GlFramebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, m.texture.get(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("the shadow-map framebuffer (" + std::to_string(size) + "x" +
                      std::to_string(size) + ") is incomplete");
  check_gl("the shadow map");
  m.size = size;
  return m;
}

}  // namespace render
