// The contact of two bodies: its geometry (docs/physics.md section 3) and
// the law (sections 5-9): viscoelastic Hertz-Mindlin with sliding, rolling
// and twisting friction and spring history. Stateless functions fed plain
// structs, templated on the effect set: an effect that is off has none of
// its arithmetic and none of its history traffic. The plain loops of
// world_step.cpp and the batched kernels of solver/fast/ call these same
// functions, so both give every contact the same bits.
#pragma once
#include <algorithm>
#include <cmath>

#include "solver/effects.hpp"
#include "solver/material.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

// Every function of the law is inlined where it is called: the batched
// kernels (solver/fast/contact_batch.hpp) vectorise their loop over the
// contacts only if no call is left in it, and GCC's own limits leave some.
// Not in the sanitizer build, which checks and does not race: there the
// compiler's own choice builds faster.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TINYDEM_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(TINYDEM_SANITIZED)
#define TINYDEM_LAW inline
#else
#define TINYDEM_LAW [[gnu::always_inline]] inline
#endif
#undef TINYDEM_SANITIZED

// Geometry of one contact (docs/physics.md section 3).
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

// ---------------------------------------------------------------------------
// Contact geometry (docs/physics.md section 3)

// What body j of a contact is: another sphere, or a wall (a mesh element,
// which counts as flat, rigid and of infinite mass).
enum class Partner { Sphere, Wall };

// 1/p, 1/q, 1/r and 1/s from one division: (p q r s)^-1 times the other
// three. The divider is the slowest unit the contact law uses; this saves
// three of its operations per pair for a few roundings more.
struct Reciprocals {
  double p, q, r, s;
};
TINYDEM_LAW Reciprocals reciprocals(double p, double q, double r, double s) {
  const double a = p * q, b = r * s;
  const double inv_ab = 1.0 / (a * b);
  const double inv_a = b * inv_ab, inv_b = a * inv_ab;  // 1/(p q), 1/(r s)
  return {q * inv_a, p * inv_a, s * inv_b, r * inv_b};
}

// docs/physics.md section 3. Sphere i (radius R_i, inverse mass inv_m_i)
// touching body j, for d = x_i - c (c: the centre of sphere j, or the
// closest point on the wall element's core, of radius R_j) with
// dist2 = |d|^2 < (R_i + R_j)^2:
//   dist  = |d|                  delta = R_i + R_j - dist
//   n     = d / dist             r_i = R_i - delta/2,  r_j = R_j - delta/2
//   sphere: R* = 1/(1/R_i + 1/R_j),  R_roll = 1/(1/r_i + 1/r_j),  m* = 1/(1/m_i + 1/m_j)
//   wall:   R* = R_i,                R_roll = r_i,                m* = m_i
// (R_roll is never negative). Coincident centres (dist = 0) get the normal
// n_coincident; no value is ever NaN. Written without branches around the
// arithmetic: the batched kernel runs it in a loop the compiler vectorises.
template <Partner kPartner>
TINYDEM_LAW ContactGeometry contact_geometry(const Vec3& d, double dist2, double R_i, double R_j, double inv_m_i,
                                             double inv_m_j, const Vec3& n_coincident) {
  ContactGeometry g;
  const double dist = std::sqrt(dist2);
  const double reach = R_i + R_j;
  g.delta = reach - dist;
  g.r_i = R_i - 0.5 * g.delta;
  g.r_j = R_j - 0.5 * g.delta;
  if constexpr (kPartner == Partner::Wall) {
    g.n = select(dist > 0, (1.0 / dist) * d, n_coincident);
    g.R_eff = R_i;
    g.R_roll = std::max(0.0, g.r_i);
    g.m_eff = 1.0 / inv_m_i;
  } else {
    const double arms = g.r_i + g.r_j, inv_mass = inv_m_i + inv_m_j;
    const double dist_1 = dist > 0 ? dist : 1.0, arms_1 = arms > 0 ? arms : 1.0;  // never 1/0
    const Reciprocals inv = reciprocals(dist_1, reach, arms_1, inv_mass);
    const double inv_dist = inv.p, inv_reach = inv.q, inv_arms = inv.r, m_eff = inv.s;
    g.n = select(dist > 0, inv_dist * d, n_coincident);
    g.R_eff = R_i * R_j * inv_reach;
    const double R_roll = g.r_i * g.r_j * inv_arms;
    g.R_roll = arms > 0 ? std::max(0.0, R_roll) : 0.0;
    g.m_eff = m_eff;
  }
  return g;
}

