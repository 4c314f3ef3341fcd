// Seams that cannot be felt: a sphere rolling across a triangulated floor
// feels what it feels on one face (docs/physics.md section 14.1): the same
// vertical velocity, normal force and energy, to round-off, step by step,
// on regular and irregular triangulations, across seams at any angle and
// close by vertices; the same bits on the plain and batched paths, on 1
// and 2 threads, and after a restore.
#include <catch2/catch.hpp>
#include <omp.h>

#include <random>

#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

const double kR = 0.005, kG = 9.81, kCell = 0.02;

// Right triangles of legs `cell` on z = 0 over [-L, L]^2, each square split
// along one diagonal; jitter moves the interior vertices in the plane.
Mesh right_triangle_floor(double cell, int n, double jitter = 0, unsigned seed = 1) {
  Mesh mesh;
  mesh.groups.push_back({});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> v((2 * n + 1) * (2 * n + 1));
  auto at = [&](int i, int j) -> Vec3& { return v[(j + n) * (2 * n + 1) + (i + n)]; };
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const bool inner = std::abs(i) < n && std::abs(j) < n;
      at(i, j) = {i * cell + (inner ? jitter * cell * u(rng) : 0), j * cell + (inner ? jitter * cell * u(rng) : 0), 0};
    }
  for (int j = -n; j < n; ++j)
    for (int i = -n; i < n; ++i) {
      Element t1, t2;
      t1.shape = t2.shape = Shape::Triangle;
      t1.v = {at(i, j), at(i + 1, j), at(i + 1, j + 1), {}};
      t2.v = {at(i, j), at(i + 1, j + 1), at(i, j + 1), {}};
      mesh.elements.push_back(t1);
      mesh.elements.push_back(t2);
    }
  return mesh;
}

Mesh one_face(double L) {
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-L, -L, 0}, {L, -L, 0}, {-L, L, 0}));
  return mesh;
}

World rolling_world(const Mesh& mesh, bool batched) {
  WorldConfig c = test_config(test_material(0.5, 0.4), 2e-6, kRotation | kSliding | kRolling | kTwisting | kMesh);
  c.gravity = {0, 0, -kG};
  c.batched = batched;
  return World(c, mesh);
}

// Launched sliding along dir with half the rolling spin, from a drop of
// R / 1000: it bounces, slides, then rolls, over several seams.
void launch(World& w, const Vec3& start, double degrees, double speed = 0.3) {
  const double a = degrees * M_PI / 180;
  const Vec3 dir{std::cos(a), std::sin(a), 0};
  w.add_particle(start + Vec3{0, 0, 0.999 * kR}, kR, speed * dir, (0.5 * speed / kR) * cross(Vec3{0, 0, 1}, dir));
}

struct Largest {
  double v_z = 0, normal_force = 0, energy = 0;
  int elements = 0;  // elements that carried the touch (changes of element)
};

// Both floors, step by step: the largest differences of v_z, of the summed
// normal force (World::contacts) and of the total energy (World::energies).
Largest compare(const Mesh& floor, const Vec3& start, double degrees, int steps, bool batched = false) {
  World tri = rolling_world(floor, batched), flat = rolling_world(one_face(0.2), batched);
  launch(tri, start, degrees);
  launch(flat, start, degrees);
  Largest d;
  std::int64_t carrier = -2;
  for (int k = 0; k < steps; ++k) {
    tri.step();
    flat.step();
    double fn_tri = 0, fn_flat = 0;
    for (const ContactReport& c : tri.contacts()) {
      fn_tri += c.normal_force;
      if (c.element != carrier) carrier = c.element, ++d.elements;
    }
    for (const ContactReport& c : flat.contacts()) fn_flat += c.normal_force;
    d.v_z = std::max(d.v_z, std::abs(tri.particles().v[0].z - flat.particles().v[0].z));
    d.normal_force = std::max(d.normal_force, std::abs(fn_tri - fn_flat));
    d.energy = std::max(d.energy, std::abs(tri.energies().total() - flat.energies().total()));
  }
  return d;
}

// What the checks measure against: the launch speed, the weight, the
// launch kinetic energy.
const double kSpeed = 0.3;
double weight() { return sphere_mass(test_material().density, kR) * kG; }
double launch_energy() { return 0.5 * sphere_mass(test_material().density, kR) * kSpeed * kSpeed; }

// Round-off-sized: the two floors differ only in the closest point, whose
// in-plane coordinates carry errors of ~1e-16 of a cell and which tilt the
// normal by ~1e-16; over 60,000 steps those stay below 1e-12 of the speed
// and the launch energy (measured: ~5e-14 and ~3e-14), and below 1e-9 of
// the weight for the normal force (~2e-11: its largest value is during the
// first bounce). A spring lost or restarted at a seam shows as 1e-7 of the
// energy, a second touch for one step as a whole weight.
void check_round_off(const Largest& d) {
  CHECK(d.elements > 2);  // it crossed seams
  CHECK(d.v_z < 1e-12 * kSpeed);
  CHECK(d.normal_force < 1e-9 * weight());
  CHECK(d.energy < 1e-12 * launch_energy());
}

}  // namespace

