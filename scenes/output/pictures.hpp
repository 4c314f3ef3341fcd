// Pictures of runs, between scenes/ and render/: a scene's [camera] and
// [render] keys resolved into renderer settings, solver state and CSV frames
// as renderer input, and the files a run leaves so that `tinydem render DIR`
// can draw its frames again (docs/rendering.md):
//   DIR/render.toml       the [camera] and [render] keys, resolved
//   DIR/mesh%06d.csv      the mesh from that frame on (written when it changes)
//   DIR/frame%06d.png     the pictures
#pragma once
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/frame_input.hpp"
#include "render/png_worker.hpp"
#include "render/renderer.hpp"
#include "render/settings.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/run/simulation.hpp"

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

// DIR/mesh%06d.csv: one element per row, shape,radius,x0,y0,z0,...,x3,y3,z3
// (unused vertices 0). Only active groups' elements are written.
void write_mesh_csv(const std::string& path, const Mesh& mesh);
Mesh read_mesh_csv(const std::string& path);  // throws InputError naming file and line

// The files "<stem><number>.<ext>" in dir, by number.
std::vector<std::pair<int, std::string>> numbered_files(const std::string& dir, const std::string& stem,
                                                        const std::string& ext);
std::string numbered_name(const std::string& stem, int number, const std::string& ext);  // stem%06d.ext

// A table as the columns the renderer reads.
struct ParticleColumns {
  std::vector<Vec3> x, v;
  std::vector<double> R;
  std::vector<Quat> q;
  explicit ParticleColumns(const ParticleTable& rows);
  render::FrameInput input() const;  // ids are the row numbers
};

// The pictures of a run: rendered after each CSV frame, encoded and written
// on the PNG worker thread while the simulation goes on.
class RunPictures {
 public:
  // Writes dir/render.toml; size (nonzero) overrides render.size.
  RunPictures(const std::string& dir, const Scene& scene, std::array<int, 2> size);
  ~RunPictures();
  void write(int frame, const Simulation& sim);
  void finish();  // waits for the last pictures; rethrows a write error
  // After a restart: the mesh of the restored frame counts as written, as it
  // was in the run that is being continued.
  void resume(const Simulation& sim);

 private:
  std::string dir_;
  render::Renderer renderer_;
  render::PngWorker worker_;
  std::vector<Element> mesh_written_;
  bool any_mesh_written_ = false;
};

}  // namespace tinydem