// The touch test and contact_geometry in one: false when sphere i at x_i
// and body j at c (radius R_j) do not touch. Inverse masses of 1 unless
// given (m* then stands for a unit pair).
template <Partner kPartner = Partner::Sphere>
TINYDEM_LAW bool contact_geometry(const Vec3& x_i, double R_i, const Vec3& c, double R_j, const Vec3& n_coincident,
                                  ContactGeometry& g, double inv_m_i = 1, double inv_m_j = 1) {
  const Vec3 d = x_i - c;
  const double reach = R_i + R_j;
  const double dist2 = norm2(d);
  if (dist2 >= reach * reach) return false;
  g = contact_geometry<kPartner>(d, dist2, R_i, R_j, inv_m_i, inv_m_j, n_coincident);
  return true;
}

// ---------------------------------------------------------------------------
// The contact law (docs/physics.md sections 5-9), one sub-model per
// function, as the sub-model kernels of LAMMPS' GRANULAR package. The
// helpers compute every candidate result and then select one, with no
// branch around the arithmetic; values that are not selected (a 0/0 among
// them) are dropped. They take and return scalars and Vec3s: a returned
// struct of several stiffnesses kept GCC from vectorising the batched loop.

// docs/physics.md section 5: the Hertz contact radius a = sqrt(R* delta),
// the normal stiffness k_n = 4/3 E* a and the damping c_n = beta sqrt(5 m* k_n).
TINYDEM_LAW double contact_radius(const ContactGeometry& g) { return std::sqrt(g.R_eff * g.delta); }
TINYDEM_LAW double normal_stiffness(const ContactLaw& law, double a) { return 4.0 / 3.0 * law.E_eff * a; }
TINYDEM_LAW double normal_damping(const ContactLaw& law, double m_eff, double k_n) {
  return law.beta * std::sqrt(5.0 * m_eff * k_n);
}

// docs/physics.md section 5: the velocity of i relative to j at the contact
// point, v = v_i - v_j + n x (r_i w_i + r_j w_j).
template <class EffectSet>
TINYDEM_LAW Vec3 contact_velocity(const ContactGeometry& g, const Vec3& dv, const Vec3& w_i, const Vec3& w_j) {
  Vec3 v = dv;
  if constexpr (EffectSet::rotation) v += cross(g.n, g.r_i * w_i + g.r_j * w_j);
  return v;
}

// docs/physics.md section 5: F_n = k_n delta - c_n v_n, along n, at least
// F_n_min (ContactLaw: -infinity keeps the attractive end of a damped
// contact, 0 floors it; a max with -infinity changes no bit).
TINYDEM_LAW double normal_force(double k_n, double c_n, double delta, double v_n, double F_n_min) {
  return std::max(k_n * delta - c_n * v_n, F_n_min);
}

// docs/physics.md section 5.3: DMT adhesion (Derjaguin, Muller and Toporov
// 1975), a constant pull 2 pi w R* while the bodies overlap, w the work of
// adhesion of the pair (ContactLaw::adhesion = 2 pi w). Its largest value,
// reached as delta -> 0, is the pull-off force.
TINYDEM_LAW double adhesion_force(const ContactLaw& law, double R_eff) { return law.adhesion * R_eff; }

// docs/physics.md section 6: the tangential stiffness k_s = 8 G* a and
// damping c_s = (c_s/c_n) c_n, shared by sliding and twisting (section 8).
TINYDEM_LAW double shear_stiffness(const ContactLaw& law, double a) { return 8.0 * law.G_eff * a; }
TINYDEM_LAW double shear_damping(const ContactLaw& law, double c_n) { return law.shear_damping * c_n; }

// docs/physics.md section 6, step 1: turn a spring into the current tangent
// plane, keeping its length. A spring that has become parallel to n (or is
// zero) is zeroed.
TINYDEM_LAW Vec3 rotate_into_tangent_plane(const Vec3& u, const Vec3& n) {
  const double len2 = norm2(u);
  const Vec3 t = u - dot(u, n) * n;
  const double t2 = norm2(t);
  const Vec3 turned = std::sqrt(len2 / t2) * t;
  return select(len2 == 0.0, u, select(t2 == 0.0, Vec3{}, turned));
}

// Whether a trial friction force f exceeds its Coulomb limit.
TINYDEM_LAW bool slips(const Vec3& f, double limit) { return norm2(f) > limit * limit; }
TINYDEM_LAW bool slips(double f, double limit) { return std::fabs(f) > limit; }

