// The batched contact kernels against the law of one contact: every lane of
// a batch of pairs (contact_forces) and of wall touches (wall_forces) gets
// bit for bit what contact_geometry and contact_force of solver/contact.hpp
// give that contact alone, whatever the batch's length (padded to whole
// vectors or not), however many of its lanes slip, and whichever of the two
// ways the pair kernel takes (a pass as if every lane sticks and a second
// on those that slip, or the whole law on every lane at once).
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <random>

#include "solver/contact.hpp"
#include "solver/fast/contact_batch.hpp"
#include "solver/fast/wall_batch.hpp"
#include "solver/material.hpp"

using namespace tinydem;

namespace {

using AllLaw = Effects<kRotation | kSliding | kRolling | kTwisting>;
using SlidingRolling = Effects<kRotation | kSliding | kRolling>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z); }

ContactLaw test_law() {
  Material m;
  m.young = 1e7;
  m.sliding_friction = 0.3;
  m.rolling_friction = 0.1;
  m.twisting_friction = 0.2;
  return make_contact_law(m, m);
}

// One contact's inputs: overlapping spheres (or a sphere on a wall), springs
// and velocities of a size that makes it stick, or slip by far.
struct Contact {
  Vec3 d, dv, w_i, w_j, u_s, u_r;
  double R_i, R_j, inv_m_i, inv_m_j, u_t;
};

Contact random_contact(std::mt19937_64& rng, bool slip) {
  std::uniform_real_distribution<double> u(-1, 1), radius(0.002, 0.01);
  Contact c;
  c.R_i = radius(rng), c.R_j = radius(rng);
  Vec3 n{u(rng), u(rng), u(rng)};
  n = (1 / std::sqrt(norm2(n))) * n;
  c.d = ((c.R_i + c.R_j) * (1 - 0.01 * (1.1 + u(rng)))) * n;  // overlaps of 0.1-2.1%
  c.inv_m_i = 1 / (1000 * c.R_i * c.R_i * c.R_i), c.inv_m_j = 1 / (1000 * c.R_j * c.R_j * c.R_j);
  const double v = slip ? 2.0 : 1e-4, spring = slip ? 1e-3 : 1e-8;
  c.dv = {v * u(rng), v * u(rng), v * u(rng)};
  c.w_i = {v * 100 * u(rng), v * 100 * u(rng), v * 100 * u(rng)};
  c.w_j = {v * 100 * u(rng), v * 100 * u(rng), v * 100 * u(rng)};
  c.u_s = {spring * u(rng), spring * u(rng), spring * u(rng)};
  c.u_r = {spring * u(rng), spring * u(rng), spring * u(rng)};
  c.u_t = spring * u(rng);
  return c;
}

struct Expected {
  ContactResult r;
  Vec3 u_s, u_r;
  double u_t;
};

template <class EffectSet, Partner kPartner>
Expected one_contact(const Contact& c, const ContactLaw& law, double dt) {
  const ContactGeometry g = contact_geometry<kPartner>(c.d, norm2(c.d), c.R_i, c.R_j, c.inv_m_i,
                                                        kPartner == Partner::Wall ? 0.0 : c.inv_m_j, Vec3{0, 0, 1});
  Expected e{{}, c.u_s, c.u_r, c.u_t};
  ContactSprings springs;
  if constexpr (EffectSet::sliding) springs.u_s = &e.u_s;
  if constexpr (EffectSet::rolling) springs.u_r = &e.u_r;
  if constexpr (EffectSet::twisting) springs.u_t = &e.u_t;
  e.r = contact_force<EffectSet>(g, law, c.dv, c.w_i, c.w_j, dt, springs);
  return e;
}

// Lanes of the batch that differ from their contacts alone.
template <class EffectSet, class Batch, bool kPairs>
int differing_lanes(const Batch& b, const std::vector<Expected>& expected) {
  int differ = 0;
  for (int l = 0; l < int(expected.size()); ++l) {
    const Expected& e = expected[std::size_t(l)];
    bool same = same_bits(b.F.get(l), e.r.F) && same_bits(b.T_i.get(l), e.r.T_i);
    if constexpr (kPairs) same = same && same_bits(b.T_j.get(l), e.r.T_j);
    if constexpr (EffectSet::sliding) same = same && same_bits(b.u_s.get(l), e.u_s);
    if constexpr (EffectSet::rolling) same = same && same_bits(b.u_r.get(l), e.u_r);
    if constexpr (EffectSet::twisting) same = same && same_bits(b.u_t[l], e.u_t);
    differ += !same;
  }
  return differ;
}

