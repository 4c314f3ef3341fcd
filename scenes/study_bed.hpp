// The bulk case of the study: polydisperse beads settled under gravity from a
// loose lattice into an open box of rectangles, and the packing fraction of a
// central sub-volume away from the walls.
#pragma once
#include <cstdint>
#include <memory>

#include "solver/effects.hpp"
#include "solver/material.hpp"
#include "solver/world.hpp"
#include "study_progress.hpp"

namespace tinydem::study {

struct BedSpec {
  int n = 600;               // beads, radii uniform in [kBeadRmin, kBeadRmax]
  int per_side = 8;          // lattice sites per side of a layer
  double duration = 0.5;     // s of settling
  double young = 1e7;        // Pa
  double dt = 0;             // s; 0 = the reference step (solver/timestep.hpp)
  unsigned effects = kRotation | kSliding | kRolling | kMesh;  // those of scenes/pour.toml
  double viscosity = 0;      // Pa s (drag, with kDrag)
  double skin = 0;           // m; 0 = the solver's default
  int block_size = 0, sort_interval = 1000;  // WorldConfig defaults (block size 0: block_size_for(n))
  std::uint64_t seed = 5;
  bool keep_world = false;   // BedResult::world holds the final world
};

struct BedResult {
  double packing_fraction = 0;  // central sub-volume, see bed_region
  double max_overlap = 0;       // largest delta / R during the run (sampled every 1 ms)
  double final_overlap = 0;     // largest delta / R at the end
  double kinetic = 0;           // final kinetic + rotational energy per bead over m g R (mean bead)
  double dt = 0;
  std::int64_t steps = 0, rebuilds = 0;
  std::size_t contacts = 0;     // at the end, particle-particle and particle-wall
  std::size_t removed = 0;
  std::int64_t tunnelling_steps = 0;
  bool ok = false;              // finite, nothing lost, overlaps below half a radius
  std::shared_ptr<World> world;
};

// The reference step of the bed's material at its stiffness.
double bed_reference_dt(const BedSpec& s);
// Hertz contact time of the smallest bead falling onto the floor from the top of the lattice.
double bed_contact_time(const BedSpec& s);
// The region the packing fraction is measured in: 2.5 R_max from every wall,
// from 2.5 R_max above the floor to 2.5 R_max below the expected bed top.
Box bed_region(const BedSpec& s);

BedResult run_bed(const BedSpec& s, const Progress& progress = {});

// The bed every sweep uses: 800 beads settling for 0.4 s; with quick, 300 for 0.3 s.
BedSpec bed_for(bool quick);

}  // namespace tinydem::study
