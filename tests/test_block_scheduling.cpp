// How step_batched schedules its blocks.
// BlockReaders (solver/fast/block_readers.hpp): blocks finished in any order, on
// any number of threads, are each advanced exactly once, never before every
// block that reads them has finished, and all of them by the end.
// BlockHandoff (solver/fast/block_handoff.hpp): with the two, each block is
// integrated exactly once, after its last reader, by the thread that took it.
// BlockQueue (solver/fast/block_queue.hpp): every block is handed out exactly
// once, a thread alone runs its own run first, in order, and the runs of
// threads that never come are taken by the others.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include "solver/fast/block_handoff.hpp"
#include "solver/fast/block_queue.hpp"
#include "solver/fast/block_readers.hpp"

using tinydem::BlockHandoff;
using tinydem::BlockQueue;
using tinydem::BlockReaders;

namespace {

// last_read[a] in [a, a + reach], capped at the last block.
std::vector<std::uint32_t> random_reads(std::size_t blocks, int reach, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint32_t> last_read(blocks);
  for (std::size_t a = 0; a < blocks; ++a)
    last_read[a] = std::uint32_t(std::min<std::size_t>(blocks - 1, a + rng() % (reach + 1)));
  return last_read;
}

struct Check {
  std::vector<std::atomic<int>> finished, advanced;
  std::atomic<int> early{0};
  explicit Check(std::size_t blocks) : finished(blocks), advanced(blocks) {}
};

void finish(BlockReaders& readers, const std::vector<std::uint32_t>& last_read, Check& c, std::size_t a) {
  c.finished[a].store(1);
  readers.finished(a, [&](std::size_t b) {
    // Every reader of b (a' <= b with last_read[a'] >= b) has finished.
    for (std::size_t r = 0; r <= b; ++r)
      if (last_read[r] >= b && !c.finished[r].load()) c.early.fetch_add(1);
    c.advanced[b].fetch_add(1);
  });
}

void require_each_once(const Check& c, const BlockReaders& readers) {
  REQUIRE(readers.complete());
  REQUIRE(c.early.load() == 0);
  for (const auto& a : c.advanced) REQUIRE(a.load() == 1);
}

}  // namespace

TEST_CASE("block readers: blocks finished in shuffled order are advanced once, after their last reader",
          "[readers]") {
  const std::size_t blocks = 60;
  const std::vector<std::uint32_t> last_read = random_reads(blocks, 3, 7);
  BlockReaders readers;
  readers.set(last_read);
  std::vector<std::size_t> order(blocks);
  for (std::size_t k = 0; k < blocks; ++k) order[k] = blocks - 1 - k;
  for (int shuffle = 0; shuffle < 4; ++shuffle) {
    if (shuffle > 0) std::shuffle(order.begin(), order.end(), std::mt19937(shuffle));
    readers.reset();
    Check c(blocks);
    for (std::size_t k = 0; k < blocks; ++k) {
      finish(readers, last_read, c, order[k]);
      // A block is advanced exactly when all of its readers have finished.
      for (std::size_t b = 0; b < blocks; ++b) {
        bool ready = true;
        for (std::size_t r = 0; r <= b; ++r) ready = ready && (last_read[r] < b || c.finished[r].load());
        REQUIRE(c.advanced[b].load() == (ready ? 1 : 0));
      }
    }
    require_each_once(c, readers);
  }
}

TEST_CASE("block readers: threads finishing blocks at once advance each block once", "[readers]") {
  const std::size_t blocks = 2000;
  for (int threads : {2, 4, 8}) {
    for (int round = 0; round < 10; ++round) {
      const std::vector<std::uint32_t> last_read = random_reads(blocks, 1 + round % 4, unsigned(round));
      BlockReaders readers;
      readers.set(last_read);
      readers.reset();
      Check c(blocks);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
      for (std::int64_t a = 0; a < std::int64_t(blocks); ++a) {
        // Uneven work, so that blocks finish out of order.
        volatile double sink = 0;
        for (int k = 0; k < int((a * 7919 + round * 104729) % 97) * 20; ++k) sink = sink + k;
        finish(readers, last_read, c, std::size_t(a));
      }
      require_each_once(c, readers);
    }
  }
}

TEST_CASE("block readers: no blocks is complete at once", "[readers]") {
  BlockReaders readers;
  readers.set({});
  readers.reset();
  REQUIRE(readers.complete());
}

TEST_CASE("block readers: one object set and reset between loops of more and fewer blocks", "[readers]") {
  BlockReaders readers;  // as World keeps it, from step to step
  for (const std::size_t blocks : {300, 1200, 40, 1200, 0, 700}) {
    const std::vector<std::uint32_t> last_read = random_reads(blocks, 2, unsigned(blocks));
    readers.set(last_read);
    for (int step = 0; step < 3; ++step) {
      readers.reset();
      Check c(blocks);
#pragma omp parallel for schedule(static) num_threads(2)
      for (std::int64_t a = 0; a < std::int64_t(blocks); ++a) finish(readers, last_read, c, std::size_t(a));
      require_each_once(c, readers);
    }
  }
}

