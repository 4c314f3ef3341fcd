// Effective moduli and damping of docs/physics.md section 4, and the traps of docs/physics.md section 15.
#include <catch2/catch.hpp>

#include "solver/contact.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

TEST_CASE("effective moduli for two materials, one material, and a rigid wall", "[material]") {
  Material a = test_material(), b = test_material();
  a.young = 1e8;
  a.poisson = 0.3;
  b.young = 3e9;
  b.poisson = 0.2;
  const double Ga = a.young / 2.6, Gb = b.young / 2.4;
  CHECK(effective_young(a, b) == Approx(1 / ((1 - 0.09) / 1e8 + (1 - 0.04) / 3e9)).epsilon(1e-14));
  CHECK(effective_shear(a, b) == Approx(1 / ((2 - 0.3) / Ga + (2 - 0.2) / Gb)).epsilon(1e-14));
  CHECK(effective_young(a, a) == Approx(a.young / (2 * (1 - 0.09))).epsilon(1e-14));
  CHECK(effective_shear(a, a) == Approx(Ga / (2 * (2 - 0.3))).epsilon(1e-14));
  Material wall = a;
  wall.young = std::numeric_limits<double>::infinity();
  CHECK(effective_young(a, wall) == Approx(a.young / (1 - 0.09)).epsilon(1e-14));
  CHECK(effective_shear(a, wall) == Approx(Ga / (2 - 0.3)).epsilon(1e-14));
}

TEST_CASE("damping ratio: zero for e_n = 1, the closed form otherwise", "[material]") {
  CHECK(damping_ratio(1.0) == 0.0);
  for (double e : {1e-4, 0.1, 0.5, 0.9, 0.999}) {
    const double l = std::log(e);
    CHECK(damping_ratio(e) == Approx(-l / std::sqrt(l * l + M_PI * M_PI)).epsilon(1e-14));
  }
  CHECK(shear_damping_factor(0.3) == Approx(std::sqrt(0.7 / (10 * 1.7))).epsilon(1e-14));
}

TEST_CASE("coincident centres: a normal, finite forces, the pair pushed apart", "[material]") {
  World w(test_config(test_material(0.5, 0.5), 1e-6));
  w.add_particle({0, 0, 0}, 0.005, {}, {1, 2, 3});
  w.add_particle({0, 0, 0}, 0.004);
  w.steps(2000);
  const Particles& p = w.particles();
  for (std::size_t i = 0; i < 2; ++i) {
    REQUIRE(is_finite(p.x[i]));
    REQUIRE(is_finite(p.v[i]));
    REQUIRE(is_finite(p.w[i]));
  }
  CHECK(norm(p.x[0] - p.x[1]) > 0.001);
}

TEST_CASE("springs: zero and normal-parallel springs rotate without 0/0", "[material]") {
  const Vec3 n{0, 0, 1};
  CHECK(rotate_into_tangent_plane({}, n) == Vec3{});
  CHECK(rotate_into_tangent_plane({0, 0, 2}, n) == Vec3{});
  const Vec3 u = rotate_into_tangent_plane({3, 0, 4}, n);
  CHECK(u.x == Approx(5));
  CHECK(u.z == 0);
}

TEST_CASE("a fresh world reports its initial contacts and their elastic energy", "[material]") {
  const Material m = test_material();
  World w(test_config(m, 1e-6));
  const double R = 0.005, delta = 1e-4;
  w.add_particle({0, 0, 0}, R);
  w.add_particle({0, 0, 2 * R - delta}, R);
  w.prepare();
  const Energies e = w.energies();
  REQUIRE(e.contacts == 1);
  // 2/5 k_n delta^2 with k_n = 4/3 E* sqrt(R* delta): the Hertz potential.
  const double E_eff = m.young / (2 * (1 - m.poisson * m.poisson));
  const double expected = 0.4 * (4.0 / 3.0) * E_eff * std::sqrt(R / 2 * delta) * delta * delta;
  CHECK(e.elastic == Approx(expected).epsilon(1e-12));
  CHECK(e.max_overlap_ratio == Approx(delta / R).epsilon(1e-9));
}
