// Semi-implicit Euler and the quaternion update of docs/physics.md section 10.
#include <catch2/catch.hpp>

#include "solver/integrator.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {
using Rot = Effects<kRotation>;
double qdist(const Quat& a, const Quat& b) {
  // q and -q are the same rotation.
  const double plus = norm2(Quat{a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z});
  const double minus = norm2(Quat{a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z});
  return std::sqrt(std::min(plus, minus));
}
}  // namespace

TEST_CASE("constant angular velocity: orientation exact to 1e-12 after many steps", "[integrator]") {
  const Vec3 w0{1.0, 2.0, -0.5};
  const Quat q0 = normalized(Quat{0.3, -0.2, 0.9, 0.1});
  World world(test_config(test_material(), 1e-4, kRotation));
  world.add_particle({0, 0, 0}, 0.01, {}, w0, q0);
  const std::int64_t n = 20000;
  world.steps(n);
  const Quat expected = rotation(double(n) * 1e-4 * w0) * q0;
  const Quat& q = world.particles().q[0];
  CHECK(qdist(q, expected) < 1e-12);
  CHECK(std::abs(norm2(q) - 1) < 1e-15);
  CHECK(world.particles().w[0] == w0);
}

TEST_CASE("world-frame angular velocity: a quarter turn about z takes body x to world y", "[integrator]") {
  Quat q;
  Vec3 w{0, 0, M_PI / 2};
  for (int k = 0; k < 1000; ++k) advance_rotation<Rot>(q, w, {}, 0, 1e-3);
  const Vec3 x = rotate(q, {1, 0, 0});
  CHECK(x.x == Approx(0).margin(1e-12));
  CHECK(x.y == Approx(1).epsilon(1e-12));
}

TEST_CASE("rotations compose in the order they happen: A then B is B A", "[integrator]") {
  Quat q;
  Vec3 wa{M_PI / 2, 0, 0}, wb{0, M_PI / 2, 0};
  for (int k = 0; k < 1000; ++k) advance_rotation<Rot>(q, wa, {}, 0, 1e-3);
  for (int k = 0; k < 1000; ++k) advance_rotation<Rot>(q, wb, {}, 0, 1e-3);
  const Quat expected = rotation({0, M_PI / 2, 0}) * rotation({M_PI / 2, 0, 0});
  CHECK(qdist(q, expected) < 1e-12);
  // Body z: turned to -y by A (about x), then -y stays -y under B (about y).
  const Vec3 z = rotate(q, {0, 0, 1});
  CHECK(z.y == Approx(-1).epsilon(1e-12));
}

TEST_CASE("constant angular acceleration: the dt^2 alpha / 4 term keeps second order", "[integrator]") {
  // Rotation about a fixed axis with w = alpha t: angle = alpha t^2 / 2 exactly.
  const double alpha = 3.0, T = 1.0;
  auto angle_error = [&](int n) {
    Quat q;
    Vec3 w;
    const double dt = T / n;
    for (int k = 0; k < n; ++k) advance_rotation<Rot>(q, w, {0, 0, alpha}, 0, dt);
    const double angle = 2 * std::atan2(q.z, q.w);
    return std::abs(angle - 0.5 * alpha * T * T);
  };
  const double e1 = angle_error(1000), e2 = angle_error(2000);
  CHECK(e1 < 1e-10);  // exact for constant alpha: the increments telescope
  CHECK(e2 < 1e-10);
}

TEST_CASE("semi-implicit Euler: free fall uses the new velocity", "[integrator]") {
  using None = Effects<0>;
  Vec3 x, v;
  const double dt = 0.01, g = -10;
  advance_translation<None>(x, v, {0, 0, g}, 0, dt);
  CHECK(v.z == g * dt);
  CHECK(x.z == g * dt * dt);
  // Stokes drag: v' = v + dt (a - gamma v).
  using Drag = Effects<kDrag>;
  Vec3 x2, v2{1, 0, 0};
  advance_translation<Drag>(x2, v2, {}, 2.0, dt);
  CHECK(v2.x == Approx(1 - dt * 2.0));
}
