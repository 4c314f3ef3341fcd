// The fast path's step: compute_forces and integrate of world_step.cpp in
// one pass over fixed blocks of particles, on threads. The touching pairs
// of each block are gathered into batches for the vectorised kernel
// (contact_batch.hpp) and their results added in pair order, so the sums
// are those of compute_forces. A block is integrated once every block that
// reads its particles as partners has its forces (BlockReaders), by the
// thread that computed its forces (BlockHandoff), so that its particles
// stay in that core's cache. Each thread takes its own run of consecutive blocks,
// the same from step to step, so that a block's state mostly stays with one
// core, and then helps with what is left of the others (BlockQueue). A
// block whose other readers are all done when it starts is integrated
// right after its forces, by the same thread: its forces are summed in that
// thread's scratch (which stays in cache) instead of whole-world arrays
// (which, at 100,000 particles, would go out to memory and back every
// step); only a block that waits keeps them in LateForces.
// This header holds the step's templates; step_batched.cpp the rest, and
// the step_family_*.cpp files compile the step for the effect sets of
// one family each (FastPath::step_family).
#pragma once
#include <algorithm>
#include <cassert>
#include <cmath>

#include <omp.h>

#include "solver/contact.hpp"
#include "solver/effects.hpp"
#include "solver/fast/contact_batch.hpp"
#include "solver/fast/fast_path.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "solver/fast/step_machinery.hpp"
#include "solver/fast/wall_batch.hpp"
#include "solver/integrator.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/world.hpp"

