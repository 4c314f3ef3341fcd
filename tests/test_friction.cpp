// Sliding friction against rigid-body impact theory, and torque balance.
#include <catch2/catch.hpp>

#include "solver/contact.hpp"
#include "solver/timestep.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

TEST_CASE("oblique impact in gross sliding: rebound tangential velocity and spin", "[friction]") {
  // Rigid-body theory with Coulomb friction throughout the contact:
  // v_t' = v_t - mu (1+e) v_n,  omega' = 5/2 mu (1+e) v_n / R.
  const double R = 0.005, v_n = 1.0, v_t = 5.0, mu = 0.1, e = 1.0;
  // Stiff enough that the lever arm R - delta/2 is R to 0.2% (the rigid-body
  // formula has R; at E = 1e8 the overlap would cost 1.2% of the spin).
  Material m = test_material(e, mu);
  m.young = 1e10;
  REQUIRE(v_t > 3.5 * mu * (1 + e) * v_n);  // sliding during the whole contact
  const double t_c = hertz_contact_time(sphere_mass(m.density, R), R, m.young / (1 - m.poisson * m.poisson), v_n);
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  World w(test_config(m, t_c / 500, kRotation | kSliding | kMesh), mesh);
  w.add_particle({-0.5, 0, R + 1e-9}, R, {v_t, 0, -v_n});
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    w.step();
    const bool in_contact = w.particles().x[0].z < R;
    touched |= in_contact;
    if (touched && !in_contact) break;
  }
  REQUIRE(touched);
  const Particles& p = w.particles();
  const double vt_expected = v_t - mu * (1 + e) * v_n;
  const double w_expected = 2.5 * mu * (1 + e) * v_n / R;
  CHECK(p.v[0].x == Approx(vt_expected).epsilon(0.01));
  CHECK((v_t - p.v[0].x) / (mu * (1 + e) * v_n) == Approx(1).epsilon(0.01));  // the friction impulse itself
  CHECK(p.w[0].y == Approx(w_expected).epsilon(0.01));  // +y: backspin for motion along +x
  CHECK(p.v[0].z == Approx(v_n).epsilon(0.005));
  CHECK(std::abs(p.w[0].x) < 1e-9 * w_expected);
}

TEST_CASE("Coulomb limit: a block-like slide decelerates at mu g", "[friction]") {
  // A sphere launched along a floor without rotation effects cannot roll: it
  // slides, and Coulomb friction decelerates it at mu g until it stops.
  const double R = 0.005, mu = 0.4, g = 9.81, v0 = 0.5;
  const Material m = test_material(0.5, mu);
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  WorldConfig c = test_config(m, 1e-6, kSliding | kMesh);
  c.gravity = {0, 0, -g};
  World w(c, mesh);
  // Start resting at the static overlap so there is no bounce.
  const double E_eff = m.young / (1 - m.poisson * m.poisson);
  const double delta0 = std::pow(sphere_mass(m.density, R) * g / (4.0 / 3.0 * E_eff * std::sqrt(R)), 2.0 / 3.0);
  w.add_particle({0, 0, R - delta0}, R, {v0, 0, 0});
  const double t_check = 0.5 * v0 / (mu * g);
  w.steps(static_cast<std::int64_t>(t_check / c.dt));
  CHECK(w.particles().v[0].x == Approx(v0 - mu * g * w.time()).epsilon(0.005));
}

TEST_CASE("contact kernel: equal and opposite forces, torques balance angular momentum", "[friction]") {
  const Material m = test_material(0.5, 0.5);
  const ContactLaw law = make_contact_law(m, m);
  ContactGeometry g;
  REQUIRE(contact_geometry({0, 0, 0.0199}, 0.01, {0.0001, 0.0002, 0}, 0.01, {0, 0, 1}, g));
  g.R_eff = 0.005;
  g.R_roll = g.r_i * g.r_j / (g.r_i + g.r_j);
  g.m_eff = 0.5 * sphere_mass(m.density, 0.01);
  Vec3 u_s{1e-6, 0, 0}, u_r{0, 1e-6, 0};
  double u_t = 1e-7;
  ContactSprings s{&u_s, &u_r, &u_t};
  const Vec3 x_i{0, 0, 0.0199}, x_j{0.0001, 0.0002, 0};
  const ContactResult r =
      contact_force<Effects<kAllEffects>>(g, law, {0.1, -0.2, -0.3}, {3, 1, 2}, {-1, 4, 0}, 1e-6, s);
  // Total torque about the origin: x_i x F + x_j x (-F) + T_i + T_j = 0.
  const Vec3 total = cross(x_i, r.F) - cross(x_j, r.F) + r.T_i + r.T_j;
  CHECK(norm(total) < 1e-12 * (norm(r.F) * 0.02 + norm(r.T_i)));
}
