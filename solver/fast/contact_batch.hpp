// Particle-particle contacts in batches. The force loop collects the pairs
// that touch into plain arrays (one lane per pair: i, j, k, d and |d|^2),
// gather_lanes fills in the rest of each lane's state, contact_forces runs the
// contact law of contact.hpp over the batch in a loop the compiler vectorises
// (the law has no branches around its arithmetic), and the loop scatters the
// results in pair order. Each lane calls contact_geometry and contact_force
// of solver/contact.hpp, the functions the plain per-pair loop calls, so
// every pair gets bit for bit the force of that loop.
#pragma once
#include <cstdint>

#include "solver/contact.hpp"
#include "solver/fast/lanes.hpp"
#include "solver/pair_list.hpp"
#include "solver/spring_pool.hpp"

namespace tinydem {

constexpr int kBatch = 32;  // pairs per batch: with the wall batch and the rotation lanes it stays in L1
static_assert(kBatch <= 32, "a batch's lanes are bits of a 32-bit word");
// Doubles in the widest vector register the compiler may use: a batch of a
// multiple of this many lanes never runs the vectorised loop's scalar remainder.
constexpr int kVectorLanes = 8;
// Slipping lanes of a batch from which the next batch runs the whole law at once.
constexpr int kSlipHeavy = 8;

// The law of each lane, a field per array, for batches of pairs whose laws
// differ (several materials): read lane by lane, the vectorised loop loads
// each field of consecutive lanes at once, where looking each lane's law
// up in the table would gather it field by field.
struct LawLanes {
  double E_eff[kBatch], G_eff[kBatch], beta[kBatch], shear_damping[kBatch];
  double mu_s[kBatch], mu_r[kBatch], mu_t[kBatch], F_n_min[kBatch], adhesion[kBatch];
  void set(int l, const ContactLaw& law) {
    E_eff[l] = law.E_eff, G_eff[l] = law.G_eff, beta[l] = law.beta, shear_damping[l] = law.shear_damping;
    mu_s[l] = law.mu_s, mu_r[l] = law.mu_r, mu_t[l] = law.mu_t, F_n_min[l] = law.F_n_min, adhesion[l] = law.adhesion;
  }
  ContactLaw get(int l) const {
    ContactLaw law;
    law.E_eff = E_eff[l], law.G_eff = G_eff[l], law.beta = beta[l], law.shear_damping = shear_damping[l];
    law.mu_s = mu_s[l], law.mu_r = mu_r[l], law.mu_t = mu_t[l], law.F_n_min = F_n_min[l], law.adhesion = adhesion[l];
    return law;
  }
};

struct PairBatch {
  static constexpr bool kPairs = true;  // two bodies: T_j too
  int count = 0;
  // where each pair came from, for the scatter
  std::uint32_t k[kBatch], i[kBatch], j[kBatch];
  std::uint32_t slot[kBatch];      // the pair's springs in the SpringPool, kNoIndex: none yet (zero)
  std::uint32_t deferred[kBatch];  // where the reaction on j goes (StepMachinery::deferred_F), kNoIndex: straight to j
  // in: d = x_i - x_j, |d|^2, radii, inverse masses, v_i - v_j, w_i, w_j
  Lanes3<kBatch> d, dv, w_i, w_j;
  double dist2[kBatch], R_i[kBatch], R_j[kBatch], inv_m_i[kBatch], inv_m_j[kBatch];
  // springs, advanced in place
  Lanes3<kBatch> u_s, u_r;
  double u_t[kBatch];
  // out: what i receives (F, T_i) and what j receives (-F, T_j)
  Lanes3<kBatch> F, T_i, T_j;
  // with a table of laws: the pair's entry in it (m_i M + m_j), and its
  // law, copied from the table by contact_forces
  std::uint32_t law[kBatch];
  LawLanes laws;
  // Whether this batch's law runs with its limits on every lane at once:
  // set where the last batch had kSlipHeavy slipping lanes or more.
  bool slip_heavy = false;
};

// A batch of pairs that ends inside a vector runs its last lanes through
// the vectorised loop's scalar remainder, several times slower a lane: the
// lanes up to the next whole vector repeat the last pair (their results are
// not added).
inline void pad_to_vectors(PairBatch& b) {
  if (b.count == 0) return;
  const int l = b.count - 1;
  while (b.count % kVectorLanes != 0) {
    const int m = b.count++;
    b.k[m] = b.k[l], b.i[m] = b.i[l], b.j[m] = b.j[l], b.deferred[m] = b.deferred[l], b.slot[m] = b.slot[l];
    b.d.set(m, b.d.get(l));
    b.dist2[m] = b.dist2[l];
  }
}

// Where the lanes of a PairBatch read their state: the particle arrays, by
// the lane's i and j, and the springs, by the lane's slot in the chunks of
// the SpringPool (solver/spring_pool.hpp).
// What a pair that holds no entry reads: zero springs, of any layout.
alignas(64) inline constexpr double kNoSprings[8] = {};

struct PairSources {
  const Vec3 *v, *w;
  const double *R, *inv_m;
  const double* const* springs;  // SpringPool::table()
  // With a table of laws: each particle's material, and how many there are
  // (the law of materials a, b is entry a M + b).
  const std::uint8_t* material;
  std::uint32_t materials;
};

// Fills the lanes [0, b.count) whose i, j, k, d and dist2 are set: radii,
// inverse masses, v_i - v_j, w_i, w_j and the springs, by a scalar load and
// store per value and lane. Vectorised, the loop becomes one vector gather
// per value and 4 or 8 lanes, and a gather can cost more than its
// elements' loads and stores (docs/performance.md): hence no vectorisation
// here, and no inlining into the vectorised force loop, whose options
// differ.
#if defined(__clang__)
#define TINYDEM_NOT_VECTORISED
#else
#define TINYDEM_NOT_VECTORISED __attribute__((optimize("no-tree-vectorize")))
#endif
// kTable: each lane's entry in the table of laws too.
template <class EffectSet, bool kTable>
[[gnu::noinline]] TINYDEM_NOT_VECTORISED void gather_lanes(PairBatch& b, const PairSources& src) {
  const int count = b.count;
#if defined(__clang__)
#pragma clang loop vectorize(disable)
#endif
  for (int l = 0; l < count; ++l) {
    const std::uint32_t i = b.i[l], j = b.j[l];
    b.R_i[l] = src.R[i], b.R_j[l] = src.R[j];
    b.inv_m_i[l] = src.inv_m[i], b.inv_m_j[l] = src.inv_m[j];
    b.dv.x[l] = src.v[i].x - src.v[j].x, b.dv.y[l] = src.v[i].y - src.v[j].y, b.dv.z[l] = src.v[i].z - src.v[j].z;
    if constexpr (EffectSet::rotation) {
      b.w_i.x[l] = src.w[i].x, b.w_i.y[l] = src.w[i].y, b.w_i.z[l] = src.w[i].z;
      b.w_j.x[l] = src.w[j].x, b.w_j.y[l] = src.w[j].y, b.w_j.z[l] = src.w[j].z;
    }
    if constexpr (EffectSet::sliding || EffectSet::rolling || EffectSet::twisting) {
      // A pair that began to touch in this step holds no entry: zero springs.
      constexpr SpringLayout L = SpringLayout::of(EffectSet::bits);
      const std::uint32_t s = b.slot[l];
      const double* const u =
          s == kNoIndex ? kNoSprings : src.springs[s >> SpringPool::kShift] + (s & SpringPool::kMask) * L.size;
      const SpringEntry e = L.load(u);
      if constexpr (EffectSet::sliding) b.u_s.set(l, e.u_s);
      if constexpr (EffectSet::rolling) b.u_r.set(l, e.u_r);
      if constexpr (EffectSet::twisting) b.u_t[l] = e.u_t;
    }
    if constexpr (kTable) b.law[l] = src.material[i] * src.materials + src.material[j];
  }
}
#undef TINYDEM_NOT_VECTORISED

// The law on lane l of a batch (PairBatch, or WallBatch of wall_batch.hpp)
// with geometry g: springs read from the lane and advanced in place, F and
// T_i (and T_j for a pair) written to it. With kAssumeSticking the Coulomb limits are
// left out (friction_limit) and a lane that would slip keeps its input
// springs; the return value says whether the limits act (or would have).
template <class EffectSet, bool kAssumeSticking, class Batch>
[[gnu::always_inline]] inline bool law_lane(Batch& b, int l, const ContactGeometry& g, const ContactLaw& law,
                                            double dt) {
  [[maybe_unused]] Vec3 u_s, u_r, w_i, w_j;
  [[maybe_unused]] double u_t = 0;
  ContactSprings springs;
  if constexpr (EffectSet::sliding) u_s = b.u_s.get(l), springs.u_s = &u_s;
  if constexpr (EffectSet::rolling) u_r = b.u_r.get(l), springs.u_r = &u_r;
  if constexpr (EffectSet::twisting) u_t = b.u_t[l], springs.u_t = &u_t;
  if constexpr (EffectSet::rotation) w_i = b.w_i.get(l), w_j = b.w_j.get(l);
  bool slipping = false;
  const ContactResult r = contact_force<EffectSet, kAssumeSticking>(g, law, b.dv.get(l), w_i, w_j, dt, springs, &slipping);
  b.F.set(l, r.F);
  if constexpr (EffectSet::rotation) {
    b.T_i.set(l, r.T_i);
    if constexpr (Batch::kPairs) b.T_j.set(l, r.T_j);
  }
  const bool keep = kAssumeSticking && slipping;  // to be redone from the input springs
  if constexpr (EffectSet::sliding) b.u_s.set(l, select(keep, b.u_s.get(l), u_s));
  if constexpr (EffectSet::rolling) b.u_r.set(l, select(keep, b.u_r.get(l), u_r));
  if constexpr (EffectSet::twisting) b.u_t[l] = keep ? b.u_t[l] : u_t;
  return slipping;
}

// One pass of the law over lanes [0, b.count); kAssumeSticking as in law_lane, with
// slip[l] set where the limits act (or, assuming sticking, would: that
// lane's outputs are then to be redone). flatten, and the law's functions
// marked always inline (TINYDEM_LAW, solver/contact.hpp): a call left in
// the loop stops vectorisation.
// kTable: each lane takes its own law (b.laws); otherwise every lane takes
// law, the one law.
template <class EffectSet, bool kTable, bool kAssumeSticking>
[[gnu::flatten]] inline void contact_lanes(PairBatch& b, const ContactLaw& law, double dt, int* slip) {
  const Vec3 fallback_n{0, 0, 1};
  const int count = b.count;  // a local: the stores to slip cannot change it
  for (int l = 0; l < count; ++l) {
    const ContactGeometry g = contact_geometry<Partner::Sphere>(b.d.get(l), b.dist2[l], b.R_i[l], b.R_j[l],
                                                                b.inv_m_i[l], b.inv_m_j[l], fallback_n);
    bool slipping;
    if constexpr (kTable)
      slipping = law_lane<EffectSet, kAssumeSticking>(b, l, g, b.laws.get(l), dt);
    else
      slipping = law_lane<EffectSet, kAssumeSticking>(b, l, g, law, dt);
    slip[l] = slipping;
  }
}

// The law over a batch: every pair first as if it sticks, then the pairs
// that slip again with their Coulomb limits, gathered into a batch of their
// own (so that it vectorises too); or, after a batch with kSlipHeavy
// slipping lanes or more (b.slip_heavy), the whole law on every pair in one
// pass. kTable: laws is the table of laws, and
// each lane's law is copied from it by the lane's entry b.law[l] into b.laws
// first; otherwise every lane takes laws[0], the one law. Which of the two
// is decided per batch, never per pair.
template <class EffectSet, bool kTable>
inline void contact_forces(PairBatch& b, const ContactLaw* laws, double dt) {
  if constexpr (kTable)
    for (int l = 0; l < b.count; ++l) b.laws.set(l, laws[b.law[l]]);
  const ContactLaw& law = laws[0];
  if constexpr (!EffectSet::sliding && !EffectSet::rolling && !EffectSet::twisting) {
    int slip[kBatch];
    contact_lanes<EffectSet, kTable, false>(b, law, dt, slip);
  } else {
    int slip[kBatch];
    // Where many lanes slipped in the batch before, the law with its limits
    // on every lane costs less than the pass as if they stick and a second
    // pass on those that slip; both give each lane the same bits.
    if (b.slip_heavy) {
      contact_lanes<EffectSet, kTable, false>(b, law, dt, slip);
      int slipped = 0;
      for (int l = 0; l < b.count; ++l) slipped += slip[l];
      b.slip_heavy = slipped >= kSlipHeavy;
      return;
    }
    contact_lanes<EffectSet, kTable, true>(b, law, dt, slip);
    std::uint32_t slipping = 0;  // bit l: lane l would slip
    for (int l = 0; l < b.count; ++l) slipping |= std::uint32_t(slip[l] != 0) << l;
    b.slip_heavy = __builtin_popcount(slipping) >= kSlipHeavy;
    if (slipping == 0) return;
    // The slipping lanes into a batch of their own, visited by their bits
    // (a branch on each lane's slip mispredicts), and padded with copies of
    // its last lane to a whole number of vectors: a batch that ends inside
    // a vector would run its last lanes through the loop's scalar remainder.
    PairBatch s;
    int from[kBatch];
    auto copy_lane = [&](int l) {
      const int m = s.count++;
      s.d.set(m, b.d.get(l));
      s.dist2[m] = b.dist2[l];
      s.R_i[m] = b.R_i[l];
      s.R_j[m] = b.R_j[l];
      s.inv_m_i[m] = b.inv_m_i[l];
      s.inv_m_j[m] = b.inv_m_j[l];
      s.dv.set(m, b.dv.get(l));
      if constexpr (EffectSet::rotation) s.w_i.set(m, b.w_i.get(l)), s.w_j.set(m, b.w_j.get(l));
      if constexpr (EffectSet::sliding) s.u_s.set(m, b.u_s.get(l));
      if constexpr (EffectSet::rolling) s.u_r.set(m, b.u_r.get(l));
      if constexpr (EffectSet::twisting) s.u_t[m] = b.u_t[l];
      if constexpr (kTable) s.laws.set(m, b.laws.get(l));
    };
    int last = 0;
    for (std::uint32_t bits = slipping; bits != 0; bits &= bits - 1) {
      last = __builtin_ctz(bits);
      from[s.count] = last;
      copy_lane(last);
    }
    const int slipped = s.count;
    while (s.count % kVectorLanes != 0) copy_lane(last);
    contact_lanes<EffectSet, kTable, false>(s, law, dt, slip);  // slip: not read again
    for (int m = 0; m < slipped; ++m) {
      const int l = from[m];
      b.F.set(l, s.F.get(m));
      if constexpr (EffectSet::rotation) b.T_i.set(l, s.T_i.get(m)), b.T_j.set(l, s.T_j.get(m));
      if constexpr (EffectSet::sliding) b.u_s.set(l, s.u_s.get(m));
      if constexpr (EffectSet::rolling) b.u_r.set(l, s.u_r.get(m));
      if constexpr (EffectSet::twisting) b.u_t[l] = s.u_t[m];
    }
  }
}

}  // namespace tinydem
