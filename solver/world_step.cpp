// One time step, specialised at compile time on the effect set: forces over
// fixed blocks of particles, a fixed-order gather, then semi-implicit Euler.
#include <algorithm>
#include <cassert>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <omp.h>

#include "solver/fast/block_queue.hpp"
#include "solver/fast/block_readers.hpp"
#include "solver/contact.hpp"
#include "solver/fast/contact_batch.hpp"
#include "solver/effects.hpp"
#include "solver/integrator.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/fast/wall_batch.hpp"
#include "solver/world.hpp"

namespace tinydem {

template <class EffectSet>
void World::compute_forces() {
  const std::size_t n = p_.size();
  const std::size_t B = block_size_;
  const std::int64_t blocks = std::int64_t(cross_start_.size()) - 1;
  const double dt = cfg_.dt;
  const Vec3 fallback_n{0, 0, 1};
  Vec3* const f = f_.data();
  Vec3* const t = t_.data();

#pragma omp parallel for schedule(dynamic, 1) if (parallel_step(blocks))
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t lo = std::size_t(b) * B, hi = std::min(n, lo + B);
    for (std::size_t i = lo; i < hi; ++i) {
      f[i] = {};
      if constexpr (EffectSet::rotation) t[i] = {};
    }
    std::uint32_t slot = cross_start_[b];
    for (std::size_t i = lo; i < hi; ++i) {
      const Vec3 x_i = p_.x[i];
      const double R_i = p_.R[i];
      for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
        const std::uint32_t j = pairs_.other[k];
        ContactResult res;
        const Vec3 d = x_i - p_.x[j];
        const double reach = R_i + p_.R[j], dist2 = norm2(d);
        if (dist2 < reach * reach) {
          const ContactGeometry g =
              contact_geometry<Partner::Sphere>(d, dist2, R_i, p_.R[j], p_.inv_m[i], p_.inv_m[j], fallback_n);
          ContactSprings springs;
          if constexpr (EffectSet::sliding) springs.u_s = &pairs_.u_s[k];
          if constexpr (EffectSet::rolling) springs.u_r = &pairs_.u_r[k];
          if constexpr (EffectSet::twisting) springs.u_t = &pairs_.u_t[k];
          res = contact_force<EffectSet>(g, law_pp_, p_.v[i] - p_.v[j], p_.w[i], p_.w[j], dt, springs);
        } else {
          pairs_.erase_history(k);
        }
        f[i] += res.F;
        if constexpr (EffectSet::rotation) t[i] += res.T_i;
        if (j < hi) {
          f[j] -= res.F;
          if constexpr (EffectSet::rotation) t[j] += res.T_j;
        } else {
          cross_F_[slot_place_[slot]] = res.F;
          if constexpr (EffectSet::rotation) cross_T_[slot_place_[slot]] = res.T_j;
          ++slot;
        }
      }
      if constexpr (EffectSet::mesh) {
        Vec3 no_torque;  // t_ is empty without rotation
        mesh_forces<EffectSet>(i, f[i], EffectSet::rotation ? t[i] : no_torque);
      }
    }
  }
}

