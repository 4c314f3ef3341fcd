// Exact restore: a World rebuilt from its state continues bit for bit.
#include <catch2/catch.hpp>

#include <cstring>

#include "same_bits.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

World box_world() {
  WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, kAllEffects);
  c.material.viscosity = 1e-3;
  c.gravity = {0, 0, -9.81};
  c.block_size = 64;
  c.sort_interval = 250;
  c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
  World w(c, open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2}));
  add_random_particles(w, 300, {{-0.03, -0.03, 0.0}, {0.03, 0.03, 0.06}}, 0.002, 0.004, 1.0);
  return w;
}

using tinydem::test::same_bits;

}  // namespace

TEST_CASE("a restored world continues bit for bit, through rebuilds, reorders and a moving wall", "[restart]") {
  World original = box_world();
  original.steps(700);  // mid-way between reorders, lists a few steps old
  const WorldState saved = original.state();

  World restored = box_world();  // same config and mesh, then the saved state
  restored.restore(saved);

  for (World* w : {&original, &restored}) {
    w->set_group_motion(0, {0, 0, 0.05}, {0, 0, 0.5});  // an event after the save
    w->steps(900);
  }
  const Particles &a = original.particles(), &b = restored.particles();
  REQUIRE(original.rebuilds() > saved.rebuilds + 5);
  CHECK(restored.rebuilds() == original.rebuilds());
  CHECK(same_bits(a.x, b.x));
  CHECK(same_bits(a.v, b.v));
  CHECK(same_bits(a.w, b.w));
  CHECK(same_bits(a.q, b.q));
  CHECK(same_bits(a.id, b.id));
  CHECK(restored.time() == original.time());
}
