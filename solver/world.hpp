// The simulated world: particles, mesh, materials, the effect set, and the
// step. The solver never knows where its input came from or where its
// frames go; events edit it between steps through the small API below.
#pragma once
#include <cstdint>
#include <vector>

#include <memory>

#include "solver/effects.hpp"
#include "solver/material.hpp"
#include "solver/mesh.hpp"
#include "solver/pair_list.hpp"
#include "solver/particles.hpp"
#include "solver/spring_pool.hpp"
#include "solver/world_state.hpp"

namespace tinydem {

struct WorldConfig {
  Material material;            // the particles
  Material wall;                // the mesh; young = infinity for a rigid wall
  // Several particle materials (docs/physics.md section 4.4): a particle
  // carries an index into them (add_particle). Empty: one, `material`;
  // otherwise materials[0] replaces `material` (whose viscosity is the
  // fluid's for every particle). At most kMaxMaterials.
  std::vector<Material> materials;
  // Pairs of materials whose restitution and friction are set instead of
  // derived by the pair rule (make_pair_law).
  std::vector<PairOverride> overrides;
  Vec3 gravity{0, 0, -9.81};
  double dt = 0;                // s; 0 = reference_dt of the smallest radius
  unsigned effects = 0;         // Effect bits
  Box domain;                   // particles that leave it are removed
  // Axes along which the domain is periodic (kPeriodicX | kPeriodicY |
  // kPeriodicZ of vec3.hpp; docs/physics.md section 12): a particle leaving
  // through one face comes in through the other, and contacts act across
  // the faces. Positions are brought back into the domain at each list
  // rebuild; between rebuilds they may lie up to a skin outside. Each
  // period must be at least 2 (2 r_max + skin). 0: none, and the step runs
  // exactly the code it runs without this setting.
  unsigned periodic = 0;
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
  // The batched, vectorised and threaded step of solver/fast/; false runs
  // the plain per-pair and per-particle loops of world_step.cpp. Both give
  // bit for bit the same results (tests check it).
  bool batched = true;
  // Track each sphere's orientation q (docs/physics.md section 10). It feeds back into
  // nothing (spheres); the renderer shows it. Off, q stays as it was set and
  // the spin is advanced alone: x, v and w are bit for bit those of a run
  // with it on (tests check it). Codes like LIGGGHTS (fix nve/sphere) do not
  // track it: the benchmark against them runs with it off.
  bool orientation = true;
};

// One contact as the next step's force pass sees it (World::contacts).
struct ContactReport {
  std::uint32_t id_i = 0;          // the particle (its stable id)
  std::int64_t id_j = -1;          // the other particle's id; -1 against the mesh
  std::int64_t element = -1;       // the mesh element; -1 between particles
  double overlap = 0;              // delta, m
  Vec3 point;                      // contact point: x_i - r_i n
  Vec3 normal;                     // unit, from j (or the element) towards i
  Vec3 force;                      // on i (j receives -force), N
  double normal_force = 0;         // force . normal: > 0 pushes apart
  double tangential_force = 0;     // |force - normal_force normal|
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
// Larger blocks were faster only from about 100,000 spheres on, smaller
// ones slower (bench/ab.sh).
int block_size_for(std::size_t particles);

struct StepMachinery;  // solver/fast/step_machinery.hpp
struct ContactGeometry;  // solver/contact.hpp

// Owns the World's StepMachinery, copied with it. Its members are defined
// in solver/fast/, so that this header does not depend on that folder.
class MachineryHandle {
 public:
  MachineryHandle();
  ~MachineryHandle();
  MachineryHandle(const MachineryHandle& o);
  MachineryHandle& operator=(const MachineryHandle& o);
  MachineryHandle(MachineryHandle&&) noexcept;
  MachineryHandle& operator=(MachineryHandle&&) noexcept;
  StepMachinery& operator*() const { return *owned_; }
  StepMachinery* operator->() const { return owned_.get(); }

 private:
  std::unique_ptr<StepMachinery> owned_;
};

class World {
 public:
  explicit World(const WorldConfig& config, Mesh mesh = {});