// The step of compute_forces() and integrate() in one pass: the touching
// pairs of each block are gathered into batches for the vectorised kernel
// (contact_batch.hpp) and their results added in pair order, so the sums are
// those of compute_forces. A block is integrated as soon as every block that
// reads its particles as partners has its forces (BlockReaders), by the
// thread that finished the last of them, while its forces are still in that
// core's cache. Each thread takes its own run of consecutive blocks, the
// same from step to step, so that a block's state mostly stays with one
// core, and then helps with what is left of the others (BlockQueue). A block
// whose other readers are all done when it starts is integrated right after
// its forces, by the same thread: its forces are summed in that thread's
// scratch (which stays in cache) instead of f_ and t_ (which, at 100,000
// particles, go out to memory and back every step).
template <class EffectSet>
void World::step_batched() {
  const std::size_t n = p_.size();
  const std::size_t B = block_size_;
  const std::int64_t blocks = std::int64_t(cross_start_.size()) - 1;
  const double dt = cfg_.dt;
  BlockReaders& readers = block_readers_;
  assert(readers.blocks() == std::size_t(std::max<std::int64_t>(blocks, 0)));
  readers.reset();
  const std::size_t threads = reset_thread_scratch();
  for (ThreadScratch& s : thread_scratch_) {
    s.f.resize(B);
    if constexpr (EffectSet::rotation) s.t.resize(B);
  }
  const PairSources sources{p_.v.data(), p_.w.data(),      p_.R.data(),      p_.inv_m.data(),
                            pairs_.u_s.data(), pairs_.u_r.data(), pairs_.u_t.data()};

  // The pair loop's arrays as plain pointers: through the vectors, their
  // data pointers would be reloaded after every store.
  const Vec3* const x = p_.x.data();
  const double* const R = p_.R.data();
  const std::uint32_t* const start = pairs_.start.data();
  const std::uint32_t* const other = pairs_.other.data();
  const std::uint32_t* const slot_place = slot_place_.data();

  BlockQueue& queue = block_queue_;
  queue.rebalance(std::size_t(std::max<std::int64_t>(blocks, 0)), threads);
#pragma omp parallel if (parallel_step(blocks))
  {
    const std::size_t me = std::size_t(omp_get_thread_num());
    ThreadScratch& scratch = thread_scratch_[me];
    std::size_t b;
    while (queue.next(me, b)) {
      const std::size_t lo = b * B, hi = std::min(n, lo + B);
      // Only b itself left to read b: this thread integrates b when b is done.
      const bool at_once = readers.pending(b) == 1;
      // Both indexed by particle: the scratch's first entry is particle lo's.
      Vec3* const f = at_once ? scratch.f.data() - lo : f_.data();
      Vec3* const t = !EffectSet::rotation ? nullptr : at_once ? scratch.t.data() - lo : t_.data();
      auto integrate = [&](std::size_t a) {
        if (a == b)
          integrate_block_number<EffectSet>(a, f, t);
        else
          integrate_block_number<EffectSet>(a, f_.data(), t_.data());  // a waited for b: its forces are in f_
      };
      for (std::size_t i = lo; i < hi; ++i) {
        f[i] = {};
        if constexpr (EffectSet::rotation) t[i] = {};
      }
      PairBatch batch;
      auto run_batch = [&] {
        gather_lanes<EffectSet>(batch, sources);
        contact_forces<EffectSet>(batch, law_pp_, dt);
        for (int l = 0; l < batch.count; ++l) {
          const std::uint32_t i = batch.i[l], j = batch.j[l], k = batch.k[l], s = batch.slot[l];
          const Vec3 F = batch.F.get(l);
          f[i] += F;
          if constexpr (EffectSet::rotation) t[i] += batch.T_i.get(l);
          if (s == kNoIndex) {
            f[j] -= F;
            if constexpr (EffectSet::rotation) t[j] += batch.T_j.get(l);
          } else {
            cross_F_[s] = F;
            if constexpr (EffectSet::rotation) cross_T_[s] = batch.T_j.get(l);
          }
          if constexpr (EffectSet::sliding) pairs_.u_s[k] = batch.u_s.get(l);
          if constexpr (EffectSet::rolling) pairs_.u_r[k] = batch.u_r.get(l);
          if constexpr (EffectSet::twisting) pairs_.u_t[k] = batch.u_t[l];
        }
        batch.count = 0;
      };
      std::uint32_t slot = cross_start_[b];
      for (std::size_t i = lo; i < hi; ++i) {
        const Vec3 x_i = x[i];
        const double R_i = R[i];
        for (std::uint32_t k = start[i], end = start[i + 1]; k < end; ++k) {
          const std::uint32_t j = other[k];
          const std::uint32_t s = j < hi ? kNoIndex : slot_place[slot++];
          const Vec3 d = x_i - x[j];
          const double reach = R_i + R[j], dist2 = norm2(d);
          if (dist2 >= reach * reach) {  // within the skin, not touching
            pairs_.erase_history(k);
            if (s != kNoIndex) {
              cross_F_[s] = {};
              if constexpr (EffectSet::rotation) cross_T_[s] = {};
            }
            continue;
          }
          const int l = batch.count++;
          batch.k[l] = k;
          batch.i[l] = std::uint32_t(i);
          batch.j[l] = j;
          batch.slot[l] = s;
          batch.d.set(l, d);
          batch.dist2[l] = dist2;
          if (batch.count == kBatch) run_batch();
        }
      }
      run_batch();
      // Mesh forces come last in each particle's sum, as in compute_forces:
      // no pair after particle i's own row adds to f[i].
      if constexpr (EffectSet::mesh) mesh_forces_batched<EffectSet>(b, f, t);
      readers.finished(b, integrate);
    }
  }
  assert(readers.complete());
  finish_step(merged_thread_tallies());
}

