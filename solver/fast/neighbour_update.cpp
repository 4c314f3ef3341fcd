// Rebuilding the neighbour lists (docs/physics.md section 12), and what the
// fast path derives from them: the force blocks, the deferred reactions,
// the mesh rows. Also the binned search of is_free, and the definitions of
// MachineryHandle and memory().
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "solver/effects.hpp"
#include "solver/fast/fast_path.hpp"
#include "solver/fast/neighbor_list.hpp"
#include "solver/fast/spring_order.hpp"
#include "solver/fast/step_machinery.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/timestep.hpp"
#include "solver/world.hpp"

namespace tinydem {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

MachineryHandle::MachineryHandle() : owned_(new StepMachinery) {}
MachineryHandle::~MachineryHandle() = default;
MachineryHandle::MachineryHandle(const MachineryHandle& o) : owned_(new StepMachinery(*o.owned_)) {}
MachineryHandle& MachineryHandle::operator=(const MachineryHandle& o) {
  if (this == &o) return *this;
  if (owned_)
    *owned_ = *o.owned_;
  else
    owned_.reset(new StepMachinery(*o.owned_));  // this one was moved from
  return *this;
}
MachineryHandle::MachineryHandle(MachineryHandle&&) noexcept = default;
MachineryHandle& MachineryHandle::operator=(MachineryHandle&&) noexcept = default;

bool World::is_free(const Vec3& x, double R) const {
  const StepMachinery& m = *machinery_;
  const std::size_t binned = m.bins.items.size();
  auto overlaps = [&](std::size_t j) {
    const double reach = R + particles_.R[j];
    return norm2(particles_.x[j] - x) < reach * reach;
  };
  std::size_t first_unbinned = 0;
  if (config_.periodic) {
    // Every particle, at its nearest image (a spawn's search: not per step).
    const Vec3 x_in = wrap_into(config_.domain, config_.periodic, x);
    for (std::size_t j = 0; j < particles_.size(); ++j) {
      const Vec3 x_j = wrap_into(config_.domain, config_.periodic, particles_.x[j]);
      const double reach = R + particles_.R[j];
      if (norm2(x_in - x_j + images_.shift[images_.nearest(x_in, x_j)]) < reach * reach) return false;
    }
    first_unbinned = particles_.size();
  } else if (rebuilds_ > 0 && binned <= particles_.size()) {
    // Binned particles have moved at most moved_ (the integrator's
    // max |x - x_built|) since they were binned.
    const double reach = R + binned_r_max_ + moved_;
    int lo[3], hi[3];
    m.grid.coords(x - Vec3{reach, reach, reach}, lo[0], lo[1], lo[2]);
    m.grid.coords(x + Vec3{reach, reach, reach}, hi[0], hi[1], hi[2]);
    for (int cz = lo[2]; cz <= hi[2]; ++cz)
      for (int cy = lo[1]; cy <= hi[1]; ++cy)
        for (int cx = lo[0]; cx <= hi[0]; ++cx) {
          const std::int64_t c = m.grid.index(cx, cy, cz);
          for (std::uint32_t k = m.bins.start[c]; k < m.bins.start[c + 1]; ++k)
            if (overlaps(m.bins.items[k])) return false;
        }
    first_unbinned = binned;
  }
  for (std::size_t j = first_unbinned; j < particles_.size(); ++j)
    if (overlaps(j)) return false;
  auto touches = [&](const Element& e) {
    const double reach = R + e.radius;
    return norm2(x - closest_point(e, x)) < reach * reach;
  };
  // The element bins list every element in each cell within its radius +
  // r_max + skin: a sphere no larger than r_max + skin that touches an
  // element finds it in its own cell, while the mesh is as it was binned.
  const bool binned_mesh = rebuilds_ > 0 && !mesh_dirty_ && (config_.effects & kMesh) && R <= binned_r_max_ + config_.skin &&
                           config_.domain.contains(x) && m.element_bins.start.size() == std::size_t(m.grid.count()) + 1;
  if (binned_mesh) {
    const std::int64_t c = m.grid.index(x);
    for (std::uint32_t k = m.element_bins.start[c]; k < m.element_bins.start[c + 1]; ++k)
      if (touches(mesh_.elements[m.element_bins.items[k]])) return false;
    return true;
  }
  for (const Element& e : mesh_.elements)
    if (mesh_.groups[e.group].active && touches(e)) return false;
  return true;
}

void World::rebuild(bool sort) {
  StepMachinery& m = *machinery_;
  const std::size_t n = particles_.size();
  const std::size_t old_rows = pairs_.rows();
  double r_min = config_.radius_min > 0 ? config_.radius_min : std::numeric_limits<double>::infinity();
  double r_max = config_.radius_max;
  smallest_radius_ = std::numeric_limits<double>::infinity();
  for (double R : particles_.R) {
    smallest_radius_ = std::min(smallest_radius_, R);
    r_max = std::max(r_max, R);
  }
  r_min = std::min(r_min, smallest_radius_);
  if (!std::isfinite(r_min)) r_min = r_max;
  if (config_.dt <= 0 && r_min > 0) config_.dt = reference_dt(r_min, config_.material);
  if (config_.skin <= 0 && r_min > 0) config_.skin = 0.25 * r_min;

  // old_index[i]: particle i's row in the old lists. pending_order_ holds the
  // compaction made by remove_escaped (rows of the old lists, by new index).
  std::vector<std::uint32_t>& old_index = m.list_scratch.index;
  old_index.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t o = pending_order_.empty() ? std::uint32_t(i) : pending_order_[i];
    old_index[i] = o < old_rows ? o : kNoIndex;
  }
  pending_order_.clear();
  // Positions come back into the domain along the periodic axes here only:
  // between rebuilds the displacements since the build stay continuous,
  // and each pair's image, chosen now, stays right until the next build.
  wrap_positions();
  if (sort && n > 0) {
    // Order by a grid of edge 2 r_max, which does not depend on the skin.
    const std::int64_t cells = std::min(std::max<std::int64_t>(1 << 16, 8 * n), tile_order_max_cells(n));
    const CellGrid sort_grid = CellGrid::make(config_.domain, 2 * r_max, cells);
    // target and counts are free until the lists are built
    std::vector<std::uint32_t>& order = m.list_scratch.target;
    tile_order(sort_grid, particles_.x, m.list_scratch.keys, order);
    particles_.permute(order);
    std::vector<std::uint32_t>& mapped = m.list_scratch.counts;
    mapped.resize(n);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
    for (std::int64_t k = 0; k < std::int64_t(n); ++k) mapped[k] = old_index[order[k]];
    old_index.swap(mapped);
    last_sort_ = step_count_;
  }

