// The integrator of integrator.hpp over many particles at once, laid out so
// that the compiler vectorises it. Every particle gets the operations of
// advance_translation, advance_spin and advance_rotation in the same order
// (no FMA contraction: -ffp-contract=off), so its result bit for bit.
//  - Translation and spin run straight over the particle arrays (their x, y,
//    z triples are unpicked by vector permutes).
//  - The rotation, most of the integrator's arithmetic, is copied into lanes
//    first. It uses the series branch of D(theta) in every lane; lanes whose
//    angle is too large for it are flagged, and the caller redoes them with
//    advance_rotation.
#pragma once
#include <algorithm>
#include <cstddef>

#include "solver/integrator.hpp"
#include "solver/fast/lanes.hpp"

namespace tinydem {

constexpr int kLanes = 32;

struct RotationLanes {
  // in: angular velocity, summed torque, orientation
  Lanes3<kLanes> w, T;
  LanesQuat<kLanes> q;
  double inv_I[kLanes], gamma_v[kLanes];
  // out: the new orientation and angular velocity
  Lanes3<kLanes> w_new;
  LanesQuat<kLanes> q_new;
  long long large_angle[kLanes];  // nonzero: q_new and w_new of this lane are to be redone by advance_rotation
};

template <class EffectSet>
[[gnu::flatten]] inline void advance_rotation_lanes(RotationLanes& s, double dt) {
  for (int l = 0; l < kLanes; ++l) {
    const Vec3 w = s.w.get(l);
    const Vec3 alpha = angular_acceleration<EffectSet>(s.T.get(l) * s.inv_I[l], w, s.gamma_v[l]);
    const Vec3 theta_w = 0.5 * dt * w, theta_a = (0.25 * dt * dt) * alpha;
    s.large_angle[l] = !((norm2(theta_w) < kSmallHalfAngle2) & (norm2(theta_a) < kSmallHalfAngle2));
    s.q_new.set(l, renormalized(half_angle_rotation_small(theta_a) * (half_angle_rotation_small(theta_w) * s.q.get(l))));
    s.w_new.set(l, w + dt * alpha);
  }
}

// What the translations of a step leave for World::finish_step.
struct MotionTally {
  static constexpr double kHuge = 1e300;
  double moved2 = 0, speed2 = 0;  // largest |x - x_built|^2 and |v|^2
  Vec3 lo{kHuge, kHuge, kHuge}, hi{-kHuge, -kHuge, -kHuge};  // componentwise extremes of x - x_built
  int outside = 0;                // particles that ended outside the domain (NaN among them)

