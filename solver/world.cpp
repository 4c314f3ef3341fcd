// World construction, particles in and out, the events, the mesh's motion,
// the removal of particles that left the domain.
#include "solver/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "solver/effects.hpp"
#include "solver/mesh_contact.hpp"

namespace tinydem {

World::World(const WorldConfig& config, Mesh mesh) : config_(config), mesh_(std::move(mesh)) {
  config_.effects = canonical_effects(config_.effects);
  if (mesh_.groups.empty() && !mesh_.elements.empty()) mesh_.groups.push_back({});
  make_laws();
  if (mesh_.elements.empty()) config_.effects &= ~kMesh;  // a scene without meshes pays nothing for mesh code
  if (config_.material.viscosity == 0) config_.effects &= ~kDrag;
  drag_coeff_ = 6.0 * M_PI * config_.material.viscosity;
  config_.periodic &= kPeriodicX | kPeriodicY | kPeriodicZ;
  escape_box_ = open_along(config_.domain, config_.periodic);
  images_ = PairImages(config_.domain, config_.periodic);
  update_face_normals();
}

// The tables of laws (docs/physics.md section 4.4), whether the force
// loops must look laws up in them, and whether cohesion is felt anywhere.
void World::make_laws() {
  if (config_.materials.size() > kMaxMaterials)
    throw std::invalid_argument("WorldConfig::materials: at most " + std::to_string(kMaxMaterials));
  if (config_.materials.empty()) config_.materials.push_back(config_.material);
  config_.material = config_.materials[0];
  const std::vector<Material>& mat = config_.materials;
  const std::size_t M = mat.size(), W = M + 1;
  std::vector<const PairOverride*> over(M * M, nullptr);
  for (const PairOverride& o : config_.overrides) {
    if (o.a >= M || o.b >= M) throw std::invalid_argument("WorldConfig::overrides: a material index out of range");
    over[o.a * M + o.b] = over[o.b * M + o.a] = &o;
  }
  unsigned slots_used = 0;  // bit s: some group is of wall slot s
  for (const MeshGroup& g : mesh_.groups) {
    if (g.material >= W) throw std::invalid_argument("MeshGroup::material: no such material");
    slots_used |= 1u << g.material;
  }
  pair_laws_.assign(M * M, ContactLaw{});
  wall_laws_.assign(M * W, ContactLaw{});
  for (std::size_t a = 0; a < M; ++a) {
    wall_laws_[a * W] = make_contact_law(mat[a], config_.wall);
    for (std::size_t b = 0; b < M; ++b) {
      const PairOverride* o = over[a * M + b];
      // One material against itself, without an override: 4.3's law, bit for bit.
      const ContactLaw law = o || a != b ? make_pair_law(mat[a], mat[b], o) : make_contact_law(mat[a], mat[a]);
      pair_laws_[a * M + b] = law;
      wall_laws_[a * W + 1 + b] = law;
    }
  }
  // Cohesion without a surface energy would cost and do nothing; without
  // the effect a surface energy is not felt, nor counted in the energies.
  bool adhesion = false;
  for (const ContactLaw& l : pair_laws_) adhesion |= l.adhesion != 0;
  for (const ContactLaw& l : wall_laws_) adhesion |= l.adhesion != 0;
  if (!adhesion) config_.effects &= ~kCohesion;
  if (!(config_.effects & kCohesion)) {
    for (ContactLaw& l : pair_laws_) l.adhesion = 0;
    for (ContactLaw& l : wall_laws_) l.adhesion = 0;
  }
  // One particle material and one wall slot: the force loops take the one
  // law of each, and never look anything up.
  const unsigned slot = slots_used ? unsigned(__builtin_ctz(slots_used)) : 0;
  several_laws_ = M > 1 || (slots_used & (slots_used - 1)) != 0;
  particle_law_ = pair_laws_[0];
  wall_law_ = wall_laws_[slot];
}

const ContactLaw& World::pair_law(unsigned a, unsigned b) const {
  if (a >= material_count() || b >= material_count()) throw std::out_of_range("World::pair_law: no such material");
  return pair_laws_[a * material_count() + b];
}

const ContactLaw& World::wall_law(unsigned a, unsigned slot) const {
  if (a >= material_count() || slot > material_count()) throw std::out_of_range("World::wall_law: no such material");
  return wall_laws_[a * (material_count() + 1) + slot];
}

const ContactLaw& World::law_between(std::size_t i, std::size_t j) const {
  return pair_laws_[particles_.material[i] * material_count() + particles_.material[j]];
}

const ContactLaw& World::wall_law_of(std::size_t i, std::uint32_t element) const {
  const unsigned slot = mesh_.groups[mesh_.elements[element].group].material;
  return wall_laws_[particles_.material[i] * (material_count() + 1) + slot];
}

void World::wrap_positions() {
  if (!config_.periodic) return;
  for (Vec3& x : particles_.x) x = wrap_into(config_.domain, config_.periodic, x);
}

void World::update_face_normals() {
  face_n_.resize(mesh_.elements.size());
  for (std::size_t k = 0; k < mesh_.elements.size(); ++k) {
    const Element& e = mesh_.elements[k];
    const Vec3 c = cross(e.v[1] - e.v[0], e.v[2] - e.v[0]);
    const double l = norm(c);
    const bool face = e.shape == Shape::Triangle || e.shape == Shape::Rectangle;
    face_n_[k] = face && l > 0 ? (1.0 / l) * c : Vec3{};
  }
}

std::uint32_t World::add_particle(const Vec3& x, double R, const Vec3& v, const Vec3& w, const Quat& q,
                                  double density, unsigned material) {
  if (material >= config_.materials.size()) throw std::out_of_range("World::add_particle: no such material");
  particles_.push_back(x, R, density > 0 ? density : config_.materials[material].density, v, w, q, next_id_,
                       std::uint8_t(material));
  escaped_.push_back(0);
  smallest_radius_ = particles_.size() == 1 ? R : std::min(smallest_radius_, R);
  need_rebuild_ = true;
  return next_id_++;
}

void World::set_group_motion(int group, const Vec3& velocity, const Vec3& angular_velocity) {
  MeshGroup& g = mesh_.groups.at(group);
  g.velocity = velocity;
  g.angular_velocity = angular_velocity;
  request_measured_displacements();  // move_mesh reads moved_, which must then be measured
}

bool World::mesh_moves() const {
  for (const MeshGroup& g : mesh_.groups)
    if (norm2(g.velocity) > 0 || norm2(g.angular_velocity) > 0) return true;
  return false;
}

void World::set_group_centre(int group, const Vec3& centre) { mesh_.groups.at(group).centre = centre; }

void World::set_group_active(int group, bool active) {
  mesh_.groups.at(group).active = active;
  mesh_dirty_ = need_rebuild_ = true;
}

void World::move_mesh() {
  const double dt = config_.dt;
  if (!mesh_moves()) return;
  std::vector<Quat> turn(mesh_.groups.size());
  std::vector<Vec3> old_centre(mesh_.groups.size());
  for (std::size_t k = 0; k < mesh_.groups.size(); ++k) {
    MeshGroup& g = mesh_.groups[k];
    turn[k] = rotation(dt * g.angular_velocity);
    old_centre[k] = g.centre;
    g.centre += dt * g.velocity;
  }
  for (Element& e : mesh_.elements) {
    const MeshGroup& g = mesh_.groups[e.group];
    if (norm2(g.velocity) == 0 && norm2(g.angular_velocity) == 0) continue;
    for (int k = 0; k < vertex_count(e.shape); ++k)
      e.v[k] = g.centre + rotate(turn[e.group], e.v[k] - old_centre[e.group]);
  }
  update_face_normals();
  // A rigid motion moves every point of a convex element no more than its
  // farthest-moved vertex: checking vertices bounds the whole mesh.
  if (mesh_built_.size() != mesh_.elements.size()) return;  // no mesh lists to keep valid
  double moved2 = 0;
  for (std::size_t e = 0; e < mesh_.elements.size(); ++e)
    for (int k = 0; k < vertex_count(mesh_.elements[e].shape); ++k)
      moved2 = std::max(moved2, norm2(mesh_.elements[e].v[k] - mesh_built_[e].v[k]));
  if (std::sqrt(moved2) + moved_ > config_.skin) need_rebuild_ = true;
  mesh_dirty_ = true;
}

void World::remove_escaped() {
  std::vector<std::uint32_t> keep;
  keep.reserve(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!escaped_[i]) {
      keep.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    ++removed_;
    if (!is_finite(particles_.x[i]) || !is_finite(particles_.v[i]) || !is_finite(particles_.w[i])) ++removed_nonfinite_;
  }
  particles_.permute(keep);
  pending_order_ = std::move(keep);
  rebuild(false);
}

int block_size_for(std::size_t particles) {
  int B = 512;
  while (B < 2048 && std::size_t(2 * B) * 64 <= particles) B *= 2;
  return B;
}

}  // namespace tinydem