[[gnu::always_inline]] inline bool World::mesh_row_far(std::size_t i) {
  const Vec3 x_i = p_.x[i];
  const double R_i = p_.R[i];
  const std::uint32_t k0 = mesh_pairs_.start[i], k1 = mesh_pairs_.start[i + 1];
  bool far = true;
  for (std::uint32_t k = k0; k < k1; ++k) {
    const std::uint32_t e = mesh_pairs_.other[k];
    far &= plane_far(x_i, R_i, mesh_.elements[e], face_n_[e]);
  }
  if (far)
    for (std::uint32_t k = k0; k < k1; ++k) mesh_pairs_.erase_history(k);
  return far;
}

// Particle i against the mesh: every candidate's geometry first, ghost
// touches dropped (their springs passed on to the touch that covers them when
// that one is new), then law(touch, springs) on each of the rest, in order.
template <class EffectSet, class Law>
void World::mesh_touches(std::size_t i, Law&& law) {
  constexpr int kMaxTouches = 32;
  union Slot {  // storage left uninitialised: the touches are filled as found
    MeshTouch t;
    Slot() {}
  } slots[kMaxTouches];
  MeshTouch* const touch = &slots[0].t;
  static_assert(sizeof(Slot) == sizeof(MeshTouch));
  int n = 0;
  const Vec3 x_i = p_.x[i];
  const double R_i = p_.R[i];
  for (std::uint32_t k = mesh_pairs_.start[i]; k < mesh_pairs_.start[i + 1]; ++k) {
    const std::uint32_t e = mesh_pairs_.other[k];
    const Element& el = mesh_.elements[e];
    const bool far = plane_far(x_i, R_i, el, face_n_[e]);
    MeshTouch& t = touch[n < kMaxTouches ? n : kMaxTouches - 1];
    if (far || n == kMaxTouches || !mesh_touch(x_i, R_i, p_.inv_m[i], el, t)) {
      mesh_pairs_.erase_history(k);  // no contact (or beyond the touches one sphere can have)
      continue;
    }
    if (const int sides = mesh_.groups[el.group].sides; sides != 0 && norm2(face_n_[e]) > 0)
      one_sided_geometry(x_i, R_i, el.radius, double(sides) * face_n_[e], t);
    t.k = k;
    t.e = e;
    t.covered_by = -1;
    ++n;
  }
  if (n > 1) resolve_ghost_touches(touch, n, mesh_, 1e-9 * R_i);
  for (int a = 0; a < n; ++a) {
    const MeshTouch& t = touch[a];
    if (t.covered_by < 0) continue;
    const std::uint32_t keep = touch[covering_touch(touch, a)].k;
    if constexpr (EffectSet::sliding)
      if (norm2(mesh_pairs_.u_s[keep]) == 0) mesh_pairs_.u_s[keep] = mesh_pairs_.u_s[t.k];
    if constexpr (EffectSet::rolling)
      if (norm2(mesh_pairs_.u_r[keep]) == 0) mesh_pairs_.u_r[keep] = mesh_pairs_.u_r[t.k];
    if constexpr (EffectSet::twisting)
      if (mesh_pairs_.u_t[keep] == 0) mesh_pairs_.u_t[keep] = mesh_pairs_.u_t[t.k];
    mesh_pairs_.erase_history(t.k);
  }
  for (int a = 0; a < n; ++a) {
    MeshTouch& t = touch[a];
    if (t.covered_by >= 0) continue;
    law(t);
  }
}

template <class EffectSet>
void World::mesh_forces(std::size_t i, Vec3& f_i, Vec3& t_i) {
  mesh_touches<EffectSet>(i, [&](const MeshTouch& t) {
    const MeshGroup& group = mesh_.groups[mesh_.elements[t.e].group];
    const Vec3 v_wall = surface_velocity(group, t.c);
    ContactSprings springs;
    if constexpr (EffectSet::sliding) springs.u_s = &mesh_pairs_.u_s[t.k];
    if constexpr (EffectSet::rolling) springs.u_r = &mesh_pairs_.u_r[t.k];
    if constexpr (EffectSet::twisting) springs.u_t = &mesh_pairs_.u_t[t.k];
    const ContactResult res =
        contact_force<EffectSet>(t.g, law_pw_, p_.v[i] - v_wall, p_.w[i], group.angular_velocity, cfg_.dt, springs);
    f_i += res.F;
    if constexpr (EffectSet::rotation) t_i += res.T_i;
  });
}

