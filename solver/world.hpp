// The simulated world: particles, mesh, materials, the effect set, and the
// step. The solver never knows where its input came from or where its
// frames go; events edit it between steps through the small API below.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "solver/fast/block_queue.hpp"
#include "solver/fast/block_readers.hpp"
#include "solver/fast/cell_grid.hpp"
#include "solver/effects.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "solver/material.hpp"
#include "solver/mesh.hpp"
#include "solver/fast/neighbor_list.hpp"
#include "solver/particles.hpp"
#include "solver/world_state.hpp"

namespace tinydem {

struct WorldConfig {
  Material material;            // the particles
  Material wall;                // the mesh; young = infinity for a rigid wall
  Vec3 gravity{0, 0, -9.81};
  double dt = 0;                // s; 0 = reference_dt of the smallest radius
  unsigned effects = 0;         // Effect bits
  Box domain;                   // particles that leave it are removed
  double skin = 0;              // m; 0 = 0.25 of the smallest radius
  double radius_min = 0, radius_max = 0;  // radii to expect (spawns); 0 = from the particles
  // Particles per force block; 0 = block_size_for(the particle count). Set
  // by the count, never by the threads, so results do not depend on threads.
  int block_size = 0;
  int sort_interval = 1000;     // steps between reorderings by cell
  // A step over fewer particles runs on one thread: a team of threads that
  // meets every step costs more than it saves there, and far more when
  // other programs share the cores. Results do not depend on it.
  int parallel_min = 2048;
  // Vectorised integrator and batched contact kernel (solver/*_lanes.hpp,
  // contact_batch.hpp); false runs the straightforward per-particle and
  // per-pair loops. Both give bit for bit the same results (tests check it).
  bool batched = true;
  // Track each sphere's orientation q (spec section 7). It feeds back into
  // nothing (spheres); the renderer shows it. Off, q stays as it was set and
  // the spin is advanced alone: x, v and w are bit for bit those of a run
  // with it on (tests check it). Codes like LIGGGHTS (fix nve/sphere) do not
  // track it: the benchmark against them runs with it off.
  bool orientation = true;
};

struct Energies {
  double kinetic = 0;     // translational, sum 1/2 m v^2
  double rotational = 0;  // sum 1/2 I w^2
  double potential = 0;   // sum -m g . x
  double elastic = 0;     // stored in contacts
  std::size_t particles = 0, contacts = 0;
  double max_overlap_ratio = 0;  // largest delta / R of the smaller body
  double total() const { return kinetic + rotational + potential + elastic; }
};

// The default force block: 512 particles, and from 65,536 particles on
// n / 64 rounded down to a power of two, at most 2048, so that a block
// holds more layers of its tile column (fewer pairs cross a block border)
// while a 2-core step still has some 50 blocks per thread to share out.
// bench/ab.sh on bench_settle, medians of 3 (session 13): at 100,000 spheres
// 1024 against 512 gave +3.8% / +2.5% (settling / bed) on one thread and
// +2.1% / +2.1% on two (+3.4% / +3.7% without orientation), 2048 the same
// as 1024; at 10,000, 1024 lost 3-5% on two threads and 256 lost 23% on one.
int block_size_for(std::size_t particles);

class World {
 public:
  explicit World(const WorldConfig& config, Mesh mesh = {});

  // Adds a particle of the scene material (of its own density when density
  // > 0: stiffness and friction stay the material's); returns its id.
  std::uint32_t add_particle(const Vec3& x, double R, const Vec3& v = {}, const Vec3& w = {}, const Quat& q = {},
                             double density = 0);
  // True when a sphere at x of radius R overlaps no particle and no active mesh element.
  bool is_free(const Vec3& x, double R) const;

  void step();
  // Builds the neighbour lists now if they are stale (otherwise the next step
  // does): energies() of a fresh world then sees its initial contacts.
  void prepare() {
    if (need_rebuild_) rebuild(rebuilds_ == 0);
  }
  void steps(std::int64_t n) {
    for (std::int64_t k = 0; k < n; ++k) step();
  }

  // Events: between steps only.
  void set_group_motion(int group, const Vec3& velocity, const Vec3& angular_velocity);
  void set_group_active(int group, bool active);
  void set_group_centre(int group, const Vec3& centre);  // the point the group turns about

