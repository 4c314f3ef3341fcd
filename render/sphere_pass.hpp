// Particles as exact ray-cast spheres, in two steps. First each sphere, a
// point sprite covering its silhouette, writes at each pixel centre the
// depth of the true sphere surface and the index of the sphere (or only the
// depth, for the shadow map). Then a pass over the picture lights and
// textures each pixel once, from the spheres its neighbourhood holds, with 4
// sub-pixel rays (anti-aliasing at the cost of one lit sample per sphere and
// pixel). The texture is fixed in the particle's body frame and
// turned by its quaternion, so that rolling, spinning and twisting show.
//
// Why not one instanced quad per sphere: llvmpipe spends about as much per
// instance as per pixel of a small sphere; one vertex per sphere is several
// times cheaper, and spheres too large for a sprite are quads.
#pragma once
#include <GL/glcorearb.h>

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/eye_uniforms.hpp"
#include "render/frame_input.hpp"
#include "render/settings.hpp"

namespace tinydem::render {

struct SphereInstance {
  float centre_radius[4];  // centre relative to the scene origin, radius
  float quat[4];           // w, x, y, z
  float color[4];          // base colour, alpha unused
};

// The spheres in id order, positions relative to origin (subtracted in
// double, so that float keeps the precision near the camera target).
std::vector<SphereInstance> pack_spheres(const FrameInput& f, const RenderSettings& s, const glm::dvec3& origin);

// The spheres a point sprite cannot cover as seen by e (too large, or
// reaching behind the eye): they are drawn as quads.
std::vector<std::uint32_t> large_spheres(const std::vector<SphereInstance>& spheres, const EyeUniforms& e);

// The pixels (x0, y0, x1, y1, from the bottom left, x1 and y1 past the end)
// that the spheres can cover in the perspective view e: the lighting pass
// skips the rest of the picture.
std::array<int, 4> sphere_bounds(const std::vector<SphereInstance>& spheres, const EyeUniforms& e);

class SpherePass {
 public:
  SpherePass(Pattern pattern, bool shadows, bool antialias);
  ~SpherePass();
  SpherePass(const SpherePass&) = delete;
  SpherePass& operator=(const SpherePass&) = delete;

  void upload(std::vector<SphereInstance> spheres);
  void draw_indices(const EyeUniforms& eye) const;   // into an R32UI target with depth
  void draw_shadow(const EyeUniforms& light) const;  // depth only
  // Lit spheres blended over the bound picture, from the index and mesh depth textures.
  void shade(const EyeUniforms& eye, GLuint index_texture, GLuint mesh_depth_texture) const;

 private:
  void draw(GLuint points_program, GLuint quads_program, const EyeUniforms& e) const;
  GLuint index_points_ = 0, index_quads_ = 0, shadow_points_ = 0, shadow_quads_ = 0;
  GLuint shade_program_ = 0;
  GLuint points_vao_ = 0, quads_vao_ = 0, quads_buffer_ = 0, screen_vao_ = 0;
  GLuint data_buffer_ = 0, data_texture_ = 0;  // the SphereInstance array: vertices and a buffer texture
  std::vector<SphereInstance> spheres_;
};

}  // namespace tinydem::render
