// The springs of the touching sphere pairs (docs/physics.md sections 6-8
// and 12): stored once, for the pairs that hold one, and not for every
// candidate of the Verlet list. A candidate within the skin but apart
// holds no spring (its springs are zero), and on a dense bed a third of
// the candidates are apart: the list names each pair's entry here
// (PairList::slot), and the entries live in chunks of fixed size, so that
// the pool grows without copying itself and never needs twice its size.
// An entry has room for the springs of the effects on only.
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

// The springs of one contact, as values: what is read from an entry and
// written to it (the springs of the effects off are zero).
struct SpringEntry {
  Vec3 u_s, u_r;   // sliding, rolling
  double u_t = 0;  // twisting
};

// Where the springs of the effects on lie in an entry, in doubles: sliding
// (3), then rolling (3), then twisting (1), each only when its effect is
// on, size doubles in all. An entry holds nothing for an effect that is
// off: 6 doubles with sliding and rolling, 3 with sliding alone.
struct SpringLayout {
  static constexpr unsigned kOff = ~0u;
  unsigned sliding = kOff, rolling = kOff, twisting = kOff, size = 0;

  static constexpr SpringLayout of(unsigned effects) {
    SpringLayout l;
    if (effects & kSliding) l.sliding = l.size, l.size += 3;
    if (effects & kRolling) l.rolling = l.size, l.size += 3;
    if (effects & kTwisting) l.twisting = l.size, l.size += 1;
    return l;
  }
  constexpr bool operator==(const SpringLayout& o) const {
    return sliding == o.sliding && rolling == o.rolling && twisting == o.twisting && size == o.size;
  }
  // The entry at u as values, and back. With a layout known at compile
  // time (the step's), these are plain loads and stores.
  SpringEntry load(const double* u) const {
    SpringEntry e;
    if (sliding != kOff) e.u_s = {u[sliding], u[sliding + 1], u[sliding + 2]};
    if (rolling != kOff) e.u_r = {u[rolling], u[rolling + 1], u[rolling + 2]};
    if (twisting != kOff) e.u_t = u[twisting];
    return e;
  }
  void store(double* u, const SpringEntry& e) const {
    if (sliding != kOff) u[sliding] = e.u_s.x, u[sliding + 1] = e.u_s.y, u[sliding + 2] = e.u_s.z;
    if (rolling != kOff) u[rolling] = e.u_r.x, u[rolling + 1] = e.u_r.y, u[rolling + 2] = e.u_r.z;
    if (twisting != kOff) u[twisting] = e.u_t;
  }
};

// Entries [0, used) hold the springs of the effects on. Entries [0,
// ordered) were put in list order at the last rebuild, those after were
// added since, as contacts formed. Entries no pair names any more stay
// until the next rebuild puts the pool back in list order (order_springs,
// solver/fast/spring_order.hpp). The entries live in chunks of kChunk:
// entry s is in chunk s / kChunk, at place s % kChunk; growing adds
// chunks, and entries never move.
class SpringPool {
 public:
  static constexpr unsigned kShift = 12;
  static constexpr std::size_t kChunk = std::size_t(1) << kShift, kMask = kChunk - 1;
  std::uint32_t used = 0, ordered = 0;

  SpringPool() = default;
  SpringPool(const SpringPool& o) : used(o.used), ordered(o.ordered), layout_(o.layout_), chunks_(o.chunks_) { point(); }
  SpringPool& operator=(const SpringPool& o) {
    used = o.used, ordered = o.ordered, layout_ = o.layout_, chunks_ = o.chunks_;
    point();
    return *this;
  }
  SpringPool(SpringPool&&) noexcept = default;
  SpringPool& operator=(SpringPool&&) noexcept = default;

  // The layout of the effects (of a World, which never change): a pool of
  // another layout is emptied.
  void set_effects(unsigned effects) {
    const SpringLayout l = SpringLayout::of(effects);
    if (l == layout_) return;
    *this = SpringPool{};
    layout_ = l;
  }
  const SpringLayout& layout() const { return layout_; }
  bool any() const { return layout_.size != 0; }

  // Entry s: its first double.
  double* at(std::size_t s) { return table_[s >> kShift] + (s & kMask) * layout_.size; }
  const double* at(std::size_t s) const { return table_[s >> kShift] + (s & kMask) * layout_.size; }
  SpringEntry get(std::size_t s) const { return layout_.load(at(s)); }
  void put(std::size_t s, const SpringEntry& e) { layout_.store(at(s), e); }
  void copy(std::size_t to, std::size_t from) { std::copy_n(at(from), layout_.size, at(to)); }
  void swap(std::size_t a, std::size_t b) { std::swap_ranges(at(a), at(a) + layout_.size, at(b)); }
  // A new entry, zero: its index.
  std::uint32_t add() {
    const std::uint32_t s = used++;
    if (std::size_t(used) > capacity()) reserve(used);  // one chunk more
    std::fill_n(at(s), layout_.size, 0.0);
    return s;
  }

  // Room for n entries, in whole chunks (contents of kept chunks kept).
  void reserve(std::size_t n) {
    chunks_.resize((n + kMask) >> kShift);
    for (std::vector<double>& c : chunks_) c.resize(kChunk * layout_.size);
    chunks_.shrink_to_fit();
    point();
  }
  std::size_t capacity() const { return chunks_.size() * kChunk; }
  std::size_t bytes() const { return capacity() * layout_.size * sizeof(double); }
  // The chunks, for loops that index them themselves (entry s is at
  // table()[s >> kShift] + (s & kMask) * layout().size).
  double* const* table() const { return table_.data(); }

 private:
  void point() {
    table_.resize(chunks_.size());
    for (std::size_t c = 0; c < chunks_.size(); ++c) table_[c] = chunks_[c].data();
  }
  SpringLayout layout_;
  std::vector<std::vector<double>> chunks_;
  std::vector<double*> table_;
};

struct PairList;

// A pool from springs by pair (a WorldState's), in list order: an entry
// for each pair with any spring whose bits are not zero; pairs.slot names
// them, and pairs' springs by pair are cleared.
void pool_from_pairs(PairList& pairs, SpringPool& pool, unsigned effects);

// The springs by pair again (zero where a pair holds none), into out.
void pairs_from_pool(const PairList& pairs, const SpringPool& pool, PairList& out);

}  // namespace tinydem
