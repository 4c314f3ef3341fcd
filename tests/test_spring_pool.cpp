// The springs of the sphere pairs live in a pool, one entry per touching
// pair (solver/spring_pool.hpp); a rebuild carries each pair's entry over
// and puts the pool back in list order (solver/fast/spring_order.hpp).
// Whatever path the ordering takes, each pair must keep exactly its own
// springs: checked here against the springs by pair taken before, bit for
// bit, on pools that span several chunks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>

#include "solver/fast/neighbor_list.hpp"
#include "solver/fast/spring_order.hpp"

using namespace tinydem;

namespace {

constexpr unsigned kAll = kSliding | kRolling | kTwisting;

SpringEntry entry_for(std::uint32_t tag) {
  SpringEntry e;
  e.u_s = {1e-6 * tag, -2e-6 * tag, 3e-6};
  e.u_r = {4e-6, 5e-6 * tag, -6e-6 * tag};
  e.u_t = 7e-6 * tag + 1;
  return e;
}

bool same_bits(const PairList& a, const PairList& b) {
  auto eq = [](const auto& x, const auto& y) {
    return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0);
  };
  return eq(a.u_s, b.u_s) && eq(a.u_r, b.u_r) && eq(a.u_t, b.u_t);
}

// A list of P pairs (one row) whose pool holds `ordered` entries in list
// order, of which the pairs in `dropped` no longer name theirs, and then
// `added` entries named by pairs that hold none, in the given order.
struct Case {
  PairList list;
  SpringPool pool;
};
Case make_case(std::uint32_t P, double holding, std::uint32_t added, bool shuffled, std::uint32_t seed,
               unsigned effects = kAll) {
  Case c;
  c.list.start = {0, P};
  c.list.other.resize(P);
  std::iota(c.list.other.begin(), c.list.other.end(), 1u);
  c.pool.set_effects(effects);
  c.list.slot.assign(P, kNoIndex);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::uint32_t> holders;
  for (std::uint32_t k = 0; k < P; ++k)
    if (u(rng) < holding) holders.push_back(k);
  for (std::uint32_t k : holders) c.list.slot[k] = c.pool.add(), c.pool.put(c.list.slot[k], entry_for(k + 1));
  c.pool.ordered = c.pool.used;
  // Some holders drop their entry (they separated).
  for (std::uint32_t k : holders)
    if (u(rng) < 0.2) c.list.slot[k] = kNoIndex;
  // Pairs that began to touch get entries at the end, in pair order.
  for (std::uint32_t k = 0, n = 0; k < P && n < added; ++k)
    if (c.list.slot[k] == kNoIndex && u(rng) < 0.5)
      c.list.slot[k] = c.pool.add(), c.pool.put(c.list.slot[k], entry_for(k + 1)), ++n;
  if (shuffled) {  // as after a re-sort: the list order no longer follows the pool's
    std::vector<std::uint32_t> perm(P);
    std::iota(perm.begin(), perm.end(), 0u);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<std::uint32_t> slot(P);
    for (std::uint32_t k = 0; k < P; ++k) slot[k] = c.list.slot[perm[k]];
    c.list.slot = slot;
  }
  return c;
}

void check_ordering(Case c, bool expect_moved) {
  PairList before;
  pairs_from_pool(c.list, c.pool, before);
  const std::uint32_t live =
      std::uint32_t(std::count_if(c.list.slot.begin(), c.list.slot.end(), [](std::uint32_t s) { return s != kNoIndex; }));
  const std::uint32_t used = c.pool.used;
  order_springs(c.list, c.pool);
  PairList after;
  pairs_from_pool(c.list, c.pool, after);
  CHECK(same_bits(before, after));  // each pair its own springs
  if (expect_moved) {
    // In list order, front to back, nothing else kept.
    CHECK(c.pool.used == live);
    CHECK(c.pool.ordered == live);
    std::uint32_t next = 0;
    bool in_order = true;
    for (std::uint32_t s : c.list.slot)
      if (s != kNoIndex) in_order = in_order && s == next++;
    CHECK(in_order);
  } else {
    CHECK(c.pool.used == used);  // left as it was
  }
}

}  // namespace

