// The course, exercises 01 to 06 (docs/course/): each case runs the page's
// scene the way a student does (tinydem run SCENE --no-render --out DIR
// --set ...), reads the CSV the run writes and checks the page's expected
// result, within the tolerance the page states, against the closed form or
// law the page derives. Never against a number the code printed before.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/child_process.hpp"
#include "tests/csv_table.hpp"

namespace {

using tinydem_test::TempDir;

const double kPi = 3.14159265358979323846;

using tinydem_test::Csv;
using tinydem_test::read_csv;

// summary.csv: measure,quantity,value,unit
double summary_value(const std::string& path, const std::string& measure, const std::string& quantity) {
  std::istringstream in(tinydem_test::slurp(path));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::string m, q, v;
    std::getline(r, m, ',');
    std::getline(r, q, ',');
    std::getline(r, v, ',');
    if (m == measure && q == quantity) return std::stod(v);
  }
  FAIL("no " << measure << "," << quantity << " in " << path);
  return 0;
}

std::string course_scene(const std::string& name) {
  return std::string(TINYDEM_SOURCE_DIR) + "/docs/course/scenes/" + name;
}

// tinydem run SCENE --no-render --out DIR --set ...; requires exit code `code`.
tinydem_test::Run run_scene(const TempDir& tmp, const std::string& scene, const std::string& out,
                            const std::vector<std::string>& sets, int code = 0) {
  std::vector<std::string> args{"run", course_scene(scene), "--no-render", "--out", tmp.path(out)};
  for (const std::string& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const tinydem_test::Run r = tinydem_test::run_tinydem(args, tmp.dir);
  INFO("stdout: " << r.out);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == code);
  return r;
}

// A number printed after `key` on the run's header ("Rayleigh time 0.0001368 s").
double printed_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size()));
}

// The glass bead of the course: rho = 2500, R = 5 mm, nu = 0.3.
const double kRho = 2500, kR = 0.005, kNu = 0.3;
double bead_mass(double R = kR) { return 4.0 / 3.0 * kPi * kRho * R * R * R; }

// Hertz contact time of a sphere on a rigid wall: E* = E/(1 - nu^2), m* = m, R* = R.
double hertz_time_on_wall(double E, double v) {
  const double Es = E / (1 - kNu * kNu), m = bead_mass();
  return 2.868 * std::pow(m * m / (kR * Es * Es * v), 0.2);
}

// Least squares slope and intercept of y against x.
std::pair<double, double> fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {slope, (sy - slope * sx) / n};
}

std::string num(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

std::string vec3(double x, double y, double z) {
  char text[128];
  std::snprintf(text, sizeof text, "[%.9g, %.9g, %.9g]", x, y, z);
  return text;
}

}  // namespace

