// Blocks of a parallel loop finish in any order. Work that needs every block
// up to b finished (integrating block b, whose particles earlier blocks read
// as partners) runs block by block, in block order, on whichever thread finds
// it ready, never on two threads at once. No thread waits for another.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace tinydem {

class BlockFrontier {
 public:
  BlockFrontier() = default;
  explicit BlockFrontier(std::size_t blocks) { reset(blocks); }
  // Scratch: a copy starts empty (reset before use, as every loop does).
  BlockFrontier(const BlockFrontier&) {}
  BlockFrontier& operator=(const BlockFrontier&) { return *this; }

  // Ready for a loop over `blocks` blocks, none finished. Call it outside the
  // parallel loop. The flags are kept from loop to loop: no allocation in a
  // step unless the block count grows.
  void reset(std::size_t blocks) {
    if (blocks > capacity_) {
      done_.reset(new std::atomic<std::uint8_t>[blocks]);
      capacity_ = blocks;
    }
    for (std::size_t b = 0; b < blocks; ++b) done_[b].store(0);
    blocks_ = blocks;
    next_ = 0;
    busy_.store(false);
  }

  // Marks block b finished, then runs advance(f) for every block f at the
  // frontier that is ready, unless another thread is doing so.
  template <class Advance>
  void finished(std::size_t b, Advance&& advance) {
    done_[b].store(1);
    while (!busy_.exchange(true)) {
      std::size_t f = next_;
      while (f < blocks_ && done_[f].load()) advance(f++);
      next_ = f;
      busy_.store(false);
      // A block marked while this thread held the frontier saw it busy and
      // left it: look again (sequentially consistent atomics make sure that
      // one of the two threads sees the other).
      if (f == blocks_ || !done_[f].load()) return;
    }
  }

  // After the loop (every block finished): true when all were advanced.
  bool complete() const { return next_ == blocks_; }

 private:
  std::unique_ptr<std::atomic<std::uint8_t>[]> done_;
  std::size_t capacity_ = 0, blocks_ = 0;
  std::size_t next_ = 0;  // first block not advanced; read and written only by the thread holding busy_
  std::atomic<bool> busy_{false};
};

}  // namespace tinydem
