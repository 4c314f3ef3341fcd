// What the geometry passes need to know about the eye they draw for: the
// camera's eye (main pass) or the light's (shadow pass).
#pragma once
#include <GL/glcorearb.h>

#include <glm/glm.hpp>

namespace tinydem::render {

struct EyeUniforms {
  glm::mat4 view{1.0f}, proj{1.0f};  // scene origin -> eye space -> clip space
  bool ortho = false;                // the shadow pass looks along parallel rays (its shaders know it)
  glm::vec2 size{1, 1};              // of the viewport, pixels
  glm::vec2 ray_scale{1, 1};         // perspective: tan of the half field of view, x and y; orthographic: half the view
  // Lighting, main pass only.
  glm::mat3 eye_to_world{1.0f};
  glm::vec3 light{0, 0, 1}, up{0, 0, 1};  // eye space
  bool shadows = false;
  GLuint shadow_map = 0;
  glm::mat4 eye_to_shadow{1.0f};
  float normal_offset = 0;
};

// Sets the uniforms of program (which must be in use) and binds the shadow map.
void apply(GLuint program, const EyeUniforms& e);

}  // namespace tinydem::render
