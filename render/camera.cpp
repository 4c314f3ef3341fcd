#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace tinydem::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
// The automatic camera looks from the -y side, turned 30 degrees towards +x,
// 25 degrees above the horizon (for up = +z).
constexpr double kAzimuth = 30 * kPi / 180, kElevation = 25 * kPi / 180;
// The frame fills this share of the view's height or width.
constexpr double kFill = 0.94;

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

// A unit vector perpendicular to up: world x projected, or world y.
glm::dvec3 horizontal_x(const glm::dvec3& up) {
  glm::dvec3 e = glm::dvec3(1, 0, 0) - up.x * up;
  if (glm::length(e) < 1e-6) e = glm::dvec3(0, 1, 0) - up.y * up;
  return glm::normalize(e);
}

// The corners of the frame: of the box, or of the octagonal prism that
// frame_cut leaves of it when up is along an axis.
std::vector<glm::dvec3> frame_corners(const CameraSpec& c) {
  const glm::dvec3 lo = g(c.frame.lo), hi = g(c.frame.hi), centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  const glm::dvec3 up = glm::normalize(g(c.up));
  int axis = -1;
  for (int k = 0; k < 3; ++k)
    if (std::abs(up[k]) > 0.999) axis = k;
  std::vector<glm::dvec3> out;
  if (axis < 0 || !(c.frame_cut < 2)) {
    for (int k = 0; k < 8; ++k) out.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    return out;
  }
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const double e = std::clamp(c.frame_cut, 1.0, 2.0) - 1;  // the octagon's vertices: (1, e) and (e, 1)
  for (int level = 0; level < 2; ++level)
    for (int k = 0; k < 8; ++k) {
      const double a = k & 4 ? e : 1, b = k & 4 ? 1 : e;
      glm::dvec3 p = centre;
      p[axis] = level ? hi[axis] : lo[axis];
      p[i] += (k & 1 ? a : -a) * half[i];
      p[j] += (k & 2 ? b : -b) * half[j];
      out.push_back(p);
    }
  return out;
}

// Where the camera stands and the point it looks at, at time 0.
struct Placement {
  glm::dvec3 eye, look;
};

// The automatic camera: it looks along the default direction, from where the
// projection of the frame box's corners is as large as the view allows,
// centred (the point looked at moves off the target, across the line of
// sight, by as much as perspective and elevation make the box lopsided).
// In the view's coordinates about the target (u right, t up, s forward), the
// eye at (eu, et, -d) sees a corner when |u - eu| <= tan_x (s + d), and the
// same for t: the four planes of the view each give a bound on d, and the
// smallest d that keeps all corners inside puts the eye midway between them.
Placement automatic_placement(const CameraSpec& c, double aspect) {
  const glm::dvec3 up = glm::normalize(g(c.up)), target = g(c.target);
  const glm::dvec3 e1 = horizontal_x(up), e2 = glm::cross(up, e1);
  const glm::dvec3 back =  // from the target towards the eye
      std::cos(kElevation) * (std::sin(kAzimuth) * e1 - std::cos(kAzimuth) * e2) + std::sin(kElevation) * up;
  const glm::dvec3 forward = -back;
  const glm::dvec3 right = glm::normalize(glm::cross(forward, up)), top = glm::cross(right, forward);
  const double tan_y = kFill * std::tan(0.5 * c.fov_deg * kPi / 180), tan_x = aspect * tan_y;
  double right_x = -1e300, left_x = -1e300, top_y = -1e300, bottom_y = -1e300;
  for (const glm::dvec3& corner : frame_corners(c)) {
    const glm::dvec3 r = corner - target;
    const double u = glm::dot(r, right), t = glm::dot(r, top), s = glm::dot(r, forward);
    right_x = std::max(right_x, u - tan_x * s);
    left_x = std::max(left_x, -u - tan_x * s);
    top_y = std::max(top_y, t - tan_y * s);
    bottom_y = std::max(bottom_y, -t - tan_y * s);
  }
  const double d = std::max({(right_x + left_x) / (2 * tan_x), (top_y + bottom_y) / (2 * tan_y), 1e-9});
  const glm::dvec3 shift = 0.5 * (right_x - left_x) * right + 0.5 * (top_y - bottom_y) * top;
  return {target + shift - d * forward, target + shift};
}

Placement placement_at_start(const CameraSpec& c, double aspect) {
  return c.automatic ? automatic_placement(c, aspect) : Placement{g(c.position), g(c.target)};
}

glm::dvec3 eye_at_start(const CameraSpec& c, double aspect) { return placement_at_start(c, aspect).eye; }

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
  const Placement p = placement_at_start(c, aspect);  // eye and the point looked at turn together
  const glm::dvec3 eye = target + glm::dvec3(turn * glm::dvec4(p.eye - target, 0.0));
  const glm::dvec3 look = target + glm::dvec3(turn * glm::dvec4(p.look - target, 0.0));
  return make_view(eye, look, up, c.fov_deg, c.frame, aspect);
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
