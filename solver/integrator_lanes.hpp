// The rotation update of integrator.hpp for kLanes particles at once, laid
// out in plain arrays so that the compiler vectorises it (the quaternion
// update is most of the integrator's arithmetic; the translation is cheaper
// done particle by particle, without moving the state into lanes). Every
// lane does the operations of advance_rotation in the same order (no FMA
// contraction: -ffp-contract=off), so each particle gets its result bit for
// bit. The update uses the series branch of D(theta) in every lane; lanes
// whose angle is too large for it are flagged, and the caller redoes them
// with advance_rotation.
#pragma once
#include "integrator.hpp"
#include "lanes.hpp"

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

template <class Fx>
[[gnu::flatten]] inline void advance_rotation_lanes(RotationLanes& s, double dt) {
  for (int l = 0; l < kLanes; ++l) {
    const Vec3 w = s.w.get(l);
    const Vec3 alpha = angular_acceleration<Fx>(s.T.get(l) * s.inv_I[l], w, s.gamma_v[l]);
    const Vec3 theta_w = 0.5 * dt * w, theta_a = (0.25 * dt * dt) * alpha;
    s.large_angle[l] = !((norm2(theta_w) < kSmallHalfAngle2) & (norm2(theta_a) < kSmallHalfAngle2));
    s.q_new.set(l, renormalized(half_angle_rotation_small(theta_a) * (half_angle_rotation_small(theta_w) * s.q.get(l))));
    s.w_new.set(l, w + dt * alpha);
  }
}

}  // namespace tinydem
