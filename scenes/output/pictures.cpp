#include "scenes/output/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tinydem {

ParticleColumns::ParticleColumns(const ParticleTable& rows) {
  bool ids = !rows.empty();
  for (const ParticleRow& p : rows) {
    x.push_back(p.x);
    v.push_back(p.v);
    R.push_back(p.R);
    q.push_back(p.q);
    ids = ids && p.id >= 0 && p.id <= 0xffffffffLL;
    id.push_back(static_cast<std::uint32_t>(p.id));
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
  return f;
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
                                 scene.file)) {}

void RunPictures::start() { write_picture_keys(dir_ + "/render.toml", renderer_.settings()); }

RunPictures::~RunPictures() = default;  // the worker writes what is queued

void RunPictures::resume(const Simulation& sim) {
  mesh_written_ = active_elements(sim.world().mesh());
  any_mesh_written_ = !mesh_written_.empty();
}

void RunPictures::write(int frame, const Simulation& sim) {
  const World& w = sim.world();
  // The mesh a re-render needs, whenever it differs from the last one written.
  std::vector<Element> mesh = active_elements(w.mesh());
  auto same = [](const Element& a, const Element& b) {
    return a.shape == b.shape && a.radius == b.radius && a.v[0] == b.v[0] && a.v[1] == b.v[1] && a.v[2] == b.v[2] &&
           a.v[3] == b.v[3];
  };
  const bool changed = mesh.size() != mesh_written_.size() ||
                       !std::equal(mesh.begin(), mesh.end(), mesh_written_.begin(), same);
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
  f.mesh = &w.mesh();
  f.time = w.time();
  f.frame = frame;
  // The force network, and colours by force: the particle-particle contacts
  // (World::contacts gives ids; the renderer takes rows of the columns above).
  std::vector<render::Contact> contacts;
  const render::RenderSettings& s = renderer_.settings();
  if (s.force_network || s.color_by == render::ColorBy::Force) {
    std::unordered_map<std::uint32_t, std::uint32_t> row_of;
    for (std::size_t i = 0; i < p.size(); ++i) row_of[p.id[i]] = static_cast<std::uint32_t>(i);
    for (const ContactReport& c : w.contacts())
      if (c.id_j >= 0)
        contacts.push_back({row_of.at(c.id_i), row_of.at(static_cast<std::uint32_t>(c.id_j)), std::abs(c.normal_force)});
    f.contacts = contacts;
  }
  worker_.submit(dir_ + "/" + numbered_name("frame", frame, "png"), renderer_.render(f));
}

void RunPictures::finish() { worker_.finish(); }

}  // namespace tinydem
