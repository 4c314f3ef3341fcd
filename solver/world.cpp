// World construction, particles in and out, neighbour-list rebuilds.
#include "solver/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "solver/effects.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/timestep.hpp"

namespace tinydem {

World::World(const WorldConfig& config, Mesh mesh) : cfg_(config), mesh_(std::move(mesh)) {
  cfg_.effects = canonical_effects(cfg_.effects);
  if (mesh_.elements.empty()) cfg_.effects &= ~kMesh;  // a scene without meshes pays nothing for mesh code
  if (cfg_.material.viscosity == 0) cfg_.effects &= ~kDrag;
  if (mesh_.groups.empty() && !mesh_.elements.empty()) mesh_.groups.push_back({});
  law_pp_ = make_contact_law(cfg_.material, cfg_.material);
  law_pw_ = make_contact_law(cfg_.material, cfg_.wall);
  drag_coeff_ = 6.0 * M_PI * cfg_.material.viscosity;
  update_face_normals();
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
                                  double density) {
  p_.push_back(x, R, density > 0 ? density : cfg_.material.density, v, w, q, next_id_);
  escaped_.push_back(0);
  r_small_ = p_.size() == 1 ? R : std::min(r_small_, R);
  need_rebuild_ = true;
  return next_id_++;
}

bool World::is_free(const Vec3& x, double R) const {
  const std::size_t binned = bins_.items.size();
  auto overlaps = [&](std::size_t j) {
    const double reach = R + p_.R[j];
    return norm2(p_.x[j] - x) < reach * reach;
  };
  std::size_t first_unbinned = 0;
  if (rebuilds_ > 0 && binned <= p_.size()) {
    // Binned particles have moved at most moved() (the integrator's
    // max |x - x_built|) since they were binned.
    const double reach = R + binned_r_max_ + moved();
    int lo[3], hi[3];
    grid_.coords(x - Vec3{reach, reach, reach}, lo[0], lo[1], lo[2]);
    grid_.coords(x + Vec3{reach, reach, reach}, hi[0], hi[1], hi[2]);
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          const std::int64_t c = grid_.index(cx, cy, cz);
          for (std::uint32_t k = bins_.start[c]; k < bins_.start[c + 1]; ++k)
            if (overlaps(bins_.items[k])) return false;
        }
    first_unbinned = binned;
  }
  for (std::size_t j = first_unbinned; j < p_.size(); ++j)
    if (overlaps(j)) return false;
  auto touches = [&](const Element& e) {
    const double reach = R + e.radius;
    return norm2(x - closest_point(e, x)) < reach * reach;
  };
  // The element bins list every element in each cell within its radius +
  // r_max + skin: a sphere no larger than r_max + skin that touches an
  // element finds it in its own cell, while the mesh is as it was binned.
  const bool binned_mesh = rebuilds_ > 0 && !mesh_dirty_ && (cfg_.effects & kMesh) && R <= binned_r_max_ + cfg_.skin &&
                           cfg_.domain.contains(x) && element_bins_.start.size() == std::size_t(grid_.count()) + 1;
  if (binned_mesh) {
    const std::int64_t c = grid_.index(x);
    for (std::uint32_t k = element_bins_.start[c]; k < element_bins_.start[c + 1]; ++k)
      if (touches(mesh_.elements[element_bins_.items[k]])) return false;
    return true;
  }
  for (const Element& e : mesh_.elements)
    if (mesh_.groups[e.group].active && touches(e)) return false;
  return true;
}

void World::set_group_motion(int group, const Vec3& velocity, const Vec3& angular_velocity) {
  MeshGroup& g = mesh_.groups.at(group);
  g.velocity = velocity;
  g.angular_velocity = angular_velocity;
  track_ = true;  // move_mesh reads moved(), which must then be measured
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
  const double dt = cfg_.dt;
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
  if (std::sqrt(moved2) + moved() > cfg_.skin) need_rebuild_ = true;
  mesh_dirty_ = true;
}

void World::remove_escaped() {
  std::vector<std::uint32_t> keep;
  keep.reserve(p_.size());
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!escaped_[i]) {
      keep.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    ++removed_;
    if (!is_finite(p_.x[i]) || !is_finite(p_.v[i]) || !is_finite(p_.w[i])) ++removed_nonfinite_;
  }
  p_.permute(keep);
  pending_order_ = std::move(keep);
  rebuild(false);
}

