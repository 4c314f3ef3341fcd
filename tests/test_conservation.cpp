// Conserved quantities of docs/physics.md section 13.
#include <catch2/catch.hpp>

#include "solver/timestep.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

// A cloud of particles that collide with each other: no gravity, no walls.
World colliding_cloud(unsigned effects, double restitution, int n = 200) {
  World w(test_config(test_material(restitution, 0.5), 2e-6, effects));
  add_random_particles(w, n, {{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}}, 0.003, 0.006, 1.0);
  return w;
}

double momentum_scale(const World& w) {
  double s = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) s += w.particles().mass(i) * norm(w.particles().v[i]);
  return s;
}

// One sphere bouncing on a floor under gravity, e_n = 1, no friction:
// largest |E(t) - E(0)| / E(0) over several bounces.
double bounce_energy_error(double dt) {
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  WorldConfig c = test_config(test_material(1.0, 0.0), dt, kMesh);
  c.gravity = {0, 0, -9.81};
  World w(c, mesh);
  w.add_particle({0, 0, 0.02}, 0.005, {0, 0, -1.0});
  const double E0 = w.energies().total();
  double worst = 0;
  while (w.time() < 0.5) {
    w.step();
    worst = std::max(worst, std::abs(w.energies().total() - E0) / E0);
  }
  return worst;
}

}  // namespace

TEST_CASE("linear and angular momentum are conserved in particle-only contact", "[conservation]") {
  World w = colliding_cloud(kAllEffects & ~kDrag, 0.5);
  const Vec3 P0 = w.momentum(), L0 = w.angular_momentum();
  const double scale = momentum_scale(w);
  w.steps(4000);
  REQUIRE(w.energies().contacts + w.rebuilds() > 0);
  CHECK(norm(w.momentum() - P0) < 1e-12 * scale);
  // Torques balance pair by pair (docs/physics.md section 9), and semi-implicit Euler keeps
  // x x v + I w exactly up to round-off.
  CHECK(norm(w.angular_momentum() - L0) < 1e-12 * scale * 0.1);
}

TEST_CASE("some collisions happen in the momentum test cloud", "[conservation]") {
  World w = colliding_cloud(kAllEffects & ~kDrag, 0.5);
  const double K0 = w.energies().kinetic;
  w.steps(4000);
  CHECK(w.energies().kinetic < 0.9 * K0);  // restitution 0.5 took energy out: contacts did happen
}

TEST_CASE("elastic, frictionless: energy conserved, error shrinking with dt", "[conservation]") {
  const double R = 0.005;
  const Material m = test_material(1.0, 0.0);
  const double t_c = hertz_contact_time(sphere_mass(m.density, R), R, m.young / (1 - m.poisson * m.poisson), 1.0);
  const double e1 = bounce_energy_error(t_c / 50);
  const double e2 = bounce_energy_error(t_c / 100);
  const double e3 = bounce_energy_error(t_c / 200);
  INFO("largest relative energy error: " << e1 << ", " << e2 << ", " << e3);
  // Semi-implicit Euler is first order in the energy error of an impact:
  // halving dt halves the error.
  CHECK(e1 < 0.05);
  CHECK(e2 / e1 == Approx(0.5).margin(0.1));
  CHECK(e3 / e2 == Approx(0.5).margin(0.1));
}

TEST_CASE("dissipative cloud: total energy never grows", "[conservation]") {
  World w = colliding_cloud(kAllEffects & ~kDrag, 0.5);
  double previous = w.energies().total();
  const double scale = previous;
  for (int k = 0; k < 40; ++k) {
    w.steps(100);
    const double E = w.energies().total();
    CHECK(E <= previous + 1e-6 * scale);
    previous = E;
  }
}
