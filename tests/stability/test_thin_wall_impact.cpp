// A sphere hitting a floor of many small zero-thickness triangles at 50 m/s.
// With a step that resolves the contact it bounces: its centre never goes
// below the floor, and it leaves upwards. With a coarse step it must not do
// anything else silently: either it still bounces, or the run warns.
#include <catch2/catch.hpp>

#include <string>

#include "scenes/run/simulation.hpp"
#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;

namespace {

constexpr double kR = 0.005, kSpeed = 50, kHalf = 0.02, kEdge = 0.002;

// [-2 cm, 2 cm]^2 at z = 0 in squares of 2 mm, each split into two triangles
// of radius 0 (zero thickness): 800 triangles, normals +z. A sphere of radius
// 5 mm touches up to a dozen of them at once.
Mesh triangle_floor() {
  Mesh mesh;
  mesh.groups.push_back({});
  const int n = static_cast<int>(std::lround(2 * kHalf / kEdge));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a{-kHalf + i * kEdge, -kHalf + j * kEdge, 0}, b = a + Vec3{kEdge, 0, 0},
                 c = a + Vec3{kEdge, kEdge, 0}, d = a + Vec3{0, kEdge, 0};
      Element t;
      t.shape = Shape::Triangle;
      t.v = {a, b, c, Vec3{}};
      mesh.elements.push_back(t);
      t.v = {a, c, d, Vec3{}};
      mesh.elements.push_back(t);
    }
  return mesh;
}

Material stiff(double restitution, double mu) {
  Material m = test_material(restitution, mu);
  m.young = 1e10;  // glass-like: the Hertz overlap at 50 m/s is 8.7% of R on a flat rigid wall
  if (mu == 0) m.rolling_friction = m.twisting_friction = 0;
  return m;
}

double contact_time(const Material& m) {
  return hertz_contact_time(sphere_mass(m.density, kR), kR, m.young / (1 - m.poisson * m.poisson), kSpeed);
}
double max_overlap(const Material& m) {
  return hertz_max_overlap(sphere_mass(m.density, kR), kR, m.young / (1 - m.poisson * m.poisson), kSpeed);
}

// The impact as a scene, so that the run's own checks (StepEstimates) see it.
Scene impact_scene(const Material& m, double dt, const Vec3& at, const Vec3& velocity) {
  Scene s;
  s.file = s.name = "impact";
  s.duration = 1e-3;
  s.frames = 1;
  s.dt = dt;
  s.gravity = {0, 0, -9.81};
  s.effects = kAllEffects & ~kDrag;
  s.domain = {{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}};
  s.material = m;
  s.wall = m;
  s.wall.young = kInf;
  s.mesh = triangle_floor();
  s.group_names = {"floor"};
  ParticleRow p;
  p.x = at + Vec3{0, 0, kR + 0.005};  // 5 mm above the floor
  p.R = kR;
  p.v = velocity;
  s.particles.push_back(p);
  return s;
}

struct Bounce {
  double z_min = kInf;       // lowest centre height
  double overlap_max = 0;    // largest overlap with the floor plane, m
  double rise = 0;           // (max E - E0) / K0
  double rebound = 0;        // v_z after it left the floor
  double speed_after = 0;    // |v| after it left the floor
  bool bounced = false, removed = false, finite = true;
};

// Runs until the sphere is 1 cm above the floor and rising, or gone.
Bounce run_impact(World& w, std::int64_t max_steps = 200000) {
  Bounce b;
  w.prepare();
  const double E0 = w.energies().total(), K0 = w.energies().kinetic;
  for (std::int64_t k = 0; k < max_steps; ++k) {
    w.step();
    if (w.particles().size() == 0) {
      b.removed = true;
      break;
    }
    const Vec3 x = w.particles().x[0], v = w.particles().v[0];
    b.finite = b.finite && is_finite(x) && is_finite(v);
    b.z_min = std::min(b.z_min, x.z);
    b.overlap_max = std::max(b.overlap_max, kR - x.z);
    b.rise = std::max(b.rise, (w.energies().total() - E0) / K0);
    if (x.z > kR + 0.01 && v.z > 0) {
      b.bounced = true;
      b.rebound = v.z;
      b.speed_after = norm(v);
      break;
    }
  }
  return b;
}

}  // namespace

