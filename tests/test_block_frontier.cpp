// BlockFrontier (solver/block_frontier.hpp): blocks finished in any order, on
// any number of threads, are each advanced once, in block order, never
// before every block up to them has finished, and never on two threads at once.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include "solver/block_frontier.hpp"

using tinydem::BlockFrontier;

namespace {

struct Check {
  std::vector<std::atomic<int>> finished;
  std::vector<int> advanced;  // written only while the frontier is held
  std::atomic<int> inside{0}, overlaps{0}, early{0};
  explicit Check(std::size_t blocks) : finished(blocks) {}
};

void finish(BlockFrontier& frontier, Check& c, std::size_t b) {
  c.finished[b].store(1);
  frontier.finished(b, [&](std::size_t f) {
    if (c.inside.fetch_add(1) != 0) c.overlaps.fetch_add(1);
    for (std::size_t k = 0; k <= f; ++k)
      if (!c.finished[k].load()) c.early.fetch_add(1);
    c.advanced.push_back(int(f));
    c.inside.fetch_sub(1);
  });
}

void require_in_order(Check& c, const BlockFrontier& frontier, std::size_t blocks) {
  REQUIRE(frontier.complete());
  REQUIRE(c.overlaps.load() == 0);
  REQUIRE(c.early.load() == 0);
  REQUIRE(c.advanced.size() == blocks);
  for (std::size_t k = 0; k < blocks; ++k) REQUIRE(c.advanced[k] == int(k));
}

}  // namespace

TEST_CASE("block frontier: blocks finished in reverse and shuffled order advance in order", "[frontier]") {
  const std::size_t blocks = 50;
  std::vector<std::size_t> order(blocks);
  for (std::size_t k = 0; k < blocks; ++k) order[k] = blocks - 1 - k;
  for (int shuffle = 0; shuffle < 3; ++shuffle) {
    if (shuffle > 0) std::shuffle(order.begin(), order.end(), std::mt19937(shuffle));
    BlockFrontier frontier(blocks);
    Check c(blocks);
    for (std::size_t k = 0; k + 1 < blocks; ++k) {
      finish(frontier, c, order[k]);
      // Nothing past the first unfinished block has been advanced.
      std::size_t first_open = 0;
      while (first_open < blocks && c.finished[first_open].load()) ++first_open;
      REQUIRE(c.advanced.size() == first_open);
    }
    finish(frontier, c, order[blocks - 1]);
    require_in_order(c, frontier, blocks);
  }
}

TEST_CASE("block frontier: threads finishing blocks at once advance each block once, in order", "[frontier]") {
  const std::size_t blocks = 2000;
  for (int threads : {2, 4, 8}) {
    for (int round = 0; round < 20; ++round) {
      BlockFrontier frontier(blocks);
      Check c(blocks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
      for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
        // Uneven work, so that blocks finish out of order.
        volatile double sink = 0;
        for (int k = 0; k < int((b * 7919 + round * 104729) % 97) * 20; ++k) sink = sink + k;
        finish(frontier, c, std::size_t(b));
      }
      require_in_order(c, frontier, blocks);
    }
  }
}

TEST_CASE("block frontier: no blocks is complete at once", "[frontier]") {
  BlockFrontier frontier(0);
  REQUIRE(frontier.complete());
}

TEST_CASE("block frontier: one frontier reset between loops of more and fewer blocks", "[frontier]") {
  BlockFrontier frontier;  // as World keeps it, from step to step
  for (const std::size_t blocks : {300, 1200, 40, 1200, 0, 700}) {
    frontier.reset(blocks);
    Check c(blocks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(2)
    for (std::int64_t b = 0; b < std::int64_t(blocks); ++b) {
      volatile double sink = 0;
      for (int k = 0; k < int((b * 7919) % 97) * 20; ++k) sink = sink + k;
      finish(frontier, c, std::size_t(b));
    }
    require_in_order(c, frontier, blocks);
  }
}
