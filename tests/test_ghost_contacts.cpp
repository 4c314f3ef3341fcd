// Ghost collisions: a sphere on a floor of many triangles must feel what it
// feels on one rectangle (docs/physics.md section 12: a particle may touch several
// elements at once). Genuine edge and corner contacts must stay.
#include <catch2/catch.hpp>

#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

const double kR = 0.005, kG = 9.81;

Material floor_material() { return test_material(0.5, 0.4); }

double rigid_E_eff(const Material& m) { return m.young / (1 - m.poisson * m.poisson); }

// Overlap at which the Hertz force on a rigid wall equals F.
double hertz_overlap(double F, const Material& m) {
  return std::pow(F / (4.0 / 3.0 * rigid_E_eff(m) * std::sqrt(kR)), 2.0 / 3.0);
}

// Equilateral triangles of edge a on z = 0; every inner vertex is shared by
// six triangles, and (0, 0) is such a vertex.
Mesh triangle_floor(double a, int n) {
  Mesh mesh;
  mesh.groups.push_back({});
  const double h = a * std::sqrt(3.0) / 2;
  auto vertex = [&](int i, int j) { return Vec3{(i + 0.5 * (j & 1)) * a, j * h, 0}; };
  for (int j = -n; j < n; ++j)
    for (int i = -n; i < n; ++i) {
      const bool odd = j & 1;
      Element t1, t2;
      t1.shape = t2.shape = Shape::Triangle;
      if (!odd) {
        t1.v = {vertex(i, j), vertex(i + 1, j), vertex(i, j + 1), {}};
        t2.v = {vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1), {}};
      } else {
        t1.v = {vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1), {}};
        t2.v = {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), {}};
      }
      mesh.elements.push_back(t1);
      mesh.elements.push_back(t2);
    }
  return mesh;
}

Mesh rectangle_floor() {
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  return mesh;
}

World resting_sphere(const Mesh& mesh, const Vec3& where, const Vec3& v) {
  const Material m = floor_material();
  WorldConfig c = test_config(m, 2e-6, kRotation | kSliding | kRolling | kMesh);
  c.gravity = {0, 0, -kG};
  World w(c, mesh);
  const double mg = sphere_mass(m.density, kR) * kG;
  w.add_particle(where + Vec3{0, 0, kR - hertz_overlap(mg, m)}, kR, v);
  return w;
}

}  // namespace

TEST_CASE("the triangle floor has a vertex shared by six triangles", "[ghost]") {
  const Mesh floor = triangle_floor(0.01, 6);
  int sharing = 0;
  for (const Element& e : floor.elements)
    for (int k = 0; k < 3; ++k) sharing += norm(e.v[k]) < 1e-15;
  CHECK(sharing == 6);
}

TEST_CASE("resting on a six-fold vertex of a triangle floor: normal force m g", "[ghost]") {
  World w = resting_sphere(triangle_floor(0.01, 6), {0, 0, 0}, {});
  const double mg = sphere_mass(floor_material().density, kR) * kG;
  for (int k = 0; k < 2000; ++k) {
    w.step();
    REQUIRE(w.forces().f[0].z == Approx(mg).epsilon(0.01));
  }
  CHECK(w.energies().contacts == 1);
}

TEST_CASE("rolling across seams and vertices: the same force and velocity as on one rectangle", "[ghost]") {
  // The path y = 0 runs along triangle edges through six-fold vertices; the
  // path y = a/5 crosses seams at an angle.
  const double a = 0.01, mg = sphere_mass(floor_material().density, kR) * kG;
  for (double y : {0.0, a / 5}) {
    const Vec3 start{-0.03, y, 0}, v0{0.3, 0.02, 0};
    World tri = resting_sphere(triangle_floor(a, 8), start, v0);
    World flat = resting_sphere(rectangle_floor(), start, v0);
    double worst_force = 0, worst_velocity = 0;
    for (int k = 0; k < 100000; ++k) {  // 0.2 s: slides, then rolls, across several triangles
      tri.step();
      flat.step();
      // The normal force at every step: the sum of the sphere's contacts
      // (World::contacts, the force the next step applies, as forces()
      // gives it without copying the world). A ghost contact at a seam or
      // vertex would show as a second contact pushing up.
      double fz = 0;
      for (const ContactReport& c : tri.contacts()) fz += c.force.z;
      worst_force = std::max(worst_force, std::abs(fz - mg) / mg);
      worst_velocity = std::max(worst_velocity, norm(tri.particles().v[0] - flat.particles().v[0]) / norm(v0));
    }
    INFO("path y = " << y << ": largest normal force error " << worst_force << ", velocity difference "
                     << worst_velocity);
    CHECK(tri.particles().x[0].x > 0.0);  // it did cross the floor
    CHECK(worst_force < 0.01);
    CHECK(worst_velocity < 0.01);
  }
}

