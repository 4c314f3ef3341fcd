// Several particle materials in one World (docs/physics.md section 4.4):
// the pair rule and its override measured in head-on collisions, momentum
// exchange of unequal masses against the closed form, the contact time of a
// soft-stiff pair against Hertz, and the same bits on threads, on the plain
// path and after a restore.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "solver/timestep.hpp"
#include "solver/world.hpp"
#include "tests/world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

constexpr double kR = 0.005;

Material material_of(double restitution, double young = 1e8, double density = 2500) {
  Material m = test_material(restitution, 0.0);
  m.young = young;
  m.density = density;
  m.rolling_friction = m.twisting_friction = 0;
  return m;
}

// Two spheres of materials a and b on the x axis, just touching, at
// velocities v1 (left) and v2 (right); no gravity, no friction.
struct Collision {
  double v1_after = 0, v2_after = 0, m1 = 0, m2 = 0, contact_time = 0;
};

Collision collide(const std::vector<Material>& mats, const std::vector<PairOverride>& over, unsigned a, unsigned b,
                  double v1, double v2, double dt_fraction = 200) {
  const Material &A = mats[a], &B = mats[b];
  const double m1 = sphere_mass(A.density, kR), m2 = sphere_mass(B.density, kR);
  const double m_eff = m1 * m2 / (m1 + m2);
  const double t_c = hertz_contact_time(m_eff, kR / 2, effective_young(A, B), v1 - v2);
  WorldConfig c = test_config(mats[0], t_c / dt_fraction, 0);
  c.materials = mats;
  c.overrides = over;
  World w(c);
  w.add_particle({-kR, 0, 0}, kR, {v1, 0, 0}, {}, {}, 0, a);
  w.add_particle({kR, 0, 0}, kR, {v2, 0, 0}, {}, {}, 0, b);
  REQUIRE(w.several_laws());
  Collision r;
  r.m1 = m1, r.m2 = m2;
  std::int64_t touching = 0;
  for (int s = 0; s < 20 * int(dt_fraction); ++s) {
    const Particles& p = w.particles();
    const std::size_t i = p.id[0] == 0 ? 0 : 1, j = 1 - i;
    const bool touch = norm(p.x[j] - p.x[i]) < 2 * kR;
    if (touch) ++touching;
    if (!touch && touching > 0) break;  // apart again
    w.step();
  }
  const Particles& p = w.particles();
  const std::size_t i = p.id[0] == 0 ? 0 : 1, j = 1 - i;
  r.v1_after = p.v[i].x;
  r.v2_after = p.v[j].x;
  r.contact_time = double(touching) * w.dt();
  return r;
}

double restitution_of(const Collision& c, double v1, double v2) { return (c.v2_after - c.v1_after) / (v1 - v2); }

}  // namespace

TEST_CASE("materials: each pair of three rebounds with the pair rule's restitution, an override changes that pair alone",
          "[materials]") {
  const std::vector<Material> mats = {material_of(0.3), material_of(0.6), material_of(0.9)};
  const PairOverride over{0, 2, 0.75};
  for (unsigned a = 0; a < 3; ++a)
    for (unsigned b = a; b < 3; ++b) {
      const double rule = std::min(mats[a].restitution, mats[b].restitution);
      const Collision plain = collide(mats, {}, a, b, 0.5, -0.5);
      const Collision with = collide(mats, {over}, a, b, 0.5, -0.5);
      const bool overridden = a == 0 && b == 2;
      INFO("materials " << a << ", " << b);
      CHECK(restitution_of(plain, 0.5, -0.5) == Approx(rule).margin(1e-3));
      CHECK(restitution_of(with, 0.5, -0.5) == Approx(overridden ? 0.75 : rule).margin(1e-3));
      if (!overridden) CHECK(with.v1_after == plain.v1_after);  // the other pairs' bits unchanged
    }
}

