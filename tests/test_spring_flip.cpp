// A contact's springs when the index order of its particles flips: a pair
// is listed as (i, j) with i < j, and a re-sort that reverses the order of
// two touching particles makes it (j, i). The sliding spring integrates
// v_i - v_j at the contact and turns sign with the pair; the rolling and
// twisting springs integrate (w_i - w_j) x n and (w_i - w_j) . n, in which
// both factors turn sign, and keep theirs (docs/physics.md section 6.1).
// The impact of spheres of radii R and 5R with spin (a benchmark of DEM
// codes at the impact level) must rebound alike whatever the order of the
// two in the scene and whatever the sort does while they touch.
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>

#include "solver/fast/neighbor_list.hpp"
#include "solver/timestep.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

// The small sphere (R = 0.1 m, aluminium alloy) hits the large one (5R,
// 1000 times as dense: nearly a wall) at v_n = 0.2 m/s along +x, spinning
// at R w_z / v_n = incident (and, with all effects, about x: the twisting
// spring) as in test 8 of Chung and Ooi (2011, Granular Matter 13, 643).
// Both start in one cell of the sort's grid (edge 2 R_max = 1 m in this
// domain), where the particles are sorted by index, 2e-6 m below the cell
// border y = 0. With incident < 0 friction pushes the small sphere along
// +y, across that border: it then sorts after the large one. Listed first
// in the scene, it is sorted first until then, and a re-sort in the
// contact reverses the pair.
struct ImpactCase {
  double incident = -0.5;  // R w_z / v_n
  unsigned effects = kRotation | kSliding | kRolling | kTwisting;
  NormalForce normal_force = NormalForce::Signed;
};

constexpr double kR = 0.1, kVn = 0.2, kMu = 0.4, kE = 0.5, kDensity = 2700, kHeavy = 1000;

Material aluminium(NormalForce f) {
  Material m;
  m.density = kDensity;
  m.young = 7e10;
  m.poisson = 0.33;
  m.restitution = kE;
  m.sliding_friction = kMu;
  m.rolling_friction = 0.1;
  m.twisting_friction = 0.2;
  m.normal_force = f;
  return m;
}

double contact_time(const Material& m) {
  return hertz_contact_time(sphere_mass(kDensity, kR), 5.0 / 6.0 * kR, effective_young(m, m), kVn);
}

struct Rebound {
  Vec3 v, w, V, W;  // the small sphere's, the large one's
  int flips = 0;    // steps in contact whose sort reversed the pair
  int steps = 0;    // steps in contact
};

Rebound impact(const ImpactCase& ic, bool small_first, int sort_interval, bool batched) {
  const Material m = aluminium(ic.normal_force);
  WorldConfig c = test_config(m, contact_time(m) / 400, ic.effects);
  c.domain = {{-2, -2, -2}, {2, 2, 2}};
  c.sort_interval = sort_interval;
  c.batched = batched;
  World w(c);
  const double y0 = -2e-6, gap = 2 * kVn * c.dt;  // touch in the second step
  const Vec3 x_small{0.2, y0, 0}, x_large{0.2 + 6 * kR + gap, y0, 0};
  const double w_x = (ic.effects & kTwisting) ? 0.3 * kVn / kR : 0.0;
  const Vec3 v_small{kVn, 0, 0}, w_small{w_x, 0, ic.incident * kVn / kR};
  auto add_small = [&] { return w.add_particle(x_small, kR, v_small, w_small); };
  auto add_large = [&] { w.add_particle(x_large, 5 * kR, {}, {}, {}, kHeavy * kDensity); };
  std::uint32_t small_id;
  if (small_first) {
    small_id = add_small();
    add_large();
  } else {
    add_large();
    small_id = add_small();
  }
  Rebound r;
  bool touched = false;
  std::uint32_t first = kNoIndex;
  for (int k = 0; k < 100000; ++k) {
    w.step();
    const Particles& p = w.particles();
    const bool in_contact = norm(p.x[0] - p.x[1]) < 6 * kR;
    r.flips += in_contact && first != kNoIndex && p.id[0] != first;
    first = p.id[0];
    r.steps += in_contact;
    touched |= in_contact;
    if (touched && !in_contact) break;
  }
  const Particles& p = w.particles();
  const int s = p.id[0] == small_id ? 0 : 1;
  r.v = p.v[s], r.w = p.w[s], r.V = p.v[1 - s], r.W = p.w[1 - s];
  return r;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }
bool same_bits(const Rebound& a, const Rebound& b) {
  return same_bits(a.v, b.v) && same_bits(a.w, b.w) && same_bits(a.V, b.V) && same_bits(a.W, b.W);
}

