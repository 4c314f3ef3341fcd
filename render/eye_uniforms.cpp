#include "render/eye_uniforms.hpp"

#include "render/gl_program.hpp"

namespace tinydem::render {

void apply(GLuint program, const EyeUniforms& e) {
  set_uniform(program, "u_view", e.view);
  set_uniform(program, "u_proj", e.proj);
  set_uniform(program, "u_size", e.size);
  set_uniform(program, "u_ray_scale", e.ray_scale);
  set_uniform(program, "u_eye_to_world", e.eye_to_world);
  set_uniform(program, "u_light", e.light);
  set_uniform(program, "u_up", e.up);
  set_uniform(program, "u_eye_to_shadow", e.eye_to_shadow);
  set_uniform(program, "u_normal_offset", e.normal_offset);
  set_uniform(program, "u_shadow_map", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, e.shadows ? e.shadow_map : 0);
}

}  // namespace tinydem::render