TEST_CASE("materials: the pair law is symmetric and, for one material, make_contact_law's", "[materials]") {
  Material a = material_of(0.3, 1e7), b = material_of(0.8, 3e9);
  a.poisson = 0.25, b.normal_force = NormalForce::Floored, b.sliding_friction = 0.4;
  const ContactLaw ab = make_pair_law(a, b), ba = make_pair_law(b, a), aa = make_pair_law(a, a),
                   ref = make_contact_law(a, a);
  CHECK(ab.E_eff == ba.E_eff);
  CHECK(ab.G_eff == ba.G_eff);
  CHECK(ab.beta == ba.beta);
  CHECK(ab.shear_damping == ba.shear_damping);
  CHECK(ab.mu_s == 0.0);  // min(0, 0.4)
  CHECK(ab.F_n_min == 0.0);  // b floors the force
  CHECK(ab.beta == floored_damping_ratio(0.3));
  CHECK(aa.E_eff == ref.E_eff);
  CHECK(aa.beta == ref.beta);
  CHECK(aa.shear_damping == ref.shear_damping);
  CHECK(aa.mu_s == ref.mu_s);
  CHECK(aa.F_n_min == ref.F_n_min);
  // One nu: sqrt(G*/(5 E*)) is the shear_damping_factor of that nu.
  Material c = b;
  c.poisson = 0.3;
  b.poisson = 0.3 + 1e-12;
  CHECK(make_pair_law(b, c).shear_damping == Approx(shear_damping_factor(0.3)).epsilon(1e-9));
}

TEST_CASE("materials: a light and a heavy sphere exchange momentum as the closed form says", "[materials]") {
  const double v1 = 0.8, v2 = -0.3;
  {
    const std::vector<Material> mats = {material_of(1.0, 1e8, 1000), material_of(1.0, 1e8, 8000)};
    const Collision c = collide(mats, {}, 0, 1, v1, v2, 2000);
    const double m1 = c.m1, m2 = c.m2;
    CHECK(c.v1_after == Approx(((m1 - m2) * v1 + 2 * m2 * v2) / (m1 + m2)).epsilon(1e-6));
    CHECK(c.v2_after == Approx(((m2 - m1) * v2 + 2 * m1 * v1) / (m1 + m2)).epsilon(1e-6));
  }
  {
    const std::vector<Material> mats = {material_of(0.5, 1e8, 1000), material_of(0.5, 1e8, 8000)};
    const Collision c = collide(mats, {}, 0, 1, v1, v2);
    const double m1 = c.m1, m2 = c.m2;
    const double v_cm = (m1 * v1 + m2 * v2) / (m1 + m2);
    CHECK((m1 * c.v1_after + m2 * c.v2_after) / (m1 + m2) == Approx(v_cm).epsilon(1e-12));
    CHECK(restitution_of(c, v1, v2) == Approx(0.5).margin(1e-3));
  }
}

TEST_CASE("materials: a soft and a stiff sphere touch for the Hertz time of their E*", "[materials]") {
  const std::vector<Material> mats = {material_of(1.0, 1e7), material_of(1.0, 1e9)};
  const double m = sphere_mass(2500, kR), v = 1.0;
  const double E_eff = effective_young(mats[0], mats[1]);
  const Collision c = collide(mats, {}, 0, 1, 0.5 * v, -0.5 * v);
  const double t_c = hertz_contact_time(m / 2, kR / 2, E_eff, v);
  CHECK(c.contact_time == Approx(t_c).epsilon(0.01));
  // Neither material's own E*: the soft pair touches 2^(2/5) longer, the stiff far shorter.
  CHECK(std::fabs(c.contact_time - hertz_contact_time(m / 2, kR / 2, effective_young(mats[0], mats[0]), v)) > 0.1 * t_c);
  CHECK(std::fabs(c.contact_time - hertz_contact_time(m / 2, kR / 2, effective_young(mats[1], mats[1]), v)) > 0.1 * t_c);
}

