// One time step, in phases. The plain path, the place to start reading:
//   update_neighbours  rebuild the candidate lists when stale (section 12)
//   compute_forces     for each pair: geometry, law, accumulate; then each
//                      particle against the mesh (sections 3-9)
//   integrate          for each particle: semi-implicit Euler (section 10)
//   check_lists        schedule a rebuild when the skin is used up, remove
//                      the particles that left the domain
//   move_mesh          moving mesh groups advance
// (sections of docs/physics.md). WorldConfig::batched runs step_batched
// instead of compute_forces, integrate and check_lists: the same sums in
// the same order, over blocks on threads (solver/fast/step_batched.hpp).
#include <algorithm>
#include <cmath>
#include <utility>

#include "solver/contact.hpp"
#include "solver/effects.hpp"
#include "solver/integrator.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/world.hpp"

namespace tinydem {

void World::step() {
  update_neighbours();
  if (config_.batched) {
    step_batched();
  } else {
    compute_forces();
    check_lists(integrate());
  }
  if (config_.effects & kMesh) move_mesh();
  time_ += config_.dt;
  ++step_count_;
}

void World::update_neighbours() {
  const bool sort = rebuilds_ == 0 || step_count_ - last_sort_ >= config_.sort_interval;
  if (need_rebuild_ || sort) rebuild(sort);
}

void World::compute_forces() {
  // Periodic or not is chosen here, once per step: a run without periodic
  // axes runs the force loop it always did, compiled as it always was.
  if (config_.periodic)
    with_effect_set(config_.effects, [this](auto effects) { compute_forces<decltype(effects), true>(); });
  else
    with_effect_set(config_.effects, [this](auto effects) { compute_forces<decltype(effects), false>(); });
}

World::Motion World::integrate() {
  return with_effect_set(config_.effects, [this](auto effects) {
    using Motion = MotionEffects<decltype(effects)>;  // the integrator reads rotation and drag alone
    return config_.orientation ? integrate<Motion, true>() : integrate<Motion, false>();
  });
}

// Forces and torques of every contact into force_ and torque_
// (docs/physics.md sections 3-9), summed in the order block_size_ fixes.
// With kPeriodic each pair's separation is taken to the image of j its
// list entry names (section 12.3).
template <class EffectSet, bool kPeriodic>
void World::compute_forces() {
  const Particles& p = particles_;
  const std::size_t n = p.size();
  const double dt = config_.dt;
  const Vec3 n_coincident{0, 0, 1};
  constexpr bool kSprings = EffectSet::sliding || EffectSet::rolling || EffectSet::twisting;
  force_.assign(n, Vec3{});
  if constexpr (EffectSet::rotation) torque_.assign(n, Vec3{});
  later_reaction_F_.resize(pairs_.size());
  if constexpr (EffectSet::rotation) later_reaction_T_.resize(pairs_.size());
  auto in_later_block = [&](std::size_t i, std::size_t j) { return j / block_size_ > i / block_size_; };

  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.other[k];
      ContactResult res;  // zero unless they touch
      Vec3 d = p.x[i] - p.x[j];
      if constexpr (kPeriodic) d += images_.shift[pairs_.image[k]];
      const double reach = p.R[i] + p.R[j], dist2 = norm2(d);
      if (dist2 < reach * reach) {
        const ContactGeometry g =
            contact_geometry<Partner::Sphere>(d, dist2, p.R[i], p.R[j], p.inv_m[i], p.inv_m[j], n_coincident);
        ContactSprings springs;
        constexpr SpringLayout kLayout = SpringLayout::of(EffectSet::bits);
        SpringEntry u;  // the pair's springs, read from the pool and written back
        std::uint32_t e = kNoIndex;
        if constexpr (kSprings) {
          e = pairs_.slot[k];
          if (e == kNoIndex) e = pairs_.slot[k] = springs_.add();  // it begins to touch: springs from zero
          u = kLayout.load(springs_.at(e));
          if constexpr (EffectSet::sliding) springs.u_s = &u.u_s;
          if constexpr (EffectSet::rolling) springs.u_r = &u.u_r;
          if constexpr (EffectSet::twisting) springs.u_t = &u.u_t;
        }
        // The law of the two materials (section 4.4).
        res = contact_force<EffectSet>(g, law_between(i, j), p.v[i] - p.v[j], p.w[i], p.w[j], dt, springs);
        if constexpr (kSprings) kLayout.store(springs_.at(e), u);
      } else {
        if constexpr (kSprings) pairs_.slot[k] = kNoIndex;  // within the skin, not touching: springs dropped
      }
      force_[i] += res.F;
      if constexpr (EffectSet::rotation) torque_[i] += res.T_i;
      if (!in_later_block(i, j)) {
        force_[j] -= res.F;
        if constexpr (EffectSet::rotation) torque_[j] += res.T_j;
      } else {
        later_reaction_F_[k] = res.F;
        if constexpr (EffectSet::rotation) later_reaction_T_[k] = res.T_j;
      }
    }
  }
  if constexpr (EffectSet::mesh)
    for (std::size_t i = 0; i < n; ++i) mesh_forces<EffectSet, kPeriodic>(i);
  // The reactions on particles of later blocks, last, in pair order.
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.other[k];
      if (!in_later_block(i, j)) continue;
      force_[j] -= later_reaction_F_[k];
      if constexpr (EffectSet::rotation) torque_[j] += later_reaction_T_[k];
    }
}

