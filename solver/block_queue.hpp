// Hands out the blocks of a loop to the threads of a parallel region: each
// thread owns one run of consecutive blocks, the same from loop to loop, and
// takes them from the front; a thread whose run is done takes what is left
// of another run from its back. So a block's state mostly stays with one
// core (as with a static schedule), and a thread that is slowed down (by
// another process on its core, or by heavier blocks) does not hold up the
// step (as with a dynamic one). Which thread runs which block changes no
// result of the solver.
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
    for (std::size_t t = 0; t < runs; ++t)
      runs_[t].ends.store(pack(std::uint32_t(blocks * t / runs), std::uint32_t(blocks * (t + 1) / runs)));
  }

  // The next block for thread t: from the front of its own run, else from
  // the back of another's. False when every block has been handed out.
  bool next(std::size_t t, std::size_t& block) {
    if (t < count_ && take(runs_[t], true, block)) return true;
    for (std::size_t k = 1; k <= count_; ++k)
      if (take(runs_[(t + k) % count_], false, block)) return true;
    return false;
  }

 private:
  struct alignas(64) Run {
    std::atomic<std::uint64_t> ends{0};  // first block not taken (low half), one past the last (high half)
  };
  static std::uint64_t pack(std::uint32_t front, std::uint32_t back) { return std::uint64_t(back) << 32 | front; }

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
