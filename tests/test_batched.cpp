// The vectorised integrator and the batched contact kernel against the
// straightforward per-particle and per-pair loops (WorldConfig::batched =
// false): the same operations in the same order, so the states must agree
// bit for bit, for every effect set, with fast spinners (the large-angle
// path of the quaternion update), a moving wall, drag and particle counts
// that are no multiple of the lane or block width.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cstring>

#include "solver/integrator_lanes.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

World box_fill(unsigned effects, bool batched, bool orientation = true) {
  WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, effects);
  c.orientation = orientation;
  c.material.viscosity = 1e-3;
  c.gravity = {0, 0, -9.81};
  c.block_size = 32;  // many blocks, many pairs across blocks
  c.sort_interval = 300;
  c.batched = batched;
  c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
  Mesh mesh = open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2});
  mesh.groups[0].velocity = {0.01, 0, 0};  // the box slides: moving-wall surface velocities
  World w(c, mesh);
  add_random_particles(w, 397, {{-0.03, -0.03, 0.0}, {0.03, 0.03, 0.06}}, 0.002, 0.005, 2.0);
  // Spinners whose step angle needs sin and cos, not the series.
  for (int k = 0; k < 5; ++k) {
    const Vec3 x{-0.02 + 0.01 * k, 0.0, 0.075};
    if (w.is_free(x, 0.003)) w.add_particle(x, 0.003, {0, 0, -1}, {5e3, -3e3 * k, 2e3});
  }
  return w;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_state(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  return same_bits(p.x, q.x) && same_bits(p.v, q.v) && same_bits(p.w, q.w) && same_bits(p.q, q.q) &&
         same_bits(p.id, q.id);
}

}  // namespace

TEST_CASE("batched kernels match the straightforward loops bit for bit", "[batched][determinism]") {
  const unsigned sets[] = {kAllEffects, kRotation | kSliding | kRolling | kMesh, kSliding | kMesh, kMesh,
                           kRotation | kTwisting | kDrag | kMesh, kAllEffects & ~kMesh};
  for (const unsigned effects : sets) {
    INFO("effects " << effects_to_string(effects));
    World plain = box_fill(effects, false), batched = box_fill(effects, true);
    REQUIRE(plain.particles().size() % kLanes != 0);
    for (int k = 0; k < 6; ++k) {
      plain.steps(200);
      batched.steps(200);
      REQUIRE(same_state(plain, batched));
    }
    const Energies e = plain.energies();
    CHECK(e.contacts > 10);
    CHECK(plain.rebuilds() > 2);
  }
}

// Orientation feeds back into nothing: a run that does not track it moves
// every sphere exactly as one that does, and leaves q as it was set.
TEST_CASE("a run without orientation tracking has the same motion bit for bit", "[batched][determinism]") {
  for (const bool batched : {true, false}) {
    INFO((batched ? "batched" : "plain"));
    World tracked = box_fill(kAllEffects, batched), untracked = box_fill(kAllEffects, batched, false);
    const std::vector<Quat> q0 = untracked.particles().q;
    for (int k = 0; k < 4; ++k) {
      tracked.steps(300);
      untracked.steps(300);
      const Particles &a = tracked.particles(), &b = untracked.particles();
      REQUIRE(same_bits(a.x, b.x));
      REQUIRE(same_bits(a.v, b.v));
      REQUIRE(same_bits(a.w, b.w));
      REQUIRE(same_bits(a.id, b.id));
    }
    // Reordering by cell moves q along with its particle: compare by id.
    const Particles& b = untracked.particles();
    bool q_kept = true, turned = false;
    for (std::size_t i = 0; i < b.size(); ++i) {
      q_kept &= std::memcmp(&b.q[i], &q0[b.id[i]], sizeof(Quat)) == 0;
      turned |= std::memcmp(&tracked.particles().q[i], &b.q[i], sizeof(Quat)) != 0;
    }
    CHECK(q_kept);
    CHECK(turned);  // the tracked run did turn its spheres
  }
}
