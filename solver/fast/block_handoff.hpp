// Which thread integrates a block. A block may be integrated once its last
// reader has finished (BlockReaders), and the thread that finished that
// reader need not be the one that computed the block's forces. Integrated
// there, the block's particles would move to that core's cache, and at the
// next step back to the core that computes their forces: where two cores
// share no cache, every line of them crosses twice. So each block is
// integrated by its owner, the thread that took it from the BlockQueue.
// Another thread that finishes its last reader hands it over, and the
// owner integrates it after its next block, or once every block is taken.
// Which thread integrates a block changes no result: integrating touches
// the block's own particles only, and the step's tallies are extremes.
//
// In the loop, per thread t, with `awaiting` its own list:
//   take(b, t, awaiting) when t takes block b;
//   ready(a, t) from BlockReaders::finished: true when t integrates a now;
//   integrate_handed_over(awaiting, integrate) after each block, and
//   finish(awaiting, integrate) when no block is left to take.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace tinydem {

class BlockHandoff {
 public:
  BlockHandoff() = default;
  // Scratch: a copy starts empty (reset before use, as World does).
  BlockHandoff(const BlockHandoff&) {}
  BlockHandoff& operator=(const BlockHandoff&) { return *this; }

  // Ready for a loop over `blocks` blocks, none taken. Outside the loop.
  void reset(std::size_t blocks) {
    if (blocks > capacity_) {
      blocks_.reset(new Block[blocks]);
      capacity_ = blocks;
    }
    for (std::size_t b = 0; b < blocks; ++b) blocks_[b].state.store(kWaiting, std::memory_order_relaxed);
  }
  // Thread t took block b, which waits in t's list until it is integrated.
  // b's last reader sees the owner: b's own finish, after this, is one of
  // its readers, and BlockReaders::finished orders them.
  void take(std::size_t b, std::size_t t, std::vector<std::uint32_t>& awaiting) {
    blocks_[b].owner = std::uint32_t(t);
    awaiting.push_back(std::uint32_t(b));
  }
  // Block a's last reader finished on thread t: true when t owns a (and
  // integrates it now); otherwise a is handed over to its owner.
  bool ready(std::size_t a, std::size_t t) {
    if (blocks_[a].owner == t) {
      blocks_[a].state.store(kIntegrated, std::memory_order_relaxed);
      return true;
    }
    blocks_[a].state.store(kHandedOver, std::memory_order_release);  // with the forces its readers wrote
    return false;
  }
  // Integrates (integrate(a)) those of the owner's awaiting blocks that have
  // been handed over, and drops from the list those it integrated itself.
  template <class Integrate>
  void integrate_handed_over(std::vector<std::uint32_t>& awaiting, Integrate&& integrate) {
    for (std::size_t q = 0; q < awaiting.size();) {
      const std::uint32_t a = awaiting[q];
      const std::uint8_t state = blocks_[a].state.load(std::memory_order_acquire);
      if (state == kWaiting) {
        ++q;
        continue;
      }
      if (state == kHandedOver) integrate(std::size_t(a));
      awaiting[q] = awaiting.back();
      awaiting.pop_back();
    }
  }
  // Once the owner has nothing left to take: its awaiting blocks wait only
  // for blocks other threads are on, which finish.
  template <class Integrate>
  void finish(std::vector<std::uint32_t>& awaiting, Integrate&& integrate) {
    for (;;) {
      integrate_handed_over(awaiting, integrate);
      if (awaiting.empty()) return;
      std::this_thread::yield();
    }
  }

 private:
  enum : std::uint8_t { kWaiting, kHandedOver, kIntegrated };
  struct Block {
    std::uint32_t owner = 0;
    std::atomic<std::uint8_t> state{kWaiting};
  };
  std::unique_ptr<Block[]> blocks_;
  std::size_t capacity_ = 0;
};

}  // namespace tinydem
