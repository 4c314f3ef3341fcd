// The accuracy study (docs/accuracy.md): reduced sweeps run in
// process and their physics asserted (orders of convergence, energy drift,
// no missed contact), and `tinydem study` end to end.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "child_process.hpp"
#include "scenes/study/bed.hpp"
#include "scenes/study/box.hpp"
#include "scenes/study/impact.hpp"
#include "scenes/study/table.hpp"
#include "scenes/study/worlds.hpp"
#include "solver/timestep.hpp"

using namespace tinydem;
using namespace tinydem::study;
using namespace tinydem_test;

namespace {

ImpactSpec impact(double restitution, bool wall, double v_t = 0) {
  ImpactSpec s;
  s.material = bead_material();
  s.material.restitution = restitution;
  s.R = kBeadRmin;
  s.wall = wall;
  if (v_t > 0) {
    s.v_t = v_t;
    s.material.sliding_friction = 0.1;
  }
  return s;
}

double rel(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

// Relative errors of one quantity at dt = t_c / divisor, the mean over four
// places in its step where the contact begins (as the study does: a single
// one leaves a jagged curve, the phase moving with dt).
template <class Get>
std::vector<double> errors(ImpactSpec s, const std::vector<double>& divisors, Get get) {
  const double ref = get(exact_impact(s));
  std::vector<double> e;
  for (double d : divisors) {
    s.dt = closed_contact_time(s) / d;
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      s.phase = k / 4.0;
      const ImpactResult r = run_impact(s);
      REQUIRE(r.ok);
      sum += rel(get(r), ref) / 4;
    }
    e.push_back(sum);
  }
  return e;
}

std::vector<double> steps_of(const std::vector<double>& divisors) {
  std::vector<double> x;
  for (double d : divisors) x.push_back(1 / d);
  return x;
}

void check_shrinking(const std::vector<double>& e) {
  for (std::size_t k = 1; k < e.size(); ++k) CHECK(e[k] < e[k - 1]);
}

const std::vector<double> kDivisors = {100, 200, 400, 800};

}  // namespace

TEST_CASE("study: the order fit recovers a power law, and skips round-off", "[study]") {
  std::vector<double> x, y;
  for (double h : {1e-3, 2e-3, 4e-3, 8e-3, 0.5}) {
    x.push_back(h);
    y.push_back(3 * std::pow(h, 1.5));
  }
  y[0] = 1e-14;  // below the floor: not fitted
  const OrderFit f = fit_order(x, y, 0.01);
  CHECK(f.points == 3);
  CHECK(f.order == Approx(1.5).epsilon(1e-9));
  CHECK(std::isnan(fit_order(x, y, 0.003).order));  // fewer than 3 points
}

TEST_CASE("study: the sampled packing fraction of scattered spheres is their volume over the box's", "[study]") {
  // 150 non-overlapping spheres inside a 3 cm cube at random places: the
  // fraction of sample points they cover, at the study's spacing R_min / 5,
  // against the sum of their volumes.
  const double L = 0.03;
  Particles p;
  Rng rng(3);
  double volume = 0;
  while (p.size() < 150) {
    const double R = kBeadRmin + (kBeadRmax - kBeadRmin) * rng.uniform();
    const Vec3 x{R + (L - 2 * R) * rng.uniform(), R + (L - 2 * R) * rng.uniform(), R + (L - 2 * R) * rng.uniform()};
    bool free = true;
    for (std::size_t j = 0; j < p.size() && free; ++j) free = norm(p.x[j] - x) > R + p.R[j];
    if (!free) continue;
    p.push_back(x, R, 2500, {}, {}, {}, std::uint32_t(p.size()));
    volume += 4.0 / 3.0 * M_PI * R * R * R;
  }
  const double exact = volume / (L * L * L);
  REQUIRE(exact > 0.25);
  CHECK(packing_fraction(p, {{0, 0, 0}, {L, L, L}}, kBeadRmin / 5) == Approx(exact).epsilon(0.01));
}

