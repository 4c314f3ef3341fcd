#include "render/shaders.hpp"

namespace tinydem::render::shaders {

namespace {

const char* const kVersion = "#version 330 core\n";
const char* const kShadowPass = "#define SHADOW_PASS\n";

// Blinn-Phong with a sky/ground ambient and a filtered shadow map.
// Everything in eye space.
const char* const kLighting = R"(
uniform vec3 u_light;            // towards the light
uniform vec3 u_up;               // the scene's up
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_eye_to_shadow;    // eye space -> shadow map coordinates in [0, 1]^3
uniform float u_normal_offset;   // the lookup moves this far along the normal (no self-shadowing acne)

// 1 in the light, 0 in shadow; the comparison is filtered over 2x2 texels.
float light_reaching(vec3 p, vec3 n) {
#ifdef SHADOWS
  vec3 t = (u_eye_to_shadow * vec4(p + u_normal_offset * n, 1.0)).xyz;  // orthographic: w = 1
  if (any(lessThan(t, vec3(0.0))) || any(greaterThan(t, vec3(1.0)))) return 1.0;
  return texture(u_shadow_map, vec3(t.xy, t.z - 0.0004));
#else
  return 1.0;
#endif
}

vec3 shade(vec3 albedo, vec3 p, vec3 n, vec3 to_eye) {
  float lit = light_reaching(p, n);
  float diffuse = max(dot(n, u_light), 0.0);
  vec3 h = normalize(u_light + to_eye);
  float s = max(dot(n, h), 0.0);
  s *= s * s;  // s^48 by squaring: pow is slow in llvmpipe
  s *= s;
  s *= s;
  s *= s;
  s *= s;
  float specular = diffuse > 0.0 ? s : 0.0;
  float ambient = mix(0.22, 0.45, 0.5 + 0.5 * dot(n, u_up));  // darker towards the ground
  return albedo * (ambient + 0.68 * diffuse * lit) + vec3(0.25 * specular * lit);
}
)";

// Spheres, first step. Each sphere is a point sprite (one vertex) large
// enough to cover its silhouette; a sphere too large for a point sprite
// (QUADS: the caller lists these) is a quad of 6 vertices instead, in the
// plane through its centre perpendicular to the line of sight. Either way
// the fragment shader casts the pixel's own ray.
const char* const kSphereVertex = R"(
layout(location = 0) in vec4 a_sphere;  // centre (relative to the scene origin), radius
#ifdef QUADS
layout(location = 1) in float a_index;
#endif
uniform mat4 u_view, u_proj;
uniform vec2 u_size;       // viewport, pixels
uniform vec2 u_ray_scale;  // perspective: tan of the half field of view; orthographic: half the view
flat out vec3 v_centre;
flat out float v_radius;
flat out uint v_index;

void main() {
  vec3 c = (u_view * vec4(a_sphere.xyz, 1.0)).xyz;
  float R = a_sphere.w;
  v_centre = c;
  v_radius = R;
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the view: not drawn
#ifdef QUADS
  v_index = uint(a_index);
  const int corners[6] = int[6](0, 1, 2, 2, 1, 3);
  int corner = corners[gl_VertexID % 6];
#ifdef SHADOW_PASS
  vec3 w = vec3(0.0, 0.0, -1.0);
  float half_size = R;
#else
  float d2 = dot(c, c);
  if (d2 <= 1.0001 * R * R) return;  // the eye is inside
  vec3 w = c * inversesqrt(d2);
  float half_size = R * sqrt(d2 / (d2 - R * R));  // the silhouette cone's radius at the centre
#endif
  vec3 u = normalize(cross(abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0), w));
  vec3 v = cross(w, u);
  vec3 p = c + half_size * ((float(corner & 1) * 2.0 - 1.0) * u + (float(corner >> 1) * 2.0 - 1.0) * v);
  gl_Position = u_proj * vec4(p, 1.0);
#else
  v_index = uint(gl_VertexID);
#ifdef SHADOW_PASS
  float half_px = R * u_size.y / (2.0 * u_ray_scale.y);
#else
  // Radially the silhouette reaches tan(theta + alpha) on the image plane,
  // theta the centre's angle off the axis and sin(alpha) = R / |c|.
  float z = -c.z;
  if (z <= R) return;  // reaches behind the eye: drawn as a quad
  float t1 = length(c.xy) / z, t2 = R * inversesqrt(dot(c, c) - R * R);
  if (t1 * t2 >= 0.85) return;  // near 90 degrees off the axis: a quad
  float half_px = ((t1 + t2) / (1.0 - t1 * t2) - t1) * u_size.y / (2.0 * u_ray_scale.y);
#endif
  if (half_px > 120.0) return;  // larger than point sprites go: a quad
  gl_PointSize = 2.0 * half_px + 0.5;  // pixels whose centre lies in the disc lie in its square
  gl_Position = u_proj * vec4(c, 1.0);
#endif
}
)";

