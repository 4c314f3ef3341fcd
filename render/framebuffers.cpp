#include "render/framebuffers.hpp"

#include <stdexcept>
#include <string>

namespace tinydem::render {

namespace {

GLuint renderbuffer(GLenum format, int w, int h, int samples) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return rb;
}

GLuint texture(GLenum internal, GLenum format, GLenum type, int w, int h) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return t;
}

// A framebuffer with the given colour (renderbuffer or texture, 0: none) and depth.
GLuint framebuffer(GLuint color_rb, GLuint color_tex, GLuint depth_rb, GLuint depth_tex) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  if (color_rb) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
  if (color_tex) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex, 0);
  if (depth_rb) glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
  if (depth_tex) glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_tex, 0);
  if (!color_rb && !color_tex) {
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("OpenGL: incomplete framebuffer (status " + std::to_string(status) + ")");
  return fbo;
}

}  // namespace

Framebuffers::Framebuffers(int w, int h, int samples, int shadow_size)
    : width_(w), height_(h), shadow_size_(shadow_size) {
  mesh_color_ = renderbuffer(GL_RGBA8, w, h, samples);
  mesh_depth_ = renderbuffer(GL_DEPTH_COMPONENT24, w, h, samples);
  mesh_fbo_ = framebuffer(mesh_color_, 0, mesh_depth_, 0);

  picture_color_ = renderbuffer(GL_RGBA8, w, h, 1);
  depth_ = renderbuffer(GL_DEPTH_COMPONENT24, w, h, 1);
  picture_fbo_ = framebuffer(picture_color_, 0, depth_, 0);

  index_tex_ = texture(GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, w, h);
  index_fbo_ = framebuffer(0, index_tex_, depth_, 0);

  mesh_depth_tex_ = texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, w, h);
  mesh_depth_fbo_ = framebuffer(0, 0, 0, mesh_depth_tex_);

  // A shadow sampler: texture() compares, and filters 2x2 comparisons linearly.
  shadow_tex_ = texture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, shadow_size, shadow_size);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  shadow_fbo_ = framebuffer(0, 0, 0, shadow_tex_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Framebuffers::~Framebuffers() {
  const GLuint fbos[] = {mesh_fbo_, picture_fbo_, index_fbo_, mesh_depth_fbo_, shadow_fbo_};
  const GLuint rbs[] = {mesh_color_, mesh_depth_, picture_color_, depth_};
  const GLuint textures[] = {index_tex_, mesh_depth_tex_, shadow_tex_};
  glDeleteFramebuffers(5, fbos);
  glDeleteRenderbuffers(4, rbs);
  glDeleteTextures(3, textures);
}

void Framebuffers::bind_mesh() const {
  glBindFramebuffer(GL_FRAMEBUFFER, mesh_fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffers::bind_picture() const {
  glBindFramebuffer(GL_FRAMEBUFFER, picture_fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffers::bind_index() const {
  glBindFramebuffer(GL_FRAMEBUFFER, index_fbo_);
  glViewport(0, 0, width_, height_);
  const GLuint none[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, none);
}

void Framebuffers::bind_shadow() const {
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glViewport(0, 0, shadow_size_, shadow_size_);
}

void Framebuffers::resolve_mesh() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, mesh_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, picture_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, picture_fbo_);  // single-sampled now: a cheap copy
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, mesh_depth_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace tinydem::render
