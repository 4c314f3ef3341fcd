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

// Id: a categorical colour per particle; Species: one per FrameInput::species;
// Material: one per FrameInput::material, with a legend naming them;
// Radius, Speed, Force (the sum of |F_n| over a particle's contacts) and
// Value (FrameInput::value): viridis over [range_lo, range_hi], with a colour bar.
enum class ColorBy { Id, Radius, Speed, Uniform, Force, Species, Value, Material };
enum class Pattern { Checker, BeachBall, Plain };

struct CameraSpec {
  bool automatic = true;     // place the eye so that `frame` fills the view; `position` unused
  Vec3 position;             // the eye at time 0 (when not automatic)
  Vec3 target;               // the point looked at
  Vec3 up{0, 0, 1};          // unit vector; the orbit turns about it
  double fov_deg = 35;       // vertical field of view
  double orbit_deg_per_s = 0;  // turn of the eye about up through target, per simulated second
  Box frame{{-1, -1, -1}, {1, 1, 1}};  // what automatic framing fits and the shadow map covers
  // The frame's cross-section across up (when up is along an axis) is the
  // octagon |u| / hu + |v| / hv <= frame_cut of the box's half sides hu, hv:
  // 2 is the whole rectangle, sqrt(2) the octagon round a disc or a cylinder,
  // so that automatic framing fits round content, not the box's corners.
  double frame_cut = 2;
};

// A change of camera at a simulated time (a scene's camera event): from then
// on the view is `camera`'s, its orbit counted from `time`, blended from the
// view before over `transition` seconds.
struct CameraCue {
  double time = 0, transition = 0;
  CameraSpec camera;
};

// What the overlay will have to show over a whole run, so that its panel
// keeps one size and its numbers one place from frame to frame. Zero: not
// known (the panel then fits each frame's text).
struct OverlayLayout {
  double frame_interval = 0;  // s between frames: the time is printed with the decimals it needs
  double max_time = 0;        // s, the latest time shown
  int max_frame = 0;          // the largest frame number
  long long max_count = 0;    // the most particles at once
};

struct RenderSettings {
  int width = 1280, height = 720;
  bool antialias = true;     // 4 samples per pixel: multisampled mesh, supersampled sphere edges
  CameraSpec camera;          // the camera until the first cue; its light and shadow frame hold throughout
  std::vector<CameraCue> cues;  // in time order
  ColorBy color_by = ColorBy::Id;
  double range_lo = 0, range_hi = 1;  // of the mapped radius (m), speed (m/s), force (N) or value
  std::string value_name = "value";   // the colour bar's label when colouring by value
  // The names of the materials (index = FrameInput::material), for the
  // legend when colouring by material; empty: the legend lists "material k"
  // for each material of the frame.
  std::vector<std::string> material_names;
  Pattern pattern = Pattern::Checker;
  bool overlay = true;       // text (title, time, frame, count) and the colour bar or the material legend
  std::string title;         // first overlay line, usually the scene name
  OverlayLayout layout;      // fixes the overlay's panel for a run
  Vec3 background{0.27, 0.31, 0.37};  // RGB in [0, 1]: a slate blue the light mesh and the beads stand out on
  bool force_network = false;  // contacts (FrameInput::contacts) as lines between centres, width by |F_n|
  double force_scale = 1;      // N: a contact of this |F_n| or more is drawn at full width
  double mesh_opacity = 0.3;  // of faces between the eye and the frame centre (1: all opaque)
  bool mesh_glass = false;    // every face at mesh_opacity, as for a glass vessel seen from outside
  bool shadows = true;
};

const char* color_by_name(ColorBy c);  // "id", "radius", "speed", "none", "force", "species", "value", "material"
const char* pattern_name(Pattern p);   // "checker", "beachball", "plain"

}  // namespace tinydem::render