TEST_CASE("study: the model's exact impacts agree with the closed forms of docs/physics.md section 11", "[study]") {
  for (bool wall : {true, false}) {
    const ImpactSpec s = impact(1.0, wall);
    const ImpactResult ex = exact_impact(s);
    // 2.87 in docs/physics.md section 11 is the rounded constant of the Hertz contact time.
    CHECK(ex.contact_time == Approx(closed_contact_time(s)).epsilon(0.002));
    CHECK(ex.max_overlap == Approx(closed_max_overlap(s)).epsilon(1e-6));
    CHECK(ex.restitution == Approx(1.0).epsilon(1e-6));
  }
  // Damping calibrated to e_n reproduces it (docs/physics.md section 16: to 1e-7).
  CHECK(exact_impact(impact(0.5, true)).restitution == Approx(0.5).epsilon(1e-5));
  // Gross sliding: the tangential impulse is mu (1+e) m v_n exactly; the spin
  // differs from the rigid-body 5/2 mu (1+e) v_n / R by the lever arm R - delta/2.
  const ImpactSpec ob = impact(1.0, true, 5.0);
  const ImpactResult ex = exact_impact(ob);
  CHECK(ex.tangential == Approx(closed_tangential(ob)).epsilon(1e-6));
  CHECK(ex.spin < closed_spin(ob));
  CHECK(ex.spin == Approx(closed_spin(ob)).epsilon(closed_max_overlap(ob) / ob.R));
}

TEST_CASE("study: elastic impacts converge at second order in dt", "[study]") {
  // Semi-implicit Euler with forces of position only is the Stoermer-Verlet
  // scheme with velocities at half steps: second order. Expected order 2,
  // asserted within 0.3, and every halving of dt lowers the error.
  for (bool wall : {true, false}) {
    const ImpactSpec s = impact(1.0, wall);
    const std::vector<double> e = errors(s, kDivisors, [](const ImpactResult& r) { return r.contact_time; });
    INFO((wall ? "wall" : "pair") << ": contact time errors " << e[0] << " " << e[1] << " " << e[2] << " " << e[3]);
    check_shrinking(e);
    CHECK(fit_order(steps_of(kDivisors), e, 1).order == Approx(2).margin(0.3));
  }
  // Oblique impact in gross sliding: the friction mu |F_n| depends on the
  // position only too. The spin (an impulse of a time-symmetric scheme)
  // converges a little faster than 2 (2.4 measured): at least 1.7 asserted.
  const ImpactSpec s = impact(1.0, true, 5.0);
  const std::vector<double> e = errors(s, kDivisors, [](const ImpactResult& r) { return r.spin; });
  INFO("spin errors " << e[0] << " " << e[1] << " " << e[2] << " " << e[3]);
  check_shrinking(e);
  CHECK(fit_order(steps_of(kDivisors), e, 1).order > 1.7);
}

TEST_CASE("study: damped impacts converge at first order in dt", "[study]") {
  // The dashpot uses the velocity at the start of the step, half a step away
  // from the staggered velocity of the scheme: first order. Expected order 1,
  // asserted within 0.3.
  for (bool wall : {true, false}) {
    const ImpactSpec s = impact(0.5, wall);
    const std::vector<double> tc = errors(s, kDivisors, [](const ImpactResult& r) { return r.contact_time; });
    const std::vector<double> e = errors(s, kDivisors, [](const ImpactResult& r) { return r.restitution; });
    INFO((wall ? "wall" : "pair") << ": contact time errors " << tc[0] << " " << tc[3] << ", restitution " << e[0]
                                  << " " << e[3]);
    check_shrinking(tc);
    check_shrinking(e);
    CHECK(fit_order(steps_of(kDivisors), tc, 1).order == Approx(1).margin(0.3));
    CHECK(fit_order(steps_of(kDivisors), e, 1).order == Approx(1).margin(0.3));
  }
  const std::vector<double> spin = errors(impact(0.5, true, 5.0), kDivisors, [](const ImpactResult& r) { return r.spin; });
  INFO("spin errors " << spin[0] << " " << spin[3]);
  check_shrinking(spin);
  CHECK(fit_order(steps_of(kDivisors), spin, 1).order == Approx(1).margin(0.3));
}