TEST_CASE("course 01: a run's files, one bead followed by its id, the flow measure's first passage", "[course]") {
  TempDir tmp;
  run_scene(tmp, "01-reading-output.toml", "out", {});
  const std::string out = tmp.path("out");
  const double g = 9.81;
  // Every frame, with the id column, the rows in id order.
  for (int k : {0, 30, 60}) {
    char name[64];
    std::snprintf(name, sizeof name, "/particles%06d.csv", k);
    const Csv f = read_csv(out + name);
    REQUIRE(f.columns.at(0) == "id");
    REQUIRE(f.rows.size() == 3);
    for (int i = 0; i < 3; ++i) CHECK(f.rows[i][0] == i);
  }
  // Bead 1 (thrown at 0.2 m/s from 15 cm) in the frames before it lands, at
  // t < sqrt(2 (0.15 - R) / g) = 0.172 s: the parabola, lower by the
  // semi-implicit Euler step's g dt t / 2 (the page: 16 um at 0.16 s), to 1e-9 m.
  const double dt = 2e-5;
  for (int k = 1; k <= 16; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "/particles%06d.csv", k);
    const Csv f = read_csv(out + name);
    const double t = 0.01 * k;
    const auto& b = f.rows.at(1);
    REQUIRE(b[0] == 1);
    CHECK(std::abs(b[f.col("x")] - 0.2 * t) < 1e-9);
    CHECK(std::abs(b[f.col("z")] - (0.15 - 0.5 * g * t * t - 0.5 * g * dt * t)) < 1e-9);
    CHECK(std::abs(b[f.col("vz")] + g * t) < 1e-9);
  }
  // The probe of bead 1 has its own interval (1 ms): 601 rows, the id column.
  const Csv probe = read_csv(out + "/bead1.csv");
  REQUIRE(probe.columns == std::vector<std::string>{"step", "time", "id", "x", "z", "vx", "vz", "wy"});
  CHECK(probe.rows.size() == 601);
  // At the end bead 1 rolls: w R = v within 1%.
  const auto& last = probe.rows.back();
  CHECK(last[7] * 0.005 == Approx(last[5]).epsilon(0.01));
  // energy.csv: a row per frame. Before the first landing (bead 0 at
  // t = sqrt(2 (0.10 - 0.004) / g) = 0.140 s) the total energy falls by
  // exactly M g^2 dt t / 2 (semi-implicit Euler, M the beads' mass), to 1e-10 J; after, it only falls.
  const Csv energy = read_csv(out + "/energy.csv");
  REQUIRE(energy.rows.size() == 61);
  const auto total = [&](std::size_t k) {
    const auto& r = energy.rows[k];
    return r[energy.col("kinetic")] + r[energy.col("rotational")] + r[energy.col("potential")] +
           r[energy.col("elastic")];
  };
  double M = 0;
  for (double R : {0.004, 0.005, 0.006}) M += bead_mass(R);
  for (std::size_t k = 1; k <= 13; ++k) {
    const double t = energy.rows[k][energy.col("time")];
    CHECK(std::abs(total(k) - (total(0) - 0.5 * M * g * g * dt * t)) < 1e-10);
  }
  CHECK(total(60) < 0.5 * total(0));
  // summary.csv: all three beads pass 5 cm; the first, bead 0, after
  // sqrt(2 (0.10 - 0.05) / g) = 0.1010 s, to the measure's interval (1 ms).
  const std::string summary = out + "/summary.csv";
  CHECK(summary_value(summary, "falling", "passed") == 3);
  CHECK(std::abs(summary_value(summary, "falling", "first_passage") - std::sqrt(2 * 0.05 / g)) <= 0.001);
}

TEST_CASE("course 02: Hertz contact time against impact speed, the -1/5 exponent", "[course]") {
  TempDir tmp;
  const double E = 1e8, dt = 5e-7;
  const std::vector<double> speeds{0.1, 0.5, 3.0};
  std::vector<double> log_v, log_t;
  for (double v : speeds) {
    INFO("v = " << v);
    const std::string out = "v" + num(v);
    run_scene(tmp, "02-hertz-impact.toml", out, {"particle[0].velocity=" + vec3(0, 0, -v)});
    // Contact time: the samples (one per step) at which the floor feels a force, times the step.
    const Csv wall = read_csv(tmp.path(out) + "/wall.csv");
    int touching = 0;
    for (const auto& r : wall.rows) touching += r[wall.col("wall_fz")] != 0;
    const double tc = touching * dt;
    // The page: within 1% of 2.868 (m*^2 / (R* E*^2 v))^(1/5).
    CHECK(tc == Approx(hertz_time_on_wall(E, v)).epsilon(0.01));
    // Elastic: the bead leaves at the speed it came, within 0.1%.
    const Csv impact = read_csv(tmp.path(out) + "/impact.csv");
    CHECK(impact.rows.back()[impact.col("vz")] == Approx(v).epsilon(1e-3));
    log_v.push_back(std::log(v));
    log_t.push_back(std::log(tc));
  }
  // The fitted exponent: -1/5 within 0.005.
  const double exponent = fit_line(log_v, log_t).first;
  CHECK(exponent == Approx(-0.2).margin(0.005));
}