  const Particles& particles() const { return p_; }
  const Mesh& mesh() const { return mesh_; }
  const WorldConfig& config() const { return cfg_; }
  const ContactLaw& particle_law() const { return law_pp_; }
  const ContactLaw& wall_law() const { return law_pw_; }
  double dt() const { return cfg_.dt; }
  double skin() const { return cfg_.skin; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_count_; }
  std::size_t removed() const { return removed_; }        // particles that left the domain
  std::size_t removed_nonfinite() const { return removed_nonfinite_; }  // of those, with NaN or infinite state
  std::int64_t rebuilds() const { return rebuilds_; }
  double max_speed() const { return max_speed_; }       // largest |v| after the last step
  // Steps in which some particle moved more than half its radius: it may
  // have passed through a thin wall (spec section 8). Zero in a sound run.
  std::int64_t tunnelling_steps() const { return tunnelling_steps_; }
  // Whether the next step measures every particle's displacement since the
  // list build, or only bounds it from the speeds (it then reads less
  // memory, and rebuilds at the same steps).
  bool will_measure_displacements() const { return track_; }
  // Particles with mesh candidates that the next step passes over: none of
  // their candidates can be within reach yet (step_batched).
  std::size_t mesh_rows_out_of_reach() const;
  std::size_t pair_count() const { return pairs_.size(); }
  // Bytes the solver holds (vector capacities), by what they hold.
  struct Memory {
    std::size_t particles = 0, pair_lists = 0, springs = 0, bins = 0, blocks = 0, rebuild_scratch = 0;
    std::size_t total() const { return particles + pair_lists + springs + bins + blocks + rebuild_scratch; }
  };
  Memory memory() const;

  // Exact save and restore: a World restored from state() continues bit for
  // bit as the original would have (same build, same config).
  WorldState state() const;
  void restore(const WorldState& s);

  Energies energies() const;
  // The contact and mesh force and torque on each particle as the world
  // stands: what the next step applies besides gravity and drag. The step
  // keeps no whole-world force arrays; this costs a copy of the world and a
  // force pass.
  struct Forces {
    std::vector<Vec3> f, t;  // by particle index, as particles()
  };
  Forces forces() const;
  Vec3 momentum() const;
  Vec3 angular_momentum() const;  // about the origin, spin included

 private:
  template <unsigned E>
  void step_impl();
  template <unsigned E>
  void forces_impl();
  // The step (kStep) or the force pass of forces(), one per effect set.
  template <bool kStep, std::size_t... E>
  static constexpr std::array<void (World::*)(), sizeof...(E)> make_table(std::index_sequence<E...>) {
    if constexpr (kStep)
      return {&World::step_impl<canonical_effects(E)>...};
    else
      return {&World::forces_impl<canonical_effects(E)>...};
  }
  template <class EffectSet>
  void compute_forces();
  template <class EffectSet>
  void step_batched();
  template <class EffectSet, class Law>
  void mesh_touches(std::size_t i, Law&& law);
  template <class EffectSet>
  void mesh_forces(std::size_t i, Vec3& f_i, Vec3& t_i);
  bool mesh_row_far(std::size_t i);  // every candidate of i well out of reach: their springs erased
  template <class EffectSet>
  void mesh_forces_batched(std::size_t block, Vec3* f, Vec3* t);
  template <class EffectSet>
  void integrate();
  // f and t: the forces and torques of the block's particles, at their indices.
  template <class EffectSet, bool kOrientation>
  void integrate_block(std::size_t b, Vec3* f, Vec3* t, MotionTally& tally);
  template <class EffectSet>
  void integrate_block_number(std::size_t b, Vec3* f, Vec3* t);
  // the places [first, last) of cross_owner_: reactions left in slots by earlier blocks
  template <class EffectSet>
  void add_cross_reactions(std::size_t first, std::size_t last, Vec3* f, Vec3* t) const;
  bool parallel_step(std::int64_t blocks) const;  // a team of threads for this step (parallel_min)
  std::size_t reset_thread_scratch();             // returns the thread count it is sized for
  MotionTally merged_thread_tallies() const;
  void finish_step(const MotionTally& tally);
  double step_drift() const;                // no particle moved further in the last step
  MotionTally displacement_tally() const;   // x - x_built of every particle, measured
  bool mesh_moves() const;                  // some mesh group has a velocity or an angular velocity
  // A displacement of at most D per particle changes min(2 max|x - x_built|,
  // |hi - lo|) by at most 2 sqrt(3) D (each side of the box [lo, hi] by D).
  static constexpr double kPairDrift = 3.4641016151377546 * (1 + 1e-12);
  void move_mesh();
  void update_face_normals();
  void rebuild(bool sort);
  void remove_escaped();
  void build_blocks();  // what the steps derive from the lists: blocks, slots, mesh rows
  void mesh_row_gaps();  // mesh_row_gap_, at a rebuild
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  WorldConfig cfg_;
  Mesh mesh_;
  Particles p_;
  ContactLaw law_pp_, law_pw_;
  double drag_coeff_ = 0;   // 6 pi eta: gamma_v = 6 pi eta R / m (Stokes, any density)