TEST_CASE("study: energy of an elastic box stays bounded and its error shrinks with dt", "[study]") {
  BoxSpec s;
  s.n = 60;
  s.duration = 0.02;
  const double t_c = box_contact_time(s);
  std::vector<double> e;
  for (double d : {20.0, 40.0, 80.0}) {
    s.dt = t_c / d;
    const BoxResult r = run_box(s);
    REQUIRE(r.ok);
    CHECK(r.collisions > 100);  // many collisions, not a few
    e.push_back(r.max_error);
  }
  INFO("largest relative energy errors " << e[0] << " " << e[1] << " " << e[2]);
  CHECK(e[0] < 0.02);
  // The largest error (during contacts) is first order: halving dt halves it.
  CHECK(e[1] / e[0] == Approx(0.5).margin(0.15));
  CHECK(e[2] / e[1] == Approx(0.5).margin(0.15));
}

TEST_CASE("study: the skin sweep misses no contact (bitwise equal to a rebuild every step)", "[study]") {
  BedSpec s;
  s.n = 150;
  s.per_side = 5;
  s.duration = 0.05;
  s.keep_world = true;
  s.skin = 1e-300;
  const BedResult every = run_bed(s);
  REQUIRE(every.ok);
  CHECK(every.rebuilds >= every.steps);
  CHECK(every.max_overlap > 0.005);  // the beads have landed: contacts to miss
  for (double skin : {0.05, 0.25, 1.0}) {
    s.skin = skin * kBeadRmin;
    const BedResult r = run_bed(s);
    INFO("skin " << skin << " R_min: " << r.rebuilds << " rebuilds in " << r.steps << " steps");
    CHECK(r.rebuilds < r.steps / 3);
    CHECK(same_state(*r.world, *every.world));
  }
}

TEST_CASE("tinydem study --quick writes the tables and plots, and bad flags exit 2", "[study]") {
  TempDir tmp;
  const std::string out = tmp.path("study");
  const Run r = run_tinydem({"study", "--quick", "--out", out}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("estimated"));
  for (const char* name : {"dt_impacts", "dt_impact_references", "dt_orders", "dt_energy", "dt_bed", "stiffness",
                           "effects", "skin", "dials", "scenes"}) {
    const fs::path csv = fs::path(out) / (std::string(name) + ".csv");
    INFO(csv);
    REQUIRE(fs::is_regular_file(csv));
    const std::string text = slurp(csv);
    CHECK(std::count(text.begin(), text.end(), '\n') >= (std::string(name) == "scenes" ? 1 : 3));
  }
  CHECK(fs::is_regular_file(fs::path(out) / "summary.txt"));
  CHECK_THAT(slurp(fs::path(out) / "scenes.csv"), Catch::Contains("marble_run") && Catch::Contains("spin ratio"));
  CHECK_THAT(slurp(fs::path(out) / "skin.csv"), !Catch::Contains(",no"));  // every skin identical
  CHECK_THAT(r.out, Catch::Contains("no missed contact"));
  if (std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0)
    for (const char* name : {"dt_impacts_elastic", "dt_impacts_damped", "dt_impacts_cost", "dt_energy", "dt_bed", "stiffness_overlap",
                             "stiffness_bulk", "effects", "skin", "dials"}) {
      const fs::path png = fs::path(out) / (std::string(name) + ".png");
      INFO(png);
      CHECK(fs::file_size(png) > 1000);
      CHECK(slurp(png).substr(1, 3) == "PNG");
    }

  check_one_line_error(run_tinydem({"study", "--bogus"}, tmp.dir), 2, {"study", "--bogus"});
  check_one_line_error(run_tinydem({"study", "--only", "dt,nonsense"}, tmp.dir), 2, {"--only", "nonsense"});
  check_one_line_error(run_tinydem({"study", "--out"}, tmp.dir), 2, {"--out", "expected a value"});
}

TEST_CASE("tinydem study without gnuplot: one line says so, the CSVs are written", "[study]") {
  TempDir tmp;
  const std::string out = tmp.path("study");
  const Run r = run_tinydem({"study", "--quick", "--only", "skin", "--out", out}, tmp.dir, {"PATH=/nonexistent"});
  REQUIRE(r.exited);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("gnuplot"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1 + 1);  // that line and the sweep's start (not a tty)
  CHECK(fs::is_regular_file(fs::path(out) / "skin.csv"));
  CHECK(!fs::exists(fs::path(out) / "skin.png"));
}
