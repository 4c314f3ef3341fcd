// The contact law of spec sections 3-6: viscoelastic Hertz-Mindlin with
// sliding, rolling and twisting friction and spring history. A free function
// fed plain structs, templated on the effect set: an effect that is off has
// none of its arithmetic and none of its history traffic.
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/effects.hpp"
#include "solver/material.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

// Geometry of one contact (spec section 3).
struct ContactGeometry {
  Vec3 n;              // unit normal, from j towards i
  double delta = 0;    // overlap, > 0
  double r_i = 0, r_j = 0;   // lever arms R - delta/2
  double R_eff = 0;    // R*
  double R_roll = 0;   // 1/(1/r_i + 1/r_j)
  double m_eff = 0;    // m*
};

// Spring displacements carried from step to step; only the ones of the
// active effects are read or written.
struct ContactSprings {
  Vec3* u_s = nullptr;
  Vec3* u_r = nullptr;
  double* u_t = nullptr;
};

// What body i receives; body j (a particle) receives -F and T_j.
struct ContactResult {
  Vec3 F;
  Vec3 T_i;
  Vec3 T_j;
};

// The helpers below compute every candidate result and then select one, with
// no branch around the arithmetic: the batched kernel (contact_batch.hpp)
// runs them in a loop the compiler vectorises. Values that are not selected
// (a 0/0 among them) are dropped.

// Step 1 of section 6: turn a spring into the current tangent plane, keeping
// its length. A spring that has become parallel to n (or is zero) is zeroed.
inline Vec3 rotate_into_tangent_plane(const Vec3& u, const Vec3& n) {
  const double len2 = norm2(u);
  const Vec3 t = u - dot(u, n) * n;
  const double t2 = norm2(t);
  const Vec3 turned = std::sqrt(len2 / t2) * t;
  return select(len2 == 0.0, u, select(t2 == 0.0, Vec3{}, turned));
}

// Whether a trial friction force f exceeds its Coulomb limit.
inline bool slips(const Vec3& f, double limit) { return norm2(f) > limit * limit; }
inline bool slips(double f, double limit) { return std::fabs(f) > limit; }

// Coulomb limit on a trial friction force f with spring u, stiffness k and
// dashpot c on velocity vel (step 4 of section 6): u = -(f + c vel)/k keeps
// the force continuous between sticking and slipping. Where the dashpot
// alone exceeds the limit (c |vel| > |f|), that u would turn the spring
// against the force and store (c |vel| - |f|)^2 / 2k that no force put in (up
// to a quarter of the kinetic energy when a rolling sphere touches down):
// there the spring is left empty instead, and the dashpot carries the force.
inline void coulomb_limit(Vec3& f, Vec3& u, double limit, double k, double c, const Vec3& vel) {
  const Vec3 f_slip = (limit / std::sqrt(norm2(f))) * f;
  const Vec3 spring_force = f_slip + c * vel;  // = -k u
  const Vec3 u_slip = select(dot(spring_force, f_slip) > 0, (-1.0 / k) * spring_force, Vec3{});
  const bool slip = slips(f, limit);
  f = select(slip, f_slip, f);
  u = select(slip, u_slip, u);
}

// The same for the scalar twisting spring.
inline void coulomb_limit(double& f, double& u, double limit, double k, double c, double vel) {
  const double f_slip = std::copysign(limit, f);
  const double spring_force = f_slip + c * vel;
  const double u_slip = spring_force * f_slip > 0 ? -spring_force / k : 0.0;
  const bool slip = slips(f, limit);
  f = slip ? f_slip : f;
  u = slip ? u_slip : u;
}

// The Coulomb limit of a contact_force<Fx, kStuck>: with kStuck it is left
// out (most contacts of a resting bed stick, and the limit's square root and
// divisions are a third of the law's cost) and *slipping says whether it would
// have acted; where it would not, the result is the full law's, bit for bit.
template <bool kStuck, class T, class V>
inline void friction_limit(T& f, T& u, double limit, double k, double c, const V& vel, bool* slipping) {
  if constexpr (kStuck)
    *slipping |= slips(f, limit);
  else
    coulomb_limit(f, u, limit, k, c, vel);
}

