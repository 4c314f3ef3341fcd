// Periodic boundaries (docs/physics.md section 12): a contact across a
// periodic face is the contact inside, momentum is conserved in a periodic
// gas, a particle crossing the faces keeps its state, the lists find every
// pair through the faces (two cells along an axis too), and periodic runs
// keep the solver's rules: the same bits on 1 and 2 threads and on the plain
// and fast paths, and an exact resume.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "same_bits.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

using tinydem::test::same_bits;

bool same_state(const World& a, const World& b) {
  const Particles &p = a.particles(), &q = b.particles();
  return same_bits(p.x, q.x) && same_bits(p.v, q.v) && same_bits(p.w, q.w) && same_bits(p.q, q.q) &&
         same_bits(p.id, q.id);
}

double rel(const Vec3& a, const Vec3& b) { return norm(a - b) / std::max(norm(b), 1e-300); }

// Particles under gravity on a floor that spans the periodic faces (x and y
// periodic, the floor extends beyond them by more than a diameter and the
// skin), with many blocks and two threads however few particles.
World periodic_bed(bool batched) {
  WorldConfig c = test_config(test_material(0.5, 0.4), 5e-6, kAllEffects);
  c.material.viscosity = 1e-3;
  c.gravity = {2.0, 1.0, -9.81};  // tilted: a flow through the faces
  c.block_size = 32;
  c.parallel_min = 0;
  c.sort_interval = 200;
  c.batched = batched;
  c.domain = {{-0.03, -0.02, -0.01}, {0.03, 0.02, 0.1}};
  c.periodic = kPeriodicX | kPeriodicY;
  Mesh floor;
  floor.groups.push_back({});
  floor.elements.push_back(rectangle({-0.05, -0.04, 0}, {0.05, -0.04, 0}, {-0.05, 0.04, 0}));
  World w(c, floor);
  add_random_particles(w, 300, {{-0.03, -0.02, 0.0}, {0.03, 0.02, 0.015}}, 0.0015, 0.003, 0.5);
  return w;
}

World run_bed(int threads, bool batched, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  World w = periodic_bed(batched);
  w.steps(steps);
  omp_set_num_threads(before);
  return w;
}

// A gas in a box periodic along all three axes: no walls, no gravity.
World periodic_gas(unsigned effects) {
  WorldConfig c = test_config(test_material(0.7, 0.4), 5e-6, effects);
  c.block_size = 64;
  c.sort_interval = 150;
  c.domain = {{-0.02, -0.02, -0.02}, {0.02, 0.02, 0.02}};
  c.periodic = kPeriodicX | kPeriodicY | kPeriodicZ;
  World w(c);
  add_random_particles(w, 300, c.domain, 0.001, 0.0025, 3.0, 11);
  return w;
}

// The number of pairs closer than R_i + R_j + skin at their nearest image,
// every pair tried.
std::size_t brute_force_pairs(const World& w) {
  const Particles& p = w.particles();
  const Box& d = w.config().domain;
  const Vec3 L = d.hi - d.lo;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      Vec3 s = p.x[i] - p.x[j];
      for (int k = 0; k < 3; ++k)
        if (periodic_along(w.config().periodic, k)) s[k] -= L[k] * std::round(s[k] / L[k]);
      const double reach = p.R[i] + p.R[j] + w.skin();
      count += norm2(s) < reach * reach;
    }
  return count;
}

}  // namespace