// The exact sphere: the pixel's ray, its first hit, the depth of that hit
// (so spheres cut each other and the mesh where they really do).
const char* const kSphereFragment = R"(
flat in vec3 v_centre;
flat in float v_radius;
flat in uint v_index;
uniform mat4 u_proj;
uniform vec2 u_size, u_ray_scale;
#ifndef SHADOW_PASS
out uint frag_index;  // sphere index + 1; 0 where there is no sphere
#endif

void main() {
  vec2 ndc = 2.0 * gl_FragCoord.xy / u_size - 1.0;
#ifdef SHADOW_PASS  // orthographic, rays along -z
  vec2 d = ndc * u_ray_scale - v_centre.xy;
  float h = v_radius * v_radius - dot(d, d);
  if (h < 0.0) discard;
  float z = v_centre.z + sqrt(h);
  gl_FragDepth = 0.5 * (u_proj[2][2] * z + u_proj[3][2]) + 0.5;
#else  // perspective, rays from the eye
  vec3 dir = normalize(vec3(ndc * u_ray_scale, -1.0));
  float b = dot(dir, v_centre);
  vec3 off = v_centre - b * dir;  // centre to the ray: accurate for small spheres far away
  float h = v_radius * v_radius - dot(off, off);
  if (h < 0.0) discard;
  float z = (b - sqrt(h)) * dir.z;
  float depth = 0.5 * (u_proj[3][2] / -z - u_proj[2][2]) + 0.5;
  if (depth < 0.0) discard;  // nearer than the near plane (or behind the eye): clipped
  gl_FragDepth = depth;
  frag_index = v_index + 1u;
#endif
}
)";

// Spheres lit once per pixel from the indices. With ANTIALIAS, 4 sub-pixel
// rays each take the nearer of two candidate spheres (this pixel's and
// another one its 4 neighbours show) that lies in front of the mesh; each
// candidate is lit once and weighted by its rays. The output is
// premultiplied by the share of rays that hit, blended over the mesh and
// background already in the picture. Without, one ray and this pixel's
// sphere. (llvmpipe runs both sides of a branch, and skips only the pixels
// a whole block of which is discarded: one pass does all pixels.)
const char* const kSphereShadeFragment = R"(
uniform usampler2D u_index;       // sphere index + 1 at each pixel centre
uniform sampler2D u_mesh_depth;   // window depth of the mesh alone
uniform samplerBuffer u_spheres;  // 3 texels per sphere: centre and radius, orientation, colour
uniform mat4 u_view, u_proj;
uniform mat3 u_eye_to_world;
uniform vec2 u_size;              // of the picture, pixels
uniform vec2 u_ray_scale;         // tan of the half field of view, horizontal and vertical
out vec4 frag_color;

// The patterns are cells between planes through the body's centre. Across
// each plane the colour flips; the product of the signed distances to the
// planes gives the side, the nearest plane the blend over the pixel's
// footprint w on the surface (arc length on the unit sphere), so that small
// spheres do not shimmer. No trigonometry: llvmpipe evaluates it slowly.
float ramp(float sign_, float distance, float w) { return sign(sign_) * min(distance / (0.5 * w), 1.0); }

// 1 on the polar side of the circle z = cos(edge) (edge in radians from the pole), blended.
float cap(float z, float cos_edge, float sin_edge, float w) { return clamp(0.5 + (z - cos_edge) / (sin_edge * w), 0.0, 1.0); }

// The texture fixed in the body: nb is the body-frame normal.
vec3 surface_color(vec3 nb, vec3 base, float w) {
  float x = nb.x, y = nb.y, z = nb.z;
#if PATTERN == 1
  // Checker: 8 sectors (planes x = 0, y = 0, x = +-y) by 4 bands (z = 0, z = +-cos 45).
  const float c45 = 0.70710678;
  float sector = ramp(x * y * (x - y) * (x + y), min(min(abs(x), abs(y)), c45 * min(abs(x - y), abs(x + y))), w);
  float band = ramp(z * (z - c45) * (z + c45), min(abs(z), abs(abs(z) - c45) / c45), w);
  vec3 c = mix(base, vec3(1.0), 0.65 * (0.5 - 0.5 * sector * band));
#else
  // Beach ball: 6 gores (planes y = 0, y = +-tan 60 x), white caps.
  float a = 0.5 * y - 0.8660254 * x, b = 0.5 * y + 0.8660254 * x;
  float white = 0.5 - 0.5 * ramp(y * a * b, min(abs(y), min(abs(a), abs(b))), w);
  white = max(white, max(cap(z, 0.8525245, 0.5226872, w), cap(-z, 0.9004471, 0.4349655, w)));
  vec3 c = mix(base, vec3(0.96), white);
#endif
  return mix(c, vec3(0.07), cap(z, 0.9553365, 0.2955202, w));  // the pole mark, 0.3 rad around +z
}