  void merge(const MotionTally& o) {
    moved2 = std::max(moved2, o.moved2);
    speed2 = std::max(speed2, o.speed2);
    lo = {std::min(lo.x, o.lo.x), std::min(lo.y, o.lo.y), std::min(lo.z, o.lo.z)};
    hi = {std::max(hi.x, o.hi.x), std::max(hi.y, o.hi.y), std::max(hi.z, o.hi.z)};
    outside += o.outside;
  }
};

// The state a run of particles [lo, hi) is advanced in, and what it reads.
struct MotionArrays {
  Vec3 *x, *v, *w;
  const Vec3 *f, *t, *x_built;
  const double *R, *inv_m, *inv_I;
  double drag;  // 6 pi eta: gamma_v = drag R inv_m
};

// gamma_v = 6 pi eta R / m.
template <class EffectSet>
inline double drag_rate(double drag, double R, double inv_m) {
  if constexpr (EffectSet::drag) return drag * R * inv_m;
  return 0;
}

// advance_translation for particles [lo, hi), a = F/m + g, with the extremes
// of their motion in tally: the largest speed and the particles outside the
// domain always, the displacements since the list build (x - x_built) only
// with kTrack. Maxima, minima and counts do not depend on the order they are
// taken in, so the reductions may be vectorised too.
template <class EffectSet, bool kTrack>
inline void translations(const MotionArrays& a, std::size_t lo, std::size_t hi, const Vec3& g, double dt,
                         const Box& domain, MotionTally& tally) {
  double moved2 = tally.moved2, speed2 = tally.speed2;
  double lo_x = tally.lo.x, lo_y = tally.lo.y, lo_z = tally.lo.z, hi_x = tally.hi.x, hi_y = tally.hi.y, hi_z = tally.hi.z;
  int outside = 0;
  // The arrays in restrict locals: read through `a`, they would be reloaded
  // every iteration and the loads turned into gathers.
  Vec3* __restrict x_ = a.x;
  Vec3* __restrict v_ = a.v;
  const Vec3* __restrict f_ = a.f;
  const Vec3* __restrict x_built = a.x_built;
  const double* __restrict inv_m = a.inv_m;
  const double* __restrict R = a.R;
  const double drag = a.drag;
#pragma omp simd reduction(max : moved2, speed2, hi_x, hi_y, hi_z) reduction(min : lo_x, lo_y, lo_z) reduction(+ : outside)
  for (std::size_t i = lo; i < hi; ++i) {
    // Component by component: a whole-Vec3 copy would keep the loop scalar.
    Vec3 x{x_[i].x, x_[i].y, x_[i].z}, v{v_[i].x, v_[i].y, v_[i].z};
    const Vec3 f{f_[i].x, f_[i].y, f_[i].z};
    advance_translation<EffectSet>(x, v, f * inv_m[i] + g, drag_rate<EffectSet>(drag, R[i], inv_m[i]), dt);
    x_[i].x = x.x, x_[i].y = x.y, x_[i].z = x.z;
    v_[i].x = v.x, v_[i].y = v.y, v_[i].z = v.z;
    if constexpr (kTrack) {
      const Vec3 moved{x.x - x_built[i].x, x.y - x_built[i].y, x.z - x_built[i].z};
      moved2 = std::max(moved2, norm2(moved));
      lo_x = std::min(lo_x, moved.x), lo_y = std::min(lo_y, moved.y), lo_z = std::min(lo_z, moved.z);
      hi_x = std::max(hi_x, moved.x), hi_y = std::max(hi_y, moved.y), hi_z = std::max(hi_z, moved.z);
    }
    speed2 = std::max(speed2, norm2(v));
    outside += !domain.contains(x);
  }
  tally.moved2 = moved2;
  tally.speed2 = speed2;
  tally.lo = {lo_x, lo_y, lo_z};
  tally.hi = {hi_x, hi_y, hi_z};
  tally.outside += outside;
}

// translations, with or without the displacements (World::finish_step
// says which a step needs: without, x_built is not read at all).
template <class EffectSet>
inline void advance_translations(const MotionArrays& a, std::size_t lo, std::size_t hi, const Vec3& g, double dt,
                                 const Box& domain, MotionTally& tally, bool track) {
  if (track)
    translations<EffectSet, true>(a, lo, hi, g, dt, domain, tally);
  else
    translations<EffectSet, false>(a, lo, hi, g, dt, domain, tally);
}

// advance_spin for particles [lo, hi): w alone, for runs that do not track q.
template <class EffectSet>
inline void advance_spins(const MotionArrays& a, std::size_t lo, std::size_t hi, double dt) {
  Vec3* __restrict w_ = a.w;
  const Vec3* __restrict t_ = a.t;
  const double* __restrict inv_I = a.inv_I;
  const double* __restrict inv_m = a.inv_m;
  const double* __restrict R = a.R;
  const double drag = a.drag;
#pragma omp simd
  for (std::size_t i = lo; i < hi; ++i) {
    Vec3 w{w_[i].x, w_[i].y, w_[i].z};
    const Vec3 t{t_[i].x, t_[i].y, t_[i].z};
    advance_spin<EffectSet>(w, t * inv_I[i], drag_rate<EffectSet>(drag, R[i], inv_m[i]), dt);
    w_[i].x = w.x, w_[i].y = w.y, w_[i].z = w.z;
  }
}

}  // namespace tinydem
