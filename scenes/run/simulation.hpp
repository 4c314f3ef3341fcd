// A run of a scene: the World built from it, the spawners that pour
// particles in, and the schedule of steps and frames.
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "solver/world.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"

namespace tinydem {

// Pours one [[spawn]]'s particles: up to `rate` random attempts per step,
// each placed only where it overlaps nothing.
class Spawner {
 public:
  explicit Spawner(const SpawnSpec& spec) : spec_(spec), rng_(spec.seed) {}
  // Places what fits, of the spawn's material; each placed particle's
  // species goes to species_by_id[its id].
  void attempt(World& world, std::vector<std::uint32_t>& species_by_id);
  bool done() const { return placed_ >= spec_.count; }
  // start_spawn / stop_spawn events; a stopped spawner places nothing.
  void set_active(bool active) { active_ = active; }
  bool active() const { return active_; }
  int placed() const { return placed_; }

  // For restart files: the generator's state as text, and back.
  std::string state() const;
  bool restore(int placed, const std::string& state);

 private:
  double uniform();  // in [0, 1), the same on every platform
  SpawnSpec spec_;
  std::mt19937_64 rng_;
  int placed_ = 0;
  bool active_ = true;
  double next_radius_ = -1;  // the radius drawn for the next particle, until it is placed; -1: none yet
};

// An event of the scene at the step it fires on; a move with a duration adds
// the stop that ends it.
struct ScheduledEvent {
  std::int64_t step = 0;
  EventSpec event;
};

struct StepEstimates {
  double dt = 0, rayleigh = 0, contact_time = 0, impact_speed = 0;
  double r_min = 0, r_max = 0;
  std::vector<std::string> warnings;
};

// What a run makes of its particles beyond the CSV frames (tinydem run's flags).
struct RunOutputs {
  bool pictures = true;  // frame%06d.png (no --no-render)
  bool vtk = false;      // --vtk: particles%06d.vtp
};

// Whether a run of the scene must track the spheres' orientations
// (WorldConfig::orientation): only when something it makes shows or reads them.
bool orientation_needed(const Scene& scene, const RunOutputs& outputs);

class Simulation {
 public:
  // track_orientation: WorldConfig::orientation (orientation_needed says when
  // a run needs it); off, x, v and w are bit for bit the same and each q stays as set.
  explicit Simulation(const Scene& scene, bool track_orientation = true);

  const Scene& scene() const { return scene_; }
  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const StepEstimates& estimates() const { return estimates_; }

  std::int64_t total_steps() const { return total_steps_; }
  // The step after which frame k (0..frames) is written: k steps_per_frame,
  // at the time k duration / frames (to round-off).
  std::int64_t frame_step(int k) const;
  // Steps (with spawning and events) until the world has made `step` steps.
  // Events due at a step fire before it, and those due at `step` itself fire
  // before returning, so a frame written then shows them.
  void advance_to(std::int64_t step);
  // The step an event at time t fires on: the first step that starts at or after t.
  std::int64_t event_step(double t) const;
  const std::vector<ScheduledEvent>& schedule() const { return schedule_; }
  // After the world and spawners were restored to a later step: marks the
  // events before it as fired and sets the spawners' start/stop state.
  void sync_events();

  // The particles in id order, for writers (with their species and material indices).
  ParticleTable table() const;

  // The species of every particle the run has had, by id ([[particle]] and
  // particles_file rows, then spawned ones as they are placed): the solver
  // knows nothing of species. species(id) is 0 for an id not known.
  const std::vector<std::uint32_t>& species_by_id() const { return species_by_id_; }
  std::uint32_t species(std::uint32_t id) const { return id < species_by_id_.size() ? species_by_id_[id] : 0; }
  // For restart files: the table of a later step, with the world restored
  // to that step (one entry per id the world has given).
  void restore_species(std::vector<std::uint32_t> by_id) { species_by_id_ = std::move(by_id); }

  std::vector<Spawner>& spawners() { return spawners_; }
  const std::vector<Spawner>& spawners() const { return spawners_; }

 private:
  Scene scene_;
  std::unique_ptr<World> world_;
  std::vector<Spawner> spawners_;
  std::vector<std::uint32_t> species_by_id_;
  void build_schedule();
  void fire_due_events();
  void fire(const EventSpec& e);

  StepEstimates estimates_;
  std::int64_t total_steps_ = 0;
  std::int64_t steps_per_frame_ = 0;  // the step divides the frame interval
  std::vector<ScheduledEvent> schedule_;
  std::size_t next_event_ = 0;
  std::vector<bool> initially_active_;  // per spawner, before its events
};

}  // namespace tinydem
