// Blocks of a parallel loop finish in any order. Block a reads the particles
// of blocks a to last_read[a] (its pairs' partners), so block b may be
// advanced (integrated: its particles move) once every block that reads it
// has finished: the blocks a <= b with last_read[a] >= b, b itself among
// them. The thread that finishes the last of them advances b, at once,
// while b's forces are still in its cache. No block is advanced twice, none
// too early, and no thread waits for another. Blocks may be advanced in any
// order: advancing one touches its own particles only.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace tinydem {

class BlockReaders {
 public:
  BlockReaders() = default;
  // A copy has the same reads (a copied World steps on without a build);
  // the pending counts are scratch, set by reset.
  BlockReaders(const BlockReaders& o) { set(o.last_read_); }
  BlockReaders& operator=(const BlockReaders& o) {
    if (this != &o) set(o.last_read_);
    return *this;
  }

  // The blocks' reads, from a list build: last_read[a] in [a, blocks).
  void set(std::vector<std::uint32_t> last_read) {
    last_read_ = std::move(last_read);
    const std::size_t blocks = last_read_.size();
    readers_.assign(blocks, 0);
    for (std::size_t a = 0; a < blocks; ++a)
      for (std::size_t b = a; b <= last_read_[a]; ++b) ++readers_[b];
    if (blocks > capacity_) {
      pending_.reset(new std::atomic<std::uint32_t>[blocks]);
      capacity_ = blocks;
    }
  }

  // Ready for a loop over the blocks, none finished. Call it outside the
  // parallel loop; no allocation.
  void reset() {
    for (std::size_t b = 0; b < readers_.size(); ++b) pending_[b].store(readers_[b]);
  }

  // Marks block a finished, then runs advance(b) for every block b whose
  // last reader it was.
  template <class Advance>
  void finished(std::size_t a, Advance&& advance) {
    // acq_rel: the forces the other readers of b wrote are seen by advance(b).
    for (std::size_t b = a; b <= last_read_[a]; ++b)
      if (pending_[b].fetch_sub(1, std::memory_order_acq_rel) == 1) advance(b);
  }

  // After the loop (every block finished): true when all were advanced.
  bool complete() const {
    for (std::size_t b = 0; b < readers_.size(); ++b)
      if (pending_[b].load() != 0) return false;
    return true;
  }

  // Readers of b not yet finished (for a block being worked on: at least 1).
  std::uint32_t pending(std::size_t b) const { return pending_[b].load(std::memory_order_acquire); }

  std::size_t blocks() const { return last_read_.size(); }

 private:
  std::vector<std::uint32_t> last_read_, readers_;
  std::unique_ptr<std::atomic<std::uint32_t>[]> pending_;
  std::size_t capacity_ = 0;
};

}  // namespace tinydem
