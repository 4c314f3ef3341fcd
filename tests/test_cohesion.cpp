// The effect cohesion (docs/physics.md section 5.3): DMT adhesion, a pull of
// 2 pi w R* while two bodies overlap, w = 2 gamma the work of adhesion. The
// force against the closed form, the pull-off against a sphere hanging
// under a plate, the energy of an elastic collision, and the bits.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "child_process.hpp"
#include "input_errors.hpp"
#include "scenes/scene_file/scene.hpp"
#include "solver/contact.hpp"
#include "solver/timestep.hpp"
#include "world_fixtures.hpp"

using namespace tinydem;
using namespace tinydem::test;

namespace {

Material sticky(double gamma, double restitution = 0.5, double mu_s = 0.3) {
  Material m = test_material(restitution, mu_s);
  m.surface_energy = gamma;
  return m;
}

// A plate at z = 0, facing down (two-sided: the sphere hangs under it).
Mesh plate() {
  Mesh mesh;
  mesh.groups.push_back({});
  mesh.elements.push_back(rectangle({-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}));
  return mesh;
}

}  // namespace

TEST_CASE("cohesion: the normal force is the Hertz force less 2 pi w R*", "[cohesion]") {
  const Material m = sticky(0.05);
  const ContactLaw law = make_contact_law(m, m);
  const double R_i = 0.002, R_j = 0.003, delta = 2e-6;
  ContactGeometry g;
  REQUIRE(contact_geometry(Vec3{0, 0, R_i + R_j - delta}, R_i, Vec3{}, R_j, Vec3{0, 0, 1}, g));
  // Closed forms, written out here: E* = E / (2 (1 - nu^2)), R* = R_i R_j / (R_i + R_j),
  // Hertz 4/3 E* sqrt(R*) delta^(3/2), DMT pull 2 pi (2 gamma) R*.
  const double E_star = m.young / (2 * (1 - m.poisson * m.poisson));
  const double R_star = R_i * R_j / (R_i + R_j);
  const double hertz = 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(delta, 1.5);
  const double pull = 2 * M_PI * (2 * m.surface_energy) * R_star;
  ContactSprings none;
  const ContactResult on = contact_force<Effects<kCohesion>>(g, law, Vec3{}, Vec3{}, Vec3{}, 1e-6, none);
  const ContactResult off = contact_force<Effects<0>>(g, law, Vec3{}, Vec3{}, Vec3{}, 1e-6, none);
  CHECK(on.F.z == Approx(hertz - pull).epsilon(1e-12));
  CHECK(off.F.z == Approx(hertz).epsilon(1e-12));
  CHECK(on.F.x == 0);
  CHECK(on.F.y == 0);
  // Two materials: w = 2 sqrt(gamma_1 gamma_2); none when either has none.
  CHECK(adhesion_work(sticky(0.02), sticky(0.08)) == Approx(2 * 0.04).epsilon(1e-15));
  CHECK(adhesion_work(sticky(0.02), sticky(0)) == 0);
}

TEST_CASE("cohesion: the stored energy is the Hertz energy less F_adh delta", "[cohesion]") {
  const Material m = sticky(0.05);
  const ContactLaw law = make_contact_law(m, m);
  ContactGeometry g;
  const double R = 0.002, delta = 3e-6;
  REQUIRE(contact_geometry(Vec3{0, 0, 2 * R - delta}, R, Vec3{}, R, Vec3{0, 0, 1}, g));
  // -dU/d(dist) = dU/d(delta) = F: the energy's derivative is the force, by central difference.
  const double h = 1e-9;
  ContactGeometry gp, gm;
  REQUIRE(contact_geometry(Vec3{0, 0, 2 * R - delta - h}, R, Vec3{}, R, Vec3{0, 0, 1}, gp));
  REQUIRE(contact_geometry(Vec3{0, 0, 2 * R - delta + h}, R, Vec3{}, R, Vec3{0, 0, 1}, gm));
  const double dU = (contact_elastic_energy(gp, law, {}, {}, 0) - contact_elastic_energy(gm, law, {}, {}, 0)) / (2 * h);
  ContactSprings none;
  const ContactResult r = contact_force<Effects<kCohesion>>(g, law, Vec3{}, Vec3{}, Vec3{}, 1e-6, none);
  CHECK(dU == Approx(r.F.z).epsilon(1e-5));
}

