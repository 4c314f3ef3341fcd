// The springs of the sphere pairs across a rebuild (solver/spring_pool.hpp):
// once each pair of the new list has taken the entry of the same pair in
// the old one (carry_slots, neighbor_list.hpp), the pool is put back in the
// new list's order, in place, without the entries of pairs apart. In list
// order, the step reads the pool front to back.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/pair_list.hpp"
#include "solver/spring_pool.hpp"

namespace tinydem {

// The entries fresh names, moved to [0, live) in fresh's order, the others
// dropped, once enough are out of place (otherwise left as they are).
// Entries added since the last ordering (at the end of the pool) are
// merged in through a buffer of their size; an order that changed (a
// re-sort of the particles) is undone by following the permutation's
// cycles, with one index per entry for the while.
void order_springs(PairList& fresh, SpringPool& pool);

}  // namespace tinydem