// docs/physics.md section 6, step 4: the Coulomb limit on a trial friction
// force f with spring u, stiffness k and dashpot c on velocity vel:
// u = -(f + c vel)/k keeps the force continuous between sticking and
// slipping. Where the dashpot alone exceeds the limit (c |vel| > |f|), that
// u would turn the spring against the force and store (c |vel| - |f|)^2 / 2k
// that no force put in (up to a quarter of the kinetic energy when a rolling
// sphere touches down): there the spring is left empty instead, and the
// dashpot carries the force.
TINYDEM_LAW void coulomb_limit(Vec3& f, Vec3& u, double limit, double k, double c, const Vec3& vel) {
  const Vec3 f_slip = (limit / std::sqrt(norm2(f))) * f;
  const Vec3 spring_force = f_slip + c * vel;  // = -k u
  const Vec3 u_slip = select(dot(spring_force, f_slip) > 0, (-1.0 / k) * spring_force, Vec3{});
  const bool slip = slips(f, limit);
  f = select(slip, f_slip, f);
  u = select(slip, u_slip, u);
}

// The same for the scalar twisting spring (docs/physics.md section 8).
TINYDEM_LAW void coulomb_limit(double& f, double& u, double limit, double k, double c, double vel) {
  const double f_slip = std::copysign(limit, f);
  const double spring_force = f_slip + c * vel;
  const double u_slip = spring_force * f_slip > 0 ? -spring_force / k : 0.0;
  const bool slip = slips(f, limit);
  f = slip ? f_slip : f;
  u = slip ? u_slip : u;
}

// The Coulomb limit as contact_force<EffectSet, kAssumeSticking> applies it.
// kAssumeSticking: every contact is taken to stick and the limit is left out
// (most contacts of a resting bed stick, and the limit's square root and
// divisions are a third of the law's cost). Where it would not act, the
// result is the full law's, bit for bit. Either way slipping says whether
// the limit acts, or would have.
template <bool kAssumeSticking, class T, class V>
TINYDEM_LAW void friction_limit(T& f, T& u, double limit, double k, double c, const V& vel, bool& slipping) {
  slipping |= slips(f, limit);
  if constexpr (!kAssumeSticking) coulomb_limit(f, u, limit, k, c, vel);
}

// docs/physics.md section 6: sliding friction. The spring u_s, turned into
// the tangent plane, grows by dt v_s (v_s the tangential part of v);
// F_s = -k_s u_s - c_s v_s, at most mu_s |F_n| (friction_limit).
template <bool kAssumeSticking>
TINYDEM_LAW Vec3 sliding_friction(const Vec3& v, double v_n, const Vec3& n, double k_s, double c_s, double limit,
                                  double dt, Vec3& spring, bool& slipping) {
  const Vec3 v_s = v - v_n * n;
  Vec3 u_s = rotate_into_tangent_plane(spring, n);
  u_s += dt * v_s;
  Vec3 F_s = -k_s * u_s - c_s * v_s;
  friction_limit<kAssumeSticking>(F_s, u_s, limit, k_s, c_s, v_s, slipping);
  spring = u_s;
  return F_s;
}

// docs/physics.md section 7: rolling resistance, a spring-dashpot on the
// rolling velocity v_r = R_roll (w_i - w_j) x n with k_r = k_n, c_r = c_n,
// at most mu_r |F_n|.
template <bool kAssumeSticking>
TINYDEM_LAW Vec3 rolling_resistance(const Vec3& w_rel, const Vec3& n, double R_roll, double k_n, double c_n,
                                    double limit, double dt, Vec3& spring, bool& slipping) {
  const Vec3 v_r = R_roll * cross(w_rel, n);
  Vec3 u_r = rotate_into_tangent_plane(spring, n);
  u_r += dt * v_r;
  Vec3 F_r = -k_n * u_r - c_n * v_r;
  friction_limit<kAssumeSticking>(F_r, u_r, limit, k_n, c_n, v_r, slipping);
  spring = u_r;
  return F_r;
}

// docs/physics.md section 8: twisting friction, a spring-dashpot on the
// twisting velocity v_t = R* (w_i - w_j) . n with k_t = k_s, c_t = c_s, at
// most mu_t |F_n|.
template <bool kAssumeSticking>
TINYDEM_LAW double twisting_friction(const Vec3& w_rel, const Vec3& n, double R_eff, double k_s, double c_s,
                                     double limit, double dt, double& spring, bool& slipping) {
  const double v_t = R_eff * dot(w_rel, n);
  double u_t = spring + dt * v_t;
  double F_t = -k_s * u_t - c_s * v_t;
  friction_limit<kAssumeSticking>(F_t, u_t, limit, k_s, c_s, v_t, slipping);
  spring = u_t;
  return F_t;
}

