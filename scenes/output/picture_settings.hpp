// A scene's [camera] and [render] keys resolved into renderer settings, with
// defaults from the scene (or from frames of another tool) for what the keys
// leave out, and written back as DIR/render.toml so that `tinydem render DIR`
// draws the same pictures (docs/rendering.md).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "render/settings.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"

namespace tinydem {

// "WxH" of --size, each side in [kImageSideMin, kImageSideMax]; throws InputError.
std::array<int, 2> parse_size(const std::string& flag, const std::string& text);

// What the keys may leave out, fixed for a whole run so that frames compare.
struct PictureDefaults {
  Box frame;                      // what the scene occupies
  Vec3 up{0, 0, 1};               // against gravity
  double radius_lo = 0, radius_hi = 1;
  double speed_hi = 1;            // colours by speed span [0, speed_hi]
  std::string title;
};

// From the scene: mesh, particles and spawn boxes (within the domain); the
// speed a particle reaches falling through the frame.
PictureDefaults scene_defaults(const Scene& scene);
// From frames of another tool: the particles of the given frames and the mesh.
PictureDefaults data_defaults(const std::vector<const ParticleTable*>& frames, const Mesh& mesh, std::string title);

// The settings for keys, defaults filling what they leave out; size, when
// nonzero, overrides render.size. `where` names the source in messages.
render::RenderSettings picture_settings(const PictureKeys& keys, const PictureDefaults& defaults,
                                        std::array<int, 2> size, const std::string& where);

// Writes the settings as the [camera] and [render] keys that read back to them.
void write_picture_keys(const std::string& path, const render::RenderSettings& s);

}  // namespace tinydem