  // Adds a particle of material `material` (an index into the materials;
  // of its own density when density > 0: stiffness and friction stay the
  // material's); returns its id. Throws std::out_of_range for a material
  // the World does not have.
  std::uint32_t add_particle(const Vec3& x, double R, const Vec3& v = {}, const Vec3& w = {}, const Quat& q = {},
                             double density = 0, unsigned material = 0);
  // True when a sphere at x of radius R overlaps no particle and no active mesh element.
  bool is_free(const Vec3& x, double R) const;

  // One time step, in phases (world_step.cpp): update_neighbours, then
  // compute_forces and integrate (the plain path), or step_batched (the
  // fast path: both at once, over blocks on threads), then the mesh moves.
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

  const Particles& particles() const { return particles_; }
  const Mesh& mesh() const { return mesh_; }
  const WorldConfig& config() const { return config_; }
  const ContactLaw& particle_law() const { return particle_law_; }  // of material 0 against itself
  const ContactLaw& wall_law() const { return wall_law_; }          // of material 0 against the wall
  // The particle materials (config().materials, or the one material), and
  // the law of each pair of them and of each against the wall.
  std::size_t material_count() const { return config_.materials.size(); }
  const ContactLaw& pair_law(unsigned a, unsigned b) const;
  // Material a against a mesh group of MeshGroup::material slot.
  const ContactLaw& wall_law(unsigned a, unsigned slot) const;
  // True when the force loops look each contact's law up (several particle
  // materials, or meshes of several); false: one law of each kind.
  bool several_laws() const { return several_laws_; }
  double dt() const { return config_.dt; }
  double skin() const { return config_.skin; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_count_; }
  std::size_t removed() const { return removed_; }        // particles that left the domain
  std::size_t removed_nonfinite() const { return removed_nonfinite_; }  // of those, with NaN or infinite state
  std::int64_t rebuilds() const { return rebuilds_; }
  double max_speed() const { return max_speed_; }       // largest |v| after the last step
  // Steps in which some particle moved more than half its radius: it may
  // have passed through a thin wall (docs/physics.md section 11). Zero in a sound run.
  std::int64_t tunnelling_steps() const { return tunnelling_steps_; }
  // Whether the next step measures every particle's displacement since the
  // list build, or only bounds it from the speeds (it then reads less
  // memory, and rebuilds at the same steps). The plain path always measures.
  bool will_measure_displacements() const;
  // Particles with mesh candidates that the next batched step passes over:
  // none of their candidates can be within reach yet.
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
  // stands: what the next step applies besides gravity and drag. This costs
  // a copy of the world and a force pass.
  struct Forces {
    std::vector<Vec3> f, t;  // by particle index, as particles()
  };
  Forces forces() const;
  // Every touching contact with the force the next step applies to it
  // (docs/physics.md sections 3-9; the springs as they are, not changed), by
  // the ids of its particles: the force network, and the contact output.
  std::vector<ContactReport> contacts() const;
  Vec3 momentum() const;
  Vec3 angular_momentum() const;  // about the origin, spin included

 private:
  // What integrate measures for check_lists: the extremes of the
  // particles' motion since the list build.
  struct Motion {
    double moved2 = 0, speed2 = 0;  // largest |x - x_built|^2 and |v|^2
    Vec3 lo, hi;                    // componentwise extremes of x - x_built
    int outside = 0;                // particles that ended outside the domain (NaN among them)
  };

  // The plain path (world_step.cpp): one function per phase, each run
  // for the effect set of the run (with_effect_set).
  void update_neighbours();
  void compute_forces();
  Motion integrate();
  void check_lists(const Motion& m);  // rebuild at the next step when the skin is used up
  template <class EffectSet, bool kPeriodic>
  void compute_forces();
  template <class EffectSet, bool kPeriodic>
  void mesh_forces(std::size_t i);
  template <class EffectSet, bool kOrientation>
  Motion integrate();

  // The fast path (solver/fast/step_batched.hpp and .cpp), and its helpers there
  // and in solver/fast/neighbour_update.cpp.
  void step_batched();
  friend struct FastPath;