// docs/physics.md sections 5-9: the whole law on one contact. dv = v_i - v_j
// (for a wall, v_j is its surface velocity at the contact); w_i, w_j the
// angular velocities (zero for a static wall). The force on i is
// F = F_n n + F_s; the torques (section 9) are r_i F_s x n on i and
// r_j F_s x n on j, plus -+ R* n x F_r and -+ R* F_t n. kAssumeSticking: see
// friction_limit; *slipping (when given) says whether a limit acts or would.
template <class EffectSet, bool kAssumeSticking = false>
TINYDEM_LAW ContactResult contact_force(const ContactGeometry& g, const ContactLaw& law, const Vec3& dv,
                                        const Vec3& w_i, const Vec3& w_j, double dt, ContactSprings springs,
                                        bool* slipping = nullptr) {
  const Vec3& n = g.n;
  const double a = contact_radius(g);
  const double k_n = normal_stiffness(law, a);
  const double c_n = normal_damping(law, g.m_eff, k_n);
  const Vec3 v = contact_velocity<EffectSet>(g, dv, w_i, w_j);
  const double v_n = dot(v, n);
  const double F_n = normal_force(k_n, c_n, g.delta, v_n, law.F_n_min);
  const double F_n_abs = std::fabs(F_n);
  bool slipped = false;  // whether a friction limit acts (or would have)

  ContactResult out;
  if constexpr (EffectSet::cohesion)
    out.F = (F_n - adhesion_force(law, g.R_eff)) * n;  // section 5.3: the limits below keep the load F_n
  else
    out.F = F_n * n;

  [[maybe_unused]] double k_s = 0, c_s = 0;
  if constexpr (EffectSet::sliding || EffectSet::twisting) {
    k_s = shear_stiffness(law, a);
    c_s = shear_damping(law, c_n);
  }

  if constexpr (EffectSet::sliding) {
    const Vec3 F_s =
        sliding_friction<kAssumeSticking>(v, v_n, n, k_s, c_s, law.mu_s * F_n_abs, dt, *springs.u_s, slipped);
    out.F += F_s;
    if constexpr (EffectSet::rotation) {
      const Vec3 t = cross(F_s, n);
      out.T_i = g.r_i * t;
      out.T_j = g.r_j * t;
    }
  }

  if constexpr (EffectSet::rolling || EffectSet::twisting) {
    const Vec3 w_rel = w_i - w_j;
    if constexpr (EffectSet::rolling) {
      const Vec3 F_r = rolling_resistance<kAssumeSticking>(w_rel, n, g.R_roll, k_n, c_n, law.mu_r * F_n_abs, dt,
                                                           *springs.u_r, slipped);
      const Vec3 T_r = g.R_eff * cross(n, F_r);
      out.T_i += T_r;
      out.T_j -= T_r;
    }
    if constexpr (EffectSet::twisting) {
      const double F_t = twisting_friction<kAssumeSticking>(w_rel, n, g.R_eff, k_s, c_s, law.mu_t * F_n_abs, dt,
                                                            *springs.u_t, slipped);
      const Vec3 T_t = (g.R_eff * F_t) * n;
      out.T_i += T_t;
      out.T_j -= T_t;
    }
  }
  if (slipping) *slipping |= slipped;
  return out;
}

// docs/physics.md section 13: the elastic energy stored in one contact,
// 2/5 k_n delta^2 + 1/2 k_s |u_s|^2 + 1/2 k_n |u_r|^2 + 1/2 k_s u_t^2, and
// the adhesion's -F_adh delta (zero unless the law has adhesion).
inline double contact_elastic_energy(const ContactGeometry& g, const ContactLaw& law, const Vec3& u_s,
                                     const Vec3& u_r, double u_t) {
  const double a = contact_radius(g);
  const double k_n = normal_stiffness(law, a);
  const double k_s = shear_stiffness(law, a);
  return 0.4 * k_n * g.delta * g.delta + 0.5 * k_s * norm2(u_s) + 0.5 * k_n * norm2(u_r) + 0.5 * k_s * u_t * u_t -
         adhesion_force(law, g.R_eff) * g.delta;
}

#undef TINYDEM_LAW

}  // namespace tinydem