TEST_CASE("spring pool: ordering keeps each pair's springs, on every path", "[springs]") {
  SECTION("many entries dropped and added: closed up and merged") {
    check_ordering(make_case(20000, 0.7, 3000, false, 1), true);
  }
  SECTION("a fifth dropped, none added: closed up") {
    check_ordering(make_case(20000, 0.7, 0, false, 3), true);
  }
  SECTION("few out of place: left where they are") {
    Case few;
    few.list.start = {0, 9000};
    few.list.other.assign(9000, 0);
    few.pool.set_effects(kAll);
    few.list.slot.assign(9000, kNoIndex);
    for (std::uint32_t k = 0; k < 9000; ++k) few.list.slot[k] = few.pool.add(), few.pool.put(k, entry_for(k + 1));
    few.pool.ordered = few.pool.used;
    for (std::uint32_t k = 0; k < 9000; k += 100) few.list.slot[k] = kNoIndex;  // 90 dropped: 1%
    check_ordering(few, false);
  }
  SECTION("after a re-sort: by the permutation's cycles") {
    check_ordering(make_case(20000, 0.7, 500, true, 4), true);
  }
  SECTION("entries of the effects on only: sliding, sliding and rolling") {
    check_ordering(make_case(20000, 0.7, 3000, false, 7, kSliding), true);
    check_ordering(make_case(20000, 0.7, 500, true, 8, kSliding | kRolling), true);
    check_ordering(make_case(20000, 0.7, 0, false, 9, kRolling | kTwisting), true);
  }
  SECTION("empty lists and empty pools") {
    check_ordering(make_case(0, 0.7, 0, false, 5), true);
    check_ordering(make_case(1000, 0.0, 0, false, 6), true);
  }
}

TEST_CASE("spring pool: an entry holds the springs of the effects on, and reads zero for the others", "[springs]") {
  CHECK(SpringLayout::of(kAll).size == 7);
  CHECK(SpringLayout::of(kSliding | kRolling).size == 6);
  CHECK(SpringLayout::of(kSliding).size == 3);
  CHECK(SpringLayout::of(kRotation | kMesh).size == 0);
  SpringPool pool;
  pool.set_effects(kSliding | kTwisting);
  CHECK(pool.layout().size == 4);
  const std::uint32_t a = pool.add(), b = pool.add();
  pool.put(a, entry_for(5));
  pool.put(b, entry_for(6));
  const SpringEntry e = entry_for(5), got = pool.get(a);
  CHECK(got.u_s == e.u_s);
  CHECK(got.u_r == Vec3{});  // rolling is off: not held
  CHECK(got.u_t == e.u_t);
  CHECK(pool.get(b).u_t == entry_for(6).u_t);  // entries do not overlap
  CHECK(pool.bytes() == SpringPool::kChunk * 4 * sizeof(double));
  // Across chunks: entry kChunk is the first of the second chunk.
  for (std::size_t s = 2; s <= SpringPool::kChunk; ++s) pool.put(pool.add(), entry_for(std::uint32_t(s)));
  CHECK(pool.get(SpringPool::kChunk).u_s == entry_for(std::uint32_t(SpringPool::kChunk)).u_s);
  CHECK(pool.get(a).u_s == e.u_s);
}

TEST_CASE("spring pool: carried across a rebuild, a reversed pair's sliding spring turns sign, the others do not",
          "[springs][flip]") {
  // Two particles whose indices swap: the old list has the pair as (0, 1),
  // the new one as (0, 1) again, with new 0 = old 1.
  PairList old_list, fresh;
  old_list.start = {0, 1, 1};
  old_list.other = {1};
  SpringPool pool;
  pool.set_effects(kAll);
  old_list.slot = {pool.add()};
  const SpringEntry e = entry_for(3);
  pool.put(0, e);
  fresh.start = {0, 1, 1};
  fresh.other = {1};
  carry_slots(old_list, fresh, {1, 0}, pool);
  REQUIRE(fresh.slot.size() == 1);
  REQUIRE(fresh.slot[0] == 0);
  CHECK(pool.get(0).u_s == -e.u_s);
  CHECK(pool.get(0).u_r == e.u_r);
  CHECK(pool.get(0).u_t == e.u_t);
  // Kept order: as it was (the sign already turned above stays turned).
  carry_slots(old_list, fresh, {0, 1}, pool);
  CHECK(fresh.slot[0] == 0);
  CHECK(pool.get(0).u_s == -e.u_s);
  // A pair with a particle the old list does not have holds nothing.
  fresh.start = {0, 1, 1, 1};
  fresh.other = {2};
  carry_slots(old_list, fresh, {0, 1, kNoIndex}, pool);
  CHECK(fresh.slot[0] == kNoIndex);
}
