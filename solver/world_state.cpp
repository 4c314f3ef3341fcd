#include <algorithm>
#include <stdexcept>

#include "solver/spring_pool.hpp"
#include "solver/world.hpp"

namespace tinydem {

WorldState World::state() const {
  WorldState s;
  s.particles = particles_;
  s.pairs = pairs_;
  pairs_from_pool(pairs_, springs_, s.pairs);  // a state holds the springs by pair
  s.mesh_pairs = mesh_pairs_;
  s.x_built = x_built_;
  s.mesh = mesh_;
  s.mesh_built = mesh_built_;
  s.time = time_;
  s.dt = config_.dt;
  s.skin = config_.skin;
  s.binned_r_max = binned_r_max_;
  s.max_speed = max_speed_;
  s.moved = moved_;
  s.step_count = step_count_;
  s.rebuilds = rebuilds_;
  s.last_sort = last_sort_;
  s.tunnelling_steps = tunnelling_steps_;
  s.removed = removed_;
  s.removed_nonfinite = removed_nonfinite_;
  s.next_id = next_id_;
  s.need_rebuild = need_rebuild_;
  s.mesh_dirty = mesh_dirty_;
  return s;
}

void World::restore(const WorldState& s) {
  particles_ = s.particles;
  if (particles_.material.size() != particles_.size()) particles_.material.assign(particles_.size(), 0);  // a state without them: all of material 0
  for (std::uint8_t m : particles_.material)
    if (m >= material_count()) throw std::invalid_argument("World::restore: a particle of a material the World does not have");
  pairs_ = s.pairs;
  pool_from_pairs(pairs_, springs_, config_.effects);
  mesh_pairs_ = s.mesh_pairs;
  x_built_ = s.x_built;
  mesh_ = s.mesh;
  mesh_built_ = s.mesh_built;
  time_ = s.time;
  config_.dt = s.dt;
  config_.skin = s.skin;
  binned_r_max_ = s.binned_r_max;
  max_speed_ = s.max_speed;
  moved_ = s.moved;
  step_count_ = s.step_count;
  rebuilds_ = s.rebuilds;
  last_sort_ = s.last_sort;
  tunnelling_steps_ = s.tunnelling_steps;
  removed_ = s.removed;
  removed_nonfinite_ = s.removed_nonfinite;
  next_id_ = s.next_id;
  need_rebuild_ = s.need_rebuild;
  mesh_dirty_ = s.mesh_dirty;
  escaped_.assign(particles_.size(), 0);
  smallest_radius_ = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) smallest_radius_ = i == 0 ? particles_.R[i] : std::min(smallest_radius_, particles_.R[i]);
  update_face_normals();

  restore_machinery(s.moved);
}

}  // namespace tinydem
