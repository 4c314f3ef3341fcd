#include "render/sphere_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>

#include "render/colormap.hpp"
#include "render/force_network.hpp"
#include "render/gl_program.hpp"
#include "render/shaders.hpp"

namespace tinydem::render {

namespace {

glm::vec3 base_color(const FrameInput& f, const RenderSettings& s, std::size_t i, std::uint32_t id,
                     const std::vector<double>& force) {
  switch (s.color_by) {
    case ColorBy::Id: return id_color(id);
    case ColorBy::Species: return species_color(f.species.empty() ? 0 : f.species[i]);
    case ColorBy::Material: return material_color(f.material.empty() ? 0 : f.material[i]);
    case ColorBy::Force: return viridis(normalized(force[i], s.range_lo, s.range_hi));
    case ColorBy::Value: return viridis(f.value.empty() ? 0.0 : normalized(f.value[i], s.range_lo, s.range_hi));
    case ColorBy::Radius: return viridis(normalized(f.R[i], s.range_lo, s.range_hi));
    case ColorBy::Speed: return viridis(f.v.empty() ? 0.0 : normalized(norm(f.v[i]), s.range_lo, s.range_hi));
    case ColorBy::Uniform: break;
  }
  return uniform_color();
}

int pattern_code(Pattern p) {
  switch (p) {
    case Pattern::Plain: return 0;
    case Pattern::Checker: return 1;
    case Pattern::BeachBall: return 2;
  }
  return 0;
}

struct QuadVertex {
  float centre_radius[4];
  float index;
};

}  // namespace

std::vector<SphereInstance> pack_spheres(const FrameInput& f, const RenderSettings& s, const glm::dvec3& origin) {
  const std::size_t n = f.count();
  auto id_of = [&](std::size_t i) { return f.id.empty() ? static_cast<std::uint32_t>(i) : f.id[i]; };
  // Draw order is id order, so that a run and a re-render from its CSV
  // frames (rows in id order) give the same picture.
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  if (!f.id.empty() && !std::is_sorted(f.id.data, f.id.data + n))
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return f.id[a] < f.id[b]; });

  const std::vector<double> force = s.color_by == ColorBy::Force ? particle_forces(f) : std::vector<double>{};
  std::vector<SphereInstance> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    const Vec3& x = f.x[i];
    const Quat& q = f.q[i];
    const glm::vec3 c = base_color(f, s, i, id_of(i), force);
    out[k] = {{static_cast<float>(x.x - origin.x), static_cast<float>(x.y - origin.y),
               static_cast<float>(x.z - origin.z), static_cast<float>(f.R[i])},
              {static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)},
              {c.r, c.g, c.b, 1.0f}};
  }
  return out;
}

// The same test as the point sprite vertex shader, with margins, so that
// every sphere the shader leaves out is listed here.
std::vector<std::uint32_t> large_spheres(const std::vector<SphereInstance>& spheres, const EyeUniforms& e) {
  const glm::dmat4 view(e.view);
  const double pixels = e.size.y / (2.0 * e.ray_scale.y);  // per unit of the image plane (or of length, orthographic)
  std::vector<std::uint32_t> large;
  for (std::uint32_t i = 0; i < spheres.size(); ++i) {
    const float* s = spheres[i].centre_radius;
    const glm::dvec3 c(view * glm::dvec4(s[0], s[1], s[2], 1.0));
    const double R = s[3];
    if (e.ortho) {
      if (R * pixels > 100) large.push_back(i);
      continue;
    }
    const double d = glm::length(c);
    if (-c.z <= 1.01 * R) {
      large.push_back(i);
      continue;
    }
    const double t1 = std::hypot(c.x, c.y) / -c.z, t2 = R / std::sqrt(d * d - R * R);  // tan theta, tan alpha
    if (t1 * t2 >= 0.8 || ((t1 + t2) / (1 - t1 * t2) - t1) * pixels > 100) large.push_back(i);
  }
  return large;
}

std::array<int, 4> sphere_bounds(const std::vector<SphereInstance>& spheres, const EyeUniforms& e) {
  const std::array<int, 4> all{0, 0, static_cast<int>(e.size.x), static_cast<int>(e.size.y)};
  const glm::dmat4 view(e.view);
  const double f = e.size.y / (2.0 * e.ray_scale.y);  // pixels per unit of the image plane
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const SphereInstance& s : spheres) {
    const glm::dvec3 c(view * glm::dvec4(s.centre_radius[0], s.centre_radius[1], s.centre_radius[2], 1.0));
    const double R = s.centre_radius[3], z = -c.z, t1 = std::hypot(c.x, c.y) / z;
    const double t2 = R / std::sqrt(std::max(glm::dot(c, c) - R * R, 1e-300));
    if (z <= R || t1 * t2 >= 0.8) return all;  // reaches (nearly) sideways or behind the eye
    const double half = ((t1 + t2) / (1 - t1 * t2) - t1) * f + 2;  // as the sprites, and a margin
    const double px = 0.5 * e.size.x + f * c.x / z, py = 0.5 * e.size.y + f * c.y / z;
    x0 = std::min(x0, px - half), x1 = std::max(x1, px + half);
    y0 = std::min(y0, py - half), y1 = std::max(y1, py + half);
  }
  auto clamp = [](double v, int hi) { return static_cast<int>(std::clamp(std::floor(v), 0.0, double(hi))); };
  return {clamp(x0, all[2]), clamp(y0, all[3]), clamp(x1 + 1, all[2]), clamp(y1 + 1, all[3])};
}

