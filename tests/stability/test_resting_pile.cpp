// A pile left resting for a long time must come to rest and stay there:
// its kinetic energy decays below 1e-9 of the potential-energy scale
// (sum m g R) and nothing creeps by more than 1e-6 R per 1e5 steps.
// The default run settles 40 particles for 1e5 steps and then watches them
// for 2e5 steps (a few seconds); TINYDEM_LONG=1 (scripts/test.sh --long)
// watches them for 1e6 steps instead.
#include <catch2/catch.hpp>

#include <vector>

#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;

namespace {

constexpr double kRmin = 0.002, kRmax = 0.003;
constexpr std::int64_t kWindow = 100000;  // creep is measured per this many steps

std::vector<Vec3> positions_by_id(const World& w) {
  const Particles& p = w.particles();
  std::vector<Vec3> x(p.size() + w.removed());
  for (std::size_t i = 0; i < p.size(); ++i) x.at(p.id[i]) = p.x[i];
  return x;
}

struct Rest {
  double kinetic_ratio = 0;  // (kinetic + rotational) / sum m g R at the end
  double worst_creep = 0;    // largest displacement over one window, in units of R_min
  std::int64_t steps = 0;
};

Rest settle_and_watch(double restitution, std::int64_t watch_steps, const char* label) {
  const Material m = test_material(restitution, 0.5);
  WorldConfig c = test_config(m, reference_dt(kRmin, m), kAllEffects & ~kDrag);
  c.gravity = {0, 0, -9.81};
  const Vec3 lo{0, 0, 0}, hi{0.02, 0.02, 0.04};
  c.domain = {{-0.01, -0.01, -0.01}, {0.03, 0.03, 0.05}};
  World w(c, open_box(lo, hi));
  add_random_particles(w, 40, {lo, {0.02, 0.02, 0.035}}, kRmin, kRmax, 0.0, 11);
  w.prepare();
  REQUIRE(w.particles().size() == 40);
  Monitor mon(w, open_box_container(lo, hi), energy_scale(w, lo.z));
  const double mgR = mgR_scale(w);

  mon.run(w, kWindow, 10);  // settling
  Rest r;
  std::vector<Vec3> before = positions_by_id(w);
  for (std::int64_t done = 0; done < watch_steps; done += kWindow) {
    mon.run(w, kWindow, 10);
    const std::vector<Vec3> after = positions_by_id(w);
    for (std::size_t k = 0; k < after.size(); ++k) r.worst_creep = std::max(r.worst_creep, norm(after[k] - before[k]) / kRmin);
    before = after;
    r.steps += kWindow;
  }
  const Energies e = w.energies();
  r.kinetic_ratio = (e.kinetic + e.rotational) / mgR;
  check_invariants(mon, kEnergyBound, label);
  CHECK(w.removed() == 0);
  figure("%s: %lld steps at rest, kinetic/(sum m g R) = %.3e, worst creep %.3e R per %lld steps", label,
         static_cast<long long>(r.steps), r.kinetic_ratio, r.worst_creep, static_cast<long long>(kWindow));
  return r;
}

std::int64_t watch_steps() { return long_runs() ? 1000000 : 200000; }

}  // namespace

static void check_rests(double e_n) {
  const std::string label = "resting pile, e_n = " + std::to_string(e_n);
  const Rest r = settle_and_watch(e_n, watch_steps(), label.c_str());
  INFO("after " << r.steps << " steps: kinetic / sum m g R = " << r.kinetic_ratio << ", worst creep "
                << r.worst_creep << " R per " << kWindow << " steps");
  CHECK(r.kinetic_ratio < 1e-9);
  CHECK(r.worst_creep < 1e-6);
}

TEST_CASE("stability: a resting pile comes to rest and does not creep (e_n = 0.5)", "[stability]") {
  check_rests(0.5);
}

// Light damping. With the tangential springs advanced after the force
// (forward Euler, see test_extreme_parameters.cpp) this pile never came to
// rest at the reference step: after 1e5 + 2e5 steps its kinetic energy was
// still 1.2e-4 of sum m g R and particles moved up to 0.64 R per 1e5 steps.
// With the springs advanced before the force it rests (8.9e-29, 3e-11 R).
TEST_CASE("stability: a resting pile comes to rest and does not creep (e_n = 0.9)", "[stability]") {
  check_rests(0.9);
}
