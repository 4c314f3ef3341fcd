// An OpenGL core-profile context from OSMesa: Mesa's llvmpipe rasteriser on
// the CPU, no GPU, no display, no libGL. Rendering goes to framebuffer
// objects; the OSMesa buffer itself is a token 16x16 one.
#pragma once
#include <GL/osmesa.h>

#include <string>
#include <vector>

namespace tinydem::render {

class GlContext {
 public:
  // OpenGL 4.5 core, or 3.3 core when 4.5 is refused. Current on this thread
  // afterwards. Throws std::runtime_error when OSMesa gives neither.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void make_current();
  std::string version() const;  // GL_VERSION and GL_RENDERER

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace tinydem::render