  // Neighbour lists and what they were built from.
  CellGrid grid_;
  CellBins bins_, element_bins_;
  PairList pairs_, mesh_pairs_;
  // The lists of the build before, their storage reused: a rebuild builds
  // into them (swapped in) and carries the springs over from the lists they
  // replace, which then wait here for the next rebuild.
  PairList old_pairs_, old_mesh_pairs_;
  ListScratch list_scratch_;                 // the rest of a rebuild's working storage
  std::vector<Vec3> x_built_;        // positions at the last build
  std::vector<Element> mesh_built_;  // mesh at the last build
  std::vector<Vec3> face_n_;         // unit normal of each face, zero for points, segments and degenerate faces
  std::vector<std::uint32_t> mesh_rows_;  // the particles with mesh candidates, ascending
  std::vector<std::uint32_t> block_mesh_row_;  // per block, its first mesh row (a lookup, not a search per step)
  std::vector<double> mesh_row_gap_;      // per mesh row: how far its particle may move, beyond reach of all
  bool need_rebuild_ = true, mesh_dirty_ = true;
  double binned_r_max_ = 0;

  // Fixed force blocks: pairs whose j lies past i's block leave their
  // reaction in a slot, gathered per particle in slot order after the loop.
  std::vector<std::uint32_t> cross_start_;    // per block, first slot
  std::vector<std::uint32_t> slot_place_;     // slot -> its place in cross_F_, cross_T_
  std::vector<std::uint32_t> cross_owner_;    // place -> the particle that receives it (ascending)
  std::vector<std::uint32_t> block_place_;    // per block, the first place its particles receive
  std::vector<Vec3> cross_F_, cross_T_;
  BlockReaders block_readers_;  // which blocks read which: step_batched integrates a block after its last reader
  std::size_t block_size_ = 512;  // particles per block of the lists in use (build_blocks)
  // Force and torque of each particle in the step (step scratch). step_batched
  // uses them only for blocks that are integrated later, by another thread.
  std::vector<Vec3> f_, t_;
  // One per thread, a cache line apart: the extremes of its particles'
  // motion, and the force and torque of the block it is on when that block
  // is to be integrated by this thread at once (step_batched). These stay in
  // the core's cache; the whole-world f_ and t_ would go out to memory and
  // back every step.
  struct alignas(64) ThreadScratch {
    MotionTally tally;
    std::vector<Vec3> f, t;
  };
  std::vector<ThreadScratch> thread_scratch_;
  BlockQueue block_queue_;  // which thread force-computes which block

  std::vector<std::uint8_t> escaped_;
  std::vector<std::uint32_t> pending_order_;  // compaction by remove_escaped: old row of each particle
  double time_ = 0;
  std::int64_t step_count_ = 0, rebuilds_ = 0, last_sort_ = 0, tunnelling_steps_ = 0;
  std::size_t removed_ = 0, removed_nonfinite_ = 0;
  double max_speed_ = 0;
  double r_small_ = 0;  // no larger than the smallest radius (the fast-particle check)
  // The rebuild trigger without reading x_built every step: the last
  // measured displacements since the build (the largest, and the pair bound
  // of finish_step), how far any particle may have moved since (drift_),
  // and whether the next step measures them (track_).
  double moved_exact_ = 0, pairs_moved_exact_ = 0, drift_ = 0;
  bool track_ = true;
  // Largest particle displacement since the last build, or a bound on it.
  double moved() const { return moved_exact_ + drift_; }
  // How far any particle may have moved relative to the mesh since the build:
  // infinite once the mesh has moved (its faces are no longer where the
  // rows' gaps were measured).
  double mesh_moved_bound() const { return mesh_dirty_ ? kInf : moved(); }
  std::uint32_t next_id_ = 0;
};

}  // namespace tinydem
