// The vectorised integrator and the batched contact kernel against the
// straightforward per-particle and per-pair loops (WorldConfig::batched =
// false): the same operations in the same order, so the states must agree
// bit for bit, for every effect set, with fast spinners (the large-angle
// path of the quaternion update), a moving wall, drag and particle counts
// that are no multiple of the lane or block width.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "same_bits.hpp"
#include "solver/fast/integrator_lanes.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

World box_fill(unsigned effects, bool batched, bool orientation = true, int parallel_min = 2048) {
  WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, effects);
  c.orientation = orientation;
  c.parallel_min = parallel_min;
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

using tinydem::test::same_bits;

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
    CHECK(e.contacts >= 10);  // a settling box: contacts between particles, not a gas
    CHECK(plain.rebuilds() > 2);
  }
}

// Against a static mesh the batched step passes over the particles that
// cannot yet reach any of their mesh candidates (World::mesh_row_gaps); the
// plain loop visits every one. With a wide skin many particles are listed
// against walls they are still far from, and spheres thrown at the walls
// cross that distance between two builds: the states must still agree bit
// for bit, with walls touched and rows passed over along the way.
TEST_CASE("passing over particles out of the mesh's reach changes no bit", "[batched][determinism]") {
  auto make = [](bool batched) {
    WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, kAllEffects & ~kDrag);
    c.gravity = {0, 0, -9.81};
    c.block_size = 32;
    c.batched = batched;
    c.skin = 0.006;  // beyond the largest radius: rows against walls 6 mm away
    c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
    World w(c, open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2}));
    add_random_particles(w, 150, {{-0.03, -0.03, 0.0}, {0.03, 0.03, 0.05}}, 0.002, 0.004, 3.0);
    return w;
  };
  auto wall_touched = [](const World& w) {  // some sphere overlaps a wall of the box
    const Particles& p = w.particles();
    bool touched = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& x = p.x[i];
      touched |= std::min({x.x + 0.03, 0.03 - x.x, x.y + 0.03, 0.03 - x.y, x.z}) < p.R[i];
    }
    return touched;
  };
  World plain = make(false), batched = make(true);
  std::size_t passed_over = 0, touching_steps = 0;
  for (int k = 0; k < 3000; ++k) {
    passed_over += batched.mesh_rows_out_of_reach();
    plain.step();
    batched.step();
    if (k % 100 == 99) REQUIRE(same_state(plain, batched));
    touching_steps += wall_touched(batched);
  }
  CHECK(same_state(plain, batched));
  CHECK(passed_over > 3000);  // on average more than one particle a step
  CHECK(touching_steps > 2000);
  CHECK(batched.rebuilds() > 5);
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

// World::forces() reports what the next step applies: each particle's
// velocity and spin change in that step follow from it (semi-implicit
// Euler, no drag), on one thread and on two (blocks that integrate at once
// and blocks that wait for the other thread), and asking changes nothing.
TEST_CASE("forces() are the forces and torques the next step applies", "[batched]") {
  const unsigned effects = kAllEffects & ~kDrag;
  const double eps = std::numeric_limits<double>::epsilon();
  for (const int threads : {1, 2}) {
    INFO(threads << " threads");
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    World w = box_fill(effects, true, true, 0), twin = box_fill(effects, true, true, 0);
    w.steps(1500);
    twin.steps(1500);
    const World::Forces F = w.forces();
    const Particles before = w.particles();
    REQUIRE(F.f.size() == before.size());
    REQUIRE(F.t.size() == before.size());
    w.step();
    twin.step();
    omp_set_num_threads(saved);
    CHECK(same_state(w, twin));  // forces() changed nothing

    // The step adds dt (F/m + g) to v and dt T/I to w, the very values
    // computed below; v_new - v_old then differs from them by the rounding
    // of the sum and the difference alone, a few eps of |v| + |dv|.
    const Particles& after = w.particles();
    std::vector<std::size_t> index_of(before.size() + 64);
    for (std::size_t i = 0; i < after.size(); ++i) index_of.at(after.id[i]) = i;  // a sort may reorder them
    const double dt = w.dt();
    const Vec3 g = w.config().gravity;
    double worst = 0, lifted = 0, torqued = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
      const std::size_t k = index_of.at(before.id[i]);
      const Vec3 dv = dt * (F.f[i] * before.inv_m[i] + g), dw = dt * (F.t[i] * before.inv_I[i]);
      worst = std::max(worst, norm(after.v[k] - before.v[i] - dv) / (eps * (norm(before.v[i]) + norm(dv))));
      worst = std::max(worst, norm(after.w[k] - before.w[i] - dw) / (eps * (norm(before.w[i]) + norm(dw)) + 1e-300));
      lifted = std::max(lifted, norm(F.f[i]) * before.inv_m[i] / norm(g));
      torqued = std::max(torqued, norm(F.t[i]));
    }
    INFO("worst error in eps of |v| + |dv|: " << worst);
    CHECK(lifted > 1.0);  // contacts carry more than a weight somewhere
    CHECK(torqued > 0.0);
    CHECK(worst <= 4.0);
  }
}
