// Stability at the edges of the parameter ranges: restitution e_n = 1e-4
// (nearly critical damping) and exactly 1 (no damping: the ln(1) = 0 trap),
// friction coefficients 0 and 10, each in a bed of 40 particles bouncing and
// settling in a closed box under gravity at the reference step. Then the two
// smallest setups that showed the failures those beds ran into.
#include <catch2/catch.hpp>

#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;

namespace {

const Vec3 kLo{0, 0, 0}, kHi{0.03, 0.03, 0.06};
constexpr double kRmin = 0.002, kRmax = 0.003;

// mu: sliding, rolling and twisting coefficients alike.
Material bed_material(double restitution, double mu) {
  Material m = test_material(restitution, mu);
  m.rolling_friction = mu;
  m.twisting_friction = mu;
  return m;
}

struct Bed {
  Monitor mon;
  std::size_t count, removed;
  double beta;  // damping ratio of the particle-particle law
};

// 40 particles of radii 2-3 mm thrown at up to 0.5 m/s into a closed
// 3 x 3 x 6 cm box, run for 0.3 s at dt_factor times the reference step.
Bed run_bed(double restitution, double mu, double dt_factor) {
  const Material m = bed_material(restitution, mu);
  WorldConfig c = test_config(m, dt_factor * reference_dt(kRmin, m));
  c.gravity = {0, 0, -9.81};
  c.domain = {{-0.01, -0.01, -0.01}, {0.04, 0.04, 0.07}};
  World w(c, closed_box(kLo, kHi));
  add_random_particles(w, 40, {kLo, {0.03, 0.03, 0.05}}, kRmin, kRmax, 0.5, 11);
  w.prepare();
  Monitor mon(w, {kLo, kHi}, energy_scale(w, kLo.z));
  mon.run(w, std::llround(0.3 / w.dt()));
  return {mon, w.particles().size(), w.removed(), w.particle_law().beta};
}

}  // namespace

TEST_CASE("stability: e_n = 1, no friction: the energy error is the integrator's and halves with dt",
          "[stability]") {
  const Bed bed = run_bed(1.0, 0.0, 1.0);
  const Monitor& full = bed.mon;
  CHECK(bed.count == 40);
  CHECK(bed.beta == 0.0);  // ln(1) = 0: no damping, and no 0/0
  const Monitor half = run_bed(1.0, 0.0, 0.5).mon;
  INFO("max |E - E0| / scale: " << full.max_abs_error() << " at the reference step, " << half.max_abs_error()
                                << " at half of it");
  figure("e_n = 1, mu = 0: max |E-E0|/scale %.3e at dt_ref, %.3e at dt_ref/2", full.max_abs_error(),
         half.max_abs_error());
  check_invariants(full, kEnergyBound, "e_n = 1, mu = 0, dt_ref");
  check_invariants(half, kEnergyBound, "e_n = 1, mu = 0, dt_ref/2");
  // Conservative: the error goes both ways and is bounded the same way.
  CHECK(full.max_abs_error() < kEnergyBound);
  // First order: halving dt at least takes off a quarter of the error.
  CHECK(half.max_abs_error() < 0.75 * full.max_abs_error());
}

TEST_CASE("stability: e_n = 1e-4, no friction", "[stability]") {
  const Bed bed = run_bed(1e-4, 0.0, 1.0);
  check_invariants(bed.mon, kEnergyBound, "e_n = 1e-4, mu = 0");
  CHECK(bed.removed == 0);
}

TEST_CASE("stability: e_n = 1e-4, friction 10", "[stability]") {
  const Bed bed = run_bed(1e-4, 10.0, 1.0);
  check_invariants(bed.mon, kEnergyBound, "e_n = 1e-4, mu = 10");
  CHECK(bed.removed == 0);
}

// Guards the tangential spring update. With the springs advanced by the
// velocity from before the step *after* the trial force (u_s += dt v_s last,
// forward Euler for a sticking contact: amplitude x sqrt(1 + (omega_t dt)^2)
// per step) this bed ran away at the reference step: energy x2.9e5 of its
// scale within 0.3 s, overlaps of 150% of a radius, 39 of 40 particles
// through the closed box's walls. With the spring advanced before the force
// (solver/contact.hpp as of this suite) it stays within 1.3e-3 of the scale.
TEST_CASE("stability: e_n = 1, friction 10", "[stability]") {
  const Bed bed = run_bed(1.0, 10.0, 1.0);
  check_invariants(bed.mon, kEnergyBound, "e_n = 1, mu = 10");
  CHECK(bed.removed == 0);
}

