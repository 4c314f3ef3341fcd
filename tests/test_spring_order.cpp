// The springs of docs/physics.md section 6 are advanced before the trial force is taken
// (as LAMMPS and LIGGGHTS do), not after: a force from the spring as it was
// lags the motion by one step, and a lagging spring feeds energy into every
// sticking contact (negative damping of about omega dt per cycle). These
// tests pin the behaviour that order decides: see docs/physics.md section 15.1.
#include <catch2/catch.hpp>

#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {
// Soft beads (E = 1 MPa, rho = 1000) on a rigid floor under gravity, at the
// benchmark's step of 1.5e-4 s, rotation, sliding and rolling on.
World soft_world_on_floor(Material m) {
  m.young = 1e6;
  m.density = 1000;
  WorldConfig c = test_config(m, 1.5e-4, kRotation | kSliding | kRolling | kMesh);
  c.gravity = {0, 0, -9.81};
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  return World(c, mesh);
}
}  // namespace

TEST_CASE("a sticking contact with e_n = 1 keeps its energy: no growth from the spring update", "[springs]") {
  // A sphere resting on a floor, nudged sideways: it rocks on its sliding and
  // rolling springs without slipping (mu = 10). Nothing dissipates, so the
  // total energy, springs included, must stay at its start to the
  // integrator's error, for thousands of oscillations.
  Material m = test_material(1.0, 10.0);
  m.rolling_friction = 10.0;
  World w = soft_world_on_floor(m);
  m = w.config().material;
  const double R = 0.005;
  const double mg = sphere_mass(m.density, R) * 9.81;
  const double delta0 = std::pow(mg / (4.0 / 3.0 * m.young / (1 - m.poisson * m.poisson) * std::sqrt(R)), 2.0 / 3.0);
  w.add_particle({0, 0, R - delta0}, R, {1e-3, 0, 0});
  w.prepare();
  const double E0 = w.energies().total();
  const double K0 = 0.5 * sphere_mass(m.density, R) * 1e-6;  // the energy of the nudge
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    w.steps(200);
    worst = std::max(worst, std::abs(w.energies().total() - E0));
  }
  INFO("largest energy change " << worst << " J against the nudge's " << K0 << " J");
  CHECK(worst < 0.1 * K0);
}

TEST_CASE("a sphere balanced on another comes to rest instead of rocking itself off", "[springs]") {
  Material m = test_material(0.5, 0.3);
  m.rolling_friction = 0.3;
  World w = soft_world_on_floor(m);
  const double R = 0.005;
  w.add_particle({0, 0, R}, R);
  w.add_particle({0, 0, 3 * R - 1e-5}, R, {}, {5, 0, 0});  // a spin to damp out
  w.steps(20000);
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(norm(p.w[i]) < 1e-6);
    CHECK(norm(p.v[i]) < 1e-8);
  }
  CHECK(std::abs(p.x[1].x) < 1e-4);  // still on top
}
