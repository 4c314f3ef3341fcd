// A particle fired at 1000 m/s leaves the domain: it is removed and
// reported (World::removed()), the others are untouched, and the memory the
// run needs does not grow with how far the particle got (docs/physics.md section 12: the cell
// grid covers the domain, not the particles' bounding box).
#include <sys/resource.h>

#include <catch2/catch.hpp>

#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;

// Under AddressSanitizer freed memory is held in a quarantine (256 MB by
// default) and every allocation has shadow memory: the peak RSS then says
// nothing about what the run needs, so the memory check is skipped there.
#if defined(__SANITIZE_ADDRESS__)
#define TINYDEM_STABILITY_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TINYDEM_STABILITY_ASAN 1
#endif
#endif

namespace {

// Peak resident set of this process so far, in kB (Linux: ru_maxrss is in kB).
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

constexpr double kR = 0.002;

// A 10 cm domain with a floor and 24 particles resting near it; the bullet
// starts at the centre, above them, and flies along `direction`.
World small_world(double dt) {
  const Material m = test_material(0.5, 0.3);
  WorldConfig c = test_config(m, dt);
  c.gravity = {0, 0, -9.81};
  c.domain = {{-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05}};
  Mesh floor;
  floor.groups.push_back({});
  floor.elements.push_back(rectangle({-0.04, -0.04, -0.04}, {0.04, -0.04, -0.04}, {-0.04, 0.04, -0.04}));
  World w(c, floor);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j) w.add_particle({-0.03 + 0.012 * i, -0.03 + 0.012 * j, -0.04 + kR}, kR);
  return w;
}

struct Escape {
  std::size_t removed, removed_nonfinite, left;
  double max_travel;  // largest max_speed() * dt seen, in units of R
  Monitor mon;
};

Escape fire(double dt, const Vec3& velocity, std::int64_t steps) {
  World w = small_world(dt);
  w.add_particle({0, 0, 0.01}, kR, velocity);
  w.prepare();
  Monitor mon(w, w.config().domain, energy_scale(w, -0.04));
  double travel = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    w.step();
    mon.sample(w, k % 10 == 0);
    travel = std::max(travel, w.max_speed() * w.dt() / kR);
  }
  return {w.removed(), w.removed_nonfinite(), w.particles().size(), travel, mon};
}

}  // namespace

TEST_CASE("stability: a particle fired at 1000 m/s leaves the domain, is removed and reported", "[stability]") {
  const double dt = reference_dt(kR, test_material(0.5, 0.3));
  for (const Vec3 v : {Vec3{1000, 0, 0}, Vec3{0, 0, 1000}, Vec3{-600, 500, 600}}) {
    const Escape e = fire(dt, v, 20000);
    INFO("velocity " << v.x << ", " << v.y << ", " << v.z << ": removed " << e.removed << ", left " << e.left
                     << ", largest travel per step " << e.max_travel << " R");
    CHECK(e.removed == 1);
    CHECK(e.removed_nonfinite == 0);
    CHECK(e.left == 24);
    CHECK(e.max_travel > 1);  // 1000 m/s at this step is ~4.8 R per step: the World does report it
    // The 24 others rest on the floor (energy bound of the suite; the escaped
    // particle's energy leaves with it, so the total only falls).
    check_invariants(e.mon, kEnergyBound, "escape at 1000 m/s");
  }
}

TEST_CASE("stability: an escaping particle does not make the run's memory grow", "[stability]") {
  const double dt = reference_dt(kR, test_material(0.5, 0.3));
  // Warm up with the same world and no escape, so that one-off allocations
  // (the runtime, the first grid) are already in the peak.
  fire(dt, {0, 0, 0}, 2000);
  const long before = peak_rss_kb();
  // 1000 m/s for 20000 steps would be 190 m away: a grid over the particles'
  // bounding box would need ~(190 m / 1 cm)^3 cells.
  const Escape e = fire(dt, {1000, 0, 0}, 20000);
  // And a step so large that it lands 1 km out in one step.
  const Escape far = fire(1.0, {1000, 0, 0}, 3);
  const long after = peak_rss_kb();
  INFO("peak RSS " << before << " kB before, " << after << " kB after");
  figure("escape: peak RSS %ld kB before, %ld kB after (+%ld kB)", before, after, after - before);
  CHECK(e.removed == 1);
  CHECK(far.removed >= 1);
#ifdef TINYDEM_STABILITY_ASAN
  WARN("AddressSanitizer build: the peak-RSS bound is not checked (grew " << after - before << " kB)");
#else
  CHECK(after - before < 4 * 1024);  // less than 4 MB
#endif
}