void World::rebuild(bool sort) {
  const std::size_t n = p_.size();
  const std::size_t old_rows = pairs_.rows();
  double r_min = cfg_.radius_min > 0 ? cfg_.radius_min : std::numeric_limits<double>::infinity();
  double r_max = cfg_.radius_max;
  r_small_ = std::numeric_limits<double>::infinity();
  for (double R : p_.R) {
    r_small_ = std::min(r_small_, R);
    r_max = std::max(r_max, R);
  }
  r_min = std::min(r_min, r_small_);
  if (!std::isfinite(r_min)) r_min = r_max;
  if (cfg_.dt <= 0 && r_min > 0) cfg_.dt = reference_dt(r_min, cfg_.material);
  if (cfg_.skin <= 0 && r_min > 0) cfg_.skin = 0.25 * r_min;

  // old_index[i]: particle i's row in the old lists. pending_order_ holds the
  // compaction made by remove_escaped (rows of the old lists, by new index).
  std::vector<std::uint32_t>& old_index = list_scratch_.index;
  old_index.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t o = pending_order_.empty() ? std::uint32_t(i) : pending_order_[i];
    old_index[i] = o < old_rows ? o : kNoIndex;
  }
  pending_order_.clear();
  if (sort && n > 0) {
    // Order by a grid of edge 2 r_max, which does not depend on the skin.
    const std::int64_t cells = std::min(std::max<std::int64_t>(1 << 16, 8 * n), tile_order_max_cells(n));
    const CellGrid sort_grid = CellGrid::make(cfg_.domain, 2 * r_max, cells);
    // target and counts are free until the lists are built
    std::vector<std::uint32_t>& order = list_scratch_.target;
    tile_order(sort_grid, p_.x, list_scratch_.keys, order);
    p_.permute(order);
    std::vector<std::uint32_t>& mapped = list_scratch_.counts;
    mapped.resize(n);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
    for (std::int64_t k = 0; k < std::int64_t(n); ++k) mapped[k] = old_index[order[k]];
    old_index.swap(mapped);
    last_sort_ = step_count_;
  }

  const double edge = 2 * r_max + cfg_.skin;
  const CellGrid grid = CellGrid::make(cfg_.domain, edge, std::max<std::int64_t>(1 << 16, 16 * n));
  const bool grid_changed = grid.edge != grid_.edge || grid.nx != grid_.nx || grid.ny != grid_.ny ||
                            grid.nz != grid_.nz || r_max != binned_r_max_;
  grid_ = grid;
  binned_r_max_ = r_max;
  bins_.build(grid_, p_.x, list_scratch_);

  // The new lists are built in the storage of the lists before the last
  // ones (a long run then allocates little and does not fragment the heap),
  // and take their springs from the last ones, which keep them until then.
  std::swap(pairs_, old_pairs_);
  build_pair_list(grid_, bins_, p_, cfg_.skin, pairs_, list_scratch_);
  pairs_.size_history(cfg_.effects);
  carry_history(old_pairs_, pairs_, old_index, true);

  if (cfg_.effects & kMesh) {
    if (grid_changed || mesh_dirty_) bin_elements(grid_, mesh_, r_max, cfg_.skin, element_bins_);
    std::swap(mesh_pairs_, old_mesh_pairs_);
    build_mesh_list(element_bins_, bins_, p_, mesh_, cfg_.skin, mesh_pairs_, list_scratch_);
    mesh_pairs_.size_history(cfg_.effects);
    carry_history(old_mesh_pairs_, mesh_pairs_, old_index, false);
    mesh_built_ = mesh_.elements;
  }
  mesh_dirty_ = false;

  // In parallel, each thread writing about the half it will step: written
  // by one thread, the other's half would sit in that thread's cache, to be
  // fetched from there at the next step.
  x_built_.resize(n);
  escaped_.resize(n);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) x_built_[i] = p_.x[i], escaped_[i] = 0;
  moved_exact_ = pairs_moved_exact_ = drift_ = 0;
  // Their values do not matter: each block zeroes its own before use.
  f_.resize(n);
  t_.resize((cfg_.effects & kRotation) ? n : 0);
  build_blocks();
  if (cfg_.effects & kMesh) mesh_row_gaps();
  need_rebuild_ = false;
  ++rebuilds_;
}

int block_size_for(std::size_t particles) {
  int B = 512;
  while (B < 2048 && std::size_t(2 * B) * 64 <= particles) B *= 2;
  return B;
}