// dv = v_i - v_j (for a wall, v_j is its surface velocity at the contact);
// w_i, w_j the angular velocities (zero for a static wall). kStuck: see
// friction_limit.
template <class Fx, bool kStuck = false>
inline ContactResult contact_force(const ContactGeometry& g, const ContactLaw& law, const Vec3& dv,
                                   const Vec3& w_i, const Vec3& w_j, double dt, ContactSprings springs,
                                   bool* slipping = nullptr) {
  const Vec3& n = g.n;
  const double a = std::sqrt(g.R_eff * g.delta);  // contact radius
  const double k_n = 4.0 / 3.0 * law.E_eff * a;
  const double c_n = law.beta * std::sqrt(5.0 * g.m_eff * k_n);

  Vec3 v = dv;
  if constexpr (Fx::rotation) v += cross(n, g.r_i * w_i + g.r_j * w_j);
  const double v_n = dot(v, n);
  const double F_n_scalar = k_n * g.delta - c_n * v_n;
  const double F_n_abs = std::fabs(F_n_scalar);

  ContactResult out;
  out.F = F_n_scalar * n;

  [[maybe_unused]] double k_s = 0, c_s = 0;
  if constexpr (Fx::sliding || Fx::twisting) {
    k_s = 8.0 * law.G_eff * a;
    c_s = law.shear_damping * c_n;
  }

  if constexpr (Fx::sliding) {
    const Vec3 v_s = v - v_n * n;
    Vec3 u_s = rotate_into_tangent_plane(*springs.u_s, n);
    u_s += dt * v_s;
    Vec3 F_s = -k_s * u_s - c_s * v_s;
    friction_limit<kStuck>(F_s, u_s, law.mu_s * F_n_abs, k_s, c_s, v_s, slipping);
    *springs.u_s = u_s;
    out.F += F_s;
    if constexpr (Fx::rotation) {
      const Vec3 t = cross(F_s, n);  // T_s = r_i F_s x n on i, r_j F_s x n on j
      out.T_i = g.r_i * t;
      out.T_j = g.r_j * t;
    }
  }

  if constexpr (Fx::rolling || Fx::twisting) {
    const Vec3 w_rel = w_i - w_j;
    if constexpr (Fx::rolling) {
      const Vec3 v_r = g.R_roll * cross(w_rel, n);
      Vec3 u_r = rotate_into_tangent_plane(*springs.u_r, n);
      u_r += dt * v_r;
      Vec3 F_r = -k_n * u_r - c_n * v_r;  // k_r = k_n, c_r = c_n
      friction_limit<kStuck>(F_r, u_r, law.mu_r * F_n_abs, k_n, c_n, v_r, slipping);
      *springs.u_r = u_r;
      const Vec3 T_r = g.R_eff * cross(n, F_r);
      out.T_i += T_r;
      out.T_j -= T_r;
    }
    if constexpr (Fx::twisting) {
      const double v_t = g.R_eff * dot(w_rel, n);
      double u_t = *springs.u_t + dt * v_t;
      double F_t = -k_s * u_t - c_s * v_t;  // k_t = k_s, c_t = c_s
      friction_limit<kStuck>(F_t, u_t, law.mu_t * F_n_abs, k_s, c_s, v_t, slipping);
      *springs.u_t = u_t;
      const Vec3 T_t = (g.R_eff * F_t) * n;
      out.T_i += T_t;
      out.T_j -= T_t;
    }
  }
  return out;
}

// Elastic energy stored in one contact (spec section 10).
inline double contact_elastic_energy(const ContactGeometry& g, const ContactLaw& law, const Vec3& u_s,
                                     const Vec3& u_r, double u_t) {
  const double a = std::sqrt(g.R_eff * g.delta);
  const double k_n = 4.0 / 3.0 * law.E_eff * a;
  const double k_s = 8.0 * law.G_eff * a;
  return 0.4 * k_n * g.delta * g.delta + 0.5 * k_s * norm2(u_s) + 0.5 * k_n * norm2(u_r) + 0.5 * k_s * u_t * u_t;
}

// For d = x_i - c with dist2 = |d|^2 < (R_i + R_j)^2: n, delta and the
// lever arms. Coincident centres get the normal fallback_n (never NaN).
inline void touching_geometry(const Vec3& d, double dist2, double R_i, double R_j, const Vec3& fallback_n,
                              ContactGeometry& g) {
  const double dist = std::sqrt(dist2);
  const Vec3 n = (1.0 / dist) * d;
  g.n = select(dist > 0, n, fallback_n);
  g.delta = (R_i + R_j) - dist;
  g.r_i = R_i - 0.5 * g.delta;
  g.r_j = R_j - 0.5 * g.delta;
}

// Geometry of particle i against a body at c with radius R_j (a particle
// centre, or the closest point of a mesh element). Returns false when they
// do not touch.
inline bool contact_geometry(const Vec3& x_i, double R_i, const Vec3& c, double R_j, const Vec3& fallback_n,
                             ContactGeometry& g) {
  const Vec3 d = x_i - c;
  const double reach = R_i + R_j;
  const double dist2 = norm2(d);
  if (dist2 >= reach * reach) return false;
  touching_geometry(d, dist2, R_i, R_j, fallback_n, g);
  return true;
}

// The whole geometry of two touching particles (spec section 3), for d =
// x_i - x_j with dist2 = |d|^2 < (R_i + R_j)^2: what touching_geometry
// gives, and R*, R_roll and m*. Their four reciprocals (of |d|, R_i + R_j,
// the summed lever arms and the summed inverse masses) come from one
// division: the divider is the slowest unit the contact law uses, and this
// saves three of its operations per pair for a few roundings more.
inline void particle_pair_geometry(const Vec3& d, double dist2, double R_i, double R_j, double inv_m_i,
                                   double inv_m_j, const Vec3& fallback_n, ContactGeometry& g) {
  const double dist = std::sqrt(dist2);
  const double reach = R_i + R_j;
  g.delta = reach - dist;
  g.r_i = R_i - 0.5 * g.delta;
  g.r_j = R_j - 0.5 * g.delta;
  const double arms = g.r_i + g.r_j, inv_mass = inv_m_i + inv_m_j;
  const double dist_1 = dist > 0 ? dist : 1.0, arms_1 = arms > 0 ? arms : 1.0;  // never 1/0
  const double a = dist_1 * reach, b = arms_1 * inv_mass;
  const double inv_ab = 1.0 / (a * b);
  const double inv_a = b * inv_ab, inv_b = a * inv_ab;  // 1/a, 1/b
  g.n = select(dist > 0, (reach * inv_a) * d, fallback_n);
  g.R_eff = R_i * R_j * (dist_1 * inv_a);
  const double R_roll = g.r_i * g.r_j * (inv_mass * inv_b);
  g.R_roll = arms > 0 ? std::max(0.0, R_roll) : 0.0;
  g.m_eff = arms_1 * inv_b;
}

}  // namespace tinydem
