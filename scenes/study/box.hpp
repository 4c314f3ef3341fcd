// The energy-drift case of the time-step study: elastic frictionless spheres
// (e_n = 1, no gravity) colliding for a long time in a closed box.
#pragma once
#include <cstdint>

#include "scenes/study/progress.hpp"

namespace tinydem::study {

struct BoxSpec {
  int n = 200;                   // particles
  double solid_fraction = 0.15;  // sets the box size
  double speed = 1.0;            // initial speed of every particle, random direction, m/s
  double duration = 0.05;        // s
  double dt = 0;                 // s
  double young = 1e7;            // Pa
  std::uint64_t seed = 11;
};

struct BoxResult {
  double max_error = 0;    // largest |E(t) - E(0)| / E(0), sampled about 1000 times
  double final_error = 0;  // (E(end) - E(0)) / E(0)
  double collisions = 0;   // contacts begun, estimated from the contact count and t_c
  std::int64_t steps = 0;
  std::size_t removed = 0;
  std::int64_t tunnelling_steps = 0;
  bool ok = false;         // finite, nothing left the box
};

// Hertz contact time of two spheres of the mean radius at relative speed sqrt(2) speed.
double box_contact_time(const BoxSpec& s);
BoxResult run_box(const BoxSpec& s, const Progress& progress = {});

}  // namespace tinydem::study
