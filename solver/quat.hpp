// Unit quaternions q = [w, (x, y, z)] rotating body-frame vectors into the
// world frame: x_world = q x_body q*  (docs/physics.md section 1).
#pragma once
#include "solver/vec3.hpp"

namespace tinydem {

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
};

// Hamilton product a b.
constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

constexpr Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
constexpr double norm2(const Quat& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }

inline Quat normalized(const Quat& q) {
  const double s = 1.0 / std::sqrt(norm2(q));
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// For a q within round-off of unit length: one Newton step of 1/sqrt,
// (3 - |q|^2)/2, brings |q| back to 1 to round-off without sqrt or division.
inline Quat renormalized(const Quat& q) {
  const double s = 0.5 * (3 - norm2(q));
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// D(theta) = [cos|theta|, sin|theta| theta/|theta|]: the rotation by 2|theta|
// about theta (docs/physics.md section 10); the identity for a zero vector. Per-step
// angles are small: below 0.01 rad the Taylor series of cos a and sin(a)/a in
// a^2, cut after the a^8 terms, are exact to round-off (the next terms are
// below 1e-27) and need neither sqrt nor sincos.
constexpr double kSmallHalfAngle2 = 1e-4;  // |theta|^2 below which the series is used

// The series branch of D(theta), valid for norm2(theta) < kSmallHalfAngle2.
inline Quat half_angle_rotation_small(const Vec3& theta) {
  const double a2 = norm2(theta);
  const double c =
      1 - a2 * 0.5 * (1 - a2 * (1.0 / 12) * (1 - a2 * (1.0 / 30) * (1 - a2 * (1.0 / 56) * (1 - a2 * (1.0 / 90)))));
  const double s = 1 - a2 * (1.0 / 6) * (1 - a2 * (1.0 / 20) * (1 - a2 * (1.0 / 42) * (1 - a2 * (1.0 / 72))));
  return {c, s * theta.x, s * theta.y, s * theta.z};
}

inline Quat half_angle_rotation(const Vec3& theta) {
  const double a2 = norm2(theta);
  if (a2 < kSmallHalfAngle2) return half_angle_rotation_small(theta);
  const double a = std::sqrt(a2);
  const double s = std::sin(a) / a;
  return {std::cos(a), s * theta.x, s * theta.y, s * theta.z};
}

// Rotation by |axis_angle| radians about axis_angle.
inline Quat rotation(const Vec3& axis_angle) { return half_angle_rotation(0.5 * axis_angle); }

// q v q*, without building the quaternion product twice.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
  const Vec3 u{q.x, q.y, q.z};
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

}  // namespace tinydem
