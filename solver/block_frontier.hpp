// Blocks of a parallel loop finish in any order. Work that needs every block
// up to b finished (integrating block b, whose particles earlier blocks read
// as partners) runs block by block, in block order, on whichever thread finds
// it ready, never on two threads at once. No thread waits for another.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tinydem {

class BlockFrontier {
 public:
  explicit BlockFrontier(std::size_t blocks) : done_(blocks) {}

  // Marks block b finished, then runs advance(f) for every block f at the
  // frontier that is ready, unless another thread is doing so.
  template <class Advance>
  void finished(std::size_t b, Advance&& advance) {
    done_[b].store(1);
    while (!busy_.exchange(true)) {
      std::size_t f = next_;
      while (f < done_.size() && done_[f].load()) advance(f++);
      next_ = f;
      busy_.store(false);
      // A block marked while this thread held the frontier saw it busy and
      // left it: look again (sequentially consistent atomics make sure that
      // one of the two threads sees the other).
      if (f == done_.size() || !done_[f].load()) return;
    }
  }

  // After the loop (every block finished): true when all were advanced.
  bool complete() const { return next_ == done_.size(); }

 private:
  std::vector<std::atomic<std::uint8_t>> done_;
  std::size_t next_ = 0;  // first block not advanced; read and written only by the thread holding busy_
  std::atomic<bool> busy_{false};
};

}  // namespace tinydem
