// Particle-particle contacts in batches. The force loop gathers the pairs
// that touch into plain arrays (one lane per pair), contact_forces runs the
// contact law of contact.hpp over the batch in a loop the compiler vectorises
// (the law has no branches around its arithmetic), and the loop scatters the
// results in pair order. Each lane does the operations of contact_geometry,
// particle_pair_geometry and contact_force in their order, so every pair gets
// bit for bit the force of the straightforward per-pair loop.
#pragma once
#include <cstdint>

#include "contact.hpp"
#include "lanes.hpp"

namespace tinydem {

constexpr int kBatch = 64;  // pairs per batch: the batch stays in L1

struct PairBatch {
  int count = 0;
  // where each pair came from, for the scatter
  std::uint32_t k[kBatch], i[kBatch], j[kBatch], slot[kBatch];
  // in: d = x_i - x_j, |d|^2, radii, inverse masses, v_i - v_j, w_i, w_j
  Lanes3<kBatch> d, dv, w_i, w_j;
  double dist2[kBatch], R_i[kBatch], R_j[kBatch], inv_m_i[kBatch], inv_m_j[kBatch];
  // springs, advanced in place
  Lanes3<kBatch> u_s, u_r;
  double u_t[kBatch];
  // out: what i receives (F, T_i) and what j receives (-F, T_j)
  Lanes3<kBatch> F, T_i, T_j;
};

// flatten: everything the law calls is inlined, however many instantiations
// share the translation unit (a call left in the loop stops vectorisation).
template <class Fx>
[[gnu::flatten]] inline void contact_forces(PairBatch& b, const ContactLaw& law, double dt) {
  const Vec3 fallback_n{0, 0, 1};
  for (int l = 0; l < b.count; ++l) {
    ContactGeometry g;
    touching_geometry(b.d.get(l), b.dist2[l], b.R_i[l], b.R_j[l], fallback_n, g);
    particle_pair_geometry(b.R_i[l], b.R_j[l], b.inv_m_i[l], b.inv_m_j[l], g);
    [[maybe_unused]] Vec3 u_s, u_r, w_i, w_j;
    [[maybe_unused]] double u_t = 0;
    ContactSprings springs;
    if constexpr (Fx::sliding) u_s = b.u_s.get(l), springs.u_s = &u_s;
    if constexpr (Fx::rolling) u_r = b.u_r.get(l), springs.u_r = &u_r;
    if constexpr (Fx::twisting) u_t = b.u_t[l], springs.u_t = &u_t;
    if constexpr (Fx::rotation) w_i = b.w_i.get(l), w_j = b.w_j.get(l);
    const ContactResult r = contact_force<Fx>(g, law, b.dv.get(l), w_i, w_j, dt, springs);
    b.F.set(l, r.F);
    if constexpr (Fx::rotation) b.T_i.set(l, r.T_i), b.T_j.set(l, r.T_j);
    if constexpr (Fx::sliding) b.u_s.set(l, u_s);
    if constexpr (Fx::rolling) b.u_r.set(l, u_r);
    if constexpr (Fx::twisting) b.u_t[l] = u_t;
  }
}

}  // namespace tinydem