TEST_CASE("block queue: one thread takes its own run in order, then the others' from their backs", "[queue]") {
  BlockQueue queue;
  queue.reset(10, 2);  // runs [0, 5) and [5, 10)
  std::vector<std::size_t> got;
  std::size_t b;
  while (queue.next(0, b)) got.push_back(b);
  REQUIRE(got == std::vector<std::size_t>{0, 1, 2, 3, 4, 9, 8, 7, 6, 5});
  queue.reset(10, 2);
  got.clear();
  while (queue.next(1, b)) got.push_back(b);
  REQUIRE(got == std::vector<std::size_t>{5, 6, 7, 8, 9, 4, 3, 2, 1, 0});
}

TEST_CASE("block queue: rebalanced runs follow what each thread took in the last loop", "[queue]") {
  BlockQueue queue;
  std::size_t b;
  auto drain = [&](std::size_t t) {
    std::vector<std::size_t> got;
    while (queue.next(t, b)) got.push_back(b);
    return got;
  };
  queue.reset(10, 2);  // runs [0, 5) and [5, 10)
  REQUIRE(queue.next(1, b));
  REQUIRE(b == 5);
  REQUIRE(queue.next(1, b));
  REQUIRE(b == 6);
  REQUIRE(drain(0) == std::vector<std::size_t>{0, 1, 2, 3, 4, 9, 8, 7});  // took 8 of 10
  // Thread 0's run moves halfway from 5 to 8 blocks: (5 + 8) / 2 = 6.
  queue.rebalance(10, 2);
  REQUIRE(drain(0) == std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 9, 8, 7, 6});
  // Now it took all 10: (6 + 10) / 2 = 8.
  queue.rebalance(10, 2);
  REQUIRE(drain(1) == std::vector<std::size_t>{8, 9, 7, 6, 5, 4, 3, 2, 1, 0});
  // Thread 1 took all 10: thread 0's run is (8 + 0) / 2 = 4 long.
  queue.rebalance(10, 2);
  REQUIRE(drain(1) == std::vector<std::size_t>{4, 5, 6, 7, 8, 9, 3, 2, 1, 0});

  // Other blocks or runs, or a loop not run to its end: equal runs again.
  queue.rebalance(12, 2);
  REQUIRE(drain(1) == std::vector<std::size_t>{6, 7, 8, 9, 10, 11, 5, 4, 3, 2, 1, 0});
  queue.rebalance(12, 3);
  REQUIRE(drain(2) == std::vector<std::size_t>{8, 9, 10, 11, 3, 2, 1, 0, 7, 6, 5, 4});
  queue.rebalance(12, 3);
  REQUIRE(queue.next(0, b));
  queue.rebalance(12, 3);  // 1 of 12 taken
  REQUIRE(drain(1) == std::vector<std::size_t>{4, 5, 6, 7, 11, 10, 9, 8, 3, 2, 1, 0});
}

TEST_CASE("block queue: a lasting imbalance stops costing steals", "[queue]") {
  // Thread 1 gets through one block for every three of thread 0's, taking
  // turns as in a parallel loop: after a few loops each keeps to its run.
  BlockQueue queue;
  queue.reset(400, 2);
  std::size_t steals = 0;
  for (int loop = 0; loop < 12; ++loop) {
    queue.rebalance(400, 2);
    std::vector<std::size_t> mine[2];
    std::size_t b;
    bool more = true;
    for (int turn = 0; more; ++turn) {
      const std::size_t t = turn % 4 == 3 ? 1 : 0;
      more = queue.next(t, b);
      if (more) mine[t].push_back(b);
    }
    // Without steals thread 0 took [0, m) and thread 1 the rest.
    const std::size_t m = mine[0].size();
    steals = std::size_t(std::count_if(mine[0].begin(), mine[0].end(), [&](std::size_t x) { return x >= m; }));
    if (loop == 0) REQUIRE(steals >= 90);  // equal runs: thread 0 took a hundred of thread 1's blocks
  }
  REQUIRE(steals <= 1);
}

TEST_CASE("block queue: threads taking blocks at once get each block once", "[queue]") {
  BlockQueue queue;  // one queue over loops of more and fewer blocks, as World keeps it
  for (const std::size_t blocks : {0, 1, 3, 2000, 40, 2000, 700}) {
    for (int threads : {1, 2, 3, 8}) {
      for (std::size_t runs : {std::size_t(threads), std::size_t(threads) + 2}) {  // more runs than threads: some never come
        queue.rebalance(blocks, runs);  // after the last loop's shares, or equal
        std::vector<std::atomic<int>> taken(blocks);
#pragma omp parallel num_threads(threads)
        {
          std::size_t b;
          while (queue.next(std::size_t(omp_get_thread_num()), b)) {
            volatile double sink = 0;  // uneven work
            for (int k = 0; k < int((b * 7919) % 97) * 10; ++k) sink = sink + k;
            taken[b].fetch_add(1);
          }
        }
        for (const auto& t : taken) REQUIRE(t.load() == 1);
      }
    }
  }
}

