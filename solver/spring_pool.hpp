// The springs of the touching sphere pairs (docs/physics.md sections 6-8
// and 12): stored once, for the pairs that hold one, and not for every
// candidate of the Verlet list. A candidate within the skin but apart
// holds no spring (its springs are zero), and on a dense bed a third of
// the candidates are apart: the list names each pair's entry here
// (PairList::slot), and the entries live in chunks of fixed size, so that
// the pool grows without copying itself and never needs twice its size.
// How entries are added during a step and put back in list order at a
// rebuild is in solver/fast/ (step_batched.hpp, spring_order.cpp).
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/effects.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

// An array in chunks of kChunk entries: entry s is chunk s / kChunk, place
// s % kChunk. Growing adds chunks, shrinking frees them; entries never move.
template <class T>
class ChunkedArray {
 public:
  static constexpr unsigned kShift = 12;
  static constexpr std::size_t kChunk = std::size_t(1) << kShift, kMask = kChunk - 1;

  ChunkedArray() = default;
  ChunkedArray(const ChunkedArray& o) : chunks_(o.chunks_) { point(); }
  ChunkedArray& operator=(const ChunkedArray& o) {
    chunks_ = o.chunks_;
    point();
    return *this;
  }
  ChunkedArray(ChunkedArray&&) noexcept = default;
  ChunkedArray& operator=(ChunkedArray&&) noexcept = default;

  T& operator[](std::size_t s) { return table_[s >> kShift][s & kMask]; }
  const T& operator[](std::size_t s) const { return table_[s >> kShift][s & kMask]; }
  // Room for n entries, in whole chunks (contents of kept chunks kept).
  void reserve_entries(std::size_t n) {
    chunks_.resize((n + kMask) >> kShift);
    for (std::vector<T>& c : chunks_) c.resize(kChunk);
    chunks_.shrink_to_fit();
    point();
  }
  std::size_t capacity() const { return chunks_.size() * kChunk; }
  std::size_t bytes() const { return capacity() * sizeof(T); }
  // The chunks, for loops that index them themselves.
  T* const* table() const { return table_.data(); }

 private:
  void point() {
    table_.resize(chunks_.size());
    for (std::size_t c = 0; c < chunks_.size(); ++c) table_[c] = chunks_[c].data();
  }
  std::vector<std::vector<T>> chunks_;
  std::vector<T*> table_;
};

// The springs of one contact. Each entry has room for all three, whatever
// the effects on: one entry is one place in memory (a cache line, mostly),
// read and written as one by the step.
struct SpringEntry {
  Vec3 u_s, u_r;  // sliding, rolling
  double u_t = 0;  // twisting
};

// Entries [0, used) hold the springs of the effects on (the others stay
// zero). Entries [0, ordered) were put in list order at the last rebuild,
// those after were added since, as contacts formed. Entries no pair names
// any more stay until the next rebuild puts the pool back in list order
// (order_springs, solver/fast/spring_order.hpp).
struct SpringPool {
  ChunkedArray<SpringEntry> entry;
  std::uint32_t used = 0, ordered = 0;
  bool sliding = false, rolling = false, twisting = false;

  void set_effects(unsigned effects) {
    sliding = effects & kSliding, rolling = effects & kRolling, twisting = effects & kTwisting;
    if (!any()) entry = {}, used = ordered = 0;
  }
  bool any() const { return sliding || rolling || twisting; }
  // Room for n entries.
  void reserve(std::size_t n) { entry.reserve_entries(n); }
  // A new entry, zero: its index.
  std::uint32_t add() {
    const std::uint32_t s = used++;
    if (std::size_t(used) > entry.capacity()) reserve(used);  // one chunk more
    entry[s] = {};
    return s;
  }
  void copy(std::size_t to, std::size_t from) { entry[to] = entry[from]; }
  std::size_t bytes() const { return entry.bytes(); }
};

struct PairList;

// A pool from springs by pair (a WorldState's), in list order: an entry
// for each pair with any spring whose bits are not zero; pairs.slot names
// them, and pairs' springs by pair are cleared.
void pool_from_pairs(PairList& pairs, SpringPool& pool, unsigned effects);

// The springs by pair again (zero where a pair holds none), into out.
void pairs_from_pool(const PairList& pairs, const SpringPool& pool, PairList& out);

}  // namespace tinydem
