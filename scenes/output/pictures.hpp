// Pictures of runs: solver state and CSV frames as renderer input, and the
// files a run leaves so that `tinydem render DIR` can draw its frames again
// (docs/rendering.md):
//   DIR/render.toml       the [camera] and [render] keys, resolved
//   DIR/mesh%06d.csv      the mesh from that frame on (written when it changes)
//   DIR/contacts%06d.csv  the contacts, when the pictures draw them (force network, colours by force)
//   DIR/frame%06d.png     the pictures
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/frame_input.hpp"
#include "render/png_worker.hpp"
#include "render/renderer.hpp"
#include "render/settings.hpp"
#include "scenes/files/numbered_files.hpp"
#include "scenes/files/particle_quantity.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/output/mesh_csv.hpp"
#include "scenes/output/picture_settings.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/run/simulation.hpp"

namespace tinydem {

// A table as the columns the renderer reads.
struct ParticleColumns {
  std::vector<Vec3> x, v;
  std::vector<double> R;
  std::vector<Quat> q;
  std::vector<std::uint32_t> id;  // the frame's id column; empty without one (then the row numbers)
  std::vector<std::uint32_t> species;
  std::vector<std::uint8_t> material;  // the material column (0..kMaxMaterials-1, as CSV frames read it)
  std::vector<double> value;      // the quantity asked for, of each row; empty without one
  explicit ParticleColumns(const ParticleTable& rows, std::optional<ParticleQuantity> value = std::nullopt);
  render::FrameInput input() const;
};

// What the pictures of these settings colour by, of each particle: the
// quantity of render.value when they colour by value, else none.
std::optional<ParticleQuantity> colored_quantity(const render::RenderSettings& s, ParticleQuantity value);

// Whether pictures of these settings draw contacts: the force network, or colours by force.
bool draws_contacts(const render::RenderSettings& s);

// The particle-particle contacts of a frame as the renderer takes them: the
// rows of their ids in the frame's id column `ids` (empty: the row numbers
// are the ids) and |F_n|, in the order given; contacts with the mesh are
// left out. An id that is not in the frame throws InputError naming `where`.
std::vector<render::Contact> picture_contacts(const std::vector<ContactReport>& contacts,
                                              const std::vector<std::uint32_t>& ids, std::size_t rows,
                                              const std::string& where);

// The pictures of a run: rendered after each CSV frame, encoded and written
// on the PNG worker thread while the simulation goes on.
class RunPictures {
 public:
  // The settings of the scene's [camera] and [render] keys (InputError when
  // they are bad); size (nonzero) overrides render.size. Writes nothing.
  RunPictures(const std::string& dir, const Scene& scene, std::array<int, 2> size);
  ~RunPictures();
  void start();  // writes dir/render.toml, before the first picture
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
  ParticleQuantity value_;  // render.value
};

}  // namespace tinydem
