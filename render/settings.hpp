// What a picture shows and how: size, camera, colours, patterns, overlay.
// Plain data filled by the caller (scenes/ fills it from a scene's [camera]
// and [render] tables); fixed for a whole run, so frames are comparable.
#pragma once
#include <string>
#include <vector>

#include "solver/vec3.hpp"

namespace tinydem::render {

// The sides a picture may have, in pixels.
constexpr int kMinSide = 16, kMaxSide = 8192;

enum class ColorBy { Id, Radius, Speed, Uniform };
enum class Pattern { Checker, BeachBall, Plain };

struct CameraSpec {
  bool automatic = true;     // place the eye so that `frame` fills the view; `position` unused
  Vec3 position;             // the eye at time 0 (when not automatic)
  Vec3 target;               // the point looked at
  Vec3 up{0, 0, 1};          // unit vector; the orbit turns about it
  double fov_deg = 35;       // vertical field of view
  double orbit_deg_per_s = 0;  // turn of the eye about up through target, per simulated second
  Box frame{{-1, -1, -1}, {1, 1, 1}};  // what automatic framing fits and the shadow map covers
};

// A change of camera at a simulated time (a scene's camera event): from then
// on the view is `camera`'s, its orbit counted from `time`, blended from the
// view before over `transition` seconds.
struct CameraCue {
  double time = 0, transition = 0;
  CameraSpec camera;
};

struct RenderSettings {
  int width = 1280, height = 720;
  bool antialias = true;     // 4 samples per pixel: multisampled mesh, supersampled sphere edges
  CameraSpec camera;          // the camera until the first cue; its light and shadow frame hold throughout
  std::vector<CameraCue> cues;  // in time order
  ColorBy color_by = ColorBy::Id;
  double range_lo = 0, range_hi = 1;  // of the mapped radius (m) or speed (m/s)
  Pattern pattern = Pattern::Checker;
  bool overlay = true;       // text (title, time, frame, count) and the colour bar
  std::string title;         // first overlay line, usually the scene name
  double mesh_opacity = 0.3;  // of faces between the eye and the frame centre (1: all opaque)
  bool mesh_glass = false;    // every face at mesh_opacity, as for a glass vessel seen from outside
  bool shadows = true;
};

const char* color_by_name(ColorBy c);  // "id", "radius", "speed", "none"
const char* pattern_name(Pattern p);   // "checker", "beachball", "plain"

}  // namespace tinydem::render