// Sphere `index` lit where the ray along dir (unit, from the eye) meets it.
vec3 lit_sphere(int index, vec3 dir) {
  vec4 s = texelFetch(u_spheres, 3 * index);
  vec3 centre = (u_view * vec4(s.xyz, 1.0)).xyz;
  float b = dot(dir, centre);
  vec3 off = centre - b * dir;
  vec3 hit = (b - sqrt(max(s.w * s.w - dot(off, off), 0.0))) * dir;
  vec3 n = normalize(hit - centre);
  vec3 albedo = texelFetch(u_spheres, 3 * index + 2).rgb;
#if PATTERN != 0
  vec4 q = texelFetch(u_spheres, 3 * index + 1);  // body -> world; q* d q turns d into the body
  vec3 d = u_eye_to_world * n;
  vec3 t = 2.0 * cross(-q.yzw, d);
  vec3 nb = d + q.x * t + cross(-q.yzw, t);
  float pixel_angle = 2.0 * u_ray_scale.y / u_size.y;
  float footprint = pixel_angle * length(hit) / (s.w * max(dot(n, -dir), 0.15));
  albedo = surface_color(nb, albedo, footprint);
#endif
  return shade(albedo, hit, n, -dir);
}

vec3 ray(vec2 pixel) { return normalize(vec3((2.0 * pixel / u_size - 1.0) * u_ray_scale, -1.0)); }

int index_at(ivec2 p) { return int(texelFetch(u_index, clamp(p, ivec2(0), ivec2(u_size) - 1), 0).r) - 1; }

#ifdef ANTIALIAS
// Keeps, for each of the 4 rays, the nearest hit so far (distance and index).
void consider(int index, mat4x3 dirs, inout vec4 nearest, inout vec4 best) {
  vec4 s = texelFetch(u_spheres, 3 * max(index, 0));
  vec3 c = (u_view * vec4(s.xyz, 1.0)).xyz;
  vec4 b = c * dirs;  // dot(c, dir) for each ray
  // R^2 minus the squared distance from the centre to each ray (no cancellation for small spheres).
  vec3 o0 = c - b.x * dirs[0], o1 = c - b.y * dirs[1], o2 = c - b.z * dirs[2], o3 = c - b.w * dirs[3];
  vec4 h = vec4(s.w * s.w) - vec4(dot(o0, o0), dot(o1, o1), dot(o2, o2), dot(o3, o3));
  vec4 t = b - sqrt(max(h, 0.0));
  bvec4 closer = bvec4(vec4(greaterThanEqual(h, vec4(0.0))) * vec4(lessThan(t, nearest)) * vec4(greaterThan(t, vec4(0.0))) *
                       float(index >= 0));
  nearest = mix(nearest, t, closer);
  best = mix(best, vec4(index), closer);
}
#endif

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int i0 = index_at(p);
#ifndef ANTIALIAS
  if (i0 < 0) discard;
  frag_color = vec4(lit_sphere(i0, ray(gl_FragCoord.xy)), 1.0);
