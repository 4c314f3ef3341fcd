// What the study's worlds share: the beads of the scenes, boxes of
// rectangles, a portable random generator, and the packing fraction of a
// sub-volume.
#pragma once
#include <cstdint>
#include <random>

#include "solver/material.hpp"
#include "solver/mesh.hpp"
#include "solver/world.hpp"

namespace tinydem::study {

// The beads of scenes/pour.toml: glass-like, softened to E = 1e7 Pa.
Material bead_material();
constexpr double kDefaultYoung = 1e7;   // Pa, the scenes' E
constexpr double kBeadRmin = 0.002, kBeadRmax = 0.003;  // m, the scenes' radii

// Five (open top) or six rectangles bounding [lo, hi].
Mesh box_mesh(const Vec3& lo, const Vec3& hi, bool closed);

// Uniform numbers in [0, 1) that are the same on every platform.
struct Rng {
  explicit Rng(std::uint64_t seed) : g(seed) {}
  double uniform() { return double(g() >> 11) * 0x1.0p-53; }
  std::mt19937_64 g;
};

// Solid volume fraction inside `region`, sampled on a grid of spacing h
// (points at cell centres that lie in some sphere).
double packing_fraction(const Particles& p, const Box& region, double h);

}  // namespace tinydem::study

namespace tinydem::study {

// Bitwise the same positions, velocities, angular velocities, orientations and ids.
bool same_state(const World& a, const World& b);
// Largest distance between the same particle (by id) in two worlds; infinity
// when their particle sets differ.
double largest_position_difference(const World& a, const World& b);

}  // namespace tinydem::study
