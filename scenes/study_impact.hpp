// Single impacts for the time-step study: a sphere on a rigid wall (normal or
// oblique) or two equal spheres head-on, run through the solver, and the same
// contact law integrated independently (RK4 at a tiny step) as the reference.
#pragma once
#include <cstdint>

#include "solver/effects.hpp"
#include "solver/material.hpp"

namespace tinydem::study {

struct ImpactSpec {
  bool wall = true;           // sphere on a rigid wall; false: two equal spheres head-on
  double R = 0.0025;          // m
  double v_n = 1.0;           // normal approach speed (relative), m/s
  double v_t = 0.0;           // tangential speed along +x (wall only), m/s
  Material material;          // e_n and mu_s are read from here
  double dt = 0;              // s
  double phase = 0;           // in [0, 1): where in its step the contact begins (the start gap grows by phase v_n dt)
  unsigned effects = kRotation | kSliding;  // kMesh is added for the wall
};

struct ImpactResult {
  double contact_time = 0;    // s, crossings of delta = 0 interpolated within their step
  double max_overlap = 0;     // m, largest delta at the end of a step
  double restitution = 0;     // normal rebound speed / approach speed
  double spin = 0;            // rad/s about +y after the contact (backspin of +x sliding)
  double tangential = 0;      // m/s along +x after the contact
  bool ok = false;            // separated, finite, never through the wall
  std::int64_t steps = 0;
};

ImpactResult run_impact(const ImpactSpec& s);

// The model's own answer: m* delta'' = -(k_n delta + c_n delta') integrated
// with classical RK4 at t_c / 200000, friction in gross sliding mu |F_n| with
// the lever arm R - delta/2 of spec 6 (dt is not used).
ImpactResult exact_impact(const ImpactSpec& s);

// Spec 8 and rigid-body impact theory for the same spec.
double closed_contact_time(const ImpactSpec& s);   // Hertz t_c (elastic)
double closed_max_overlap(const ImpactSpec& s);    // Hertz delta_max (elastic)
double closed_spin(const ImpactSpec& s);           // 5/2 mu (1+e) v_n / R, gross sliding
double closed_tangential(const ImpactSpec& s);     // v_t - mu (1+e) v_n

}  // namespace tinydem::study
