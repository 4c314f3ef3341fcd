// The state the fast path keeps besides the model's (World holds one, behind
// World::machinery_): how the lists are built, how the step's blocks are
// scheduled and summed, and the bounds that let a step skip measuring the
// displacements. None of it changes a result.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/fast/block_handoff.hpp"
#include "solver/fast/block_queue.hpp"
#include "solver/fast/block_readers.hpp"
#include "solver/fast/cell_grid.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "solver/fast/late_forces.hpp"
#include "solver/fast/neighbor_list.hpp"
#include "solver/pair_list.hpp"
#include "solver/spring_pool.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

struct StepMachinery {
  // Neighbour-list building: the grid and its bins, and the lists of the
  // build before, their storage reused: a rebuild builds into them (swapped
  // in) and carries the springs over from the lists they replace, which
  // then wait here for the next rebuild.
  CellGrid grid;
  CellBins bins, element_bins;
  PairList old_pairs, old_mesh_pairs;
  ListScratch list_scratch;  // the rest of a rebuild's working storage

  // Mesh rows: the particles with mesh candidates, ascending; per block its
  // first mesh row; per mesh row how far its particle may move before any
  // candidate comes within reach (mesh_row_gaps).
  std::vector<std::uint32_t> mesh_rows, block_mesh_row;
  std::vector<double> mesh_row_gap;

  // Deferred reactions. A pair whose j lies past i's block cannot add its
  // reaction to j (j's block may be summed by another thread): it leaves
  // it in deferred_F / deferred_T, which are ordered by receiving particle
  // (ascending), each particle's in pair order. j's block adds them to j
  // before it integrates, in that order.
  std::vector<std::uint32_t> first_cross_pair;  // per block, its first pair with j past the block (counted in pair order)
  std::vector<std::uint32_t> deferred_of;       // cross pair -> its entry in deferred_F, deferred_T
  std::vector<std::uint32_t> receiver;          // entry -> the particle that receives it (ascending)
  std::vector<std::uint32_t> first_deferred;    // per block, the first entry its particles receive
  std::vector<Vec3> deferred_F, deferred_T;
  // Per pair of the list, in runs without springs: no when its deferred
  // reaction is known to be zero (it was apart at the last step, or the
  // lists are new: build_blocks zeroes every deferred reaction), maybe
  // when it may hold one (it touched at the last step). The pair loop
  // zeroes a pair apart only when it is maybe, so that the zeroing is a
  // branch almost never taken (step_batched.hpp, collect_touching). With
  // springs, the pair's slot in the pool says the same (an entry exactly
  // when it touched at the last step), and this is empty. An enum, not a
  // char type: stores through a char may alias anything, and would make
  // the pair loop reload its arrays after each one.
  enum class Held : std::uint8_t { no, maybe };
  std::vector<Held> pair_held;

  BlockReaders block_readers;  // which blocks read which: a block is integrated after its last reader
  BlockQueue block_queue;      // which thread force-computes which block
  BlockHandoff block_handoff;  // which thread integrates which block: the one that computed its forces
  LateForces late;             // the sums of the blocks that wait for a reader on another thread
  // One per thread, a cache line apart: the extremes of its particles'
  // motion, and the force and torque of the block it is on when that block
  // is integrated by this thread right after its forces. These stay in the
  // core's cache; the whole-world force arrays would go out to memory and
  // back every step.
  // And the springs of the pairs that began to touch in this step, which
  // hold no entry in the pool yet: they get one after the step, in pair
  // order (FastPath::add_new_springs).
  struct NewSpring {
    std::uint32_t k;
    SpringEntry springs;  // of the effects on; the others zero
  };
  struct alignas(64) ThreadScratch {
    MotionTally tally;
    std::vector<Vec3> f, t;
    std::vector<NewSpring> new_springs;
    std::vector<std::uint32_t> awaiting;  // blocks it took, not yet integrated (BlockHandoff)
  };
  std::vector<ThreadScratch> thread_scratch;

  // The rebuild trigger without reading x_built every step: the last
  // measured displacements since the build (the largest, and the pair
  // bound of finish_step), how far any particle may have moved since
  // (drift), and whether the next step measures them.
  double moved_exact = 0, pairs_moved_exact = 0, drift = 0;
  bool measure_displacements = true;
};

}  // namespace tinydem