// Energy bound: the transient energy error of semi-implicit Euler during the
// contact is first order in dt: measured 1.74% of the impact energy at
// dt = t_c/100 and 0.87% at t_c/200 on this floor (the same at all three
// impact points: the overlap equals the flat-wall Hertz value, so the
// triangles act as one wall). The bound is 3% at t_c/100, and the test
// checks that it shrinks with dt (t_c/200 must give at most 0.6 of it).
TEST_CASE("stability: a 50 m/s impact on a floor of zero-thickness triangles bounces", "[stability]") {
  const Material m = stiff(1.0, 0.0);
  const double t_c = contact_time(m), d_max = max_overlap(m);
  const struct {
    const char* where;
    Vec3 at;
  } points[] = {{"on a vertex shared by 6 triangles", {0, 0, 0}},
                {"on a diagonal edge", {0.001, 0.001, 0}},
                {"inside a triangle", {0.0013, 0.0005, 0}}};
  for (const auto& pt : points) {
    double rise_coarse = 0;
    for (const int steps_per_tc : {100, 200}) {
      Simulation sim(impact_scene(m, t_c / steps_per_tc, pt.at, {0, 0, -kSpeed}));
      CHECK(sim.estimates().warnings.empty());  // this step resolves the contact: nothing to warn about
      const Bounce b = run_impact(sim.world());
      INFO(pt.where << ", dt = t_c/" << steps_per_tc << ": lowest centre " << b.z_min << " m, overlap "
                    << b.overlap_max / kR << " R (Hertz on one wall " << d_max / kR << " R), rise " << b.rise
                    << ", rebound " << b.rebound << " m/s");
      figure("impact %s, dt = t_c/%d: overlap %.4f R (flat-wall Hertz %.4f R), energy rise %.4f, rebound %.3f m/s",
             pt.where, steps_per_tc, b.overlap_max / kR, d_max / kR, b.rise, b.rebound);
      CHECK(b.finite);
      CHECK_FALSE(b.removed);
      CHECK(b.bounced);
      CHECK(b.z_min > 0);  // never below the floor
      // Several triangles share the load: never deeper than on a single flat wall.
      CHECK(b.overlap_max < 1.02 * d_max);
      CHECK(b.rebound == Approx(kSpeed).epsilon(0.02));  // e_n = 1
      CHECK(b.speed_after == Approx(kSpeed).epsilon(0.02));
      if (steps_per_tc == 100) {
        CHECK(b.rise < 0.03);
        rise_coarse = b.rise;
      } else {
        CHECK(b.rise < 0.6 * rise_coarse);
      }
    }
  }
}

TEST_CASE("stability: an oblique 50 m/s impact with friction on zero-thickness triangles bounces", "[stability]") {
  const Material m = stiff(0.5, 0.5);
  const double t_c = contact_time(m);
  const double s = kSpeed / std::sqrt(2.0);
  Simulation sim(impact_scene(m, t_c / 100, {-0.0101, 0.0003, 0}, {s, 0.3 * s, -s}));
  CHECK(sim.estimates().warnings.empty());
  World& w = sim.world();
  w.prepare();
  Monitor mon(w, {{-kHalf, -kHalf, 0}, {kHalf, kHalf, kInf}}, w.energies().kinetic);
  Bounce b;
  for (int k = 0; k < 200000 && w.particles().size() == 1; ++k) {
    w.step();
    mon.sample(w);
    const Vec3 x = w.particles().x[0], v = w.particles().v[0];
    b.z_min = std::min(b.z_min, x.z);
    if (x.z > kR + 0.005 && v.z > 0) {
      b.bounced = true;
      break;
    }
  }
  // The same first-order transient as above: 3% at t_c/100 (measured 5e-7:
  // the friction takes energy out while the normal transient builds up).
  check_invariants(mon, 0.03, "oblique impact with friction");
  CHECK(b.bounced);
  CHECK(b.z_min > 0);
  CHECK(w.removed() == 0);
}

