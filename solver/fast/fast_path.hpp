// The fast path's functions on a World (a friend of World): the batched
// step of step_batched.hpp and its helpers, which read the model's state
// and the World's StepMachinery.
#pragma once
#include <cstddef>
#include <cstdint>

#include "solver/effects.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

class World;
struct StepMachinery;

// The families of effect sets the step is compiled in, one file each
// (step_batched.hpp): these bits of the set tell them apart.
constexpr unsigned kStepFamilyBits = kRotation | kCohesion;

struct FastPath {
  // The step of the run's effect set, of family kFamily (its bits of kStepFamilyBits).
  template <unsigned kFamily>
  static void step_family(World& w);
  template <class EffectSet>
  static void step(World& w);
  template <class EffectSet>
  static void mesh_forces_batched(World& w, std::size_t block, Vec3* f, Vec3* t);
  // f and t: the forces and torques of the block's particles, at their indices.
  template <class EffectSet>
  static void integrate_block_number(World& w, std::size_t b, Vec3* f, Vec3* t);
  template <class EffectSet, bool kOrientation>
  static void integrate_block(World& w, std::size_t b, Vec3* f, Vec3* t, MotionTally& tally);
  // the entries [first, last) of deferred_F, deferred_T: reactions left by earlier blocks
  template <class EffectSet>
  static void add_deferred_reactions(const StepMachinery& m, std::size_t first, std::size_t last, Vec3* f, Vec3* t);
  static bool parallel_step(const World& w, std::int64_t blocks);  // a team of threads for this step (parallel_min)
  static std::size_t reset_thread_scratch(StepMachinery& m);       // returns the thread count it is sized for
  static MotionTally merged_thread_tallies(const StepMachinery& m);
  // The springs of the pairs that began to touch in the step into the pool.
  static void add_new_springs(World& w);
  static void finish_step(World& w, const MotionTally& tally);
  static double step_drift(const World& w);
  static MotionTally displacement_tally(const World& w);
  static double mesh_moved_bound(const World& w);

  // Neighbour lists (neighbour_update.cpp).
  static void build_blocks(World& w);   // what the steps derive from the lists: blocks, deferred reactions, mesh rows
  static void mesh_row_gaps(World& w);  // mesh_row_gap, at a rebuild
};

}  // namespace tinydem
