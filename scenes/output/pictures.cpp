#include "scenes/output/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "scenes/files/input_error.hpp"
#include "scenes/output/contacts_file.hpp"

namespace tinydem {

ParticleColumns::ParticleColumns(const ParticleTable& rows, std::optional<ParticleQuantity> quantity) {
  bool ids = !rows.empty();
  for (const ParticleRow& p : rows) {
    x.push_back(p.x);
    v.push_back(p.v);
    R.push_back(p.R);
    q.push_back(p.q);
    ids = ids && p.id >= 0 && p.id <= 0xffffffffLL;
    id.push_back(static_cast<std::uint32_t>(p.id));
    species.push_back(p.species);
    material.push_back(static_cast<std::uint8_t>(std::min<std::uint32_t>(p.material, 255)));
    // From the columns alone, as the run computes it from the same numbers.
    if (quantity) value.push_back(particle_quantity(*quantity, p.x, p.v, p.w, p.species));
  }
  if (!ids) id.clear();  // frames of another tool: the row numbers
}

render::FrameInput ParticleColumns::input() const {
  render::FrameInput f;
  f.x = x;
  f.R = R;
  f.q = q;
  f.v = v;
  f.id = id;
  f.species = species;
  f.material = material;
  f.value = value;
  return f;
}

std::optional<ParticleQuantity> colored_quantity(const render::RenderSettings& s, ParticleQuantity value) {
  if (s.color_by == render::ColorBy::Value) return value;
  return std::nullopt;
}

bool draws_contacts(const render::RenderSettings& s) {
  return s.force_network || s.color_by == render::ColorBy::Force;
}

std::vector<render::Contact> picture_contacts(const std::vector<ContactReport>& contacts,
                                              const std::vector<std::uint32_t>& ids, std::size_t rows,
                                              const std::string& where) {
  std::unordered_map<std::uint32_t, std::uint32_t> row_of;
  for (std::size_t i = 0; i < ids.size(); ++i) row_of[ids[i]] = static_cast<std::uint32_t>(i);
  auto row = [&](std::int64_t id) {
    if (ids.empty() && id >= 0 && static_cast<std::uint64_t>(id) < rows) return static_cast<std::uint32_t>(id);
    const auto it = ids.empty() || id < 0 ? row_of.end() : row_of.find(static_cast<std::uint32_t>(id));
    if (it == row_of.end())
      throw InputError(where + ": a contact of particle " + std::to_string(id) + ", which is not in the frame");
    return it->second;
  };
  std::vector<render::Contact> out;
  for (const ContactReport& c : contacts)
    if (c.id_j >= 0) out.push_back({row(c.id_i), row(c.id_j), std::abs(c.normal_force)});
  return out;
}

namespace {
std::vector<EventSpec> camera_events(const Scene& scene) {
  std::vector<EventSpec> out;
  for (const EventSpec& e : scene.events)
    if (e.action == EventAction::Camera) out.push_back(e);
  return out;
}
}  // namespace

RunPictures::RunPictures(const std::string& dir, const Scene& scene, std::array<int, 2> size)
    : dir_(dir),
      renderer_(picture_settings({scene.camera, scene.render, camera_events(scene)}, scene_defaults(scene), size,
                                 scene.file)),
      value_(value_quantity(scene.render, scene.file)) {}

void RunPictures::start() {
  write_picture_keys(dir_ + "/render.toml", renderer_.settings(), particle_quantity_name(value_));
}

RunPictures::~RunPictures() = default;  // the worker writes what is queued

void RunPictures::resume(const Simulation& sim) {
  mesh_written_ = active_elements(sim.world().mesh());
  any_mesh_written_ = !mesh_written_.empty();
}

void RunPictures::write(int frame, const Simulation& sim) {
  const World& w = sim.world();
  // The mesh a re-render needs, whenever it differs from the last one written.
  std::vector<Element> mesh = active_elements(w.mesh());
  const bool changed = !same_elements(mesh, mesh_written_);
  if ((!any_mesh_written_ && !mesh.empty()) || (any_mesh_written_ && changed)) {
    write_mesh_csv(dir_ + "/" + numbered_name("mesh", frame, "csv"), w.mesh());
    mesh_written_ = std::move(mesh);
    any_mesh_written_ = true;
  }

  const Particles& p = w.particles();
  render::FrameInput f;
  f.x = p.x;
  f.R = p.R;
  f.q = p.q;
  f.v = p.v;
  f.id = p.id;
  // Species by id, and the value of render.value from the columns a CSV
  // frame holds (ParticleColumns computes it alike for a redraw).
  std::vector<std::uint32_t> species(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) species[i] = sim.species(p.id[i]);
  f.species = species;
  // Each particle's material, as the World keeps it (ParticleColumns reads
  // the same from the CSV frame's material column for a redraw).
  if (p.material.size() == p.size()) f.material = p.material;
  std::vector<double> values;
  if (const auto q = colored_quantity(renderer_.settings(), value_)) {
    values.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) values[i] = particle_quantity(*q, p.x[i], p.v[i], p.w[i], species[i]);
    f.value = values;
  }
  f.mesh = &w.mesh();
  f.time = w.time();
  f.frame = frame;
  // The force network, and colours by force: the particle-particle contacts
  // (World::contacts gives ids; the renderer takes rows of the columns above),
  // and contacts%06d.csv for a redraw, unless [output] contacts writes it.
  std::vector<render::Contact> contacts;
  if (draws_contacts(renderer_.settings())) {
    const std::vector<ContactReport> reports = w.contacts();
    if (!sim.scene().output_contacts) write_contacts_csv(dir_ + "/" + numbered_name("contacts", frame, "csv"), reports);
    contacts = picture_contacts(reports, p.id, p.size(), "the run's contacts");
    f.contacts = contacts;
  }
  worker_.submit(dir_ + "/" + numbered_name("frame", frame, "png"), renderer_.render(f));
}

void RunPictures::finish() { worker_.finish(); }

}  // namespace tinydem