TEST_CASE("rolling across a regular triangulation at several angles feels one face", "[seams]") {
  const Mesh floor = right_triangle_floor(kCell, 4);
  for (double degrees : {0.0, 17.0, 45.0, 71.0, 135.0}) {
    const double a = degrees * M_PI / 180;
    const Vec3 start = -0.05 * Vec3{std::cos(a), std::sin(a), 0} + Vec3{0.0013, -0.0021, 0};
    const Largest d = compare(floor, start, degrees, 60000);
    INFO(degrees << " degrees: v_z " << d.v_z << " m/s, normal force " << d.normal_force << " N, energy " << d.energy
                 << " J, " << d.elements << " elements");
    check_round_off(d);
  }
}

TEST_CASE("rolling along a line of vertices, a small fraction of a radius off, feels one face", "[seams]") {
  // y = 0 holds vertices every cell, shared by six triangles each (two
  // along the diagonal); paths at 0.04 R and 0.002 R from them.
  const Mesh floor = right_triangle_floor(kCell, 4);
  for (double off : {0.04 * kR, 0.002 * kR}) {
    const Largest d = compare(floor, {-0.05, off, 0}, 0.0, 60000);
    INFO("off by " << off << " m: v_z " << d.v_z << ", normal force " << d.normal_force << ", energy " << d.energy);
    check_round_off(d);
  }
  // through a vertex along the diagonal of its squares
  const Largest d = compare(floor, {-0.05, -0.05 + 0.0001 * kR, 0}, 45.0, 60000);
  INFO("diagonal: v_z " << d.v_z << ", normal force " << d.normal_force << ", energy " << d.energy);
  check_round_off(d);
}

TEST_CASE("rolling across an irregular coplanar triangulation feels one face", "[seams]") {
  for (unsigned seed : {1u, 2u}) {
    const Mesh floor = right_triangle_floor(kCell, 4, 0.2, seed);
    for (double degrees : {17.0, 71.0}) {
      const double a = degrees * M_PI / 180;
      const Largest d = compare(floor, -0.05 * Vec3{std::cos(a), std::sin(a), 0}, degrees, 60000);
      INFO("seed " << seed << ", " << degrees << " degrees: v_z " << d.v_z << ", normal force " << d.normal_force
                   << ", energy " << d.energy);
      check_round_off(d);
    }
  }
}

TEST_CASE("the batched path feels the same seams, and the ghosts carry the springs", "[seams][batched]") {
  const Mesh floor = right_triangle_floor(kCell, 4, 0.2, 3);
  check_round_off(compare(floor, {-0.05, 0.0002, 0}, 17.0, 60000, true));
  // A ghost beside the touch holds a copy of its springs (for_each_mesh_touch):
  // the element that takes the touch over already has them.
  World w = rolling_world(floor, false);
  launch(w, {-0.05, 0.0002, 0}, 17.0);
  int copies = 0;
  for (int k = 0; k < 25000; ++k) {
    w.step();
    const WorldState state = w.state();
    const PairList& mp = state.mesh_pairs;
    int held = 0;
    for (std::uint32_t e = mp.start[0]; e < mp.start[1]; ++e) held += norm2(mp.u_s[e]) > 0;
    copies = std::max(copies, held);
  }
  CHECK(copies > 1);
}

TEST_CASE("seams: plain and batched on 1 and 2 threads, and a restore, give the same bits", "[seams][determinism]") {
  // 3000 spheres, in blocks over threads, rolling over an irregular floor.
  const Mesh floor = right_triangle_floor(kCell, 4, 0.2, 4);
  auto make = [&](bool batched) {
    World w = rolling_world(floor, batched);
    for (int n = 0; n < 3000; ++n) {
      const double x = -0.07 + 0.0102 * (n % 14), y = -0.07 + 0.0102 * ((n / 14) % 14), z = 0.0102 * (n / 196);
      const double deg = 13.0 * n;
      const double a = deg * M_PI / 180;
      w.add_particle({x, y, z + 0.999 * kR}, kR, 0.3 * Vec3{std::cos(a), std::sin(a), 0},
                     (0.15 / kR) * cross(Vec3{0, 0, 1}, Vec3{std::cos(a), std::sin(a), 0}));
    }
    return w;
  };
  World plain = make(false);
  plain.steps(300);
  const WorldState half = plain.state();
  plain.steps(300);
  const int saved = omp_get_max_threads();
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    World fast = make(true);
    fast.steps(600);
    World resumed = make(true);
    resumed.restore(half);
    resumed.steps(300);
    bool same = true, same_resumed = true;
    for (std::size_t i = 0; i < plain.particles().size(); ++i) {
      same &= plain.particles().x[i] == fast.particles().x[i] && plain.particles().w[i] == fast.particles().w[i];
      same_resumed &= plain.particles().x[i] == resumed.particles().x[i] && plain.particles().w[i] == resumed.particles().w[i];
    }
    INFO(threads << " threads");
    CHECK(same);
    CHECK(same_resumed);
    CHECK(plain.energies().elastic == fast.energies().elastic);
    CHECK(plain.energies().elastic == resumed.energies().elastic);
  }
  omp_set_num_threads(saved);
}