// Particle i against the mesh (docs/physics.md sections 3-9): a wall takes
// no reaction. Meshes are not imaged: kPeriodic changes nothing here, but
// gives each variant of compute_forces its own copy, so that the one of
// runs without periodic axes is compiled (inlined) exactly as it was
// before periodic runs existed, and keeps its bits.
template <class EffectSet, bool kPeriodic>
void World::mesh_forces(std::size_t i) {
  const Particles& p = particles_;
  for_each_mesh_touch<EffectSet>(i, p, mesh_, face_n_, mesh_pairs_, [&](const MeshTouch& t) {
    const MeshGroup& group = mesh_.groups[mesh_.elements[t.e].group];
    const Vec3 v_wall = surface_velocity(group, t.c);
    ContactSprings springs;
    if constexpr (EffectSet::sliding) springs.u_s = &mesh_pairs_.u_s[t.k];
    if constexpr (EffectSet::rolling) springs.u_r = &mesh_pairs_.u_r[t.k];
    if constexpr (EffectSet::twisting) springs.u_t = &mesh_pairs_.u_t[t.k];
    const ContactResult res = contact_force<EffectSet>(t.g, wall_law_of(i, t.e), p.v[i] - v_wall, p.w[i],
                                                       group.angular_velocity, config_.dt, springs);
    force_[i] += res.F;
    if constexpr (EffectSet::rotation) torque_[i] += res.T_i;
  });
}

// Semi-implicit Euler on every particle (docs/physics.md section 10), with
// the extremes of their motion since the list build.
template <class EffectSet, bool kOrientation>
World::Motion World::integrate() {
  Particles& p = particles_;
  const double dt = config_.dt;
  Motion m;
  const double huge = 1e300;
  m.lo = {huge, huge, huge};
  m.hi = -m.lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double gamma_v = EffectSet::drag ? drag_coeff_ * p.R[i] * p.inv_m[i] : 0.0;  // Stokes: 6 pi eta R / m
    advance_translation<EffectSet>(p.x[i], p.v[i], force_[i] * p.inv_m[i] + config_.gravity, gamma_v, dt);
    if constexpr (EffectSet::rotation && kOrientation)
      advance_rotation<EffectSet>(p.q[i], p.w[i], torque_[i] * p.inv_I[i], gamma_v, dt);
    if constexpr (EffectSet::rotation && !kOrientation)
      advance_spin<EffectSet>(p.w[i], torque_[i] * p.inv_I[i], gamma_v, dt);

    const Vec3 moved = p.x[i] - x_built_[i];
    m.moved2 = std::max(m.moved2, norm2(moved));
    m.lo = {std::min(m.lo.x, moved.x), std::min(m.lo.y, moved.y), std::min(m.lo.z, moved.z)};
    m.hi = {std::max(m.hi.x, moved.x), std::max(m.hi.y, moved.y), std::max(m.hi.z, moved.z)};
    m.speed2 = std::max(m.speed2, norm2(p.v[i]));
    if (!escape_box_.contains(p.x[i])) escaped_[i] = 1, ++m.outside;
  }
  return m;
}

// The lists stay valid while no pair's separation can have shrunk by more
// than the skin (docs/physics.md section 12): it has changed by at most
// twice the largest displacement, and by at most |hi - lo| (both x_i -
// x_built_i and x_j - x_built_j lie in the box [lo, hi]: particles that
// move together keep their list). A static wall is passed by a particle's
// own displacement.
void World::check_lists(const Motion& m) {
  max_speed_ = std::sqrt(m.speed2);
  count_tunnelling(m.speed2);
  moved_ = std::sqrt(m.moved2);
  const double pairs_moved = std::min(2 * moved_, std::sqrt(norm2(m.hi - m.lo)));
  if (pairs_moved > config_.skin) need_rebuild_ = true;
  if ((config_.effects & kMesh) && moved_ > config_.skin) need_rebuild_ = true;
  if (m.outside) remove_escaped();
}

// Did some particle move more than half its radius (docs/physics.md section
// 11)? Only when the fastest one could have (against the smallest radius)
// are the particles checked.
void World::count_tunnelling(double speed2) {
  const Particles& p = particles_;
  const double dt = config_.dt;
  if (speed2 * dt * dt > 0.25 * smallest_radius_ * smallest_radius_) {
    bool fast = false;
    for (std::size_t i = 0; i < p.size(); ++i) fast |= norm2(p.v[i]) * dt * dt > 0.25 * p.R[i] * p.R[i];
    if (fast) ++tunnelling_steps_;
  }
}

World::Forces World::forces() const {
  World w = *this;
  if (w.need_rebuild_) w.rebuild(false);  // not sorted: the particles keep their indices
  w.compute_forces();
  if (!(config_.effects & kRotation)) w.torque_.assign(w.particles_.size(), Vec3{});
  return {std::move(w.force_), std::move(w.torque_)};
}

}  // namespace tinydem