// The mesh forces of the particles of a block through wall batches, added to f
// and t in the order mesh_forces would add them.
template <class EffectSet>
void World::mesh_forces_batched(std::size_t block, Vec3* f, Vec3* t) {
  WallBatch b;
  auto run = [&] {
    wall_forces<EffectSet>(b, law_pw_, cfg_.dt);
    for (int l = 0; l < b.count; ++l) {
      const std::uint32_t i = b.i[l], k = b.k[l];
      f[i] += b.F.get(l);
      if constexpr (EffectSet::rotation) t[i] += b.T_i.get(l);
      if constexpr (EffectSet::sliding) mesh_pairs_.u_s[k] = b.u_s.get(l);
      if constexpr (EffectSet::rolling) mesh_pairs_.u_r[k] = b.u_r.get(l);
      if constexpr (EffectSet::twisting) mesh_pairs_.u_t[k] = b.u_t[l];
    }
    b.count = 0;
  };
  // Rows whose particle has not moved far enough since the build to reach
  // any candidate have nothing to do (mesh_row_gaps); none while the mesh
  // moves (its faces are then no longer where the gaps were measured).
  const double moved_since_build = mesh_moved_bound();
  for (std::size_t r = block_mesh_row_[block]; r < block_mesh_row_[block + 1]; ++r) {
    if (mesh_row_gap_[r] > moved_since_build) continue;
    const std::size_t i = mesh_rows_[r];
    if (mesh_row_far(i)) continue;  // no call, no touch slots
    mesh_touches<EffectSet>(i, [&](const MeshTouch& t) {
      const MeshGroup& group = mesh_.groups[mesh_.elements[t.e].group];
      const int l = b.count++;
      b.i[l] = std::uint32_t(i);
      b.k[l] = t.k;
      b.set_geometry(l, t.g);
      b.dv.set(l, p_.v[i] - surface_velocity(group, t.c));
      if constexpr (EffectSet::rotation) b.w_i.set(l, p_.w[i]), b.w_j.set(l, group.angular_velocity);
      if constexpr (EffectSet::sliding) b.u_s.set(l, mesh_pairs_.u_s[t.k]);
      if constexpr (EffectSet::rolling) b.u_r.set(l, mesh_pairs_.u_r[t.k]);
      if constexpr (EffectSet::twisting) b.u_t[l] = mesh_pairs_.u_t[t.k];
      if (b.count == kBatch) run();
    });
  }
  run();
}

template <class EffectSet>
void World::integrate() {
  const std::int64_t blocks = std::int64_t(cross_start_.size()) - 1;
  reset_thread_scratch();
#pragma omp parallel for schedule(static) if (parallel_step(blocks))
  for (std::int64_t b = 0; b < blocks; ++b) integrate_block_number<EffectSet>(std::size_t(b), f_.data(), t_.data());
  finish_step(merged_thread_tallies());
}

// Block b, with the orientation setting of the run, its extremes into the
// calling thread's tally.
template <class EffectSet>
void World::integrate_block_number(std::size_t b, Vec3* f, Vec3* t) {
  MotionTally& tally = thread_scratch_[std::size_t(omp_get_thread_num())].tally;
  if (cfg_.orientation)
    integrate_block<EffectSet, true>(b, f, t, tally);
  else
    integrate_block<EffectSet, false>(b, f, t, tally);
}

