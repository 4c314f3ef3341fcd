// Particles that start overlapping: pairs and a small cluster generated with
// overlaps up to 30% of the radius, and coincident centres (dist = 0, spec
// section 3: no normal, must not give NaN). They must push apart without
// gaining more kinetic energy than the elastic energy they started with
// (energies().elastic after World::prepare()).
#include <catch2/catch.hpp>

#include "solver/timestep.hpp"
#include "stability.hpp"

using namespace tinydem;
using namespace tinydem::test;
using namespace tinydem::stability;

namespace {

// Bound on (max E - E0) / E0 for these cases, E0 = the initial elastic
// energy (+ kinetic energy, zero here): 3e-2 at the reference step. Why:
// released from rest, a contact starts and ends where semi-implicit Euler's
// first-order error term (dt v . F) vanishes (v = 0 at the start, F = 0 at
// separation), so the energy a pair leaves with is off by O(dt^2) only; but
// from 30% overlap the pair separates in just 5 steps of the reference step
// (the contact is stiff there), so the constant is large: measured 1.7-2.3%
// at the reference step, 0.4-0.7% at half of it, 0.09-0.15% at a quarter.
// The tests assert the bound and that halving dt cuts the gain to less than
// half of it (0.25 would be exact second order; measured 0.22-0.42, the
// separation taking only 5-12 steps).
constexpr double kOverlapBound = 3e-2;

WorldConfig free_config(double restitution, double mu, double R, double dt_factor = 1) {
  Material m = test_material(restitution, mu);
  if (mu == 0) m.rolling_friction = m.twisting_friction = 0;
  WorldConfig c = test_config(m, dt_factor * reference_dt(R, m));
  c.domain = {{-1, -1, -1}, {1, 1, 1}};
  return c;
}

// Runs until no contact is left (and at least `min_steps`), sampling every step.
void run_apart(World& w, Monitor& mon, std::int64_t max_steps, std::int64_t min_steps = 100) {
  for (std::int64_t k = 0; k < max_steps; ++k) {
    w.step();
    mon.sample(w);
    if (k >= min_steps && w.energies().contacts == 0) return;
  }
}

double kinetic(const World& w) {
  const Energies e = w.energies();
  return e.kinetic + e.rotational;
}

struct Released {
  double elastic0, kinetic_end;
};

// Checks one overlapping start: no NaN, energy bound, everything apart.
Released release(World& w, const char* label) {
  w.prepare();
  const Energies e0 = w.energies();
  REQUIRE(e0.elastic > 0);
  Monitor mon(w, {{-1, -1, -1}, {1, 1, 1}}, e0.elastic + e0.kinetic + e0.rotational);
  run_apart(w, mon, 200000);
  check_invariants(mon, kOverlapBound, label);
  CHECK(w.energies().contacts == 0);  // they did separate
  CHECK(w.removed() == 0);
  const double K = kinetic(w);
  CHECK(K <= (e0.elastic + e0.kinetic + e0.rotational) * (1 + kOverlapBound));
  figure("%s: initial overlap/R %.3f, elastic0 %.4e J, kinetic after %.4e J (ratio %.5f)", label,
         e0.max_overlap_ratio, e0.elastic, K, K / e0.elastic);
  return {e0.elastic, K};
}

}  // namespace

TEST_CASE("stability: pairs overlapping by up to 30% of the radius push apart without gaining energy",
          "[stability]") {
  const double R = 0.003;
  for (const double ratio : {0.1, 0.2, 0.3}) {
    for (const double e_n : {1.0, 0.5}) {
      for (const double r2 : {R, 0.5 * R}) {  // equal radii, and 2:1
        const double mu = e_n == 1.0 ? 0.0 : 0.5;
        double gain[2] = {0, 0};
        for (const int halvings : {0, 1}) {
          World w(free_config(e_n, mu, std::min(R, r2), halvings ? 0.5 : 1.0));
          const double delta = ratio * std::min(R, r2);
          w.add_particle({0, 0, 0}, R, {}, {0, 0, 30});
          w.add_particle({R + r2 - delta, 0.2 * delta, 0}, r2, {}, {0, -20, 0});
          const std::string label = "pair, overlap " + std::to_string(ratio) + " R, e_n " + std::to_string(e_n) +
                                    ", radii 1:" + std::to_string(R / r2) + (halvings ? ", dt_ref/2" : ", dt_ref");
          const Released out = release(w, label.c_str());
          gain[halvings] = out.kinetic_end / out.elastic0 - 1;
          if (e_n == 1.0) CHECK(out.kinetic_end >= (1 - kOverlapBound) * out.elastic0);  // elastic: all of it comes back
        }
        if (e_n == 1.0) {
          INFO("energy gained: " << gain[0] << " at the reference step, " << gain[1] << " at half of it");
          CHECK(gain[1] < 0.5 * gain[0]);  // falls faster than first order (measured 0.22-0.42)
        }
      }
    }
  }
}