TEST_CASE("a pair across a periodic face gets the force and the springs of the same pair inside", "[periodic]") {
  // Two spheres meet obliquely, spinning, while both move fast along x: in
  // world a they meet across the face x = hi, and one of them is brought
  // back through the other face while they touch; in world b the same pair
  // meets half a period inside.
  const double R = 0.001, L = 0.02;
  auto make = [&](double x0) {
    WorldConfig c = test_config(test_material(0.5, 0.4), 2e-7, kRotation | kSliding | kRolling | kTwisting);
    c.domain = {{-L / 2, -L / 2, -L / 2}, {L / 2, L / 2, L / 2}};
    c.periodic = kPeriodicX;
    c.sort_interval = 5;  // frequent rebuilds: the wrap happens while they touch
    World w(c);
    const double dx = std::sqrt((2 * R + 2e-6) * (2 * R + 2e-6) - 0.16 * R * R);  // 2 um apart
    w.add_particle({x0 - 0.5 * dx, 0, 0.2 * R}, R, {20.05, 0.01, 0}, {0, 5, 2});
    w.add_particle({x0 + 0.5 * dx, 0, -0.2 * R}, R, {19.95, -0.01, 0}, {3, 0, -2});
    return w;
  };
  // b is a shifted by -L/2 along x: a's pair straddles the face x = L/2.
  World a = make(L / 2 - 1e-4), b = make(-1e-4);
  auto index_of = [](const World& w, std::uint32_t id) { return w.particles().id[0] == id ? 0 : 1; };
  bool wrapped_while_touching = false, touched = false;
  int springs_loaded = 0;  // steps with a sliding spring in use
  for (int step = 0; step < 500; ++step) {
    const double x_before = a.particles().x[index_of(a, 0)].x;
    a.step();
    b.step();
    const auto ca = a.contacts(), cb = b.contacts();
    REQUIRE(ca.size() == cb.size());
    if (ca.empty()) continue;
    touched = true;
    if (a.particles().x[index_of(a, 0)].x < x_before - L / 2) wrapped_while_touching = true;
    CHECK(rel(ca[0].force, cb[0].force) < 1e-6);
    CHECK(std::fabs(ca[0].overlap - cb[0].overlap) < 1e-6 * cb[0].overlap);
    const WorldState sa = a.state(), sb = b.state();
    REQUIRE(sa.pairs.size() == sb.pairs.size());
    REQUIRE(sa.pairs.size() == 1);
    // The sliding spring turns sign with the order of the pair's indices.
    const double sign = index_of(a, 0) == index_of(b, 0) ? 1.0 : -1.0;
    CHECK(rel(sa.pairs.u_s[0], sign * sb.pairs.u_s[0]) < 1e-6);
    springs_loaded += norm(sb.pairs.u_s[0]) > 0;
    CHECK(rel(sa.pairs.u_r[0], sb.pairs.u_r[0]) < 1e-6);
    CHECK(std::fabs(sa.pairs.u_t[0] - sb.pairs.u_t[0]) < 1e-6 * std::fabs(sb.pairs.u_t[0]) + 1e-20);
  }
  REQUIRE(touched);
  CHECK(wrapped_while_touching);
  CHECK(springs_loaded > 100);
  for (std::uint32_t id = 0; id < 2; ++id) {
    CHECK(rel(a.particles().v[index_of(a, id)], b.particles().v[index_of(b, id)]) < 1e-9);
    CHECK(rel(a.particles().w[index_of(a, id)], b.particles().w[index_of(b, id)]) < 1e-7);
  }
  const Vec3 sep_a = a.particles().x[index_of(a, 1)] - a.particles().x[index_of(a, 0)];
  const Vec3 sep_b = b.particles().x[index_of(b, 1)] - b.particles().x[index_of(b, 0)];
  Vec3 s = sep_a;
  s.x -= L * std::round(s.x / L);
  CHECK(norm(s - sep_b) < 1e-9);
}

TEST_CASE("momentum is conserved in a periodic gas", "[periodic]") {
  World w = periodic_gas(kRotation | kSliding | kRolling);
  const Vec3 P0 = w.momentum();
  double scale = 0;
  for (std::size_t i = 0; i < w.particles().size(); ++i) scale += w.particles().mass(i) * norm(w.particles().v[i]);
  std::size_t contacts = 0;
  for (int k = 0; k < 10; ++k) {
    w.steps(300);
    contacts += w.energies().contacts;
  }
  CHECK(contacts > 20);
  CHECK(w.particles().size() == 300);
  CHECK(w.removed() == 0);
  CHECK(norm(w.momentum() - P0) < 1e-12 * scale);
}

TEST_CASE("a particle that crosses every periodic face keeps its id, velocity and spin", "[periodic]") {
  WorldConfig c = test_config(test_material(), 1e-5, kRotation | kSliding);
  c.domain = {{-0.01, -0.02, -0.015}, {0.01, 0.02, 0.015}};
  c.periodic = kPeriodicX | kPeriodicY | kPeriodicZ;
  World w(c);
  const Vec3 v{3.1, -2.3, 1.7}, om{10, -20, 30}, x0{0.004, -0.01, 0.012};
  const std::uint32_t id = w.add_particle(x0, 0.001, v, om);
  w.add_particle({-0.008, 0.015, -0.01}, 0.001);  // at rest, out of the first one's way
  const int steps = 2000;  // 2 cm: crosses each face at least once, both ways among the axes
  w.steps(steps);
  const Particles& p = w.particles();
  REQUIRE(p.size() == 2);
  CHECK(w.removed() == 0);
  std::size_t k = p.id[0] == id ? 0 : 1;
  CHECK(p.id[k] == id);
  CHECK(p.v[k] == v);
  CHECK(p.w[k] == om);
  // Where it should be: x0 + v t, taken into the box.
  const Vec3 L = c.domain.hi - c.domain.lo;
  Vec3 expect = x0 + (steps * 1e-5) * v;
  for (int a = 0; a < 3; ++a) expect[a] -= L[a] * std::floor((expect[a] - c.domain.lo[a]) / L[a]);
  Vec3 off = p.x[k] - expect;
  for (int a = 0; a < 3; ++a) off[a] -= L[a] * std::round(off[a] / L[a]);
  CHECK(norm(off) < 1e-12);
  CHECK(w.rebuilds() > 3);
}