template <class EffectSet>
void check_pair_batches() {
  const ContactLaw law = test_law();
  const double dt = 1e-6;
  std::mt19937_64 rng(7);
  for (int count : {1, 3, 7, 8, 9, 13, 24, 31, 32}) {
    for (int slipping : {0, 1, 4, 8, count}) {
      if (slipping > count) continue;
      for (int way = 0; way < 4; ++way) {
        const bool heavy = way & 1, table = way & 2;
        std::vector<Expected> expected;
        PairBatch b;
        for (int l = 0; l < count; ++l) {
          const Contact c = random_contact(rng, l * 7 % count < slipping);
          expected.push_back(one_contact<EffectSet, Partner::Sphere>(c, law, dt));
          b.d.set(l, c.d), b.dist2[l] = norm2(c.d);
          b.R_i[l] = c.R_i, b.R_j[l] = c.R_j, b.inv_m_i[l] = c.inv_m_i, b.inv_m_j[l] = c.inv_m_j;
          b.dv.set(l, c.dv), b.w_i.set(l, c.w_i), b.w_j.set(l, c.w_j);
          b.u_s.set(l, c.u_s), b.u_r.set(l, c.u_r), b.u_t[l] = c.u_t;
          b.i[l] = b.j[l] = b.k[l] = std::uint32_t(l), b.deferred[l] = kNoIndex;
        }
        b.count = count;
        pad_to_vectors(b);  // as the step pads every batch
        for (int l = 0; l < kBatch; ++l) b.law[l] = 0;  // a table of one law
        b.slip_heavy = heavy;
        if (table)
          contact_forces<EffectSet, true>(b, &law, dt);
        else
          contact_forces<EffectSet, false>(b, &law, dt);
        INFO(count << " pairs, " << slipping << " made to slip, the whole law at once: " << heavy
                   << ", through a table of laws: " << table);
        CHECK(differing_lanes<EffectSet, PairBatch, true>(b, expected) == 0);
      }
    }
  }
}

template <class EffectSet>
void check_wall_batches() {
  const ContactLaw law = test_law();
  const double dt = 1e-6;
  std::mt19937_64 rng(11);
  for (int count : {1, 5, 8, 12, 32}) {
    for (int slipping : {0, 1, count}) {
      std::vector<Expected> expected;
      WallBatch b;
      for (int l = 0; l < count; ++l) {
        const Contact c = random_contact(rng, l < slipping);
        expected.push_back(one_contact<EffectSet, Partner::Wall>(c, law, dt));
        b.set_geometry(l, contact_geometry<Partner::Wall>(c.d, norm2(c.d), c.R_i, c.R_j, c.inv_m_i, 0.0, {0, 0, 1}));
        b.dv.set(l, c.dv), b.w_i.set(l, c.w_i), b.w_j.set(l, c.w_j);
        b.u_s.set(l, c.u_s), b.u_r.set(l, c.u_r), b.u_t[l] = c.u_t;
        b.i[l] = b.k[l] = std::uint32_t(l);
      }
      b.count = count;
      for (bool table : {false, true}) {
        WallBatch run = b;
        for (int l = 0; l < count; ++l) run.law[l] = 0;  // a table of one law
        if (table)
          wall_forces<EffectSet, true>(run, &law, dt);
        else
          wall_forces<EffectSet, false>(run, &law, dt);
        INFO(count << " wall touches, " << slipping << " made to slip, through a table of laws: " << table);
        CHECK(run.count == count);
        CHECK(differing_lanes<EffectSet, WallBatch, false>(run, expected) == 0);
      }
    }
  }
}

}  // namespace

TEST_CASE("contact batches: every lane as the law of its contact alone, slipping or not, any length",
          "[batched][kernel]") {
  check_pair_batches<AllLaw>();
  check_pair_batches<SlidingRolling>();
}

TEST_CASE("wall batches: every lane as the law of its touch alone, any length", "[batched][kernel]") {
  check_wall_batches<AllLaw>();
  check_wall_batches<SlidingRolling>();
}

TEST_CASE("contact batches: padding repeats the last pair up to whole vectors", "[batched][kernel]") {
  PairBatch b;
  for (int l = 0; l < 5; ++l) {
    b.i[l] = std::uint32_t(l), b.j[l] = std::uint32_t(10 + l), b.k[l] = std::uint32_t(20 + l);
    b.slot[l] = std::uint32_t(30 + l);
    b.deferred[l] = kNoIndex, b.d.set(l, {double(l), 0, 0}), b.dist2[l] = double(l * l);
  }
  b.count = 5;
  pad_to_vectors(b);
  CHECK(b.count % kVectorLanes == 0);
  for (int l = 5; l < b.count; ++l) {
    CHECK(b.i[l] == 4);
    CHECK(b.j[l] == 14);
    CHECK(b.k[l] == 24);
    CHECK(b.slot[l] == 34);
    CHECK(b.dist2[l] == 16);
  }
  PairBatch empty;
  pad_to_vectors(empty);
  CHECK(empty.count == 0);
}