  const double edge = 2 * r_max + config_.skin;
  for (int k = 0; k < 3; ++k)
    if (periodic_along(config_.periodic, k) && images_.period[k] < 2 * edge)
      throw std::invalid_argument("periodic domain: each period must be at least 2 (2 r_max + skin) = " +
                                  std::to_string(2 * edge) + " m");
  const CellGrid grid =
      CellGrid::make(config_.domain, edge, std::max<std::int64_t>(1 << 16, 16 * n), config_.periodic);
  const bool grid_changed = grid.edge != m.grid.edge || grid.nx != m.grid.nx || grid.ny != m.grid.ny ||
                            grid.nz != m.grid.nz || r_max != binned_r_max_;
  m.grid = grid;
  binned_r_max_ = r_max;
  m.bins.build(m.grid, particles_.x, m.list_scratch);

  // The new lists are built in the storage of the lists before the last
  // ones (a long run then allocates little and does not fragment the heap),
  // and take their springs from the last ones, which keep them until then.
  std::swap(pairs_, m.old_pairs);
  if (config_.periodic)
    build_pair_list_periodic(m.grid, m.bins, particles_, config_.skin, images_, pairs_, m.list_scratch);
  else
    build_pair_list(m.grid, m.bins, particles_, config_.skin, pairs_, m.list_scratch);
  springs_.set_effects(config_.effects);
  carry_slots(m.old_pairs, pairs_, old_index, springs_);
  order_springs(pairs_, springs_);