// A sphere under a plate, gravity pulling it away with m g = ratio times
// the pull-off force 2 pi w R (a wall: R* = R). It starts just touching, at
// rest: below the pull-off the adhesion draws it in and it stays; above,
// it falls.
TEST_CASE("cohesion: a sphere under a plate stays below the pull-off force and falls above it", "[cohesion]") {
  const double R = 0.002, gamma = 0.02;
  auto hang = [&](double ratio) {
    Material m = sticky(gamma);
    WorldConfig c = test_config(m, 0, kAllEffects | kCohesion);
    c.wall.surface_energy = gamma;
    const double mass = sphere_mass(m.density, R);
    const double pull_off = 2 * M_PI * (2 * gamma) * R;
    c.gravity = {0, 0, -ratio * pull_off / mass};
    c.dt = 0.05 * hertz_contact_time(mass, R, m.young / (1 - m.poisson * m.poisson), 0.01);
    World w(c, plate());
    w.add_particle({0, 0, -R + 1e-9}, R);
    w.steps(20000);
    return w.particles().x.empty() ? -1.0 : w.particles().x[0].z;
  };
  for (double ratio : {0.5, 0.9, 0.98}) {
    INFO("m g / F_pull-off = " << ratio);
    CHECK(hang(ratio) > -0.002);  // still at the plate: z = -R + a small overlap
    CHECK(hang(ratio) < -0.0019);
  }
  for (double ratio : {1.02, 1.1}) {
    INFO("m g / F_pull-off = " << ratio);
    CHECK(hang(ratio) < -0.0021);  // gone
  }
}

TEST_CASE("cohesion: an elastic collision keeps its energy, the adhesion's well included", "[cohesion]") {
  Material m = sticky(0.02, 1.0, 0.0);
  m.rolling_friction = 0;
  m.twisting_friction = 0;
  const double R = 0.002, v = 0.5;
  const double mass = sphere_mass(m.density, R);
  const double dt = 0.01 * hertz_contact_time(0.5 * mass, 0.5 * R, m.young / (2 * (1 - m.poisson * m.poisson)), v);
  World w(test_config(m, dt, kSliding | kCohesion));
  w.add_particle({-R - 1e-5, 0, 0}, R, {0.5 * v, 0, 0});
  w.add_particle({R + 1e-5, 0, 0}, R, {-0.5 * v, 0, 0});
  w.prepare();
  const double before = w.energies().total();
  double least = 0;
  for (int k = 0; k < 400; ++k) {
    w.step();
    least = std::min(least, w.energies().elastic);
  }
  REQUIRE(least < 0);  // the adhesion acted: the stored energy went below zero near the ends of the contact
  const Energies after = w.energies();
  REQUIRE(after.contacts == 0);  // apart again
  // The pull jumps on at first touch and off at the last: each costs at
  // most F_adh times the distance of one step (v dt).
  const double pull = 2 * M_PI * (2 * m.surface_energy) * (0.5 * R);
  CHECK(std::fabs(after.total() - before) < 2 * pull * v * dt + 1e-4 * before);
  CHECK(w.particles().v[0].x < 0);  // it rebounded: 1/2 m* v^2 far exceeds the well
}

TEST_CASE("cohesion: the same bits on 1 and 2 threads, on the plain path and after a restore", "[cohesion][batched]") {
  auto box = [](bool batched) {
    WorldConfig c = test_config(sticky(0.05, 0.5, 0.4), 5e-6, kAllEffects | kCohesion);
    c.wall.surface_energy = 0.02;
    c.gravity = {0, 0, -9.81};
    c.block_size = 32;
    c.parallel_min = 0;
    c.sort_interval = 200;
    c.batched = batched;
    c.domain = {{-0.1, -0.1, -0.01}, {0.1, 0.1, 0.3}};
    World w(c, open_box({-0.03, -0.03, 0}, {0.03, 0.03, 0.2}));
    add_random_particles(w, 300, {{-0.03, -0.03, 0.0}, {0.03, 0.03, 0.06}}, 0.002, 0.005, 2.0);
    return w;
  };
  auto run = [&](int threads, bool batched, bool restore) { return run_in_two_parts(box, threads, batched, restore, 500, 500); };
  const World one = run(1, true, false), two = run(2, true, false), plain = run(1, false, false),
              restored = run(2, true, true);
  REQUIRE(one.energies().contacts > 10);
  for (const World* o : {&two, &plain, &restored}) CHECK(same_motion(one, *o));
}