namespace {

const Box kBox{{0, 0, 0}, {0.04, 0.04, 0.06}};

WorldConfig bed_config(bool batched) {
  Material a = test_material(0.4, 0.3), b = test_material(0.7, 0.5), c = test_material(0.9, 0.1);
  b.young = 5e8, b.density = 7800, c.poisson = 0.22, c.young = 3e7;
  WorldConfig cfg = test_config(a, 5e-6);
  cfg.materials = {a, b, c};
  cfg.overrides = {PairOverride{1, 2, 0.2, 0.6, 0.05, 0.1}};
  cfg.gravity = {0, 0, -9.81};
  cfg.domain = {{-0.01, -0.01, -0.01}, {0.05, 0.05, 0.1}};
  cfg.block_size = 32;
  cfg.parallel_min = 0;
  cfg.sort_interval = 300;  // a few sorts in the run
  cfg.batched = batched;
  return cfg;
}

World bed_world(bool batched) {
  World w(bed_config(batched), open_box(kBox.lo, kBox.hi));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int placed = 0, tries = 0; placed < 300 && tries < 300000; ++tries) {
    const double R = 0.002 + 0.001 * u(rng);
    const Vec3 x{R + (0.04 - 2 * R) * u(rng), R + (0.04 - 2 * R) * u(rng), R + (0.06 - 2 * R) * u(rng)};
    if (!w.is_free(x, R)) continue;
    w.add_particle(x, R, {2 * u(rng) - 1, 2 * u(rng) - 1, -1.5 + u(rng)}, {20 * u(rng), 0, 0}, {}, 0,
                   unsigned(placed % 3));
    ++placed;
  }
  return w;
}

std::uint64_t run_bed(bool batched, int threads, int steps) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  World w = bed_world(batched);
  w.steps(steps);
  omp_set_num_threads(before);
  return state_hash(w.particles());
}

}  // namespace

TEST_CASE("materials: a bed of three materials gives the same bits on 1 and 2 threads, the plain path and after a restore",
          "[materials]") {
  const int steps = 1000;
  const std::uint64_t one = run_bed(true, 1, steps);
  CHECK(run_bed(true, 2, steps) == one);
  CHECK(run_bed(false, 1, steps) == one);

  World original = bed_world(true);
  REQUIRE(original.particles().size() == 300);
  REQUIRE(original.several_laws());
  original.steps(steps / 2);
  World restored = bed_world(true);
  restored.restore(original.state());
  original.steps(steps - steps / 2);
  restored.steps(steps - steps / 2);
  CHECK(state_hash(restored.particles()) == one);
  CHECK(state_hash(original.particles()) == one);
  // The materials travel with their particles through the sorts.
  const Particles& p = original.particles();
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(p.material[i] == p.id[i] % 3);
  CHECK(original.rebuilds() > 1);
  // The contact report reads each pair's law: per particle, its forces sum
  // to the force the next step applies.
  original.prepare();
  const World::Forces f = original.forces();
  std::vector<Vec3> sum(p.size());
  std::vector<std::size_t> row(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) row[p.id[i]] = i;
  const std::vector<ContactReport> report = original.contacts();
  INFO("contacts " << report.size());
  REQUIRE(report.size() > 20);
  for (const ContactReport& c : report) {
    sum[row[c.id_i]] += c.force;
    if (c.id_j >= 0) sum[row[std::size_t(c.id_j)]] -= c.force;
  }
  double scale = 0, worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) scale = std::max(scale, norm(f.f[i]));
  for (std::size_t i = 0; i < p.size(); ++i) worst = std::max(worst, norm(sum[i] - f.f[i]));
  CHECK(worst <= 1e-9 * scale);
  const Energies e = original.energies();
  CHECK(std::isfinite(e.elastic));
  CHECK(e.elastic > 0);
}

TEST_CASE("materials: one material gives the same bits whether `materials` is empty or holds it", "[materials]") {
  auto run = [](bool listed) {
    WorldConfig c = bed_config(true);
    c.material = c.materials[1];
    c.materials.clear();
    c.overrides.clear();
    if (listed) c.materials = {c.material};
    World w(c, open_box(kBox.lo, kBox.hi));
    add_random_particles(w, 200, kBox, 0.002, 0.003, 0.3);
    REQUIRE(!w.several_laws());
    w.steps(600);
    return state_hash(w.particles());
  };
  CHECK(run(false) == run(true));
}

