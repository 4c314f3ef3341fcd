#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace tinydem::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The automatic camera looks from the -y side, turned 30 degrees towards +x,
// 25 degrees above the horizon (for up = +z).
constexpr double kAzimuth = 30 * kPi / 180, kElevation = 25 * kPi / 180;
// The frame fills this share of the view's height or width.
constexpr double kFill = 0.9;

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

// A unit vector perpendicular to up: world x projected, or world y.
glm::dvec3 horizontal_x(const glm::dvec3& up) {
  glm::dvec3 e = glm::dvec3(1, 0, 0) - up.x * up;
  if (glm::length(e) < 1e-6) e = glm::dvec3(0, 1, 0) - up.y * up;
  return glm::normalize(e);
}

// The eye of the automatic camera: along the default direction, as close as
// possible with every corner of the frame inside the view.
glm::dvec3 automatic_eye(const CameraSpec& c, double aspect) {
  const glm::dvec3 up = glm::normalize(g(c.up)), target = g(c.target);
  const glm::dvec3 e1 = horizontal_x(up), e2 = glm::cross(up, e1);
  const glm::dvec3 back =  // from the target towards the eye
      std::cos(kElevation) * (std::sin(kAzimuth) * e1 - std::cos(kAzimuth) * e2) + std::sin(kElevation) * up;
  const glm::dvec3 right = glm::normalize(glm::cross(-back, up)), top = glm::cross(right, -back);
  const double tan_y = kFill * std::tan(0.5 * c.fov_deg * kPi / 180), tan_x = aspect * tan_y;
  double distance = 0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec3 corner{k & 1 ? c.frame.hi.x : c.frame.lo.x, k & 2 ? c.frame.hi.y : c.frame.lo.y,
                            k & 4 ? c.frame.hi.z : c.frame.lo.z};
    const glm::dvec3 r = corner - target;
    distance = std::max(distance, glm::dot(r, back) + std::max(std::abs(glm::dot(r, right)) / tan_x,
                                                               std::abs(glm::dot(r, top)) / tan_y));
  }
  return target + distance * back;
}

glm::dvec3 eye_at_start(const CameraSpec& c, double aspect) {
  return c.automatic ? automatic_eye(c, aspect) : g(c.position);
}

}  // namespace

glm::dvec3 box_centre(const Box& b) { return 0.5 * (g(b.lo) + g(b.hi)); }
double box_radius(const Box& b) { return 0.5 * glm::length(g(b.hi) - g(b.lo)); }

namespace {

// The matrices of a view from eye to target.
View make_view(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double fov_deg,
               const Box& frame, double aspect) {
  View v;
  v.eye = eye;
  v.target = target;
  v.up = up;
  v.view = glm::lookAt(v.eye, v.target, v.up);
  // Near and far planes around the frame's bounding sphere, with room for
  // particles outside it; the ratio stays below 500 for the depth buffer.
  const double d = glm::length(v.eye - box_centre(frame)), r = box_radius(frame);
  const double far = d + 2 * r, near = std::max(d - 2 * r, far / 500);
  v.proj = glm::perspective(fov_deg * kPi / 180, aspect, near, far);
  return v;
}

}  // namespace

View camera_view(const CameraSpec& c, double aspect, double time) {
  const glm::dvec3 up = glm::normalize(g(c.up)), target = g(c.target);
  const double angle = c.orbit_deg_per_s * time * kPi / 180;
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), angle, up);
  const glm::dvec3 eye = target + glm::dvec3(turn * glm::dvec4(eye_at_start(c, aspect) - target, 0.0));
  return make_view(eye, target, up, c.fov_deg, c.frame, aspect);
}

View camera_view(const RenderSettings& s, double time) {
  const double aspect = double(s.width) / s.height;
  // The camera at t, and the one before it: cue k starts at cues[k].time.
  auto camera = [&](int k, double t) {
    return k < 0 ? camera_view(s.camera, aspect, t) : camera_view(s.cues[k].camera, aspect, t - s.cues[k].time);
  };
  int k = -1;
  while (k + 1 < int(s.cues.size()) && s.cues[k + 1].time <= time) ++k;
  if (k < 0 || !(time < s.cues[k].time + s.cues[k].transition)) return camera(k, time);
  // Blend eye, target, up and field of view smoothly from the view before.
  const View a = camera(k - 1, time), b = camera(k, time);
  const double u = (time - s.cues[k].time) / s.cues[k].transition, w = u * u * (3 - 2 * u);
  const CameraSpec& ca = k > 0 ? s.cues[k - 1].camera : s.camera;
  const CameraSpec& cb = s.cues[k].camera;
  glm::dvec3 up = glm::mix(a.up, b.up, w);
  if (glm::length(up) < 1e-9) up = b.up;
  return make_view(glm::mix(a.eye, b.eye, w), glm::mix(a.target, b.target, w), glm::normalize(up),
                   (1 - w) * ca.fov_deg + w * cb.fov_deg, w < 0.5 ? ca.frame : cb.frame, aspect);
}

glm::dvec3 light_direction(const CameraSpec& c, double aspect) {
  const glm::dvec3 up = glm::normalize(g(c.up));
  glm::dvec3 h = eye_at_start(c, aspect) - g(c.target);
  h -= glm::dot(h, up) * up;
  h = glm::length(h) > 1e-9 * box_radius(c.frame) ? glm::normalize(h) : -glm::cross(up, horizontal_x(up));
  const glm::dvec3 right = glm::cross(up, h);
  // From above, from the viewer's side and from the right: shadows fall
  // back and left, onto the inside of the far walls of a box.
  return glm::normalize(1.2 * up + 0.7 * h + 0.6 * right);
}

LightView light_view(const CameraSpec& c, const glm::dvec3& light) {
  const glm::dvec3 centre = box_centre(c.frame);
  const double r = box_radius(c.frame);
  const glm::dvec3 up = glm::normalize(g(c.up));
  const glm::dvec3 light_up = std::abs(glm::dot(light, up)) < 0.99 ? up : horizontal_x(up);
  return {glm::lookAt(centre + 2 * r * light, centre, light_up), glm::ortho(-r, r, -r, r, 0.05 * r, 4 * r)};
}

glm::dvec3 project(const View& v, int width, int height, const glm::dvec3& p) {
  const glm::dvec4 clip = v.proj * v.view * glm::dvec4(p, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {0.5 * (ndc.x + 1) * width, 0.5 * (1 - ndc.y) * height, 0.5 * (ndc.z + 1)};
}

}  // namespace tinydem::render