  if (config_.effects & kMesh) {
    if (grid_changed || mesh_dirty_) bin_elements(m.grid, mesh_, r_max, config_.skin, m.element_bins);
    std::swap(mesh_pairs_, m.old_mesh_pairs);
    build_mesh_list(m.element_bins, m.bins, particles_, mesh_, config_.skin, mesh_pairs_, m.list_scratch);
    mesh_pairs_.size_history(config_.effects);
    carry_history(m.old_mesh_pairs, mesh_pairs_, old_index);
    mesh_built_ = mesh_.elements;
  }
  mesh_dirty_ = false;

  // In parallel, each thread writing about the half it will step: written
  // by one thread, the other's half would sit in that thread's cache, to be
  // fetched from there at the next step.
  x_built_.resize(n);
  escaped_.resize(n);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) x_built_[i] = particles_.x[i], escaped_[i] = 0;
  m.moved_exact = m.pairs_moved_exact = m.drift = 0;
  moved_ = 0;
  FastPath::build_blocks(*this);
  if (config_.effects & kMesh) FastPath::mesh_row_gaps(*this);
  need_rebuild_ = false;
  ++rebuilds_;
}

void FastPath::build_blocks(World& w) {
  StepMachinery& m = *w.machinery_;
  const PairList& pairs = w.pairs_;
  const PairList& mesh_pairs = w.mesh_pairs_;
  const std::size_t n = w.particles_.size();
  w.block_size_ = std::size_t(w.config_.block_size > 0 ? w.config_.block_size : block_size_for(n));
  const std::size_t B = w.block_size_;
  const std::size_t blocks = (n + B - 1) / B;
  m.first_cross_pair.assign(blocks + 1, 0);
  std::vector<std::uint32_t>& target = m.list_scratch.target;  // per cross pair, in pair order: its j
  std::vector<std::uint32_t> last_read(blocks);
  // Per block its cross pairs, those whose j lies past the block (counted,
  // then listed in block order), and the last block it reads.
  const std::uint32_t* const start = pairs.start.data();
  const std::uint32_t* const other = pairs.other.data();
  // Without springs: no pair of new lists holds a deferred reaction (they
  // are zeroed below). With springs, each pair's slot says it, and
  // pair_held is not kept.
  const bool springs = (w.config_.effects & (kSliding | kRolling | kTwisting)) != 0;
  if (springs)
    std::vector<StepMachinery::Held>().swap(m.pair_held);
  else
    m.pair_held.resize(pairs.size());
  StepMachinery::Held* const held = m.pair_held.data();
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
    const std::size_t lo = std::size_t(b) * B, hi = std::min(n, lo + B);
    if (!springs) std::fill(held + start[lo], held + start[hi], StepMachinery::Held::no);
    std::uint32_t j_max = std::uint32_t(lo), cross = 0;
    for (std::uint32_t k = start[lo]; k < start[hi]; ++k) {
      j_max = std::max(j_max, other[k]);
      cross += other[k] >= hi;
    }
    m.first_cross_pair[std::size_t(b) + 1] = cross;
    last_read[std::size_t(b)] = static_cast<std::uint32_t>(j_max / B);
  }
  for (std::size_t b = 0; b < blocks; ++b) m.first_cross_pair[b + 1] += m.first_cross_pair[b];
  target.resize(m.first_cross_pair[blocks]);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
    const std::size_t lo = std::size_t(b) * B, hi = std::min(n, lo + B);
    std::uint32_t to = m.first_cross_pair[std::size_t(b)];
    for (std::uint32_t k = start[lo]; k < start[hi]; ++k)
      if (other[k] >= hi) target[to++] = other[k];
  }
  m.block_readers.set(std::move(last_read));
  // The deferred reactions are grouped by receiving particle, ascending,
  // each particle's in pair order: a block then reads one run of them in
  // sequence.
  std::vector<std::uint32_t>& first = m.list_scratch.counts;
  first.assign(n + 1, 0);
  for (std::uint32_t j : target) ++first[j + 1];
  for (std::size_t j = 0; j < n; ++j) first[j + 1] += first[j];
  m.first_deferred.resize(blocks + 1);
  for (std::size_t b = 0; b <= blocks; ++b) m.first_deferred[b] = first[std::min(n, b * B)];
  // One entry more, never a cross pair's: the pair loop reads the next
  // entry before it knows whether the pair crosses.
  m.deferred_of.resize(target.size() + 1);
  m.deferred_of[target.size()] = kNoIndex;
  m.receiver.resize(target.size());
  for (std::size_t c = 0; c < target.size(); ++c) {
    const std::uint32_t entry = first[target[c]]++;
    m.deferred_of[c] = entry;
    m.receiver[entry] = target[c];
  }
  // resize, not assign: assign would reallocate to the exact size whenever
  // the count grows. Zeroed on both threads, each about the half of the
  // entries its blocks receive: a pair apart at the first step of the lists
  // then adds nothing, and the pair loop need not zero it.
  m.deferred_F.resize(target.size());
  m.deferred_T.resize((w.config_.effects & kRotation) ? target.size() : 0);
  const bool rotation = !m.deferred_T.empty();