// Block b, particles [lo, hi): the reactions left in slots by earlier blocks
// (in slot order) added to f and t, then semi-implicit Euler; the extremes of their
// motion go into tally. The translation and the spin run over the particle
// arrays, the rotation (with orientation) kLanes particles at a time.
template <class EffectSet, bool kOrientation>
void World::integrate_block(std::size_t b, Vec3* f, Vec3* t, MotionTally& tally) {
  const std::size_t B = block_size_;
  const std::size_t lo = b * B, hi = std::min(p_.size(), lo + B);
  const double dt = cfg_.dt;
  add_cross_reactions<EffectSet>(block_place_[b], block_place_[b + 1], f, t);
  const MotionArrays a{p_.x.data(), p_.v.data(),   p_.w.data(),     f,               t,
                       x_built_.data(), p_.R.data(), p_.inv_m.data(), p_.inv_I.data(), drag_coeff_};
  const int outside = tally.outside;
  advance_translations<EffectSet>(a, lo, hi, cfg_.gravity, dt, cfg_.domain, tally, track_);
  if (tally.outside != outside)
    for (std::size_t i = lo; i < hi; ++i) escaped_[i] |= !cfg_.domain.contains(p_.x[i]);
  if constexpr (EffectSet::rotation && !kOrientation) advance_spins<EffectSet>(a, lo, hi, dt);
  if constexpr (EffectSet::rotation && kOrientation) {
    for (std::size_t i0 = lo; i0 < hi; i0 += kLanes) {
      RotationLanes s;
      const int m = int(std::min<std::size_t>(kLanes, hi - i0));
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t i = i0 + (l < m ? l : 0);  // spare lanes repeat i0, dropped
        s.w.set(l, p_.w[i]);
        s.q.set(l, p_.q[i]);
        s.T.set(l, t[i]);
        s.inv_I[l] = p_.inv_I[i];
        s.gamma_v[l] = drag_rate<EffectSet>(drag_coeff_, p_.R[i], p_.inv_m[i]);
      }
      advance_rotation_lanes<EffectSet>(s, dt);
      for (int l = 0; l < m; ++l) {
        const std::size_t i = i0 + l;
        if (s.large_angle[l]) {  // from the old q and w, still in the lanes
          advance_rotation<EffectSet>(p_.q[i], p_.w[i], s.T.get(l) * s.inv_I[l], s.gamma_v[l], dt);
        } else {
          p_.q[i] = s.q_new.get(l);
          p_.w[i] = s.w_new.get(l);
        }
      }
    }
  }
}

template <class EffectSet>
void World::add_cross_reactions(std::size_t first, std::size_t last, Vec3* f, Vec3* t) const {
  for (std::size_t k = first; k < last; ++k) {
    const std::uint32_t i = cross_owner_[k];
    f[i] -= cross_F_[k];
    if constexpr (EffectSet::rotation) t[i] += cross_T_[k];
  }
}

std::size_t World::mesh_rows_out_of_reach() const {
  const double bound = mesh_moved_bound();
  return std::size_t(std::count_if(mesh_row_gap_.begin(), mesh_row_gap_.end(), [&](double g) { return g > bound; }));
}

bool World::parallel_step(std::int64_t blocks) const {
  return blocks > 1 && p_.size() >= std::size_t(std::max(0, cfg_.parallel_min));
}

std::size_t World::reset_thread_scratch() {
  const std::size_t threads = std::size_t(std::max(1, omp_get_max_threads()));
  if (thread_scratch_.size() < threads) thread_scratch_.resize(threads);
  for (ThreadScratch& s : thread_scratch_) s.tally = MotionTally{};
  return threads;
}

MotionTally World::merged_thread_tallies() const {
  MotionTally all;
  for (const ThreadScratch& s : thread_scratch_) all.merge(s.tally);  // extremes and a count: any order
  return all;
}