TEST_CASE("materials: bad material indices are refused", "[materials]") {
  WorldConfig c = bed_config(true);
  World w(c);
  CHECK_THROWS_AS(w.add_particle({0, 0, 0}, kR, {}, {}, {}, 0, 3), std::out_of_range);
  c.overrides = {PairOverride{0, 3, 0.5}};
  CHECK_THROWS_AS(World(c), std::invalid_argument);
  c.overrides.clear();
  c.materials.assign(kMaxMaterials + 1, Material{});
  CHECK_THROWS_AS(World(c), std::invalid_argument);
}

namespace {

// A sphere of material `mine` moving at -0.5 m/s straight down onto a floor
// of wall slot `slot`, in a World of materials mats; no gravity, no
// friction. Returns the restitution it rebounds with.
double floor_restitution(const std::vector<Material>& mats, const Material& wall, unsigned mine, unsigned slot,
                         bool batched) {
  const double v = 0.5;
  WorldConfig c = test_config(mats[0], 0, kMesh);
  c.materials = mats;
  c.wall = wall;
  c.batched = batched;
  Mesh floor;
  floor.groups.push_back({});
  floor.groups[0].material = std::uint8_t(slot);
  floor.groups.push_back({});  // a second group, of the other slot, out of reach: the table is in use
  floor.groups[1].material = std::uint8_t(slot == 0 ? 1 : 0);
  floor.elements.push_back(rectangle({-0.05, -0.05, 0}, {0.05, -0.05, 0}, {-0.05, 0.05, 0}, 0));
  floor.elements.push_back(rectangle({0.5, -0.05, 0}, {0.6, -0.05, 0}, {0.5, 0.05, 0}, 1));
  const double m = sphere_mass(mats[mine].density, kR);
  const double t_c = hertz_contact_time(m, kR, effective_young(mats[mine], slot ? mats[slot - 1] : wall), v);
  c.dt = t_c / 200;
  World w(c, floor);
  REQUIRE(w.several_laws());
  w.add_particle({0, 0, kR}, kR, {0, 0, -v}, {}, {}, 0, mine);
  bool touched = false;
  for (int s = 0; s < 4000; ++s) {
    const bool touch = w.particles().x[0].z < kR;
    touched |= touch;
    if (touched && !touch) break;
    w.step();
  }
  REQUIRE(touched);
  return w.particles().v[0].z / v;
}

}  // namespace

TEST_CASE("materials: a mesh of a named material takes the pair rule, one of the wall material the particle's own",
          "[materials]") {
  Material rigid = material_of(0.9);
  rigid.young = std::numeric_limits<double>::infinity();
  const std::vector<Material> mats = {material_of(0.8), material_of(0.4, 3e8, 7800)};
  for (bool batched : {true, false}) {
    INFO("batched " << batched);
    // Against a floor of material 1: min(0.8, 0.4). Against the wall
    // material: the particle's own restitution (section 4.3).
    CHECK(floor_restitution(mats, rigid, 0, 2, batched) == Approx(0.4).margin(2e-3));
    CHECK(floor_restitution(mats, rigid, 0, 0, batched) == Approx(0.8).margin(2e-3));
    CHECK(floor_restitution(mats, rigid, 1, 1, batched) == Approx(0.4).margin(2e-3));
    CHECK(floor_restitution(mats, rigid, 1, 0, batched) == Approx(0.4).margin(2e-3));
  }
  // The same bounce on both paths, bit for bit.
  CHECK(floor_restitution(mats, rigid, 0, 2, true) == floor_restitution(mats, rigid, 0, 2, false));
  // An override of the pair (0, 1) reaches the floor of material 1 too.
  WorldConfig c;
  c.materials = mats;
  c.overrides = {PairOverride{0, 1, 0.25}};
  World w(c);
  CHECK(w.wall_law(0, 2).beta == damping_ratio(0.25));
  CHECK(w.wall_law(0, 1).beta == w.pair_law(0, 0).beta);
  CHECK(w.wall_law(1, 0).beta == make_contact_law(mats[1], c.wall).beta);
}