// Every run of the case (either scene order, a re-sort every step or none,
// the plain and the batched path) against the first. Bit for bit: exchanging
// i and j negates d, n, v_i - v_j, the contact velocity and the sliding
// spring exactly and only reorders the factors of products and the terms of
// two-term sums, and each sphere has this one contact, so that no force sum
// is reordered either.
Rebound same_everywhere(const ImpactCase& ic) {
  const Rebound ref = impact(ic, false, std::numeric_limits<int>::max(), false);
  REQUIRE(ref.steps > 100);
  REQUIRE(ref.flips == 0);
  for (bool batched : {false, true})
    for (bool small_first : {false, true})
      for (int sort_interval : {1, std::numeric_limits<int>::max()}) {
        const Rebound r = impact(ic, small_first, sort_interval, batched);
        INFO((batched ? "batched" : "plain") << ", " << (small_first ? "small" : "large") << " sphere first, sort every "
                                             << sort_interval << " steps: " << r.flips << " reversals in contact");
        CHECK(r.steps == ref.steps);
        CHECK(same_bits(r, ref));
        // The case exercises the reversal: with a re-sort every step the
        // small-first runs reverse the pair while it touches (the others may
        // too, where the small sphere crosses back); without, none does.
        if (sort_interval == 1 && small_first) CHECK(r.flips > 0);
        if (sort_interval != 1) CHECK(r.flips == 0);
      }
  return ref;
}

}  // namespace

// The sphere pairs' carry, where the sliding spring turns sign with a
// reversed pair, is checked in test_spring_pool.cpp.
TEST_CASE("spring flip: a mesh list carries each (particle, element) pair's springs across a rebuild, unturned",
          "[flip]") {
  // Old: particle 0 near element 2, particle 1 near element 5. New: the
  // two particles swapped (new 0 = old 1), and new 0 near element 7 too.
  PairList old_list, fresh;
  old_list.start = {0, 1, 2};
  old_list.other = {2, 5};
  old_list.u_s = {{1e-6, -2e-6, 3e-6}, {8e-6, 9e-6, -1e-6}};
  old_list.u_r = {{4e-6, 5e-6, -6e-6}, {-2e-6, 1e-6, 3e-6}};
  old_list.u_t = {7e-6, -5e-6};
  fresh.start = {0, 2, 3};
  fresh.other = {5, 7, 2};
  fresh.size_history(kSliding | kRolling | kTwisting);
  carry_history(old_list, fresh, {1, 0});
  CHECK(fresh.u_s[0] == old_list.u_s[1]);  // (old 1, element 5), not negated
  CHECK(fresh.u_r[0] == old_list.u_r[1]);
  CHECK(fresh.u_t[0] == old_list.u_t[1]);
  CHECK(fresh.u_s[1] == Vec3{});  // element 7: a new candidate, zero springs
  CHECK(fresh.u_r[1] == Vec3{});
  CHECK(fresh.u_t[1] == 0);
  CHECK(fresh.u_s[2] == old_list.u_s[0]);  // (old 0, element 2)
  CHECK(fresh.u_t[2] == old_list.u_t[0]);
  // A particle the old list does not have holds nothing.
  carry_history(old_list, fresh, {kNoIndex, 0});
  CHECK(fresh.u_s[0] == Vec3{});
  CHECK(fresh.u_s[2] == old_list.u_s[0]);
}

TEST_CASE("spring flip: an R/5R impact with spin rebounds alike whatever the scene order and the re-sorts",
          "[flip]") {
  // R w / v_n = -0.5: the contact sticks for much of the impact, and its
  // springs decide the rebound; all three springs are on.
  const Rebound r = same_everywhere(ImpactCase{});
  // The small sphere rebounds at e v_n and leaves with some of its spin.
  CHECK(r.v.x / kVn == Approx(-kE).epsilon(1e-3));
  CHECK(r.w.z * kR / kVn > -0.5);
  CHECK(r.w.z * kR / kVn < 0.0);
}

TEST_CASE("spring flip: the R/5R impact in gross sliding against the rigid-body impulse", "[flip]") {
  // R w / v_n = -5 > 7/2 mu (1+e): the contact point slides throughout.
  // With the normal force floored (docs/physics.md section 5.2) the normal
  // impulse is J_n = (1+e) m* v_n and friction adds J_t = mu J_n along +y:
  //   v_y' = J_t / m,   w_z' = w_z + (r_i/R) 5/2 J_t / (m R)     (I = 2/5 m R^2)
  // with r_i = R - delta/2, R to 2e-4 here.
  ImpactCase ic;
  ic.incident = -5;
  ic.effects = kRotation | kSliding;
  ic.normal_force = NormalForce::Floored;
  const Rebound r = same_everywhere(ic);
  const double m = sphere_mass(kDensity, kR), M = sphere_mass(kHeavy * kDensity, 5 * kR);
  const double m_eff = m * M / (m + M);
  const double J_t = kMu * (1 + kE) * m_eff * kVn;
  CHECK(r.v.x / kVn == Approx(-kE).epsilon(2e-4));
  CHECK(r.v.y == Approx(J_t / m).epsilon(2e-4));
  CHECK(r.w.z * kR / kVn == Approx(ic.incident + 2.5 * J_t / (m * kVn)).epsilon(3e-4));
  // Momentum: the large sphere takes -J.
  CHECK(r.V.y * M == Approx(-J_t).epsilon(2e-4));
}
