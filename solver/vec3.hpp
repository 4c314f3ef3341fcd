// 3-vectors in double precision: the only vector type the solver uses.
#pragma once
#include <algorithm>
#include <cmath>

namespace tinydem {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

  constexpr double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
  double& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }

  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  Vec3& operator+=(const Vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
  Vec3& operator-=(const Vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) { return {s * a.x, s * a.y, s * a.z}; }
constexpr bool operator==(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// c ? a : b, component by component: a select the compiler can vectorise
// (a ternary on whole vectors becomes a branch).
constexpr Vec3 select(bool c, const Vec3& a, const Vec3& b) {
  return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Axis-aligned box [lo, hi].
struct Box {
  Vec3 lo, hi;
  // NaN is outside. The comparisons are joined without branches (the
  // integrator asks this of every particle every step).
  bool contains(const Vec3& p) const {
    return (p.x >= lo.x) & (p.y >= lo.y) & (p.z >= lo.z) & (p.x <= hi.x) & (p.y <= hi.y) & (p.z <= hi.z);
  }
  // The largest |coordinate| of the box: the scale of the roundings of points in it.
  double extent() const {
    return std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(lo.z), std::fabs(hi.x), std::fabs(hi.y), std::fabs(hi.z)});
  }
};

// Periodic axes of a domain, as bits: 1 x, 2 y, 4 z (docs/physics.md
// section 12: periodic boundaries).
constexpr unsigned kPeriodicX = 1u, kPeriodicY = 2u, kPeriodicZ = 4u;
constexpr bool periodic_along(unsigned axes, int k) { return (axes >> k) & 1u; }

// The box with its periodic axes open to infinity: what a particle must stay
// inside (a particle leaving through a periodic face comes back through the
// other). The same box when no axis is periodic.
inline Box open_along(const Box& b, unsigned axes) {
  Box o = b;
  const double inf = HUGE_VAL;
  for (int k = 0; k < 3; ++k)
    if (periodic_along(axes, k)) o.lo[k] = -inf, o.hi[k] = inf;
  return o;
}

// p brought into [lo, hi) along the periodic axes by whole periods.
inline Vec3 wrap_into(const Box& b, unsigned axes, Vec3 p) {
  for (int k = 0; k < 3; ++k) {
    if (!periodic_along(axes, k) || !std::isfinite(p[k])) continue;
    const double L = b.hi[k] - b.lo[k];
    if (p[k] < b.lo[k] || p[k] >= b.hi[k]) p[k] -= L * std::floor((p[k] - b.lo[k]) / L);
    if (p[k] >= b.hi[k]) p[k] = b.lo[k];  // a rounding of lo - tiny + L up to hi
  }
  return p;
}

}  // namespace tinydem