  // Neighbour lists (solver/fast/neighbour_update.cpp): the lists, the
  // cell bins and the fast path's blocks, rebuilt; sort: reorder the
  // particles by cell first.
  void rebuild(bool sort);
  void request_measured_displacements();   // the next step measures x - x_built
  void restore_machinery(double moved);    // what a rebuild derives, after restore()

  // Shared by both paths (world.cpp, world_step.cpp).
  void count_tunnelling(double speed2);    // tunnelling_steps_, when the fastest particle may have tunnelled
  bool mesh_moves() const;                 // some mesh group has a velocity or an angular velocity
  void move_mesh();
  void update_face_normals();
  void remove_escaped();
  bool pair_geometry(std::size_t i, std::uint32_t k, std::uint32_t j, ContactGeometry& g) const;  // diagnostics.cpp
  void wrap_positions();                   // along the periodic axes, into the domain (at a rebuild)
  void make_laws();                        // pair_laws_, wall_laws_, and the effects they call for

  WorldConfig config_;
  Box escape_box_;     // the domain, open along the periodic axes: particles that leave it are removed
  PairImages images_;  // the periodic images (all zero shifts without periodic axes)
  Mesh mesh_;
  Particles particles_;
  ContactLaw particle_law_, wall_law_;
  // The law of a pair of materials a, b is pair_laws_[a M + b] (M
  // materials; symmetric), that of material a against a group of wall slot
  // s wall_laws_[a (M + 1) + s]. Without several_laws_, particle_law_ and
  // wall_law_ are the only ones in use.
  std::vector<ContactLaw> pair_laws_, wall_laws_;
  bool several_laws_ = false;
  // The laws of particles i and j, and of particle i against mesh element e.
  const ContactLaw& law_between(std::size_t i, std::size_t j) const;
  const ContactLaw& wall_law_of(std::size_t i, std::uint32_t e) const;
  double drag_coeff_ = 0;   // 6 pi eta: gamma_v = 6 pi eta R / m (Stokes, any density)

  // The candidate contacts with their springs (docs/physics.md section 12),
  // and what they were built from: the springs of the sphere pairs are in
  // springs_, for the pairs that touch.
  PairList pairs_, mesh_pairs_;
  SpringPool springs_;
  std::vector<Vec3> x_built_;        // positions at the last build
  std::vector<Element> mesh_built_;  // mesh at the last build
  double binned_r_max_ = 0;          // largest radius at the last build
  std::vector<Vec3> face_n_;         // unit normal of each face, zero for points, segments and degenerate faces
  bool need_rebuild_ = true, mesh_dirty_ = true;
  // Largest particle displacement since the last build (or, on the fast
  // path, a bound on it no smaller).
  double moved_ = 0;

  // The order of every force sum, the same on both paths and any thread
  // count: particles are summed in blocks of block_size_ consecutive
  // indices (the fast path's unit of work, set by the particle count); a
  // pair whose j lies in a later block than i adds its reaction to j after
  // j's own contacts and mesh forces.
  std::size_t block_size_ = 512;
  // The plain path's force and torque of each particle in the step (the
  // fast path sums them per block: solver/fast/step_batched.hpp).
  std::vector<Vec3> force_, torque_;
  // The plain path's reactions of pairs whose j lies in a later block, by pair.
  std::vector<Vec3> later_reaction_F_, later_reaction_T_;

  std::vector<std::uint8_t> escaped_;
  std::vector<std::uint32_t> pending_order_;  // compaction by remove_escaped: old row of each particle
  double time_ = 0;
  std::int64_t step_count_ = 0, rebuilds_ = 0, last_sort_ = 0, tunnelling_steps_ = 0;
  std::size_t removed_ = 0, removed_nonfinite_ = 0;
  double max_speed_ = 0;
  double smallest_radius_ = 0;  // no larger than the smallest radius (the tunnelling check)
  std::uint32_t next_id_ = 0;

  // The speed machinery's state (solver/fast/step_machinery.hpp): cell
  // bins, list scratch, cross-block reactions, block readers and queue,
  // per-thread scratch, displacement bounds.
  MachineryHandle machinery_;
};

}  // namespace tinydem
