// Bitwise reproducibility: 1 and 2 threads, run to run, a neighbour list
// with a skin against one rebuilt every step, and a pinned hash of one run.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cstring>

#include "same_bits.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

// The hash of run(2, 0, 1500) below. It changes only with a commit that says
// why (a change of the order of additions, say), never by accident.
constexpr std::uint64_t kPinnedHash = 0x3c3e22afe62fce6c;  // since the sliding spring turns with a pair that flips order

// A few hundred polydisperse particles falling into a box of mesh walls.
World box_fill(double skin) {
  WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, kAllEffects);
  c.material.viscosity = 1e-3;
  c.gravity = {0, 0, -9.81};
  c.block_size = 32;  // many blocks, many pairs across blocks
  c.parallel_min = 0;  // two threads, however few particles
  c.sort_interval = 300;
  c.skin = skin;
  c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
  World w(c, open_box({-0.04, -0.04, 0}, {0.04, 0.04, 0.2}));
  add_random_particles(w, 600, {{-0.04, -0.04, 0.0}, {0.04, 0.04, 0.08}}, 0.002, 0.005, 2.0);
  return w;
}

using tinydem::test::same_bits;

bool same_state(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  return same_bits(p.x, q.x) && same_bits(p.v, q.v) && same_bits(p.w, q.w) && same_bits(p.q, q.q) &&
         same_bits(p.id, q.id);
}

World run(int threads, double skin, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  World w = box_fill(skin);
  w.steps(steps);
  omp_set_num_threads(before);
  return w;
}

}  // namespace

TEST_CASE("1 and 2 threads give bitwise identical states", "[determinism]") {
  const World one = run(1, 0, 1500);
  const World two = run(2, 0, 1500);
  REQUIRE(one.energies().contacts > 15);
  REQUIRE(one.particles().size() == 600);
  CHECK(same_state(one, two));
  const World again = run(2, 0, 1500);
  CHECK(same_state(two, again));
}

// The other tests compare runs of one build with each other; this one pins
// the bits of a run, so that a change that moves them (a new summation
// order, a rounding more or less) is seen when it is made and not by the
// next person to compare frames with stored ones. The solver's vector lanes
// do the scalar code's operations in its order, with -ffp-contract=off: the
// Release build (GCC, -march=native, AVX-512 here), the sanitizer build
// (Clang) and an AVX2 build (-march=x86-64-v3) give these bits.
TEST_CASE("a pinned run keeps its bits", "[determinism][golden]") {
  const World w = run(2, 0, 1500);
  REQUIRE(w.particles().size() == 600);
  INFO("if the bits moved on purpose, pin the new hash here and say why in the commit; otherwise find what moved them");
  CHECK(state_hash(w.particles()) == kPinnedHash);
}

TEST_CASE("a neighbour list with a skin matches one rebuilt every step, bit for bit", "[determinism]") {
  const World skinned = run(2, 0.001, 1500);
  const World every_step = run(2, 1e-300, 1500);
  CHECK(every_step.rebuilds() >= 1500);
  CHECK(skinned.rebuilds() < 300);
  CHECK(same_state(skinned, every_step));
}

// The step bounds how far the particles may have moved instead of measuring
// x - x_built when the bound leaves room in the skin (World::finish_step);
// it must rebuild at the very steps a world that measures every step does.
// Setting a mesh group's motion (here to the rest it already has) makes the
// next step measure. A sphere thrown in at 100 m/s (5e-4 m a step, the skin
// is 5e-4 m) on a step that only bounds makes the bound run out at once:
// that step then measures after the fact.
TEST_CASE("rebuilds come at the same steps whether displacements are bounded or measured", "[determinism]") {
  World bounded = box_fill(0), measured = box_fill(0);
  int bounded_steps = 0, thrown = 0;
  for (int k = 0; k < 4000; ++k) {
    if (!bounded.will_measure_displacements()) {
      ++bounded_steps;
      if (thrown == 0 && k > 1000) {
        ++thrown;
        for (World* w : {&bounded, &measured}) w->add_particle({0.01 * thrown, 0.0, 0.15}, 0.003, {0, 0, -100});
        REQUIRE(!bounded.will_measure_displacements());
      }
    }
    bounded.step();
    measured.set_group_motion(0, {}, {});
    measured.step();
    REQUIRE(bounded.rebuilds() == measured.rebuilds());
  }
  CHECK(bounded.rebuilds() > 10);
  CHECK(bounded_steps > 10);  // 43 when this test was written
  CHECK(thrown == 1);
  CHECK(same_state(bounded, measured));
}