// What a coarse step does to the elastic normal impact on a vertex, from
// the reference step (0.093 t_c) to 10 t_c. Recorded outcomes (energy after /
// before; docs/stability.md): 1.005 at the reference step, 0.99 at t_c/5
// and t_c/3.3, then x4.6 at t_c/2 and x45 at t_c, 0.02 at 2 t_c; at 5 t_c
// (1.3 R per step) it is shot out of the domain, at 10 t_c (2.6 R per step)
// it passes through the floor. The test asserts that none of that is
// silent: whenever the outcome is not a bounce within 5% of the impact
// energy with the centre above the floor, the run's StepEstimates (printed
// by `tinydem run`) carry a warning.
TEST_CASE("stability: a coarse step on a thin-wall impact either still bounces or is warned about", "[stability]") {
  const Material m = stiff(1.0, 0.0);
  const double t_c = contact_time(m);
  for (const double factor : {reference_dt(kR, m) / t_c, 0.2, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    Simulation sim(impact_scene(m, factor * t_c, {0, 0, 0}, {0, 0, -kSpeed}));
    const Bounce b = run_impact(sim.world());
    const double energy_ratio = b.bounced ? (b.speed_after * b.speed_after) / (kSpeed * kSpeed) : 0;
    const bool good = b.finite && b.bounced && b.z_min > 0 && std::abs(energy_ratio - 1) < 0.05;
    std::string warnings;
    for (const std::string& s : sim.estimates().warnings) warnings += s + "; ";
    INFO("dt = " << factor << " t_c (" << factor * t_c << " s, " << kSpeed * factor * t_c / kR
                 << " R per step): bounced " << b.bounced << ", lowest centre " << b.z_min << " m, removed "
                 << b.removed << ", energy after / before " << energy_ratio << "; warnings: " << warnings);
    figure("coarse dt = %.3f t_c (%.3f R/step): bounced %d, lowest centre %.5f m, removed %d, E after/before %.3f, "
           "warned %d",
           factor, kSpeed * factor * t_c / kR, int(b.bounced), b.z_min, int(b.removed), energy_ratio,
           int(!sim.estimates().warnings.empty()));
    CHECK((good || !sim.estimates().warnings.empty()));
  }
}

// At dt = 10 t_c (2.6e-4 s: the sphere moves 2.6 R per step) the sphere
// passes through the floor of zero-thickness triangles. The World cannot
// undo that step, but it flags it: World::tunnelling_steps() counts the steps
// in which a particle moved more than half its radius, and the command line
// reports them (and refuses such a step at the start).
TEST_CASE("stability: the World itself refuses or flags a step that tunnels through a thin wall",
          "[stability]") {
  const Material m = stiff(1.0, 0.0);
  World w(test_config(m, 10 * contact_time(m), kAllEffects & ~kDrag), triangle_floor());
  w.add_particle({0, 0, kR + 0.005}, kR, {0, 0, -kSpeed});
  const Bounce b = run_impact(w);
  INFO("lowest centre " << b.z_min << " m, removed " << b.removed);
  CHECK((b.bounced || w.tunnelling_steps() > 0));
  CHECK((b.z_min > 0 || w.tunnelling_steps() > 0));
}

TEST_CASE("stability: a resolved impact on the thin wall flags no tunnelling step", "[stability]") {
  const Material m = stiff(1.0, 0.0);
  World w(test_config(m, contact_time(m) / 100, kAllEffects & ~kDrag), triangle_floor());
  w.add_particle({0, 0, kR + 0.005}, kR, {0, 0, -kSpeed});
  const Bounce b = run_impact(w);
  CHECK(b.bounced);
  CHECK(w.tunnelling_steps() == 0);
}
