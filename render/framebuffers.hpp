// The offscreen targets of one picture size:
//   mesh     multisampled colour + depth: background and opaque mesh
//   picture  colour + depth: the mesh resolved, then spheres, translucent faces, overlay
//   index    sphere index + 1 per pixel, sharing the picture's depth
//   mesh depth  the depth of the mesh alone, read when lighting spheres
//   shadow   depth seen from the light
#pragma once
#include <GL/glcorearb.h>

namespace tinydem::render {

class Framebuffers {
 public:
  Framebuffers(int width, int height, int samples, int shadow_size);
  ~Framebuffers();
  Framebuffers(const Framebuffers&) = delete;
  Framebuffers& operator=(const Framebuffers&) = delete;

  void bind_mesh() const;
  void bind_picture() const;
  void bind_index() const;    // the index cleared to 0
  void bind_shadow() const;
  // The mesh target into the picture (colour and depth) and into the mesh depth.
  void resolve_mesh() const;

  GLuint index_texture() const { return index_tex_; }
  GLuint mesh_depth_texture() const { return mesh_depth_tex_; }
  GLuint shadow_texture() const { return shadow_tex_; }
  int shadow_size() const { return shadow_size_; }

 private:
  int width_, height_, shadow_size_;
  GLuint mesh_fbo_ = 0, mesh_color_ = 0, mesh_depth_ = 0;
  GLuint picture_fbo_ = 0, picture_color_ = 0, depth_ = 0;
  GLuint index_fbo_ = 0, index_tex_ = 0;
  GLuint mesh_depth_fbo_ = 0, mesh_depth_tex_ = 0;
  GLuint shadow_fbo_ = 0, shadow_tex_ = 0;
};

}  // namespace tinydem::render