// The smallest setup of the failure above: one sphere (R = 3 mm, E = 1e8 Pa)
// resting in its static overlap on a floor, e_n = 1, mu_s = 10, effects
// rotation + sliding + mesh, nudged sideways at 1 mm/s.
// Guards the same update in its smallest form: with the spring advanced
// after the force, its speed grew from 1 mm/s to 9 cm/s within 0.2 s and the
// total energy rose by half of m g R (4.3e-6 J; 1.4e-10 J of kinetic energy
// at the start). Now the rise is 1.7e-7 of the scale.
TEST_CASE("stability: a sphere sticking on a floor with e_n = 1 keeps its energy", "[stability]") {
  const Material m = bed_material(1.0, 10.0);
  const double R = 0.003;
  WorldConfig c = test_config(m, reference_dt(R, m), kRotation | kSliding | kMesh);
  c.gravity = {0, 0, -9.81};
  Mesh floor;
  floor.groups.push_back({});
  floor.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  World w(c, floor);
  // Static overlap under its weight: m g = 4/3 E* sqrt(R) delta^1.5.
  const double mass = sphere_mass(m.density, R), E_eff = w.wall_law().E_eff;
  const double delta = std::pow(mass * 9.81 / (4.0 / 3.0 * E_eff * std::sqrt(R)), 2.0 / 3.0);
  w.add_particle({0, 0, R - delta}, R, {1e-3, 0, 0});
  w.prepare();
  const double mgR = mgR_scale(w);
  Monitor mon(w, {{-1, -1, 0}, {1, 1, kInf}}, energy_scale(w, 0) + mgR);
  mon.run(w, std::llround(0.2 / w.dt()));
  check_invariants(mon, kEnergyBound, "sticking sphere, e_n = 1, mu = 10");
}

// A sphere that rolls (without slipping) onto a floor at 1 m/s, e_n = 0.5,
// mu_r = 0.1, all effects. Its total energy should only fall.
// It failed with a Coulomb reset without the empty-spring rule (docs/physics.md section 6.5): in the first step of the contact the total energy jumps by 29% of
// the kinetic energy (1.35e-4 J of 4.7e-4 J), the same at a tenth of the
// step; with e_n = 0.1 the jump is 215%; with rolling off it is zero. The
// jump is elastic energy of the rolling spring: at the Coulomb limit docs/physics.md section 6.4
// resets u_r = -(F_r + c_r v_r)/k_r, which stores (c_r |v_r| - mu_r |F_n|)^2 /
// (2 k_r); with k_r = k_n ~ sqrt(delta) -> 0 at first touch and c_r = c_n ~
// sqrt(k_n), that tends to 2.5 beta^2 m* |v_r|^2, energy that no force put in
// (docs/physics.md section 13 counts it as elastic energy). The same reset on the sliding spring
// stores (c_s |v_s|)^2 / (2 k_s), smaller by the factor (c_s/c_n)^2 k_n/k_s.
// The reset that keeps u = -(F + c v)/k only when the spring force points
// along F (else u = 0) stores no such energy: it passes.
TEST_CASE("stability: a sphere rolling onto a floor gains no energy when the contact starts", "[stability]") {
  Material m = test_material(0.5, 0.3);
  const double R = 0.004, v = 1.0;
  WorldConfig c = test_config(m, reference_dt(R, m));
  c.gravity = {0, 0, -9.81};
  Mesh floor;
  floor.groups.push_back({});
  floor.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  World w(c, floor);
  w.add_particle({0, 0, R}, R, {v, 0, 0}, {0, v / R, 0});
  w.prepare();
  const Energies e0 = w.energies();
  Monitor mon(w, {{-1, -1, 0}, {1, 1, kInf}}, e0.kinetic + e0.rotational);
  mon.run(w, 2000);
  check_invariants(mon, kEnergyBound, "rolling onto a floor");
}
