// Small worlds shared by the physics tests.
#pragma once
#include <limits>
#include <random>

#include <omp.h>

#include "same_bits.hpp"
#include "solver/world.hpp"

namespace tinydem::test {

inline Material test_material(double restitution = 0.5, double mu_s = 0.3) {
  Material m;
  m.density = 2500;
  m.young = 1e8;
  m.poisson = 0.3;
  m.restitution = restitution;
  m.sliding_friction = mu_s;
  m.rolling_friction = 0.1;
  m.twisting_friction = 2.0 / 3.0 * mu_s;
  return m;
}

inline WorldConfig test_config(const Material& m, double dt, unsigned effects = kAllEffects) {
  WorldConfig c;
  c.material = m;
  c.wall = m;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.gravity = {0, 0, 0};
  c.dt = dt;
  c.effects = effects;
  c.domain = {{-1, -1, -1}, {1, 1, 1}};
  return c;
}

inline Element rectangle(const Vec3& v0, const Vec3& v1, const Vec3& v3, int group = 0) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  e.group = group;
  return e;
}

// An open-topped box [lo, hi] of five rectangles, normals inwards.
inline Mesh open_box(const Vec3& lo, const Vec3& hi) {
  Mesh mesh;
  mesh.groups.push_back({});
  const Vec3 a{lo.x, lo.y, lo.z}, b{hi.x, lo.y, lo.z}, d{lo.x, hi.y, lo.z};
  mesh.elements.push_back(rectangle(a, b, d));                                   // floor
  mesh.elements.push_back(rectangle(a, d, {lo.x, lo.y, hi.z}));                  // x = lo
  mesh.elements.push_back(rectangle({hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, lo.z}));  // x = hi
  mesh.elements.push_back(rectangle(a, {lo.x, lo.y, hi.z}, b));                  // y = lo
  mesh.elements.push_back(rectangle({lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}));  // y = hi
  return mesh;
}

// n particles of radii in [r_min, r_max] at random non-overlapping places in box.
inline void add_random_particles(World& w, int n, const Box& box, double r_min, double r_max, double speed,
                                 std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int placed = 0, tries = 0; placed < n && tries < 1000 * n; ++tries) {
    const double R = r_min + (r_max - r_min) * u(rng);
    const Vec3 x{box.lo.x + R + (box.hi.x - box.lo.x - 2 * R) * u(rng),
                 box.lo.y + R + (box.hi.y - box.lo.y - 2 * R) * u(rng),
                 box.lo.z + R + (box.hi.z - box.lo.z - 2 * R) * u(rng)};
    if (!w.is_free(x, R)) continue;
    const Vec3 v{speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1), speed * (2 * u(rng) - 1)};
    const Vec3 om{50 * (2 * u(rng) - 1), 50 * (2 * u(rng) - 1), 50 * (2 * u(rng) - 1)};
    w.add_particle(x, R, v, om);
    ++placed;
  }
}

// A world made by make(batched), run `first` steps on `threads` threads,
// then (restore: in a world made anew and restored from its state) `second`
// more: the runs the thread-count, plain-path and resume checks compare.
template <class Make>
World run_in_two_parts(Make make, int threads, bool batched, bool restore, int first, int second) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  World w = make(batched);
  w.steps(first);
  if (restore) {
    World fresh = make(batched);
    fresh.restore(w.state());
    w = fresh;
  }
  w.steps(second);
  omp_set_num_threads(before);
  return w;
}

// Positions, velocities, spins and ids the same bit for bit.
inline bool same_motion(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  return same_bits(p.x, q.x) && same_bits(p.v, q.v) && same_bits(p.w, q.w) && same_bits(p.id, q.id);
}

}  // namespace tinydem::test
