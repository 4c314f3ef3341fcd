// World::is_free (the spawner's test) answers from the element bins while
// the mesh is as it was binned: the same answer as testing every element.
#include <catch2/catch.hpp>

#include <random>

#include "solver/world.hpp"

using namespace tinydem;

TEST_CASE("is_free finds the mesh elements a sphere touches, from the bins or not", "[spawn]") {
  // A fan of thin triangles and a few segments: many elements, many cells.
  Mesh mesh;
  mesh.groups.push_back({});
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * M_PI * k / 64, b = 2 * M_PI * (k + 1) / 64;
    Element t;
    t.shape = Shape::Triangle;
    t.v = {Vec3{0, 0, 0.05}, Vec3{0.1 * std::cos(a), 0.1 * std::sin(a), 0}, Vec3{0.1 * std::cos(b), 0.1 * std::sin(b), 0}, {}};
    mesh.elements.push_back(t);
    Element s;
    s.shape = Shape::Segment;
    s.radius = 0.002;
    s.v = {Vec3{0.12 * std::cos(a), 0.12 * std::sin(a), 0.02}, Vec3{0.12 * std::cos(b), 0.12 * std::sin(b), 0.03}, {}, {}};
    mesh.elements.push_back(s);
  }
  WorldConfig c;
  c.material = {2500, 1e7, 0.3, 0.5};
  c.wall = c.material;
  c.dt = 1e-5;
  c.effects = kRotation | kSliding | kMesh;
  c.domain = {{-0.2, -0.2, -0.1}, {0.2, 0.2, 0.2}};
  c.radius_min = 0.001;
  c.radius_max = 0.003;
  World w(c, mesh);
  w.add_particle({0, 0, 0.15}, 0.003);
  w.prepare();
  REQUIRE(w.rebuilds() > 0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.15, 0.15), uz(-0.02, 0.08), ur(0.001, 0.003);
  int blocked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 x{u(rng), u(rng), uz(rng)};
    const double R = ur(rng);
    bool touches = false;
    for (const Element& e : w.mesh().elements)
      touches = touches || norm(x - closest_point(e, x)) < R + e.radius;
    touches = touches || norm(x - Vec3{0, 0, 0.15}) < R + 0.003;
    CAPTURE(trial, x.x, x.y, x.z, R);
    REQUIRE(w.is_free(x, R) == !touches);
    blocked += touches;
  }
  CHECK(blocked > 300);  // the sample does probe the mesh
}