TEST_CASE("materials: one material and meshes of one slot need no table; a group of no such material is refused",
          "[materials]") {
  WorldConfig c;
  c.material = material_of(0.5);
  Mesh m = open_box(kBox.lo, kBox.hi);
  m.groups[0].material = 1;  // all of the one particle material
  const World one(c, m);
  CHECK(!one.several_laws());
  CHECK(one.wall_law().beta == one.pair_law(0, 0).beta);  // the law in use is that of the named material
  m.groups[0].material = 2;
  CHECK_THROWS_AS(World(c, m), std::invalid_argument);
}

// The three features of one bed: periodic in x and y, cohesive, two
// materials of different surface energies, on a floor of one of them.
TEST_CASE("a periodic cohesive bed of two materials: the same bits on 1 and 2 threads, the plain path and after a restore",
          "[materials][cohesion][periodic][batched]") {
  auto bed = [](bool batched) {
    Material sticky = test_material(0.3, 0.5), dry = test_material(0.7, 0.3);
    sticky.surface_energy = 0.4;
    dry.density = 7800, dry.young = 3e8, dry.surface_energy = 0.1;
    WorldConfig c = test_config(sticky, 5e-6, kAllEffects | kCohesion);
    c.materials = {sticky, dry};
    c.overrides = {PairOverride{0, 1, 0.5, 0.4}};
    c.gravity = {2.0, 1.0, -9.81};
    c.block_size = 32;
    c.parallel_min = 0;
    c.sort_interval = 200;
    c.batched = batched;
    c.domain = {{-0.03, -0.02, -0.01}, {0.03, 0.02, 0.1}};
    c.periodic = kPeriodicX | kPeriodicY;
    Mesh floor;
    floor.groups.push_back({});
    floor.groups[0].material = 2;  // of `dry`
    floor.elements.push_back(rectangle({-0.05, -0.04, 0}, {0.05, -0.04, 0}, {-0.05, 0.04, 0}));
    World w(c, floor);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    for (int placed = 0, tries = 0; placed < 300 && tries < 300000; ++tries) {
      const double R = 0.0015 + 0.0015 * u(rng);
      const Vec3 x{-0.03 + 0.06 * u(rng), -0.02 + 0.04 * u(rng), R + (0.015 - 2 * R) * u(rng)};
      if (!w.is_free(x, R)) continue;
      w.add_particle(x, R, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5}, {}, {}, 0, unsigned(placed % 2));
      ++placed;
    }
    return w;
  };
  auto run = [&](int threads, bool batched, bool restore) { return run_in_two_parts(bed, threads, batched, restore, 800, 1200); };
  const World one = run(1, true, false), two = run(2, true, false), plain = run(1, false, false),
              restored = run(2, true, true);
  REQUIRE(one.particles().size() == 300);
  REQUIRE(one.several_laws());
  REQUIRE((one.config().effects & kCohesion) != 0);
  // w = 2 sqrt(gamma_a gamma_b): the sticky pair holds hardest.
  CHECK(one.pair_law(0, 0).adhesion > one.pair_law(0, 1).adhesion);
  CHECK(one.pair_law(0, 1).adhesion > one.pair_law(1, 1).adhesion);
  CHECK(one.pair_law(1, 1).adhesion > 0);
  REQUIRE(one.energies().contacts > 10);
  std::size_t crossed = 0;  // some particle has wrapped through a face
  for (const Vec3& x : one.particles().x) crossed += x.x < -0.02 || x.y < -0.015;
  CHECK(crossed > 0);
  for (const World* o : {&two, &plain, &restored}) {
    CHECK(same_motion(one, *o));
    CHECK(o->particles().material == one.particles().material);
  }
}
