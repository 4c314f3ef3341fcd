#include "render/gl_context.hpp"

#include <GL/glcorearb.h>

#include <stdexcept>

namespace tinydem::render {

namespace {

constexpr int kBufferSide = 16;

OSMesaContext create(int major, int minor) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, major,
                            OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

}  // namespace

GlContext::GlContext() : buffer_(4 * kBufferSide * kBufferSide) {
  context_ = create(4, 5);
  if (!context_) context_ = create(3, 3);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 4.5 or 3.3 core-profile context");
  make_current();
}

GlContext::~GlContext() { OSMesaDestroyContext(context_); }

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSide, kBufferSide))
    throw std::runtime_error("OSMesa: cannot make the OpenGL context current");
}

std::string GlContext::version() const {
  const auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

}  // namespace tinydem::render
