// LateForces (solver/fast/late_forces.hpp): the slabs of the blocks that
// wait are handed out one per block, the last one the thread freed first,
// else one never used, so that only as many slabs as blocks waited at once
// are ever written, and a slab stays with one thread.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <set>
#include <vector>

#include <catch2/catch.hpp>
#include "solver/fast/late_forces.hpp"

using tinydem::LateForces;
using tinydem::Vec3;

TEST_CASE("late forces: slabs from the front, one per waiting block, freed ones first", "[blocks]") {
  const std::size_t blocks = 10, B = 64, t = 0;
  LateForces late;
  late.reset(blocks, B, true, 1);
  CHECK(late.used() == 0);
  late.take(7, t);
  late.take(2, t);
  late.take(9, t);
  CHECK(late.used() == 3);
  // The first three slabs, in the order taken, each a block's size apart.
  CHECK(late.F(2) - late.F(7) == std::ptrdiff_t(B));
  CHECK(late.F(9) - late.F(2) == std::ptrdiff_t(B));
  CHECK(late.T(2) - late.T(7) == std::ptrdiff_t(B));
  // A slab holds its block's sums until the block is integrated.
  for (std::size_t b : {7u, 2u, 9u})
    for (std::size_t i = 0; i < B; ++i) late.F(b)[i] = {double(b), double(i), 0}, late.T(b)[i] = {0, 0, double(b)};
  for (std::size_t b : {7u, 2u, 9u})
    for (std::size_t i = 0; i < B; ++i) {
      REQUIRE(late.F(b)[i].x == double(b));
      REQUIRE(late.F(b)[i].y == double(i));
      REQUIRE(late.T(b)[i].z == double(b));
    }
  // A freed slab is the next one taken, the last freed first: three blocks
  // never waited at once here, so a fourth slab is never used.
  late.free(2, t);
  late.take(5, t);
  CHECK(late.F(5) == late.F(7) + B);
  late.free(7, t);
  late.free(9, t);
  late.take(0, t);
  late.take(1, t);
  CHECK(late.F(0) == late.F(5) + B);
  CHECK(late.F(1) == late.F(5) - std::ptrdiff_t(B));
  CHECK(late.used() == 3);
  // The next step starts from the first slab again, in the same storage.
  const Vec3* first = late.F(7);
  late.reset(blocks, B, true, 1);
  CHECK(late.used() == 0);
  late.take(4, t);
  CHECK(late.F(4) == first);
}

TEST_CASE("late forces: a slab one thread freed is not another thread's", "[blocks]") {
  LateForces late;
  late.reset(8, 16, false, 2);
  late.take(0, 0);
  late.free(0, 0);
  late.take(1, 1);  // thread 1 has freed none: a new slab
  CHECK(late.F(1) != late.F(0));
  late.take(2, 0);  // thread 0 has: its own
  CHECK(late.F(2) == late.F(0));
  CHECK(late.used() == 2);
}

TEST_CASE("late forces: without rotation no torques; memory counts the slabs used; a copy starts empty", "[blocks]") {
  LateForces late;
  late.reset(4, 16, false, 1);
  late.take(1, 0);
  CHECK(late.T(1) == nullptr);
  // One slab used of the four reserved: one slab's memory.
  CHECK(late.bytes() >= 16 * sizeof(Vec3));
  CHECK(late.bytes() < 2 * 16 * sizeof(Vec3));
  // It stays counted in later steps that use fewer.
  late.reset(4, 16, false, 1);
  CHECK(late.bytes() >= 16 * sizeof(Vec3));
  LateForces copy = late;
  CHECK(copy.bytes() == 0);
  CHECK(copy.used() == 0);
  late.reset(4, 16, true, 1);
  late.take(3, 0);
  CHECK(late.T(3) != nullptr);
}

TEST_CASE("late forces: blocks taking slabs on several threads get distinct ones", "[blocks]") {
  const std::size_t blocks = 200, B = 8;
  for (int threads : {1, 2, 4}) {
    LateForces late;
    late.reset(blocks, B, true, std::size_t(threads));
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int b = 0; b < int(blocks); ++b)
      if (b % 3 != 0) late.take(std::size_t(b), std::size_t(omp_get_thread_num()));
    // None freed: a slab each, all among the first ones.
    std::set<const Vec3*> slabs;
    std::size_t waiting = 0;
    for (std::size_t b = 0; b < blocks; ++b)
      if (b % 3 != 0) ++waiting, slabs.insert(late.F(b));
    CHECK(late.used() == waiting);
    CHECK(slabs.size() == waiting);
    const Vec3* front = *std::min_element(slabs.begin(), slabs.end());
    for (const Vec3* s : slabs) CHECK(std::size_t(s - front) < waiting * B);
  }
}

TEST_CASE("late forces: blocks freeing as they go use no more slabs than wait at once", "[blocks]") {
  const std::size_t blocks = 400, B = 4;
  for (int threads : {1, 2, 4}) {
    LateForces late;
    late.reset(blocks, B, false, std::size_t(threads));
    std::atomic<int> overwritten{0};
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int b = 0; b < int(blocks); ++b) {
      const std::size_t t = std::size_t(omp_get_thread_num());
      late.take(std::size_t(b), t);
      Vec3* const f = late.F(std::size_t(b));
      for (std::size_t i = 0; i < B; ++i) f[i] = {double(b), 0, 0};
      for (std::size_t i = 0; i < B; ++i) overwritten += f[i].x != double(b);  // by another block
      late.free(std::size_t(b), t);
    }
    CHECK(overwritten == 0);
    // Each thread holds at most one slab at a time, and reuses its own.
    CHECK(late.used() >= 1);
    CHECK(late.used() <= std::size_t(threads));
  }
}
