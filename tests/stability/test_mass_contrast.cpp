// Stability under large mass contrasts: a 1:10 radius ratio (1:1000 mass
// ratio) bed settling in a box, and a 1:1000 density contrast.
#include <catch2/catch.hpp>

#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;


// In an open box one small bead (seeds 5, 13 and 14 of add_random_particles
// alike) is squeezed out from under a bead 1000 times heavier, up along a
// wall and over its top, moving up at 0.18 m/s 6 mm above the rim: a
// watermelon-seed ejection paid for by the big beads' fall (the total
// energy never rises above its start). It is physics, not a numerical
// escape, so the container here is closed (a lid at hi.z). The walls are
// one-sided as well (MeshGroup::sides): a centre pushed through a wall
// would be pushed back in (tests/test_ghost_contacts.cpp); with the lid the
// bed stays in with two-sided walls too, for all three seeds.
TEST_CASE("stability: a bed with a 1:10 radius ratio (1:1000 mass ratio) settles in a box", "[stability]") {
  const Material m = test_material(0.5, 0.3);
  WorldConfig c = test_config(m, 0.0);  // dt = 0: the reference step of the smallest radius
  c.gravity = {0, 0, -9.81};
  const Vec3 lo{0, 0, 0}, hi{0.03, 0.03, 0.06};
  c.domain = {{-0.01, -0.01, -0.01}, {0.04, 0.04, 0.1}};
  Mesh box = closed_box(lo, hi);
  box.groups[0].sides = 1;  // normals inwards: a bead pushed into a wall is pushed back in
  World w(c, box);
  const double R_big = 0.004, R_small = 0.0004;
  add_random_particles(w, 6, {{0, 0, 0.005}, {0.03, 0.03, 0.05}}, R_big, R_big, 0.0, 3);
  add_random_particles(w, 300, {{0, 0, 0.005}, {0.03, 0.03, 0.05}}, R_small, R_small, 0.0, 5);
  w.prepare();
  REQUIRE(w.particles().size() == 306);
  REQUIRE(w.dt() == Approx(reference_dt(R_small, m)));
  double m_min = kInf, m_max = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) {
    m_min = std::min(m_min, w.particles().mass(i));
    m_max = std::max(m_max, w.particles().mass(i));
  }
  REQUIRE(m_max / m_min == Approx(1000));

  Monitor mon(w, {lo, hi}, energy_scale(w, lo.z));
  mon.run(w, std::llround(0.2 / w.dt()));  // 0.2 s: the fall and the settling
  check_invariants(mon, kEnergyBound, "1:10 radius bed");
  CHECK(w.removed() == 0);
  // It has settled: what is left moving is a small fraction of what it had.
  const Energies e = w.energies();
  CHECK(e.kinetic + e.rotational < 0.1 * mon.scale());
}

TEST_CASE("stability: a per-particle density gives a 1:1000 density contrast", "[stability]") {
  const Material m = test_material(0.5, 0.3);
  World w(test_config(m, 1e-6));
  w.add_particle({0, 0, 0}, 0.002);
  w.add_particle({0.01, 0, 0}, 0.002, {}, {}, {}, m.density / 1000);
  CHECK(w.particles().mass(0) / w.particles().mass(1) == Approx(1000));
  CHECK(w.particles().inertia(0) / w.particles().inertia(1) == Approx(1000));
}

// Every other particle of a bed at a thousandth of the density of the rest.
// The step is the reference step of the light particles, the ones that set
// the stiffness-to-mass ratio.
TEST_CASE("stability: a bed with a 1:1000 density contrast at equal radii settles", "[stability]") {
  Material m = test_material(0.5, 0.3);
  m.density = 10000;  // the heavy ones; the light ones get 10 kg/m^3
  const double contrast = 1000, R = 0.002;
  Material light = m;
  light.density = m.density / contrast;
  WorldConfig c = test_config(m, reference_dt(R, light), kAllEffects & ~kDrag);
  c.gravity = {0, 0, -9.81};
  const Vec3 lo{0, 0, 0}, hi{0.025, 0.025, 0.05};
  c.domain = {{-0.01, -0.01, -0.01}, {0.035, 0.035, 0.07}};
  World placed(c, open_box(lo, hi));  // finds places that do not overlap
  add_random_particles(placed, 80, {{0, 0, 0.0}, {0.025, 0.025, 0.025}}, R, 1.25 * R, 0.0, 13);
  REQUIRE(placed.particles().size() == 80);
  World w(c, open_box(lo, hi));
  const Particles& q = placed.particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    w.add_particle(q.x[i], q.R[i], q.v[i], q.w[i], q.q[i], i % 2 == 0 ? light.density : 0.0);
  const Particles& p = w.particles();
  w.prepare();
  double m_light = kInf, m_heavy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rho = w.particles().mass(i) / (4.0 / 3.0 * M_PI * std::pow(w.particles().R[i], 3));
    m_light = std::min(m_light, rho);
    m_heavy = std::max(m_heavy, rho);
  }
  REQUIRE(m_heavy / m_light == Approx(contrast));

  Monitor mon(w, {lo, hi}, energy_scale(w, lo.z));
  mon.run(w, std::llround(0.12 / w.dt()));
  check_invariants(mon, kEnergyBound, "1:1000 mass contrast");
  CHECK(w.removed() == 0);
  const Energies e = w.energies();
  CHECK(e.kinetic + e.rotational < 0.1 * mon.scale());
}
