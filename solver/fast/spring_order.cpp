#include "solver/fast/spring_order.hpp"

#include <algorithm>
#include <utility>
#include <vector>

namespace tinydem {

namespace {
// The pool is put back in order once more than 1 / kOutOfPlace of its live
// entries are out of place.
constexpr std::uint32_t kOutOfPlace = 8;
// Capacity after an ordering: the chunks are kept unless they are more
// than half as many again as the live entries need. Freed and allocated
// anew at every ordering, each chunk would be mapped and unmapped by the
// kernel each time, and an unmapping interrupts every core the process
// runs on.
void settle_capacity(SpringPool& pool) {
  const std::size_t need = std::size_t(pool.used) + pool.used / 8;
  if (pool.capacity() > need + need / 2 + SpringPool::kChunk) pool.reserve(need);
}

// Any order: entry s goes to target[s] (live entries to their rank in
// list order, the others after them), by following the cycles of the
// permutation, each swap putting one entry in place.
void order_by_cycles(PairList& fresh, SpringPool& pool) {
  std::vector<std::uint32_t> target(pool.used, kNoIndex);  // once per re-sort: not kept
  std::uint32_t t = 0;
  for (std::uint32_t& s : fresh.slot)
    if (s != kNoIndex) target[s] = t, s = t++;
  const std::uint32_t live = t;
  for (std::uint32_t& d : target)
    if (d == kNoIndex) d = t++;
  for (std::uint32_t s = 0; s < pool.used; ++s)
    while (target[s] != s) {
      const std::uint32_t u = target[s];
      pool.swap(s, u);
      std::swap(target[s], target[u]);
    }
  pool.used = pool.ordered = live;
}
}  // namespace

void order_springs(PairList& fresh, SpringPool& pool) {
  if (!pool.any()) {
    pool.used = pool.ordered = 0;
    return;
  }
  // The entries of the last ordering that are still named, in list order:
  // in increasing order unless the particles were re-sorted.
  std::uint32_t last = kNoIndex, live = 0, added = 0;
  bool in_order = true;
  for (const std::uint32_t s : fresh.slot) {
    if (s == kNoIndex) continue;
    ++live;
    if (s >= pool.ordered) {
      ++added;
    } else {
      in_order = in_order && (last == kNoIndex || s > last);
      last = s;
    }
  }
  if (!in_order) {
    order_by_cycles(fresh, pool);
    settle_capacity(pool);
    return;
  }
  // Few entries out of place (dropped, or added since the last ordering):
  // left as they are, the pool read mostly front to back all the same.
  // Moving every entry at every rebuild would cost about a fifth of a step
  // each time on a bed of 100,000 that is still settling (and rebuilding
  // every few steps).
  const std::uint32_t dropped = pool.used - live;
  if (std::uint64_t(dropped + added) * kOutOfPlace <= live) return;
  // Forward: the old entries closed up (each moves down or stays), the
  // added ones copied out (they lie above every old one, so nothing is
  // overwritten before it is read). slot then holds the closed-up place,
  // or kAdded | the buffer's place.
  constexpr std::uint32_t kAdded = 0x80000000u;
  const std::size_t size = pool.layout().size;
  std::vector<double> buffer(added * size);
  std::uint32_t c = 0, q = 0;
  for (std::uint32_t& s : fresh.slot) {
    if (s == kNoIndex) continue;
    if (s >= pool.ordered) {
      std::copy_n(pool.at(s), size, buffer.data() + q * size);
      s = kAdded | q++;
    } else {
      if (c != s) pool.copy(c, s);
      s = c++;
    }
  }
  // Backward: each entry to its rank in list order, never below its
  // closed-up place, the highest first.
  if (added > 0) {
    std::uint32_t t = live;
    for (std::size_t k = fresh.slot.size(); k-- > 0;) {
      std::uint32_t& s = fresh.slot[k];
      if (s == kNoIndex) continue;
      --t;
      if (s & kAdded)
        std::copy_n(buffer.data() + (s & ~kAdded) * size, size, pool.at(t));
      else if (s != t)
        pool.copy(t, s);
      s = t;
    }
  }
  pool.used = pool.ordered = live;
  settle_capacity(pool);
}

}  // namespace tinydem
