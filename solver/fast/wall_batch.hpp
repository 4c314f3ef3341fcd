// Particle-wall contacts in batches, as contact_batch.hpp does for pairs:
// mesh_forces resolves each particle's touches (geometry, ghosts), the block
// gathers the kept ones into plain arrays, wall_forces runs the contact law
// over them in a loop the compiler vectorises, and the results are added in
// the order the touches were found. Each lane calls contact_force, so every
// touch gets bit for bit the force of the plain loop. The ghosts that carry
// a copy of a kept touch's springs (for_each_mesh_touch) get it when the
// batch writes its springs back.
#pragma once
#include <cstdint>

#include "solver/mesh_contact.hpp"

#include "solver/contact.hpp"
#include "solver/fast/contact_batch.hpp"
#include "solver/fast/lanes.hpp"

namespace tinydem {

struct WallBatch {
  static constexpr bool kPairs = false;  // one body: the wall takes no torque
  int count = 0;
  std::uint32_t i[kBatch], k[kBatch];  // particle and its mesh pair-list entry
  std::uint32_t law[kBatch];  // with a table of laws: the touch's entry in it (m_i (M + 1) + the group's slot)
  LawLanes laws;              // and its law, copied from the table by wall_forces
  // in: the resolved geometry, v_i - v_wall, w_i, w_wall
  Lanes3<kBatch> n, dv, w_i, w_j;
  double delta[kBatch], r_i[kBatch], r_j[kBatch], R_eff[kBatch], R_roll[kBatch], m_eff[kBatch];
  // springs, advanced in place
  Lanes3<kBatch> u_s, u_r;
  double u_t[kBatch];
  // out: what particle i receives
  Lanes3<kBatch> F, T_i;
  // ghosts that copy a lane's springs once the law has run: lane, ghost's entry
  static constexpr int kCopies = 2 * kBatch;
  int copies = 0;
  std::uint32_t copy_lane[kCopies], copy_to[kCopies];

  // Ghost entry `ghost` is to copy the springs of entry `keep` after the law:
  // queued when keep is a lane of the batch; false when its law has already
  // run and written keep back (then copy now).
  bool queue_copy(std::uint32_t keep, std::uint32_t ghost) {
    for (int l = count - 1; l >= 0; --l)
      if (k[l] == keep) {
        copy_lane[copies] = std::uint32_t(l), copy_to[copies] = ghost, ++copies;
        return true;
      }
    return false;
  }

  // Fills the lanes up to the next whole vector (kVectorLanes) with copies
  // of the last touch, so that the law's loop never runs its scalar
  // remainder, and returns where they end. count stays: their results are
  // not added. (pad_to_vectors of contact_batch.hpp does the same for a
  // batch of pairs before its gather, which moves count.)
  int pad_to_vectors() {
    if (count == 0) return 0;
    const int l = count - 1;
    int m = count;
    for (; m % kVectorLanes != 0; ++m) {
      n.set(m, n.get(l)), dv.set(m, dv.get(l)), w_i.set(m, w_i.get(l)), w_j.set(m, w_j.get(l));
      delta[m] = delta[l], r_i[m] = r_i[l], r_j[m] = r_j[l], R_eff[m] = R_eff[l], R_roll[m] = R_roll[l];
      m_eff[m] = m_eff[l];
      u_s.set(m, u_s.get(l)), u_r.set(m, u_r.get(l)), u_t[m] = u_t[l];
      law[m] = law[l];
    }
    return m;
  }

  void set_geometry(int l, const ContactGeometry& g) {
    n.set(l, g.n);
    delta[l] = g.delta, r_i[l] = g.r_i, r_j[l] = g.r_j, R_eff[l] = g.R_eff, R_roll[l] = g.R_roll, m_eff[l] = g.m_eff;
  }
  ContactGeometry geometry(int l) const {
    ContactGeometry g;
    g.n = n.get(l);
    g.delta = delta[l], g.r_i = r_i[l], g.r_j = r_j[l], g.R_eff = R_eff[l], g.R_roll = R_roll[l], g.m_eff = m_eff[l];
    return g;
  }
};

// The law over the batch, with its Coulomb limits, in one vectorised pass
// (on a poured bed 1-2% faster than a pass as if every touch sticks and the
// slipping ones again, one by one), over the lanes padded to whole
// vectors. kTable: laws is the
// table of wall laws, each lane's law is copied from it by the lane's entry
// b.law[l] into b.laws first (the law loops then load each field of
// consecutive lanes at once); otherwise every lane takes laws[0], the one law.
template <class EffectSet, bool kTable>
[[gnu::flatten]] inline void wall_forces(WallBatch& b, const ContactLaw* laws, double dt) {
  // law_of(l): lane l's law, the one law or the lane's own.
  const int lanes = b.pad_to_vectors();
  auto passes = [&](auto law_of) {
    for (int l = 0; l < lanes; ++l) law_lane<EffectSet, false>(b, l, b.geometry(l), law_of(l), dt);
  };
  if constexpr (kTable) {
    for (int l = 0; l < lanes; ++l) b.laws.set(l, laws[b.law[l]]);
    passes([&](int l) { return b.laws.get(l); });
  } else {
    const ContactLaw& law = laws[0];
    passes([&](int) -> const ContactLaw& { return law; });
  }
}

// After the lanes' springs are written back to mesh_pairs: the queued ghosts
// copy them.
template <class EffectSet>
inline void write_ghost_copies(WallBatch& b, PairList& mesh_pairs) {
  for (int c = 0; c < b.copies; ++c) copy_springs<EffectSet>(mesh_pairs, b.k[b.copy_lane[c]], b.copy_to[c]);
  b.copies = 0;
}

}  // namespace tinydem