TEST_CASE("course 03: bounce heights fall by e^2 per bounce", "[course]") {
  TempDir tmp;
  for (double e : {0.5, 0.9}) {
    INFO("e = " << e);
    const std::string out = "e" + num(e);
    run_scene(tmp, "03-restitution.toml", out, {"material.restitution=" + num(e)});
    const Csv c = read_csv(tmp.path(out) + "/bounce.csv");
    const std::size_t z = c.col("z"), vz = c.col("vz");
    // Apexes: where vz turns from up to down; the height is that of the bead's bottom.
    std::vector<double> h{0.10};
    for (std::size_t k = 1; k < c.rows.size(); ++k)
      if (c.rows[k - 1][vz] > 0 && c.rows[k][vz] <= 0) h.push_back(c.rows[k - 1][z] - kR);
    REQUIRE(h.size() >= 3);
    // The page: the first two ratios within 1.5% of e^2.
    for (std::size_t k = 1; k <= 2; ++k) CHECK(h[k] / h[k - 1] == Approx(e * e).epsilon(0.015));
  }
}

TEST_CASE("course 04: the time step: the printed times, restitution against dt, the blow-up", "[course]") {
  TempDir tmp;
  const double E = 1e8, G = E / (2 * (1 + kNu)), e = 0.5;
  const double tc = hertz_time_on_wall(E, 1.0);
  const double rayleigh = kPi * kR * std::sqrt(kRho / G) / (0.1631 * kNu + 0.8766);
  // Each bead's restitution: its vertical velocity in the last frame (it came at 1 m/s).
  struct Beads {
    double mean = 0, min = 1e9, max = -1e9;
    std::size_t count = 0;
  };
  const auto beads = [&](const std::string& out) {
    const Csv f = read_csv(tmp.path(out) + "/particles000004.csv");
    Beads b;
    for (double vz : f.column("vz")) {
      b.mean += vz;
      b.min = std::min(b.min, vz);
      b.max = std::max(b.max, vz);
    }
    b.count = f.rows.size();
    if (b.count > 0) b.mean /= double(b.count);
    return b;
  };
  {
    // t_c / 50: the mean within 1% of e, every bead within 2%.
    const auto r = run_scene(tmp, "04-time-step.toml", "fine", {"run.dt=" + num(tc / 50)});
    CHECK(printed_after(r.out, "Rayleigh time ") == Approx(rayleigh).epsilon(1e-3));
    CHECK(printed_after(r.out, "Hertz contact time ") == Approx(tc).epsilon(1e-3));
    const Beads b = beads("fine");
    REQUIRE(b.count == 100);
    CHECK(b.mean == Approx(e).epsilon(0.01));
    CHECK(b.min > 0.98 * e);
    CHECK(b.max < 1.02 * e);
  }
  {
    // t_c / 10: degraded; the mean within 3%, every bead within 5%.
    run_scene(tmp, "04-time-step.toml", "coarse", {"run.dt=" + num(tc / 10)});
    const Beads b = beads("coarse");
    REQUIRE(b.count == 100);
    CHECK(b.mean == Approx(e).epsilon(0.03));
    CHECK(b.min > 0.95 * e);
    CHECK(b.max < 1.05 * e);
  }
  {
    // t_c / 2: blown up: beads leave faster than they came (e > 1), some so
    // fast that they leave the domain through its top and are removed.
    run_scene(tmp, "04-time-step.toml", "blowup", {"run.dt=" + num(tc / 2)});
    const Beads b = beads("blowup");
    CHECK(b.count < 100);
    CHECK(b.max > 1.0);
  }
}

