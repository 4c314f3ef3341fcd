// The force and torque sums of the blocks not integrated right after their
// forces (step_batched.hpp): a block that another thread still reads keeps
// its sums here until its last reader is done. Such a block takes a slab
// of a block's size, the last one its thread freed or else one never
// used, and its thread frees it once it has integrated the block. The
// storage has room for every block but is never cleared, and the system
// gives a page memory only once something is written to it: only as many
// slabs as blocks ever waited at once take memory. On one thread no block
// waits.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "solver/vec3.hpp"

namespace tinydem {

class LateForces {
 public:
  LateForces() = default;
  // A copy starts empty: the sums live within one step.
  LateForces(const LateForces&) {}
  LateForces& operator=(const LateForces&) {
    F_.reset(), T_.reset(), slabs_ = 0, block_size_ = 0, written_ = 0;
    slab_of_.clear(), free_.clear(), used_ = 0;
    return *this;
  }

  // Room for a slab of block_size particles for each of `blocks` blocks,
  // torques too with rotation, for `threads` threads, and none taken. What
  // was stored is lost.
  void reset(std::size_t blocks, std::size_t block_size, bool rotation, std::size_t threads) {
    written_ = std::max<std::size_t>(written_, used_.load(std::memory_order_relaxed));
    if (blocks > slabs_ || block_size != block_size_) {
      F_ = allocate(blocks * block_size), T_.reset();
      slabs_ = blocks, block_size_ = block_size, written_ = 0;
    }
    if (rotation && !T_) T_ = allocate(slabs_ * block_size_);
    slab_of_.resize(blocks);
    free_.resize(threads);
    for (Freed& f : free_) f.slabs.clear();
    used_.store(0, std::memory_order_relaxed);
  }
  // Thread t takes a slab for block b: the last one it freed, else one
  // never used. b's sums go to F(b) and T(b) until t frees it. Each thread
  // frees the slabs it took (the thread that computed a block's forces
  // integrates it: BlockHandoff), and reuses them: a slab stays in the
  // cache of one core.
  void take(std::size_t b, std::size_t t) {
    std::vector<std::uint32_t>& mine = free_[t].slabs;
    if (mine.empty()) {
      slab_of_[b] = used_.fetch_add(1, std::memory_order_relaxed);
    } else {
      slab_of_[b] = mine.back();
      mine.pop_back();
    }
  }
  void free(std::size_t b, std::size_t t) { free_[t].slabs.push_back(slab_of_[b]); }
  // How many slabs were used since the reset: no more than blocks waited at once.
  std::size_t used() const { return used_.load(std::memory_order_relaxed); }
  // Block b's slab, its first particle's entry.
  Vec3* F(std::size_t b) const { return F_.get() + std::size_t(slab_of_[b]) * block_size_; }
  Vec3* T(std::size_t b) const { return T_ ? T_.get() + std::size_t(slab_of_[b]) * block_size_ : nullptr; }
  // The memory it takes: the slabs used since the storage was allocated
  // (the rest is reserved, never written).
  std::size_t bytes() const {
    std::size_t b = ((F_ ? 1 : 0) + (T_ ? 1 : 0)) * std::max(written_, used()) * block_size_ * sizeof(Vec3) +
                    slab_of_.capacity() * sizeof(std::uint32_t);
    for (const Freed& f : free_) b += f.slabs.capacity() * sizeof(std::uint32_t);
    return b;
  }

 private:
  // Raw storage: Vec3 is trivially copyable and destructible, so storing
  // to an element is all it takes to use it.
  static_assert(std::is_trivially_copyable_v<Vec3> && std::is_trivially_destructible_v<Vec3>);
  struct Release {
    void operator()(Vec3* p) const { ::operator delete(p); }
  };
  using Storage = std::unique_ptr<Vec3[], Release>;
  static Storage allocate(std::size_t n) { return Storage(static_cast<Vec3*>(::operator new(n * sizeof(Vec3)))); }

  Storage F_, T_;
  std::size_t slabs_ = 0, block_size_ = 0;
  std::size_t written_ = 0;             // the most slabs used in a step since the storage was allocated
  std::vector<std::uint32_t> slab_of_;  // per block, its slab (when it took one this step)
  struct alignas(64) Freed {
    std::vector<std::uint32_t> slabs;  // the last freed at the back
  };
  std::vector<Freed> free_;  // per thread
  std::atomic<std::uint32_t> used_{0};
};

}  // namespace tinydem