#pragma omp parallel for schedule(static) if (std::int64_t(target.size()) > kParallelMin)
  for (std::int64_t e = 0; e < std::int64_t(target.size()); ++e) {
    m.deferred_F[std::size_t(e)] = {};
    if (rotation) m.deferred_T[std::size_t(e)] = {};
  }
  m.mesh_rows.clear();
  m.mesh_row_gap.clear();
  if (mesh_pairs.rows() == n)
    for (std::size_t i = 0; i < n; ++i)
      if (mesh_pairs.start[i] != mesh_pairs.start[i + 1]) {
        m.mesh_rows.push_back(std::uint32_t(i));
        m.mesh_row_gap.push_back(-kInf);  // until mesh_row_gaps(): never skipped
      }
  // Rows ascending: block b's are those from its first particle's to the next block's.
  m.block_mesh_row.assign(blocks + 1, 0);
  for (std::size_t b = 0, r = 0; b <= blocks; ++b) {
    while (r < m.mesh_rows.size() && m.mesh_rows[r] < b * B) ++r;
    m.block_mesh_row[b] = std::uint32_t(r);
  }
}

// For each row of mesh candidates, how far its particle may move before any
// candidate can come within reach: the least margin of plane_far at the
// positions of the build (-inf where some candidate has no face plane, a
// point or a segment). The springs of candidates beyond reach now are
// erased here, as the coming step would erase them: a row that step_batched
// then skips (its gap larger than moved_) has only empty springs, and its
// forces are zero, as they would be if it were visited.
void FastPath::mesh_row_gaps(World& w) {
  StepMachinery& m = *w.machinery_;
  PairList& mesh_pairs = w.mesh_pairs_;
  const std::int64_t rows = std::int64_t(m.mesh_rows.size());
#pragma omp parallel for schedule(static) if (rows > kParallelMin)
  for (std::int64_t r = 0; r < rows; ++r) {
    const std::size_t i = m.mesh_rows[r];
    double gap = kInf;
    for (std::uint32_t k = mesh_pairs.start[i]; k < mesh_pairs.start[i + 1]; ++k) {
      const std::uint32_t e = mesh_pairs.other[k];
      const Element& el = w.mesh_.elements[e];
      const double margin = plane_margin(w.x_built_[i], w.particles_.R[i], el, w.face_n_[e]);
      if (margin > 0) mesh_pairs.erase_history(k);  // what plane_far says
      gap = std::min(gap, norm2(w.face_n_[e]) > 0 ? margin : -kInf);
    }
    m.mesh_row_gap[r] = gap;
  }
}