TEST_CASE("course 05: an oblique impact: gross sliding against mu (1 + e) v_n, sticking below the critical angle",
          "[course]") {
  TempDir tmp;
  const double mu = 0.3, e = 0.9, vn = 1.0;
  const double impulse = mu * (1 + e) * vn;       // the tangential velocity change in gross sliding
  const double critical = 3.5 * mu * (1 + e);     // tan(theta_c) = v_t / v_n at the critical angle
  const auto impact = [&](const std::string& out, double vt) {
    run_scene(tmp, "05-oblique-impact.toml", out, {"particle[0].velocity=" + vec3(vt, 0, -vn)});
    const Csv c = read_csv(tmp.path(out) + "/spin.csv");
    return c;
  };
  {
    // Twice the critical ratio: gross sliding.
    const double vt = 2 * critical * vn;
    const Csv c = impact("sliding", vt);
    const auto& last = c.rows.back();
    const double dvt = vt - last[c.col("vx")], w = last[c.col("wy")];
    CHECK(last[c.col("vz")] == Approx(e * vn).epsilon(0.005));
    // The page: the tangential velocity change within 0.5% of mu (1 + e) v_n,
    CHECK(dvt == Approx(impulse).epsilon(0.005));
    // the spin within 1% of 5 mu (1 + e) v_n / (2 R) (the lever arm R - delta/2 makes it 0.2-0.4% less).
    CHECK(w == Approx(2.5 * impulse / kR).epsilon(0.01));
    CHECK(w < 2.5 * impulse / kR);
    // Still sliding as it leaves: the contact point moves forward.
    CHECK(last[c.col("vx")] - w * kR > 0.5 * vt);
  }
  {
    // Just above the critical angle (1.1 times its tangent): gross sliding
    // too, the velocity change within 0.5% of mu (1 + e) v_n.
    const double vt = 1.1 * critical * vn;
    const Csv c = impact("above", vt);
    CHECK(vt - c.rows.back()[c.col("vx")] == Approx(impulse).epsilon(0.005));
  }
  {
    // Half the critical ratio: the contact sticks, the impulse stays below the
    // Coulomb limit by 10% or more, and (tangential compliance, Maw, Barber &
    // Fawcett) the contact point leaves moving backwards.
    const double vt = 0.5 * critical * vn;
    const Csv c = impact("sticking", vt);
    const auto& last = c.rows.back();
    const double dvt = vt - last[c.col("vx")], w = last[c.col("wy")];
    CHECK(dvt < 0.9 * impulse);
    CHECK(dvt > 0);
    CHECK(last[c.col("vx")] - w * kR < 0);
  }
}

TEST_CASE("course 06: rolling down an incline, 5/7 g sin(theta), and sliding beyond tan(theta) = 7/2 mu",
          "[course]") {
  TempDir tmp;
  const double g = 9.81, mu = 0.2;
  for (double degrees : {20.0, 45.0}) {
    INFO("theta = " << degrees);
    const double th = degrees * kPi / 180;
    const std::string out = "t" + std::to_string(static_cast<int>(degrees));
    run_scene(tmp, "06-incline.toml", out,
              {"run.gravity=" + vec3(g * std::sin(th), 0, -g * std::cos(th)), "run.duration=0.15", "run.frames=3"});
    const Csv c = read_csv(tmp.path(out) + "/roll.csv");
    std::vector<double> t, v;
    for (const auto& r : c.rows)
      if (r[c.col("time")] >= 0.02) {
        t.push_back(r[c.col("time")]);
        v.push_back(r[c.col("vx")]);
      }
    REQUIRE(t.size() > 50);
    const double a = fit_line(t, v).first;
    const auto& last = c.rows.back();
    const double ratio = last[c.col("wy")] * kR / last[c.col("vx")];
    if (std::tan(th) < 3.5 * mu) {
      // Rolling without slipping: within 0.5% of 5/7 g sin(theta), w R = v within 0.5%.
      CHECK(a == Approx(5.0 / 7.0 * g * std::sin(th)).epsilon(0.005));
      CHECK(ratio == Approx(1).epsilon(0.005));
    } else {
      // Sliding: within 0.5% of g (sin(theta) - mu cos(theta)), and w R < v.
      CHECK(a == Approx(g * (std::sin(th) - mu * std::cos(th))).epsilon(0.005));
      CHECK(ratio < 0.9);
    }
  }
}
