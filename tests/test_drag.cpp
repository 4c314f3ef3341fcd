// Stokes drag (docs/physics.md section 2): gamma_v = 9 eta / (2 rho R^2), gamma_w = 10/3 gamma_v.
#include <catch2/catch.hpp>

#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

TEST_CASE("drag: velocity and spin decay at the Stokes rates, for any density", "[drag]") {
  Material m = test_material();
  m.viscosity = 0.5;
  const double R = 0.002, dt = 1e-5;
  const std::int64_t n = 20000;
  World w(test_config(m, dt, kRotation | kDrag));
  w.add_particle({-0.5, 0, 0}, R, {1, 0, 0}, {0, 0, 10});
  w.add_particle({0.5, 0, 0}, R, {1, 0, 0}, {0, 0, 10}, {}, 10 * m.density);  // ten times denser
  w.steps(n);
  for (std::size_t i = 0; i < 2; ++i) {
    const Particles& p = w.particles();
    const double rho = p.mass(i) / (4.0 / 3.0 * M_PI * R * R * R);
    const double gamma = 9 * m.viscosity / (2 * rho * R * R);
    const double t = n * dt;
    // Semi-implicit Euler gives (1 - gamma dt)^n exactly; the ODE gives exp(-gamma t).
    CHECK(p.v[i].x == Approx(std::pow(1 - gamma * dt, double(n))).epsilon(1e-10));
    CHECK(p.v[i].x == Approx(std::exp(-gamma * t)).epsilon(gamma * dt * gamma * t));
    CHECK(p.w[i].z == Approx(10 * std::pow(1 - 10.0 / 3.0 * gamma * dt, double(n))).epsilon(1e-10));
  }
}

TEST_CASE("drag: terminal velocity 2 rho R^2 g / (9 eta)", "[drag]") {
  Material m = test_material();
  m.viscosity = 1.0;
  const double R = 0.001, g = 9.81;
  WorldConfig c = test_config(m, 1e-5, kDrag);
  c.gravity = {0, 0, -g};
  c.domain = {{-1, -1, -100}, {1, 1, 1}};
  World w(c);
  w.add_particle({0, 0, 0}, R);
  w.steps(20000);  // many relaxation times 1/gamma = 0.11 ms
  CHECK(w.particles().v[0].z == Approx(-2 * m.density * R * R * g / (9 * m.viscosity)).epsilon(1e-9));
}