namespace tinydem {

// Where collect_touching is in a block's pairs: the row, the pair, and the
// block's next cross pair (a pair whose j lies past the block).
struct PairCursor {
  std::size_t i;
  std::uint32_t k, cross_pair;
};

// The arrays the pair loop reads, as plain pointers: through the vectors,
// their data pointers would be reloaded after every store.
struct PairLoop {
  const Vec3* x;
  const double* R;
  const std::uint32_t *start, *other, *deferred_of;
  Vec3 *deferred_F, *deferred_T;
  const PairImages& images;
  std::uint32_t* slot;        // each pair's springs in the SpringPool (PairList::slot)
  StepMachinery::Held* held;  // StepMachinery::pair_held (runs without springs)
};

// The touching pairs of rows [cursor.i, hi) into batch, from pair cursor.k
// on, until the batch is full (returns true, the cursor at the next pair)
// or the rows end (false). With kPeriodic each pair's separation is taken
// to the image of j its list entry names; without, this is the loop of a run
// that has no periodic axes.
//
// Without a branch on touching: on a dense bed a third of the candidates
// are apart, in no pattern, and such a branch mispredicts. Every candidate
// is written into the next free lane, and only a touching one advances the
// count (the next candidate overwrites a lane left behind). A pair apart
// gives up its springs' entry and has its deferred reaction zeroed only
// when they may hold something (its slot, or pair_held without springs):
// at the step it separates; a branch that is nearly always not taken.
template <class EffectSet, bool kPeriodic>
[[gnu::always_inline]] inline bool collect_touching(const PairLoop& a, std::size_t hi, PairList& pairs,
                                                    PairCursor& cursor, PairBatch& batch) {
  using Held = StepMachinery::Held;
  constexpr bool kSprings = EffectSet::sliding || EffectSet::rolling || EffectSet::twisting;
  std::uint32_t k = cursor.k, cross_pair = cursor.cross_pair;
  int count = batch.count;  // in a register: stores into the lanes could alias the member
  [[maybe_unused]] const std::uint8_t* const image = kPeriodic ? pairs.image.data() : nullptr;
  for (std::size_t i = cursor.i; i < hi; ++i) {
    const Vec3 x_i = a.x[i];
    const double R_i = a.R[i];
    for (const std::uint32_t end = a.start[i + 1]; k < end; ++k) {
      const std::uint32_t j = a.other[k];
      // Where j's reaction goes: read ahead without a branch (deferred_of
      // has an entry past its last cross pair), taken only by a cross pair.
      const bool cross = j >= hi;
      const std::uint32_t next_slot = a.deferred_of[cross_pair];
      const std::uint32_t s = cross ? next_slot : kNoIndex;
      cross_pair += cross;
      Vec3 d = x_i - a.x[j];
      if constexpr (kPeriodic) d += a.images.shift[image[k]];
      const double reach = R_i + a.R[j], dist2 = norm2(d);
      const bool touching = !(dist2 >= reach * reach);
      batch.k[count] = k;
      batch.i[count] = std::uint32_t(i);
      batch.j[count] = j;
      batch.deferred[count] = s;
      batch.d.set(count, d);
      batch.dist2[count] = dist2;
      // With springs, a pair holds an entry exactly when it touched at the
      // last step (add_new_springs gives one to each that began to): the
      // entry says what pair_held would.
      [[maybe_unused]] std::uint32_t e = kNoIndex;
      if constexpr (kSprings) e = batch.slot[count] = a.slot[k];
      count += touching;
      bool erase;
      if constexpr (kSprings) {
        // Apart and holding an entry, as one test of one word: written as
        // two, the compiler branches on touching, which mispredicts.
        erase = (e | (0u - std::uint32_t(touching))) != kNoIndex;
      } else {
        erase = !touching & (a.held[k] == Held::maybe);
        a.held[k] = touching ? Held::maybe : Held::no;
      }
      if (erase) {  // within the skin, no longer touching: its springs dropped (zero)
        if constexpr (kSprings) a.slot[k] = kNoIndex;
        if (s != kNoIndex) {
          a.deferred_F[s] = {};
          if constexpr (EffectSet::rotation) a.deferred_T[s] = {};
        }
      }
      if (count == kBatch) {
        batch.count = count;
        cursor = {i, k + 1, cross_pair};
        return true;
      }
    }
  }
  batch.count = count;
  cursor = {hi, k, cross_pair};
  return false;
}

// The step of the run's effect set, where that set is of family kFamily
// (its bits of kStepFamilyBits): each step_family_*.cpp file instantiates
// this for one family, and so compiles the step for that family's sets
// alone, in parallel with the others.
template <unsigned kFamily>
void FastPath::step_family(World& w) {
  with_effect_set(w.config_.effects, [&w](auto effects) {
    using Set = decltype(effects);
    if constexpr ((Set::bits & kStepFamilyBits) == kFamily) step<Set>(w);
  });
}

template <class EffectSet>
void FastPath::step(World& w) {
  constexpr bool kSprings = EffectSet::sliding || EffectSet::rolling || EffectSet::twisting;
  StepMachinery& m = *w.machinery_;
  Particles& p = w.particles_;
  PairList& pairs = w.pairs_;
  const std::size_t n = p.size();
  const std::size_t B = w.block_size_;
  const std::int64_t blocks = std::int64_t(m.first_cross_pair.size()) - 1;
  const double dt = w.config_.dt;
  BlockReaders& readers = m.block_readers;
  assert(readers.blocks() == std::size_t(std::max<std::int64_t>(blocks, 0)));
  readers.reset();
  const std::size_t threads = reset_thread_scratch(m);
  for (StepMachinery::ThreadScratch& s : m.thread_scratch) {
    s.f.resize(B);
    if constexpr (EffectSet::rotation) s.t.resize(B);
  }
  LateForces& late = m.late;
  late.reset(std::size_t(std::max<std::int64_t>(blocks, 0)), B, EffectSet::rotation, threads);
  SpringPool& pool = w.springs_;
  double* const* const springs = pool.table();
  constexpr unsigned kShift = SpringPool::kShift;
  constexpr std::size_t kMask = SpringPool::kMask;
  constexpr SpringLayout kLayout = SpringLayout::of(EffectSet::bits);
  assert(pool.layout() == kLayout);
  const PairSources sources{p.v.data(), p.w.data(), p.R.data(), p.inv_m.data(), springs,
                            p.material.data(), std::uint32_t(w.material_count())};
  // One law, or a table of them (docs/physics.md section 4.4): decided
  // once per batch, never per pair.
  const bool table = w.several_laws_;

  // The pair loop's arrays as plain pointers: through the vectors, their
  // data pointers would be reloaded after every store.
  const Vec3* const x = p.x.data();
  const double* const R = p.R.data();
  const std::uint32_t* const start = pairs.start.data();
  const std::uint32_t* const other = pairs.other.data();
  const std::uint32_t* const deferred_of = m.deferred_of.data();
  Vec3* const deferred_F = m.deferred_F.data();
  Vec3* const deferred_T = m.deferred_T.data();
  std::uint32_t* const slot = pairs.slot.data();
  StepMachinery::Held* const held = m.pair_held.data();
  const PairImages& images = w.images_;

  BlockQueue& queue = m.block_queue;
  queue.rebalance(std::size_t(std::max<std::int64_t>(blocks, 0)), threads);
  BlockHandoff& handoff = m.block_handoff;
  handoff.reset(std::size_t(std::max<std::int64_t>(blocks, 0)));
#pragma omp parallel if (parallel_step(w, blocks))
  {
    const std::size_t me = std::size_t(omp_get_thread_num());
    StepMachinery::ThreadScratch& scratch = m.thread_scratch[me];
    // The blocks this thread took and has not integrated yet; those that
    // wait for readers on other threads are integrated once handed over.
    std::vector<std::uint32_t>& awaiting = scratch.awaiting;
    awaiting.clear();
    // A block integrated after its forces were done: they are in its slab
    // of late (both arrays indexed by particle: the slab's first entry is
    // the block's first particle's).
    auto integrate_late = [&](std::size_t a) {
      Vec3* const t = EffectSet::rotation ? late.T(a) - a * B : nullptr;
      integrate_block_number<MotionEffects<EffectSet>>(w, a, late.F(a) - a * B, t);
      late.free(a, me);
    };
    std::size_t b;
    while (queue.next(me, b)) {
      handoff.take(b, me, awaiting);
      const std::size_t lo = b * B, hi = std::min(n, lo + B);
      // Only b itself left to read b: this thread integrates b right after its forces.
      const bool integrate_here = readers.pending(b) == 1;
      // Otherwise b's sums wait in a slab of late.
      if (!integrate_here) late.take(b, me);
      // Both indexed by particle: the first entry is particle lo's.
      Vec3* const f = (integrate_here ? scratch.f.data() : late.F(b)) - lo;
      Vec3* const t = !EffectSet::rotation ? nullptr : (integrate_here ? scratch.t.data() : late.T(b)) - lo;
      auto integrate = [&](std::size_t a) {
        if (!handoff.ready(a, me)) return;  // handed over to its owner
        if (a == b && integrate_here)
          integrate_block_number<MotionEffects<EffectSet>>(w, a, f, t);
        else
          integrate_late(a);  // a waited for b, or b for another thread's block
      };
      for (std::size_t i = lo; i < hi; ++i) {
        f[i] = {};
        if constexpr (EffectSet::rotation) t[i] = {};
      }
      PairBatch batch;
      auto run_batch = [&] {
        const int count = batch.count;
        [[maybe_unused]] std::uint16_t began[kBatch];
        [[maybe_unused]] int new_lanes = 0;
        pad_to_vectors(batch);
        // Lane l's advanced springs, of the effects on (the others zero).
        [[maybe_unused]] auto lane_springs = [&](int l) {
          SpringEntry u;
          if constexpr (EffectSet::sliding) u.u_s = batch.u_s.get(l);
          if constexpr (EffectSet::rolling) u.u_r = batch.u_r.get(l);
          if constexpr (EffectSet::twisting) u.u_t = batch.u_t[l];
          return u;
        };
        if (table) {
          gather_lanes<LawEffects<EffectSet>, true>(batch, sources);
          contact_forces<LawEffects<EffectSet>, true>(batch, w.pair_laws_.data(), dt);
        } else {
          gather_lanes<LawEffects<EffectSet>, false>(batch, sources);
          contact_forces<LawEffects<EffectSet>, false>(batch, &w.particle_law_, dt);
        }
        for (int l = 0; l < count; ++l) {
          const std::uint32_t i = batch.i[l], j = batch.j[l], s = batch.deferred[l];
          const Vec3 F = batch.F.get(l);
          f[i] += F;
          if constexpr (EffectSet::rotation) t[i] += batch.T_i.get(l);
          if (s == kNoIndex) {
            f[j] -= F;
            if constexpr (EffectSet::rotation) t[j] += batch.T_j.get(l);
          } else {
            deferred_F[s] = F;
            if constexpr (EffectSet::rotation) deferred_T[s] = batch.T_j.get(l);
          }
          if constexpr (kSprings) {
            const std::uint32_t e = batch.slot[l];
            if (e != kNoIndex) {
              kLayout.store(springs[e >> kShift] + (e & kMask) * kLayout.size, lane_springs(l));
            } else {  // began to touch: an entry after the step (below, out of this loop)
              began[new_lanes++] = std::uint16_t(l);
            }
          }
        }
        if constexpr (kSprings)
          for (int q = 0; q < new_lanes; ++q) {
            const int l = began[q];
            scratch.new_springs.push_back({batch.k[l], lane_springs(l)});
          }
        batch.count = 0;
      };
      // The block's pairs, batch by batch: collect_touching fills the batch
      // and says whether it stopped because the batch was full. Periodic
      // or not is decided once per batch, never per pair.
      PairCursor cursor{lo, start[lo], m.first_cross_pair[b]};
      const PairLoop loop{x, R, start, other, deferred_of, deferred_F, deferred_T, images, slot, held};
      for (;;) {
        const bool full = images.axes ? collect_touching<EffectSet, true>(loop, hi, pairs, cursor, batch)
                                      : collect_touching<EffectSet, false>(loop, hi, pairs, cursor, batch);
        run_batch();
        if (!full) break;
      }
      // Mesh forces come last in each particle's sum, as in compute_forces:
      // no pair after particle i's own row adds to f[i].
      if constexpr (EffectSet::mesh) mesh_forces_batched<EffectSet>(w, b, f, t);
      readers.finished(b, integrate);
      handoff.integrate_handed_over(awaiting, integrate_late);
    }
    handoff.finish(awaiting, integrate_late);
  }
  assert(readers.complete());
  if constexpr (kSprings) add_new_springs(w);
  finish_step(w, merged_thread_tallies(m));
}

// The mesh forces of the particles of a block through wall batches, added to f
// and t in the order mesh_forces would add them.
template <class EffectSet>
void FastPath::mesh_forces_batched(World& w, std::size_t block, Vec3* f, Vec3* t) {
  StepMachinery& m = *w.machinery_;
  const Particles& p = w.particles_;
  PairList& mesh_pairs = w.mesh_pairs_;
  const std::uint32_t wall_slots = std::uint32_t(w.material_count() + 1);
  WallBatch b;
  auto run = [&] {
    if (w.several_laws_) {
      // Each touch's entry in the wall laws, here and not in the collection
      // below: a run of one law stores nothing for it.
      for (int l = 0; l < b.count; ++l) {
        const MeshGroup& group = w.mesh_.groups[w.mesh_.elements[mesh_pairs.other[b.k[l]]].group];
        b.law[l] = std::uint32_t(p.material[b.i[l]]) * wall_slots + group.material;
      }
      wall_forces<LawEffects<EffectSet>, true>(b, w.wall_laws_.data(), w.config_.dt);
    } else
      wall_forces<LawEffects<EffectSet>, false>(b, &w.wall_law_, w.config_.dt);
    for (int l = 0; l < b.count; ++l) {
      const std::uint32_t i = b.i[l], k = b.k[l];
      f[i] += b.F.get(l);
      if constexpr (EffectSet::rotation) t[i] += b.T_i.get(l);
      if constexpr (EffectSet::sliding) mesh_pairs.u_s[k] = b.u_s.get(l);
      if constexpr (EffectSet::rolling) mesh_pairs.u_r[k] = b.u_r.get(l);
      if constexpr (EffectSet::twisting) mesh_pairs.u_t[k] = b.u_t[l];
    }
    write_ghost_copies<EffectSet>(b, mesh_pairs);
    b.count = 0;
  };
  // Rows whose particle has not moved far enough since the build to reach
  // any candidate have nothing to do (mesh_row_gaps); none while the mesh
  // moves (its faces are then no longer where the gaps were measured).
  const double moved_since_build = mesh_moved_bound(w);
  for (std::size_t r = m.block_mesh_row[block]; r < m.block_mesh_row[block + 1]; ++r) {
    if (m.mesh_row_gap[r] > moved_since_build) continue;
    const std::size_t i = m.mesh_rows[r];
    for_each_mesh_touch<EffectSet>(i, p, w.mesh_, w.face_n_, mesh_pairs, [&](const MeshTouch& touch) {
      const MeshGroup& group = w.mesh_.groups[w.mesh_.elements[touch.e].group];
      const int l = b.count++;
      b.i[l] = std::uint32_t(i);
      b.k[l] = touch.k;
      b.set_geometry(l, touch.g);
      b.dv.set(l, p.v[i] - surface_velocity(group, touch.c));
      if constexpr (EffectSet::rotation) b.w_i.set(l, p.w[i]), b.w_j.set(l, group.angular_velocity);
      if constexpr (EffectSet::sliding) b.u_s.set(l, mesh_pairs.u_s[touch.k]);
      if constexpr (EffectSet::rolling) b.u_r.set(l, mesh_pairs.u_r[touch.k]);
      if constexpr (EffectSet::twisting) b.u_t[l] = mesh_pairs.u_t[touch.k];
      if (b.count == kBatch) run();
    }, [&](std::uint32_t ghost, std::uint32_t keep) {
      if (!b.queue_copy(keep, ghost)) copy_springs<EffectSet>(mesh_pairs, keep, ghost);  // keep is written back
      if (b.copies == WallBatch::kCopies) run();
    });
  }
  run();
}

// Block b, with the orientation setting of the run, its extremes into the
// calling thread's tally.
template <class EffectSet>
void FastPath::integrate_block_number(World& w, std::size_t b, Vec3* f, Vec3* t) {
  MotionTally& tally = w.machinery_->thread_scratch[std::size_t(omp_get_thread_num())].tally;
  if (w.config_.orientation)
    integrate_block<EffectSet, true>(w, b, f, t, tally);
  else
    integrate_block<EffectSet, false>(w, b, f, t, tally);
}

// Block b, particles [lo, hi): the reactions deferred by earlier blocks
// (in their order) added to f and t, then semi-implicit Euler; the extremes
// of their motion go into tally. The translation and the spin run over the
// particle arrays, the rotation (with orientation) kLanes particles at a time.
template <class EffectSet, bool kOrientation>
void FastPath::integrate_block(World& w, std::size_t b, Vec3* f, Vec3* t, MotionTally& tally) {
  StepMachinery& m = *w.machinery_;
  Particles& p = w.particles_;
  const WorldConfig& config = w.config_;
  const std::size_t B = w.block_size_;
  const std::size_t lo = b * B, hi = std::min(p.size(), lo + B);
  const double dt = config.dt;
  add_deferred_reactions<EffectSet>(m, m.first_deferred[b], m.first_deferred[b + 1], f, t);
  const MotionArrays a{p.x.data(),        p.v.data(), p.w.data(),     f,           t,
                       w.x_built_.data(), p.R.data(), p.inv_m.data(), p.inv_I.data(), w.drag_coeff_};
  const int outside = tally.outside;
  advance_translations<EffectSet>(a, lo, hi, config.gravity, dt, w.escape_box_, tally, m.measure_displacements);
  if (tally.outside != outside)
    for (std::size_t i = lo; i < hi; ++i) w.escaped_[i] |= !w.escape_box_.contains(p.x[i]);
  if constexpr (EffectSet::rotation && !kOrientation) advance_spins<EffectSet>(a, lo, hi, dt);
  if constexpr (EffectSet::rotation && kOrientation) {
    for (std::size_t i0 = lo; i0 < hi; i0 += kLanes) {
      RotationLanes s;
      const int count = int(std::min<std::size_t>(kLanes, hi - i0));
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t i = i0 + (l < count ? l : 0);  // spare lanes repeat i0, dropped
        s.w.set(l, p.w[i]);
        s.q.set(l, p.q[i]);
        s.T.set(l, t[i]);
        s.inv_I[l] = p.inv_I[i];
        s.gamma_v[l] = drag_rate<EffectSet>(w.drag_coeff_, p.R[i], p.inv_m[i]);
      }
      advance_rotation_lanes<EffectSet>(s, dt);
      for (int l = 0; l < count; ++l) {
        const std::size_t i = i0 + l;
        if (s.large_angle[l]) {  // from the old q and w, still in the lanes
          advance_rotation<EffectSet>(p.q[i], p.w[i], s.T.get(l) * s.inv_I[l], s.gamma_v[l], dt);
        } else {
          p.q[i] = s.q_new.get(l);
          p.w[i] = s.w_new.get(l);
        }
      }
    }
  }
}

template <class EffectSet>
void FastPath::add_deferred_reactions(const StepMachinery& m, std::size_t first, std::size_t last, Vec3* f,
                                      Vec3* t) {
  for (std::size_t k = first; k < last; ++k) {
    const std::uint32_t i = m.receiver[k];
    f[i] -= m.deferred_F[k];
    if constexpr (EffectSet::rotation) t[i] += m.deferred_T[k];
  }
}

}  // namespace tinydem
