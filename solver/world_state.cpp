#include <algorithm>

#include "solver/world.hpp"

namespace tinydem {

WorldState World::state() const {
  WorldState s;
  s.particles = p_;
  s.pairs = pairs_;
  s.mesh_pairs = mesh_pairs_;
  s.x_built = x_built_;
  s.mesh = mesh_;
  s.mesh_built = mesh_built_;
  s.time = time_;
  s.dt = cfg_.dt;
  s.skin = cfg_.skin;
  s.binned_r_max = binned_r_max_;
  s.max_speed = max_speed_;
  s.moved = moved();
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
  p_ = s.particles;
  f_.assign(p_.size(), Vec3{});
  t_.assign(p_.size(), Vec3{});
  pairs_ = s.pairs;
  mesh_pairs_ = s.mesh_pairs;
  x_built_ = s.x_built;
  mesh_ = s.mesh;
  mesh_built_ = s.mesh_built;
  time_ = s.time;
  cfg_.dt = s.dt;
  cfg_.skin = s.skin;
  binned_r_max_ = s.binned_r_max;
  max_speed_ = s.max_speed;
  // The next step measures the displacements: a restored world rebuilds at
  // the same steps as the original, whatever bounds the original kept.
  moved_exact_ = s.moved;
  pairs_moved_exact_ = 2 * s.moved;
  drift_ = 0;
  track_ = true;
  step_count_ = s.step_count;
  rebuilds_ = s.rebuilds;
  last_sort_ = s.last_sort;
  tunnelling_steps_ = s.tunnelling_steps;
  removed_ = s.removed;
  removed_nonfinite_ = s.removed_nonfinite;
  next_id_ = s.next_id;
  need_rebuild_ = s.need_rebuild;
  mesh_dirty_ = s.mesh_dirty;
  escaped_.assign(p_.size(), 0);
  r_small_ = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) r_small_ = i == 0 ? p_.R[i] : std::min(r_small_, p_.R[i]);
  update_face_normals();

  // What the last rebuild derived from x_built and mesh_built.
  const std::size_t n_built = x_built_.size();
  grid_ = CellGrid::make(cfg_.domain, 2 * binned_r_max_ + cfg_.skin, std::max<std::int64_t>(1 << 16, 16 * n_built));
  bins_.build(grid_, x_built_, list_scratch_);
  if (!mesh_built_.empty()) {
    Mesh built = mesh_;
    built.elements = mesh_built_;
    bin_elements(grid_, built, binned_r_max_, cfg_.skin, element_bins_);
  }
  if (pairs_.rows() == p_.size()) build_blocks();
}

}  // namespace tinydem
