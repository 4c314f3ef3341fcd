// Hands out the blocks of a loop to the threads of a parallel region: each
// thread owns one run of consecutive blocks, the same from loop to loop, and
// takes them from the front; a thread whose run is done takes what is left
// of another run from its back. So a block's state mostly stays with one
// core (as with a static schedule), and a thread that is slowed down (by
// another process on its core, or by heavier blocks) does not hold up the
// step (as with a dynamic one). Which thread runs which block changes no
// result of the solver.
//
// A thread that steals moves the stolen blocks' state to its core, and next
// loop back again. rebalance() makes the runs follow what each thread got
// through in the last loop, so a lasting imbalance (a heavier part of the
// domain, a worker that wakes up late) stops costing steals.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace tinydem {

class BlockQueue {
 public:
  BlockQueue() = default;
  // Scratch: a copy starts empty (reset before use, as World does).
  BlockQueue(const BlockQueue&) {}
  BlockQueue& operator=(const BlockQueue&) { return *this; }

  // blocks split into `runs` runs of (nearly) equal length, run t for thread
  // t. Call it outside the parallel region.
  void reset(std::size_t blocks, std::size_t runs) {
    if (runs == 0) runs = 1;
    if (runs > capacity_) {
      runs_.reset(new Run[runs]);
      capacity_ = runs;
    }
    count_ = runs;
    for (std::size_t t = 0; t < runs; ++t) set_run(t, blocks * t / runs, blocks * (t + 1) / runs);
  }

  // As reset, but after a loop over the same blocks and runs each run's
  // length moves halfway to the number of blocks its thread took in that
  // loop (halfway: a thread slowed down once does not lose half its run).
  void rebalance(std::size_t blocks, std::size_t runs) {
    if (runs == 0) runs = 1;
    std::size_t taken = 0;
    for (std::size_t t = 0; t < count_; ++t) taken += runs_[t].taken;
    if (runs != count_ || blocks != runs_[runs - 1].last || taken != blocks) return reset(blocks, runs);
    std::size_t sum = 0, first = 0;  // sum: of the runs' lengths and takes so far, 2 blocks in all
    for (std::size_t t = 0; t < runs; ++t) {
      sum += length(runs_[t]) + runs_[t].taken;
      const std::size_t last = t + 1 == runs ? blocks : sum / 2;
      set_run(t, first, last);
      first = last;
    }
  }

  // The next block for thread t: from the front of its own run, else from
  // the back of another's. False when every block has been handed out.
  bool next(std::size_t t, std::size_t& block) {
    const bool counted = t < count_;
    bool got = counted && take(runs_[t], true, block);
    for (std::size_t k = 1; !got && k <= count_; ++k) got = take(runs_[(t + k) % count_], false, block);
    if (got && counted) ++runs_[t].taken;
    return got;
  }

 private:
  struct alignas(64) Run {
    std::atomic<std::uint64_t> ends{0};  // first block not taken (low half), one past the last (high half)
    std::uint32_t first = 0, last = 0;   // the run as set
    std::size_t taken = 0;               // blocks its thread took since, its own and others'
  };
  static std::uint64_t pack(std::uint32_t front, std::uint32_t back) { return std::uint64_t(back) << 32 | front; }
  static std::size_t length(const Run& run) { return run.last - run.first; }

  void set_run(std::size_t t, std::size_t first, std::size_t last) {
    Run& run = runs_[t];
    run.first = std::uint32_t(first), run.last = std::uint32_t(last), run.taken = 0;
    run.ends.store(pack(run.first, run.last));
  }

  static bool take(Run& run, bool front, std::size_t& block) {
    std::uint64_t ends = run.ends.load();
    for (;;) {
      const std::uint32_t f = std::uint32_t(ends), b = std::uint32_t(ends >> 32);
      if (f >= b) return false;
      const std::uint64_t taken = front ? pack(f + 1, b) : pack(f, b - 1);
      if (run.ends.compare_exchange_weak(ends, taken)) {
        block = front ? f : b - 1;
        return true;
      }
    }
  }

  std::unique_ptr<Run[]> runs_;
  std::size_t capacity_ = 0, count_ = 0;
};

}  // namespace tinydem
