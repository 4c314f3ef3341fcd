// World::contacts(): the contacts with the force the next step applies, for
// the force network and the contact output. Checked against the Hertz closed
// form, and against the force pass itself (World::forces) summed per particle.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "solver/world.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

TEST_CASE("contact report: two spheres at rest give the Hertz force", "[contacts]") {
  const Material m = test_material(0.5, 0.3);
  World w(test_config(m, 1e-7, kRotation | kSliding));
  const double R = 0.005, delta = 1e-5;
  w.add_particle({0, 0, 0}, R);
  w.add_particle({0, 0, 2 * R - delta}, R);
  w.prepare();
  const std::vector<ContactReport> c = w.contacts();
  REQUIRE(c.size() == 1);
  // docs/physics.md section 4: one material, E* = E / (2 (1 - nu^2)); R* = R / 2.
  const double E_eff = m.young / (2 * (1 - m.poisson * m.poisson)), R_eff = R / 2;
  const double hertz = 4.0 / 3.0 * E_eff * std::sqrt(R_eff) * std::pow(delta, 1.5);
  CHECK(c[0].id_i == 0);
  CHECK(c[0].id_j == 1);
  CHECK(c[0].element == -1);
  CHECK(c[0].overlap == Approx(delta).epsilon(1e-9));
  CHECK(c[0].normal_force == Approx(hertz).epsilon(1e-9));
  CHECK(c[0].tangential_force == Approx(0).margin(1e-12 * hertz));
  CHECK(c[0].normal.z == Approx(-1));                          // from particle 1 towards particle 0
  CHECK(c[0].point.z == Approx(R - delta / 2).epsilon(1e-12));  // halfway into the overlap
}

TEST_CASE("contact report: a sphere on a floor reports the element", "[contacts]") {
  const Material m = test_material(0.5, 0.3);
  Mesh mesh = open_box({-0.05, -0.05, 0}, {0.05, 0.05, 0.05});
  World w(test_config(m, 1e-7, kRotation | kSliding | kMesh), mesh);
  const double R = 0.005, delta = 2e-6;
  w.add_particle({0, 0, R - delta}, R);
  w.prepare();
  const std::vector<ContactReport> c = w.contacts();
  REQUIRE(c.size() == 1);
  CHECK(c[0].id_j == -1);
  CHECK(c[0].element == 0);  // the floor
  // A rigid wall: E* = E / (1 - nu^2), R* = R.
  const double E_eff = m.young / (1 - m.poisson * m.poisson);
  CHECK(c[0].normal_force == Approx(4.0 / 3.0 * E_eff * std::sqrt(R) * std::pow(delta, 1.5)).epsilon(1e-9));
}

TEST_CASE("contact report: the forces sum to the force pass, particle by particle", "[contacts]") {
  const Material m = test_material(0.5, 0.3);
  WorldConfig cfg = test_config(m, 4e-6, kAllEffects & ~kDrag);
  cfg.gravity = {0, 0, -9.81};
  World w(cfg, open_box({-0.02, -0.02, 0}, {0.02, 0.02, 0.08}));
  add_random_particles(w, 150, {{-0.018, -0.018, 0.002}, {0.018, 0.018, 0.07}}, 0.0015, 0.003, 0.1);
  w.steps(75000);  // 0.3 s: a settled bed with sticking and sliding contacts, springs loaded
  const std::vector<ContactReport> c = w.contacts();
  REQUIRE(c.size() > 150);
  std::map<std::uint32_t, Vec3> sum;
  for (const ContactReport& r : c) {
    sum[r.id_i] += r.force;
    if (r.id_j >= 0) sum[static_cast<std::uint32_t>(r.id_j)] -= r.force;
  }
  const World::Forces f = w.forces();
  const Particles& p = w.particles();
  double scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) scale = std::max(scale, norm(f.f[i]));
  for (std::size_t i = 0; i < p.size(); ++i) {
    INFO("particle id " << p.id[i]);
    CHECK(norm(sum[p.id[i]] - f.f[i]) <= 1e-9 * scale);
  }
  // And the report changed nothing: the same contacts again.
  const std::vector<ContactReport> again = w.contacts();
  REQUIRE(again.size() == c.size());
  for (std::size_t k = 0; k < c.size(); ++k) CHECK(again[k].force == c[k].force);
}