// After restore(): what the last rebuild derived from x_built and
// mesh_built. The next step measures the displacements: a restored world
// rebuilds at the same steps as the original, whatever bounds the original
// kept.
void World::restore_machinery(double moved) {
  StepMachinery& m = *machinery_;
  m.moved_exact = moved;
  m.pairs_moved_exact = 2 * moved;
  m.drift = 0;
  m.measure_displacements = true;
  // What the last rebuild derived from x_built and mesh_built.
  const std::size_t n_built = x_built_.size();
  m.grid = CellGrid::make(config_.domain, 2 * binned_r_max_ + config_.skin, std::max<std::int64_t>(1 << 16, 16 * n_built),
                          config_.periodic);
  m.bins.build(m.grid, x_built_, m.list_scratch);
  // Each pair's image, as the build chose it: the nearest one at the
  // positions of the build (the state does not store it).
  pairs_.image.clear();
  if (config_.periodic && pairs_.rows() == x_built_.size()) {
    pairs_.image.resize(pairs_.size());
    for (std::size_t i = 0; i < pairs_.rows(); ++i)
      for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k)
        pairs_.image[k] = images_.nearest(x_built_[i], x_built_[pairs_.other[k]]);
  }
  if (!mesh_built_.empty()) {
    Mesh built = mesh_;
    built.elements = mesh_built_;
    bin_elements(m.grid, built, binned_r_max_, config_.skin, m.element_bins);
  }
  if (pairs_.rows() == particles_.size()) FastPath::build_blocks(*this);
}

namespace {
template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
std::size_t list_bytes(const PairList& l) {
  return bytes(l.start) + bytes(l.other);
}
std::size_t spring_bytes(const PairList& l) { return bytes(l.u_s) + bytes(l.u_r) + bytes(l.u_t); }
std::size_t bin_bytes(const CellBins& b) { return bytes(b.start) + bytes(b.items) + bytes(b.cell_of); }
}  // namespace

World::Memory World::memory() const {
  const StepMachinery& s = *machinery_;
  Memory m;
  m.particles = bytes(particles_.x) + bytes(particles_.v) + bytes(particles_.w) + bytes(particles_.q) + bytes(particles_.R) + bytes(particles_.inv_m) +
                bytes(particles_.inv_I) + bytes(particles_.id) + bytes(force_) + bytes(torque_) + s.late.bytes() + bytes(later_reaction_F_) + bytes(later_reaction_T_) + bytes(x_built_) + bytes(escaped_);
  for (const StepMachinery::ThreadScratch& t : s.thread_scratch) m.particles += bytes(t.f) + bytes(t.t);
  for (const PairList* l : {&pairs_, &mesh_pairs_, &s.old_pairs, &s.old_mesh_pairs}) {
    m.pair_lists += list_bytes(*l);
    m.springs += spring_bytes(*l) + bytes(l->slot);
  }
  m.springs += springs_.bytes();
  for (const StepMachinery::ThreadScratch& t : s.thread_scratch) m.springs += bytes(t.new_springs);
  m.bins = bin_bytes(s.bins) + bin_bytes(s.element_bins);
  m.blocks = bytes(s.first_cross_pair) + bytes(s.deferred_of) + bytes(s.receiver) + bytes(s.first_deferred) +
             bytes(s.deferred_F) + bytes(s.deferred_T) + bytes(s.pair_held) + bytes(s.mesh_rows) +
             bytes(s.mesh_row_gap) + bytes(s.block_mesh_row);
  m.rebuild_scratch = bytes(pending_order_) + s.list_scratch.bytes();
  return m;
}

}  // namespace tinydem
