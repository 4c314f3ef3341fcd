// A scene's [camera] and [render] keys resolved into renderer settings, with
// defaults from the scene (or from frames of another tool) for what the keys
// leave out, and written back as DIR/render.toml so that `tinydem render DIR`
// draws the same pictures (docs/rendering.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "render/settings.hpp"
#include "scenes/files/particle_quantity.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"

namespace tinydem {

// "WxH" of --size, each side in [kImageSideMin, kImageSideMax]; throws InputError.
std::array<int, 2> parse_size(const std::string& flag, const std::string& text);

// What the keys may leave out, fixed for a whole run so that frames compare.
struct PictureDefaults {
  Box frame;                      // what the scene occupies
  // A camera.frame of the keys is cut down to `frame` (what is seen): a scene
  // whose [quick] table shrinks the geometry is framed by its own bounds.
  // Off for render.toml, whose frame is the resolved one.
  bool clip_frame = false;
  Vec3 up{0, 0, 1};               // against gravity
  // What is seen, as spheres (mesh vertices, particles, spawn box corners):
  // how round it is across up gives the frame's camera.frame_cut.
  std::vector<std::pair<Vec3, double>> content;
  double radius_lo = 0, radius_hi = 1;
  double speed_hi = 1;            // colours by speed span [0, speed_hi]; by vx, vy, vz [-speed_hi, speed_hi]
  double spin_hi = 1;             // colours by spin span [0, spin_hi] (speed_hi over the smallest radius); wx.. +-spin_hi
  double species_hi = 1;          // colours by the value species span [0, species_hi] (the largest species, at least 1)
  double force_scale = 1;         // N: a network line at full width; colours by force span [0, 2 force_scale]
  // The names of the scene's materials, in index order: the legend of the
  // colours by material. Empty (frames of another tool): "material k".
  std::vector<std::string> material_names;
  render::OverlayLayout layout;   // what the overlay will show over the run
  std::string title;
};

// From the scene: mesh, particles and spawn boxes (within the domain); the
// speed a particle reaches falling through the frame; ten weights of the
// heaviest particle as the force scale; the run's frames, duration and
// largest particle count for the overlay.
PictureDefaults scene_defaults(const Scene& scene);
// From frames of another tool: the particles of the given frames and the mesh.
PictureDefaults data_defaults(const std::vector<const ParticleTable*>& frames, const Mesh& mesh, std::string title);

// The settings for keys, defaults filling what they leave out; size, when
// nonzero, overrides render.size. `where` names the source in messages.
// Colours by value (render.value) span, unless render.range says otherwise,
// the camera frame along x, y or z; [-speed_hi, speed_hi] for vx, vy, vz,
// [0, speed_hi] for speed; [-spin_hi, spin_hi] for wx, wy, wz, [0, spin_hi]
// for spin; [0, species_hi] for species: fixed for the run. The colour bar's
// label defaults to the quantity and its unit ("spin (rad/s)").
render::RenderSettings picture_settings(const PictureKeys& keys, const PictureDefaults& defaults,
                                        std::array<int, 2> size, const std::string& where);

// The per-particle quantity of render.value; InputError naming `where` for
// a name that is not one (particle_quantity.hpp).
ParticleQuantity value_quantity(const RenderKeys& keys, const std::string& where);

// Writes the settings as the [camera] and [render] keys that read back to
// them; value is the render.value they colour by (when color_by = "value").
void write_picture_keys(const std::string& path, const render::RenderSettings& s, const std::string& value = "z");

}  // namespace tinydem