#else
  int i1 = index_at(p + ivec2(1, 0)), i2 = index_at(p - ivec2(1, 0));
  int i3 = index_at(p + ivec2(0, 1)), i4 = index_at(p - ivec2(0, 1));
  if (max(max(i0, i1), max(max(i2, i3), i4)) < 0) discard;
  // Candidates: this pixel's sphere, or the first neighbour's; and another.
  int a = i0 >= 0 ? i0 : (i1 >= 0 ? i1 : (i2 >= 0 ? i2 : (i3 >= 0 ? i3 : i4)));
  int b = i1 >= 0 && i1 != a ? i1 : (i2 >= 0 && i2 != a ? i2 : (i3 >= 0 && i3 != a ? i3 : (i4 != a ? i4 : -1)));
  vec2 c = gl_FragCoord.xy;
  mat4x3 dirs = mat4x3(ray(c + vec2(-0.125, -0.375)), ray(c + vec2(0.375, -0.125)),
                       ray(c + vec2(0.125, 0.375)), ray(c + vec2(-0.375, 0.125)));  // rotated grid
  vec4 nearest = vec4(1e30), best = vec4(-1.0);
  consider(a, dirs, nearest, best);
  consider(b, dirs, nearest, best);
  // Rays that meet the mesh first do not count.
  vec4 z = -nearest * vec4(dirs[0].z, dirs[1].z, dirs[2].z, dirs[3].z);  // eye-space distance along -z
  vec4 depth = 0.5 * (u_proj[3][2] / z - u_proj[2][2]) + 0.5;           // perspective window depth
  best = mix(best, vec4(-1.0), greaterThanEqual(depth, vec4(texelFetch(u_mesh_depth, p, 0).r)));
  vec4 on_a = vec4(equal(best, vec4(a))) * float(a >= 0), on_b = vec4(equal(best, vec4(b))) * float(b >= 0);
  float hits_a = dot(on_a, vec4(1.0)), hits_b = dot(on_b, vec4(1.0));
  if (hits_a + hits_b == 0.0) discard;
  // Each candidate lit along the first of its rays.
  vec3 dir_a = on_a.x > 0.0 ? dirs[0] : (on_a.y > 0.0 ? dirs[1] : (on_a.z > 0.0 ? dirs[2] : dirs[3]));
  vec3 dir_b = on_b.x > 0.0 ? dirs[0] : (on_b.y > 0.0 ? dirs[1] : (on_b.z > 0.0 ? dirs[2] : dirs[3]));
  // Selected, not multiplied: a candidate without rays gives garbage (llvmpipe computes it anyway).
  vec3 color = hits_a > 0.0 ? hits_a * lit_sphere(max(a, 0), dir_a) : vec3(0.0);
  if (hits_b > 0.0) color += hits_b * lit_sphere(max(b, 0), dir_b);
  frag_color = 0.25 * vec4(color, hits_a + hits_b);
#endif
}
)";

const char* const kMeshVertex = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
uniform mat4 u_view, u_proj;
out vec3 v_pos;
out vec3 v_normal;
out vec4 v_color;

void main() {
  vec4 p = u_view * vec4(a_pos, 1.0);
  v_pos = p.xyz;
  v_normal = mat3(u_view) * a_normal;
  v_color = a_color;
  gl_Position = u_proj * p;
}
)";

const char* const kMeshFragment = R"(
in vec3 v_pos;
in vec3 v_normal;
in vec4 v_color;
#ifndef SHADOW_PASS
uniform float u_frost;
out vec4 frag_color;
#endif

void main() {
#ifndef SHADOW_PASS
  vec3 n = normalize(v_normal);
  vec3 to_eye = -normalize(v_pos);
  if (dot(n, to_eye) < 0.0) n = -n;  // both sides of a face are lit
  // Translucent faces are lightened, like frosted glass (a uniform: the
  // interpolated alpha of an opaque face is not exactly 1 everywhere).
  frag_color = vec4(mix(shade(v_color.rgb, v_pos, n, to_eye), vec3(1.0), u_frost), v_color.a);
#endif
}
)";

const char* const kScreenVertex = R"(
out vec2 v_uv;
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID >> 1) * 4 - 1));
  v_uv = 0.5 * p + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

const char* const kOverlayVertex = R"(
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
uniform vec2 u_size;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = vec4(2.0 * a_pos.x / u_size.x - 1.0, 1.0 - 2.0 * a_pos.y / u_size.y, 0.0, 1.0);
}
)";

const char* const kOverlayFragment = R"(
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

// The version line, the defines, the lighting functions when lit, the body.
std::string source(const char* body, const std::string& defines = "", bool lit = false) {
  return std::string(kVersion) + defines + (lit ? kLighting : "") + body;
}

std::string shadows_define(bool shadows) { return shadows ? "#define SHADOWS\n" : ""; }

}  // namespace

std::string sphere_vertex(bool quads, bool shadow_pass) {
  return source(kSphereVertex, std::string(quads ? "#define QUADS\n" : "") + (shadow_pass ? kShadowPass : ""));
}
std::string sphere_fragment(bool shadow_pass) { return source(kSphereFragment, shadow_pass ? kShadowPass : ""); }

std::string sphere_shade_fragment(bool antialias, int pattern, bool shadows) {
  return source(kSphereShadeFragment,
                std::string(antialias ? "#define ANTIALIAS\n" : "") + "#define PATTERN " + std::to_string(pattern) + "\n" +
                    shadows_define(shadows),
                true);
}

std::string mesh_vertex() { return source(kMeshVertex); }
std::string mesh_fragment(bool shadow_pass, bool shadows) {
  return shadow_pass ? source(kMeshFragment, kShadowPass) : source(kMeshFragment, shadows_define(shadows), true);
}
std::string screen_vertex() { return source(kScreenVertex); }
std::string overlay_vertex() { return source(kOverlayVertex); }
std::string overlay_fragment() { return source(kOverlayFragment); }

}  // namespace tinydem::render::shaders
