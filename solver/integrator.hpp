// Semi-implicit Euler and the quaternion update (docs/physics.md sections 2 and 10).
#pragma once
#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

// v <- v + dt a, then x <- x + dt v (the new v). a_ext = g + F/m; drag adds -gamma_v v.
template <class EffectSet>
inline void advance_translation(Vec3& x, Vec3& v, const Vec3& a_ext, double gamma_v, double dt) {
  Vec3 a = a_ext;
  if constexpr (EffectSet::drag) a -= gamma_v * v;
  v += dt * a;
  x += dt * v;
}

// alpha = T/I - gamma_w w, with alpha_ext = T/I and gamma_w = 10/3 gamma_v.
template <class EffectSet>
inline Vec3 angular_acceleration(const Vec3& alpha_ext, const Vec3& w, double gamma_v) {
  Vec3 alpha = alpha_ext;
  if constexpr (EffectSet::drag) alpha -= (10.0 / 3.0 * gamma_v) * w;
  return alpha;
}

// w <- w + dt alpha, the orientation left as it is: advance_rotation's w, bit
// for bit, for a run that does not track q (WorldConfig::orientation).
template <class EffectSet>
inline void advance_spin(Vec3& w, const Vec3& alpha_ext, double gamma_v, double dt) {
  w += dt * angular_acceleration<EffectSet>(alpha_ext, w, gamma_v);
}

// q <- D(dt^2 alpha / 4) D(dt w / 2) q with the old w, then w <- w + dt alpha.
template <class EffectSet>
inline void advance_rotation(Quat& q, Vec3& w, const Vec3& alpha_ext, double gamma_v, double dt) {
  const Vec3 alpha = angular_acceleration<EffectSet>(alpha_ext, w, gamma_v);
  q = renormalized(half_angle_rotation((0.25 * dt * dt) * alpha) * (half_angle_rotation(0.5 * dt * w) * q));
  w += dt * alpha;
}

}  // namespace tinydem