TEST_CASE("block readers: a copy has the same reads", "[readers]") {
  const std::size_t blocks = 30;
  const std::vector<std::uint32_t> last_read = random_reads(blocks, 3, 11);
  BlockReaders original;
  original.set(last_read);
  BlockReaders copy(original), assigned;
  assigned = original;
  for (BlockReaders* readers : {&copy, &assigned}) {
    REQUIRE(readers->blocks() == blocks);
    readers->reset();
    Check c(blocks);
    for (std::size_t a = 0; a < blocks; ++a) finish(*readers, last_read, c, a);
    require_each_once(c, *readers);
  }
}

TEST_CASE("block handoff: each block is integrated once, after its last reader, by the thread that took it",
          "[handoff]") {
  const std::size_t blocks = 500;
  BlockQueue queue;
  BlockHandoff handoff;
  for (int threads : {1, 2, 4}) {
    for (int round = 0; round < 8; ++round) {
      const std::vector<std::uint32_t> last_read = random_reads(blocks, 1 + 3 * (round % 3), unsigned(round));
      BlockReaders readers;
      readers.set(last_read);
      readers.reset();
      queue.reset(blocks, std::size_t(threads));
      handoff.reset(blocks);
      std::vector<std::atomic<int>> finished(blocks), integrated(blocks), taken_by(blocks), integrated_by(blocks);
      std::atomic<int> early{0}, handed_over{0}, left_waiting{0};
#pragma omp parallel num_threads(threads)
      {
        const std::size_t me = std::size_t(omp_get_thread_num());
        std::vector<std::uint32_t> awaiting;
        auto integrate = [&](std::size_t a) {
          for (std::size_t r = 0; r <= a; ++r)
            if (last_read[r] >= a && !finished[r].load()) early.fetch_add(1);
          integrated[a].fetch_add(1);
          integrated_by[a].store(int(me));
        };
        std::size_t b;
        while (queue.next(me, b)) {
          handoff.take(b, me, awaiting);
          taken_by[b].store(int(me));
          // Uneven work, so that the threads drift apart.
          volatile double sink = 0;
          for (int k = 0; k < int((b * 7919 + std::size_t(round) * 104729) % 97) * 20; ++k) sink = sink + k;
          finished[b].store(1);
          readers.finished(b, [&](std::size_t a) {
            if (handoff.ready(a, me))
              integrate(a);
            else
              handed_over.fetch_add(1);
          });
          handoff.integrate_handed_over(awaiting, integrate);
        }
        handoff.finish(awaiting, integrate);
        if (!awaiting.empty()) left_waiting.fetch_add(1);  // Catch2's checks are not thread-safe
      }
      REQUIRE(left_waiting.load() == 0);
      REQUIRE(readers.complete());
      REQUIRE(early.load() == 0);
      for (std::size_t a = 0; a < blocks; ++a) {
        REQUIRE(integrated[a].load() == 1);
        REQUIRE(integrated_by[a].load() == taken_by[a].load());
      }
      // One thread finishes every last reader itself.
      if (threads == 1) REQUIRE(handed_over.load() == 0);
    }
  }
}

TEST_CASE("block handoff: two threads taking turns, a block whose last reader is the other's waits for its owner",
          "[handoff]") {
  // Thread 0 takes two blocks for each of thread 1's, one block per turn,
  // each finished in its turn: the same steps on every run.
  const std::size_t blocks = 40;
  const std::vector<std::uint32_t> last_read = random_reads(blocks, 4, 3);
  BlockReaders readers;
  readers.set(last_read);
  readers.reset();
  BlockQueue queue;
  queue.reset(blocks, 2);
  BlockHandoff handoff;
  handoff.reset(blocks);
  std::vector<int> taken_by(blocks, -1), integrated_by(blocks, -1), finished(blocks, 0);
  std::vector<std::uint32_t> awaiting[2];
  int handed_over = 0, early = 0;
  auto integrate_on = [&](std::size_t t) {
    return [&, t](std::size_t a) {
      for (std::size_t r = 0; r <= a; ++r) early += last_read[r] >= a && !finished[r];
      REQUIRE(integrated_by[a] == -1);
      integrated_by[a] = int(t);
    };
  };
  bool more[2] = {true, true};
  for (int turn = 0; more[0] || more[1]; ++turn) {
    const std::size_t t = turn % 3 == 2 ? 1 : 0;
    std::size_t b;
    more[t] = more[t] && queue.next(t, b);
    if (!more[t]) continue;
    handoff.take(b, t, awaiting[t]);
    taken_by[b] = int(t);
    finished[b] = 1;
    readers.finished(b, [&](std::size_t a) {
      if (handoff.ready(a, t))
        integrate_on(t)(a);
      else
        ++handed_over;
    });
    handoff.integrate_handed_over(awaiting[t], integrate_on(t));
  }
  for (std::size_t t : {0, 1}) handoff.finish(awaiting[t], integrate_on(t));
  REQUIRE(handed_over > 0);
  REQUIRE(early == 0);
  for (std::size_t a = 0; a < blocks; ++a) REQUIRE(integrated_by[a] == taken_by[a]);
}