TEST_CASE("periodic lists find every pair through the faces, with two cells along an axis", "[periodic][neighbor]") {
  for (const double Lx : {0.0105, 0.02, 0.05}) {  // cell edge 2 r_max + skin = 0.005: 2, 4, 10 cells
    WorldConfig c = test_config(test_material(), 1e-6, kRotation | kSliding);
    c.domain = {{0, 0, 0}, {Lx, 0.012, 0.03}};
    c.periodic = kPeriodicX | kPeriodicY;
    c.skin = 0.001;
    c.radius_max = 0.002;
    World w(c);
    add_random_particles(w, 120, c.domain, 0.0008, 0.002, 0.5, 3);
    w.prepare();
    INFO("period along x " << Lx);
    CHECK(w.pair_count() == brute_force_pairs(w));
    w.steps(50);
    w.prepare();
  }
  WorldConfig c = test_config(test_material(), 1e-6, kRotation);
  c.domain = {{0, 0, 0}, {0.009, 0.02, 0.02}};  // less than 2 (2 r_max + skin) along x
  c.periodic = kPeriodicX;
  World w(c);
  w.add_particle({0.004, 0.01, 0.01}, 0.002);
  CHECK_THROWS_AS(w.prepare(), std::invalid_argument);
}

TEST_CASE("periodic runs: 1 and 2 threads and the plain path give the same bits", "[periodic][batched][determinism]") {
  const World one = run_bed(1, true, 2000);
  const World two = run_bed(2, true, 2000);
  const World plain = run_bed(1, false, 2000);
  REQUIRE(one.particles().size() == 300);
  REQUIRE(one.energies().contacts > 10);
  CHECK(same_state(one, two));
  CHECK(same_state(one, plain));
  CHECK(one.rebuilds() == plain.rebuilds());
  // Some particle has crossed a face (the tilt drives them along +x, +y).
  std::size_t outside_start = 0;
  for (const Vec3& x : one.particles().x) outside_start += x.x < -0.02 || x.y < -0.015;
  CHECK(outside_start > 0);
}

TEST_CASE("a periodic world resumes exactly from its state", "[periodic][restart]") {
  World original = periodic_bed(true);
  original.steps(700);
  WorldState saved = original.state();
  saved.pairs.image.clear();  // a restart file does not store the images: restore derives them
  World restored = periodic_bed(true);
  restored.restore(saved);
  original.steps(900);
  restored.steps(900);
  REQUIRE(original.rebuilds() > saved.rebuilds + 3);
  CHECK(restored.rebuilds() == original.rebuilds());
  CHECK(same_state(original, restored));
}

TEST_CASE("energies and contacts see the contacts across periodic faces", "[periodic]") {
  WorldConfig c = test_config(test_material(), 1e-6, kRotation | kSliding);
  c.domain = {{0, 0, 0}, {0.02, 0.02, 0.02}};
  c.periodic = kPeriodicY;
  World w(c);
  w.add_particle({0.01, 0.0005, 0.01}, 0.001);
  w.add_particle({0.01, 0.0189, 0.01}, 0.001);  // 1.6 mm apart through y = 0
  w.prepare();
  const Energies e = w.energies();
  CHECK(e.contacts == 1);
  CHECK(e.max_overlap_ratio == Approx(0.4 / 1.0).epsilon(1e-6));
  const auto cs = w.contacts();
  REQUIRE(cs.size() == 1);
  CHECK(cs[0].overlap == Approx(0.0004).epsilon(1e-6));
  CHECK(std::fabs(cs[0].normal.y) == Approx(1.0));
  const World::Forces f = w.forces();
  CHECK(rel(f.f[0], cs[0].id_i == w.particles().id[0] ? cs[0].force : -cs[0].force) < 1e-12);
  CHECK_FALSE(w.is_free({0.01, 0.0199, 0.0115}, 0.0008));  // clear of the second, overlaps the first through the face
  CHECK(w.is_free({0.01, 0.0199, 0.0119}, 0.0008));
  CHECK(w.is_free({0.01, 0.005, 0.01}, 0.001));
}