TEST_CASE("a genuine ridge: one edge contact carries the sphere", "[ghost]") {
  // Two roof faces at 30 degrees meeting along the x axis at z = 0.
  Mesh roof;
  roof.groups.push_back({});
  const double s = std::sin(M_PI / 6), c = std::cos(M_PI / 6), L = 0.05;
  roof.elements.push_back(rectangle({-L, 0, 0}, {L, 0, 0}, {-L, -L * c, -L * s}));
  roof.elements.push_back(rectangle({-L, 0, 0}, {-L, L * c, -L * s}, {L, 0, 0}));
  World w = resting_sphere(roof, {0, 0, 0}, {});
  const double mg = sphere_mass(floor_material().density, kR) * kG;
  for (int k = 0; k < 500; ++k) {
    w.step();
    REQUIRE(w.forces().f[0].z == Approx(mg).epsilon(0.01));
  }
  CHECK(w.energies().contacts == 1);
}

TEST_CASE("a genuine corner: a sphere in a V groove touches both faces", "[ghost]") {
  // Faces at 45 degrees: each carries m g / (2 cos 45) along its normal.
  Mesh groove;
  groove.groups.push_back({});
  const double L = 0.05, r = std::sqrt(0.5);
  groove.elements.push_back(rectangle({-L, 0, 0}, {-L, -L * r, L * r}, {L, 0, 0}));
  groove.elements.push_back(rectangle({-L, 0, 0}, {L, 0, 0}, {-L, L * r, L * r}));
  const Material m = floor_material();
  const double mg = sphere_mass(m.density, kR) * kG;
  const double delta = hertz_overlap(mg / (2 * r), m);
  WorldConfig cfg = test_config(m, 2e-6, kRotation | kSliding | kRolling | kMesh);
  cfg.gravity = {0, 0, -kG};
  World w(cfg, groove);
  w.add_particle({0, 0, (kR - delta) / r}, kR);
  for (int k = 0; k < 500; ++k) {
    w.step();
    const Vec3 F = w.forces().f[0];
    REQUIRE(F.z == Approx(mg).epsilon(0.01));
    REQUIRE(std::abs(F.y) < 1e-6 * mg);
  }
  CHECK(w.energies().contacts == 2);
}

// A one-sided face (MeshGroup::sides) pushes a centre that got behind it
// back to its own side; a two-sided one pushes it on through.
TEST_CASE("a one-sided floor pushes a centre that is behind it back up", "[ghost]") {
  for (const int sides : {0, 1}) {
    CAPTURE(sides);
    Mesh m;
    m.groups.push_back({});
    m.groups[0].sides = std::int8_t(sides);
    Element floor;
    floor.shape = Shape::Rectangle;
    floor.v = {Vec3{-1, -1, 0}, Vec3{1, -1, 0}, Vec3{1, 1, 0}, Vec3{-1, 1, 0}};  // normal +z
    m.elements.push_back(floor);
    WorldConfig c;
    c.material = {1000, 1e6, 0.3, 0.5};
    c.wall = c.material;
    c.wall.young = std::numeric_limits<double>::infinity();
    c.dt = 1e-6;
    c.gravity = {};
    c.effects = kMesh;
    c.domain = {{-2, -2, -2}, {2, 2, 2}};
    World w(c, m);
    const double R = 0.01;
    w.add_particle({0.1, 0.2, -0.3 * R}, R);  // centre 0.3 R below the floor
    w.step();
    const double vz = w.particles().v[0].z;
    if (sides == 1) {
      CHECK(vz > 0);
      // The overlap is measured from the plane: delta = R + 0.3 R, the
      // rigid-wall Hertz force 4/3 E* sqrt(R) delta^1.5 over one step.
      const double E_star = c.material.young / (1 - 0.3 * 0.3), delta = 1.3 * R;
      const double F = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(delta, 1.5);
      CHECK(vz == Approx(F * w.particles().inv_m[0] * c.dt).epsilon(0.05));  // damping adds a little
    } else {
      CHECK(vz < 0);
    }
  }
}