// A column of beads collapses on a plate: with adhesion it keeps more of
// its height. Bond number F_adh / (m g) = 4 pi gamma R* / (m g) of about
// 11 for the mean bead (R* = R / 2).
TEST_CASE("cohesion: a collapsed column stands higher with adhesion than without", "[cohesion]") {
  auto collapse = [](double gamma) {
    Material m = sticky(gamma, 0.3, 0.5);
    WorldConfig c = test_config(m, 2e-5, kAllEffects | kCohesion);
    c.wall.surface_energy = gamma;
    c.gravity = {0, 0, -9.81};
    c.domain = {{-0.2, -0.2, -0.01}, {0.2, 0.2, 0.2}};
    Mesh floor;
    floor.groups.push_back({});
    floor.elements.push_back(rectangle({-0.2, -0.2, 0}, {0.2, -0.2, 0}, {-0.2, 0.2, 0}));
    World w(c, floor);
    add_random_particles(w, 400, {{-0.012, -0.012, 0.0}, {0.012, 0.012, 0.08}}, 0.0015, 0.0018, 0.0, 3);
    w.steps(25000);  // 0.5 s
    double top = 0;
    for (const Vec3& x : w.particles().x) top = std::max(top, x.z);
    return top;
  };
  const double dry = collapse(0), wet = collapse(0.5);
  INFO("dry top " << dry << " m, cohesive top " << wet << " m");
  CHECK(wet > 1.3 * dry);
}

TEST_CASE("the scene keys of cohesion: material.surface_energy and the effect cohesion", "[cohesion]") {
  const tinydem_test::TempDir tmp;
  const std::string path = tmp.write("scene.toml",
                                     "[run]\nduration = 0.01\nframes = 2\ndomain = [[-1, -1, -1], [1, 1, 1]]\n"
                                     "effects = [\"sliding\", \"cohesion\"]\n"
                                     "[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n"
                                     "surface_energy = 0.03\n");
  const Scene s = read_scene(path);
  CHECK(s.material.surface_energy == 0.03);
  CHECK((s.effects & kCohesion) != 0);
  const std::string bad = tinydem_test::input_error([&] { read_scene(path, {"material.surface_energy=-1"}); });
  tinydem_test::check_message(bad, {"material.surface_energy"});
}

// Periodic boundaries and cohesion together: a sticky bed flowing through
// the faces of a cell periodic in x and y, on a floor that spans them.
TEST_CASE("a periodic cohesive bed: the same bits on 1 and 2 threads, the plain path and after a restore",
          "[cohesion][periodic][batched]") {
  auto bed = [](bool batched) {
    WorldConfig c = test_config(sticky(0.2, 0.5, 0.4), 5e-6, kAllEffects | kCohesion);
    c.gravity = {2.0, 1.0, -9.81};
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
  };
  auto run = [&](int threads, bool batched, bool restore) { return run_in_two_parts(bed, threads, batched, restore, 800, 1200); };
  const World one = run(1, true, false), two = run(2, true, false), plain = run(1, false, false),
              restored = run(2, true, true);
  REQUIRE(one.particles().size() == 300);
  REQUIRE((one.config().effects & kCohesion) != 0);
  REQUIRE(one.energies().contacts > 10);
  std::size_t crossed = 0;  // some particle has wrapped through a face
  for (const Vec3& x : one.particles().x) crossed += x.x < -0.02 || x.y < -0.015;
  CHECK(crossed > 0);
  for (const World* o : {&two, &plain, &restored}) CHECK(same_motion(one, *o));
}