void World::build_blocks() {
  const std::size_t n = p_.size();
  block_size_ = std::size_t(cfg_.block_size > 0 ? cfg_.block_size : block_size_for(n));
  const std::size_t B = block_size_;
  const std::size_t blocks = (n + B - 1) / B;
  cross_start_.assign(blocks + 1, 0);
  std::vector<std::uint32_t>& target = list_scratch_.target;
  std::vector<std::uint32_t> last_read(blocks);
  // Per block its partners beyond it (counted, then listed in block order)
  // and the last block it reads.
  const std::uint32_t* const start = pairs_.start.data();
  const std::uint32_t* const other = pairs_.other.data();
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
    const std::size_t lo = std::size_t(b) * B, hi = std::min(n, lo + B);
    std::uint32_t j_max = std::uint32_t(lo), cross = 0;
    for (std::uint32_t k = start[lo]; k < start[hi]; ++k) {
      j_max = std::max(j_max, other[k]);
      cross += other[k] >= hi;
    }
    cross_start_[std::size_t(b) + 1] = cross;
    last_read[std::size_t(b)] = static_cast<std::uint32_t>(j_max / B);
  }
  for (std::size_t b = 0; b < blocks; ++b) cross_start_[b + 1] += cross_start_[b];
  target.resize(cross_start_[blocks]);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
    const std::size_t lo = std::size_t(b) * B, hi = std::min(n, lo + B);
    std::uint32_t to = cross_start_[std::size_t(b)];
    for (std::uint32_t k = start[lo]; k < start[hi]; ++k)
      if (other[k] >= hi) target[to++] = other[k];
  }
  block_readers_.set(std::move(last_read));
  // Places are grouped by receiving particle, ascending, each particle's in
  // slot order: a block's gather then reads one run of places in sequence.
  std::vector<std::uint32_t>& first = list_scratch_.counts;
  first.assign(n + 1, 0);
  for (std::uint32_t j : target) ++first[j + 1];
  for (std::size_t j = 0; j < n; ++j) first[j + 1] += first[j];
  block_place_.resize(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b) block_place_[b] = first[std::min(n, b * B)];
  slot_place_.resize(target.size());
  cross_owner_.resize(target.size());
  for (std::size_t s = 0; s < target.size(); ++s) {
    const std::uint32_t place = first[target[s]]++;
    slot_place_[s] = place;
    cross_owner_[place] = target[s];
  }
  // resize, not assign: assign would reallocate to the exact size whenever
  // the count grows. Not zeroed: every step writes every slot before its
  // reactions are read (zeroed here by one thread, the other's places would
  // be fetched from that thread's cache at the next step).
  cross_F_.resize(target.size());
  cross_T_.resize((cfg_.effects & kRotation) ? target.size() : 0);
  mesh_rows_.clear();
  mesh_row_gap_.clear();
  if (mesh_pairs_.rows() == n)
    for (std::size_t i = 0; i < n; ++i)
      if (mesh_pairs_.start[i] != mesh_pairs_.start[i + 1]) {
        mesh_rows_.push_back(std::uint32_t(i));
        mesh_row_gap_.push_back(-kInf);  // until mesh_row_gaps(): never skipped
      }
  // Rows ascending: block b's are those from its first particle's to the next block's.
  block_mesh_row_.assign(blocks + 1, 0);
  for (std::size_t b = 0, r = 0; b <= blocks; ++b) {
    while (r < mesh_rows_.size() && mesh_rows_[r] < b * B) ++r;
    block_mesh_row_[b] = std::uint32_t(r);
  }
}

// For each row of mesh candidates, how far its particle may move before any
// candidate can come within reach: the least margin of plane_far at the
// positions of the build (-inf where some candidate has no face plane, a
// point or a segment). The springs of candidates beyond reach now are
// erased here, as the coming step would erase them: a row that step_batched
// then skips (its gap larger than moved()) has only empty springs, and its
// forces are zero, as they would be if it were visited.
void World::mesh_row_gaps() {
  const std::int64_t rows = std::int64_t(mesh_rows_.size());
#pragma omp parallel for schedule(static) if (rows > kParallelMin)
  for (std::int64_t r = 0; r < rows; ++r) {
    const std::size_t i = mesh_rows_[r];
    double gap = kInf;
    for (std::uint32_t k = mesh_pairs_.start[i]; k < mesh_pairs_.start[i + 1]; ++k) {
      const std::uint32_t e = mesh_pairs_.other[k];
      const Element& el = mesh_.elements[e];
      const double margin = plane_margin(x_built_[i], p_.R[i], el, face_n_[e]);
      if (margin > 0) mesh_pairs_.erase_history(k);  // what plane_far says
      gap = std::min(gap, norm2(face_n_[e]) > 0 ? margin : -kInf);
    }
    mesh_row_gap_[r] = gap;
  }
}

}  // namespace tinydem
