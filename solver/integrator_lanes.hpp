// The integrator of integrator.hpp for kLanes particles at once, laid out in
// plain arrays so that the compiler vectorises it. Every lane does the same
// operations in the same order as advance_translation and advance_rotation
// (no FMA contraction: -ffp-contract=off), so each particle gets their result
// bit for bit. The quaternion update uses the series branch of D(theta) in
// every lane; lanes whose angle is too large for it are flagged, and the
// caller redoes them with advance_rotation.
#pragma once
#include "integrator.hpp"
#include "lanes.hpp"

namespace tinydem {

constexpr int kLanes = 8;

struct IntegratorLanes {
  // in: state, summed force and torque, positions at the last list build
  Lanes3<kLanes> x, v, w, F, T, x_built;
  LanesQuat<kLanes> q;
  double inv_m[kLanes], inv_I[kLanes], gamma_v[kLanes], R[kLanes];
  // out: the new state (x and v in place), |x - x_built|^2, |v|^2
  Lanes3<kLanes> w_new;
  LanesQuat<kLanes> q_new;
  double moved2[kLanes], v2[kLanes];
  long long large_angle[kLanes];  // nonzero: q_new and w_new of this lane are to be redone by advance_rotation
  long long fast[kLanes];         // nonzero: moved more than half its radius (a tunnelling hazard)
  long long outside[kLanes];      // nonzero: left the domain (or not finite)
};

template <class Fx>
[[gnu::flatten]] inline void advance_lanes(IntegratorLanes& s, const Vec3& gravity, const Box& domain, double dt) {
  for (int l = 0; l < kLanes; ++l) {
    Vec3 x = s.x.get(l), v = s.v.get(l);
    advance_translation<Fx>(x, v, s.F.get(l) * s.inv_m[l] + gravity, s.gamma_v[l], dt);
    s.x.set(l, x);
    s.v.set(l, v);
    s.moved2[l] = norm2(x - s.x_built.get(l));
    s.v2[l] = norm2(v);
    s.fast[l] = s.v2[l] * dt * dt > 0.25 * s.R[l] * s.R[l];
    const bool inside = (x.x >= domain.lo.x) & (x.y >= domain.lo.y) & (x.z >= domain.lo.z) & (x.x <= domain.hi.x) &
                        (x.y <= domain.hi.y) & (x.z <= domain.hi.z);
    s.outside[l] = !inside;
    if constexpr (Fx::rotation) {
      const Vec3 w = s.w.get(l);
      const Vec3 alpha = angular_acceleration<Fx>(s.T.get(l) * s.inv_I[l], w, s.gamma_v[l]);
      const Vec3 theta_w = 0.5 * dt * w, theta_a = (0.25 * dt * dt) * alpha;
      s.large_angle[l] = !((norm2(theta_w) < kSmallHalfAngle2) & (norm2(theta_a) < kSmallHalfAngle2));
      s.q_new.set(l, renormalized(half_angle_rotation_small(theta_a) * (half_angle_rotation_small(theta_w) * s.q.get(l))));
      s.w_new.set(l, w + dt * alpha);
    }
  }
}

}  // namespace tinydem