TEST_CASE("stability: a 3x3x3 cluster overlapping by 30% of the radius pushes apart without gaining energy",
          "[stability]") {
  const double R = 0.003, spacing = 2 * R - 0.3 * R;  // face neighbours overlap by 0.3 R
  for (const double e_n : {1.0, 0.5}) {
    const double mu = e_n == 1.0 ? 0.0 : 0.5;
    World w(free_config(e_n, mu, R));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) w.add_particle({(i - 1) * spacing, (j - 1) * spacing, (k - 1) * spacing}, R);
    w.prepare();
    CHECK(w.energies().max_overlap_ratio == Approx(0.3));
    CHECK(w.energies().contacts == 54);
    const Released out = release(w, e_n == 1.0 ? "cluster 3x3x3, overlap 0.3 R, e_n 1" : "cluster 3x3x3, overlap 0.3 R, e_n 0.5");
    if (e_n == 1.0) CHECK(out.kinetic_end >= (1 - kOverlapBound) * out.elastic0);
  }
}

// Coincident centres start at an overlap of R_i + R_j: 2 R for equal radii,
// 3 R_small for 2:1. The pair separates in 3 steps of the reference step, so
// the second-order energy gain of the release (see kOverlapBound) is larger:
// measured 7.3% at the reference step, 1.6% at half of it, 0.38% at a
// quarter. Bound: 0.1 at the reference step, and halving dt must more than
// halve the gain.
constexpr double kCoincidentBound = 0.1;

TEST_CASE("stability: particles with coincident centres separate without NaN or energy gain", "[stability]") {
  const double R = 0.003;
  for (const double e_n : {1.0, 0.5}) {
    for (const double r2 : {R, 0.5 * R}) {
      const double mu = e_n == 1.0 ? 0.0 : 0.5;
      double gain[2] = {0, 0};
      for (const int halvings : {0, 1}) {
        World w(free_config(e_n, mu, std::min(R, r2), halvings ? 0.5 : 1.0));
        w.add_particle({0.001, -0.002, 0.003}, R, {}, {5, 0, 0});
        w.add_particle({0.001, -0.002, 0.003}, r2);
        const std::string label = "coincident centres, e_n " + std::to_string(e_n) + ", radii 1:" +
                                  std::to_string(R / r2) + (halvings ? ", dt_ref/2" : ", dt_ref");
        w.prepare();
        const Energies e0 = w.energies();
        CHECK(e0.contacts == 1);
        REQUIRE(std::isfinite(e0.elastic));
        REQUIRE(e0.elastic > 0);
        Monitor mon(w, {{-1, -1, -1}, {1, 1, 1}}, e0.elastic + e0.rotational);
        run_apart(w, mon, 200000);
        check_invariants(mon, kCoincidentBound, label.c_str());
        CHECK(w.energies().contacts == 0);
        const Particles& p = w.particles();
        CHECK(norm(p.x[0] - p.x[1]) >= R + r2);  // apart along the fallback normal
        gain[halvings] = kinetic(w) / (e0.elastic + e0.rotational) - 1;
        figure("%s: elastic0 %.4e J, energy gained on separation %.4e", label.c_str(), e0.elastic, gain[halvings]);
      }
      if (e_n == 1.0) {
        INFO("energy gained: " << gain[0] << " at the reference step, " << gain[1] << " at half of it");
        CHECK(gain[0] < kCoincidentBound);
        CHECK(gain[1] < 0.5 * gain[0]);
      } else {
        CHECK(gain[0] < 0);
      }
    }
  }
}

TEST_CASE("stability: a particle centred on a zero-thickness triangle leaves along its normal without NaN",
          "[stability]") {
  const double R = 0.003;
  WorldConfig c = free_config(0.5, 0.5, R);
  Mesh mesh;
  mesh.groups.push_back({});
  Element t;
  t.shape = Shape::Triangle;
  t.v = {Vec3{-0.01, -0.01, 0}, Vec3{0.01, -0.01, 0}, Vec3{0, 0.01, 0}, Vec3{}};  // normal +z
  mesh.elements.push_back(t);
  World w(c, mesh);
  w.add_particle({0, 0, 0}, R);  // the centre lies in the triangle: dist = 0
  w.prepare();
  const Energies e0 = w.energies();
  CHECK(e0.contacts == 1);
  Monitor mon(w, {{-1, -1, -1}, {1, 1, 1}}, e0.elastic);
  run_apart(w, mon, 200000);
  check_invariants(mon, kOverlapBound, "centre on a triangle");
  CHECK(w.particles().x[0].z >= R);     // pushed out along the face normal, fully
  CHECK(w.particles().v[0].z > 0);
  CHECK(kinetic(w) <= e0.elastic * (1 + kOverlapBound));
}