SpherePass::SpherePass(Pattern pattern, bool shadows, bool antialias) {
  index_points_ = link_program("sphere index", shaders::sphere_vertex(false, false), shaders::sphere_fragment(false));
  index_quads_ = link_program("sphere index (quads)", shaders::sphere_vertex(true, false), shaders::sphere_fragment(false));
  shadow_points_ = link_program("sphere shadow", shaders::sphere_vertex(false, true), shaders::sphere_fragment(true));
  shadow_quads_ = link_program("sphere shadow (quads)", shaders::sphere_vertex(true, true), shaders::sphere_fragment(true));
  shade_program_ = link_program("sphere shading", shaders::screen_vertex(),
                                shaders::sphere_shade_fragment(antialias, pattern_code(pattern), shadows));

  glGenBuffers(1, &data_buffer_);
  glGenVertexArrays(1, &points_vao_);
  glBindVertexArray(points_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, data_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(SphereInstance), nullptr);

  glGenBuffers(1, &quads_buffer_);
  glGenVertexArrays(1, &quads_vao_);
  glBindVertexArray(quads_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, quads_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(QuadVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, sizeof(QuadVertex),
                        reinterpret_cast<const void*>(offsetof(QuadVertex, index)));
  glBindVertexArray(0);

  glGenVertexArrays(1, &screen_vao_);
  glGenTextures(1, &data_texture_);
  check_gl("sphere pass setup");
}

SpherePass::~SpherePass() {
  glDeleteTextures(1, &data_texture_);
  const GLuint buffers[] = {data_buffer_, quads_buffer_};
  glDeleteBuffers(2, buffers);
  const GLuint arrays[] = {points_vao_, quads_vao_, screen_vao_};
  glDeleteVertexArrays(3, arrays);
  for (GLuint p : {index_points_, index_quads_, shadow_points_, shadow_quads_}) glDeleteProgram(p);
  glDeleteProgram(shade_program_);
}

void SpherePass::upload(std::vector<SphereInstance> spheres) {
  spheres_ = std::move(spheres);
  if (spheres_.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, data_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(spheres_.size() * sizeof(SphereInstance)), spheres_.data(),
               GL_STREAM_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, data_texture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, data_buffer_);
}

void SpherePass::draw(GLuint points_program, GLuint quads_program, const EyeUniforms& e) const {
  if (spheres_.empty()) return;
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(points_program);
  apply(points_program, e);
  glBindVertexArray(points_vao_);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(spheres_.size()));

  const std::vector<std::uint32_t> large = large_spheres(spheres_, e);
  if (large.empty()) return;
  std::vector<QuadVertex> quads;
  quads.reserve(6 * large.size());
  for (std::uint32_t i : large)
    for (int k = 0; k < 6; ++k) {
      QuadVertex v;
      std::copy_n(spheres_[i].centre_radius, 4, v.centre_radius);
      v.index = static_cast<float>(i);  // exact below 2^24 spheres
      quads.push_back(v);
    }
  glBindBuffer(GL_ARRAY_BUFFER, quads_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(quads.size() * sizeof(QuadVertex)), quads.data(),
               GL_STREAM_DRAW);
  glUseProgram(quads_program);
  apply(quads_program, e);
  glBindVertexArray(quads_vao_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(quads.size()));
}

void SpherePass::draw_indices(const EyeUniforms& eye) const { draw(index_points_, index_quads_, eye); }

void SpherePass::draw_shadow(const EyeUniforms& light) const { draw(shadow_points_, shadow_quads_, light); }

void SpherePass::shade(const EyeUniforms& eye, GLuint index_texture, GLuint mesh_depth_texture) const {
  if (spheres_.empty()) return;
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, index_texture);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, mesh_depth_texture);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_BUFFER, data_texture_);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied by coverage
  glBindVertexArray(screen_vao_);
  const GLuint p = shade_program_;
  glUseProgram(p);
  apply(p, eye);  // binds the shadow map to unit 0
  set_uniform(p, "u_index", 1);
  set_uniform(p, "u_mesh_depth", 2);
  set_uniform(p, "u_spheres", 3);
  const std::array<int, 4> b = sphere_bounds(spheres_, eye);
  glEnable(GL_SCISSOR_TEST);
  glScissor(b[0], b[1], b[2] - b[0], b[3] - b[1]);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
}

}  // namespace tinydem::render