void World::finish_step(const MotionTally& tally) {
  max_speed_ = std::sqrt(tally.speed2);
  // Did some particle move more than half its radius? Only when the fastest
  // one could have (against the smallest radius) are the particles checked.
  const double dt = cfg_.dt;
  if (tally.speed2 * dt * dt > 0.25 * r_small_ * r_small_) {
    bool fast = false;
    for (std::size_t i = 0; i < p_.size(); ++i) fast |= norm2(p_.v[i]) * dt * dt > 0.25 * p_.R[i] * p_.R[i];
    if (fast) ++tunnelling_steps_;
  }
  // A pair's separation has changed by at most twice the largest
  // displacement, and by at most |hi - lo|: both x_i - x_built_i and
  // x_j - x_built_j lie in the box [lo, hi]. Particles that move together
  // (a falling column) keep their list. A static wall, though, is passed by
  // a particle's own displacement.
  auto pairs_moved_of = [](const MotionTally& t) {
    return std::min(2 * std::sqrt(t.moved2), std::sqrt(norm2(t.hi - t.lo)));
  };
  const bool walls = cfg_.effects & kMesh;
  const double limit = cfg_.skin * (1 - 1e-9);
  const double step = step_drift();
  if (track_) {
    moved_exact_ = std::sqrt(tally.moved2);
    pairs_moved_exact_ = pairs_moved_of(tally);
    drift_ = 0;
  } else {
    // This step moved no particle further than dt |v|max, up to the
    // roundings of dt v and of x + dt v (eps of the largest coordinate).
    drift_ += step;
    // Beyond the bounds the skin may be used up: measure, as tracking would
    // have (written so that a NaN measures too).
    if (!(pairs_moved_exact_ + kPairDrift * drift_ <= limit && (!walls || moved_exact_ + drift_ <= limit))) {
      const MotionTally t = displacement_tally();
      moved_exact_ = std::sqrt(t.moved2);
      pairs_moved_exact_ = pairs_moved_of(t);
      drift_ = 0;
    }
  }
  // With drift_ 0 these are the measured values; otherwise bounds on them
  // below the skin, which give the measured values' answer (no rebuild).
  const double pairs_moved = pairs_moved_exact_ + kPairDrift * drift_;
  if (pairs_moved > cfg_.skin) need_rebuild_ = true;
  if (walls && moved() > cfg_.skin) need_rebuild_ = true;
  // The next step measures the displacements when eight more steps like this
  // one could use up the skin, or when the mesh moves (move_mesh compares
  // with moved(), which must then be measured). Either way the lists are
  // rebuilt at the same steps; skipping saves reading x_built.
  const double ahead = 8 * step;
  track_ = mesh_moves() || !(pairs_moved + kPairDrift * ahead <= limit && (!walls || moved() + ahead <= limit));
  if (tally.outside) remove_escaped();
}

double World::step_drift() const {
  const double eps = std::numeric_limits<double>::epsilon();
  return cfg_.dt * max_speed_ * (1 + 1e-12) + 8 * eps * cfg_.domain.extent();
}

MotionTally World::displacement_tally() const {
  const std::int64_t n = std::int64_t(p_.size());
  double moved2 = 0, lo_x = MotionTally::kHuge, lo_y = lo_x, lo_z = lo_x, hi_x = -lo_x, hi_y = hi_x, hi_z = hi_x;
#pragma omp parallel for schedule(static) if (n > kParallelMin) \
    reduction(max : moved2, hi_x, hi_y, hi_z) reduction(min : lo_x, lo_y, lo_z)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 moved = p_.x[i] - x_built_[i];
    moved2 = std::max(moved2, norm2(moved));
    lo_x = std::min(lo_x, moved.x), lo_y = std::min(lo_y, moved.y), lo_z = std::min(lo_z, moved.z);
    hi_x = std::max(hi_x, moved.x), hi_y = std::max(hi_y, moved.y), hi_z = std::max(hi_z, moved.z);
  }
  MotionTally t;
  t.moved2 = moved2;
  t.lo = {lo_x, lo_y, lo_z};
  t.hi = {hi_x, hi_y, hi_z};
  return t;
}

template <unsigned E>
void World::step_impl() {
  using EffectSet = Effects<E>;
  if (cfg_.batched) {
    step_batched<EffectSet>();
  } else {
    compute_forces<EffectSet>();
    integrate<EffectSet>();
  }
  if constexpr (EffectSet::mesh) move_mesh();
  time_ += cfg_.dt;
  ++step_count_;
}

template <unsigned E>
void World::forces_impl() {
  using EffectSet = Effects<E>;
  compute_forces<EffectSet>();
  add_cross_reactions<EffectSet>(0, cross_owner_.size(), f_.data(), t_.data());
}

World::Forces World::forces() const {
  static constexpr auto table = make_table<false>(std::make_index_sequence<kAllEffects + 1>{});
  World w = *this;
  if (w.need_rebuild_) w.rebuild(false);  // not sorted: the particles keep their indices
  (w.*table[w.cfg_.effects])();
  if (!(cfg_.effects & kRotation)) w.t_.assign(w.p_.size(), Vec3{});
  return {std::move(w.f_), std::move(w.t_)};
}

void World::step() {
  static constexpr auto table = make_table<true>(std::make_index_sequence<kAllEffects + 1>{});
  const bool sort = rebuilds_ == 0 || step_count_ - last_sort_ >= cfg_.sort_interval;
  if (need_rebuild_ || sort) rebuild(sort);
  (this->*table[cfg_.effects])();
}

}  // namespace tinydem
