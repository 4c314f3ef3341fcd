// The camera at a given time: automatic framing, orbit, projection, and the
// light (fixed in the world, chosen from the camera's starting side).
#pragma once
#include <glm/glm.hpp>

#include "render/settings.hpp"

namespace tinydem::render {

struct View {
  glm::dvec3 eye, target, up;  // world, up of unit length
  glm::dmat4 view;             // world -> eye space
  glm::dmat4 proj;             // eye space -> clip space (perspective)
};

// The camera at simulated time t for a picture of the given aspect (w / h).
View camera_view(const CameraSpec& camera, double aspect, double time);

// The camera at time t when the camera changes at cues (settings.cues):
// the last cue at or before t, blended in over its transition.
View camera_view(const RenderSettings& s, double time);

// Unit vector towards the light, in the world; the same at every time.
glm::dvec3 light_direction(const CameraSpec& camera, double aspect);

// The shadow map's camera: an orthographic view along the light that covers
// the bounding sphere of camera.frame.
struct LightView {
  glm::dmat4 view, proj;
};
LightView light_view(const CameraSpec& camera, const glm::dvec3& light);

// Pixel position (x right, y down, pixel centres at .5) and window depth of
// the world point p in a width x height picture seen through v.
glm::dvec3 project(const View& v, int width, int height, const glm::dvec3& p);

// Centre and radius of the bounding sphere of a box.
glm::dvec3 box_centre(const Box& b);
double box_radius(const Box& b);

}  // namespace tinydem::render
