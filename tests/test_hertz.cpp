// Normal impacts against the closed forms of docs/physics.md section 11 and against an
// independent high-accuracy integration of the same contact law.
#include <catch2/catch.hpp>
#include <cmath>

#include "solver/material.hpp"
#include "solver/timestep.hpp"
#include "solver/world.hpp"

using namespace tinydem;

namespace {

Material glass(double restitution) {
  Material m;
  m.density = 2500;
  m.young = 1e8;
  m.poisson = 0.3;
  m.restitution = restitution;
  m.sliding_friction = 0.3;
  m.rolling_friction = 0.1;
  m.twisting_friction = 0.2;
  return m;
}

WorldConfig free_space(const Material& m, double dt) {
  WorldConfig c;
  c.material = m;
  c.wall = m;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.gravity = {0, 0, 0};
  c.dt = dt;
  c.effects = kAllEffects;
  c.domain = {{-1, -1, -1}, {1, 1, 1}};
  return c;
}

Mesh floor_at_zero() {
  Mesh mesh;
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {Vec3{-0.5, -0.5, 0}, Vec3{0.5, -0.5, 0}, Vec3{0.5, 0.5, 0}, Vec3{-0.5, 0.5, 0}};
  mesh.elements.push_back(e);
  mesh.groups.push_back({});
  return mesh;
}

struct Impact {
  double contact_time = 0;
  double max_overlap = 0;
  double rebound_speed = 0;  // normal relative speed after the contact
};

// Runs until the bodies separate; overlap(w) and normal_speed(w) read the world.
template <class Overlap, class Speed>
Impact run_impact(World& w, Overlap overlap, Speed normal_speed) {
  Impact out;
  std::int64_t steps_in_contact = 0;
  bool touched = false;
  for (int k = 0; k < 10000000; ++k) {
    w.step();
    const double d = overlap(w);
    if (d > 0) {
      touched = true;
      ++steps_in_contact;
      out.max_overlap = std::max(out.max_overlap, d);
    } else if (touched) {
      break;
    }
  }
  out.contact_time = steps_in_contact * w.dt();
  out.rebound_speed = normal_speed(w);
  return out;
}

// Two equal spheres approaching head-on at relative speed v.
Impact sphere_sphere(const Material& m, double R, double v, double dt) {
  World w(free_space(m, dt));
  w.add_particle({0, 0, R + 1e-9}, R, {0, 0, -v / 2});
  w.add_particle({0, 0, -R - 1e-9}, R, {0, 0, v / 2});
  auto ids = [&](const World& ww, int which) {
    const Particles& p = ww.particles();
    return p.id[0] == std::uint32_t(which) ? 0 : 1;
  };
  return run_impact(
      w,
      [&](const World& ww) {
        const Particles& p = ww.particles();
        return p.R[0] + p.R[1] - norm(p.x[0] - p.x[1]);
      },
      [&](const World& ww) {
        const Particles& p = ww.particles();
        return p.v[ids(ww, 0)].z - p.v[ids(ww, 1)].z;
      });
}

// A sphere falling onto a rigid wall at speed v.
Impact sphere_wall(const Material& m, double R, double v, double dt) {
  World w(free_space(m, dt), floor_at_zero());
  w.add_particle({0, 0, R + 1e-9}, R, {0, 0, -v});
  return run_impact(
      w, [&](const World& ww) { return ww.particles().R[0] - ww.particles().x[0].z; },
      [&](const World& ww) { return ww.particles().v[0].z; });
}

// The same contact law, integrated independently with classical RK4 at a
// tiny step: m* delta'' = -(k_n delta + c_n delta'), k_n and c_n of docs/physics.md section 4.
double reference_restitution(double m_eff, double R_eff, double E_eff, double e_n, double v) {
  const double beta = damping_ratio(e_n);
  auto accel = [&](double d, double dd) {
    if (d <= 0) return 0.0;
    const double k_n = 4.0 / 3.0 * E_eff * std::sqrt(R_eff * d);
    const double c_n = beta * std::sqrt(5 * m_eff * k_n);
    return -(k_n * d + c_n * dd) / m_eff;
  };
  const double h = hertz_contact_time(m_eff, R_eff, E_eff, v) / 200000;
  double d = 0, dd = v;
  for (int k = 0; k < 10000000; ++k) {
    const double k1x = dd, k1v = accel(d, dd);
    const double k2x = dd + 0.5 * h * k1v, k2v = accel(d + 0.5 * h * k1x, dd + 0.5 * h * k1v);
    const double k3x = dd + 0.5 * h * k2v, k3v = accel(d + 0.5 * h * k2x, dd + 0.5 * h * k2v);
    const double k4x = dd + h * k3v, k4v = accel(d + h * k3x, dd + h * k3v);
    d += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    dd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // Contact ends where the force vanishes or the overlap does, whichever
    // comes first in the model (the force may turn attractive: docs/physics.md section 6).
    if (d <= 0 && dd < 0) break;
  }
  return -dd / v;
}

}  // namespace

TEST_CASE("elastic Hertz impact, sphere on sphere: contact time and overlap within 1%", "[hertz]") {
  const Material m = glass(1.0);
  const double R = 0.01, v = 1.0;
  const double m_eff = sphere_mass(m.density, R) / 2, R_eff = R / 2;
  const double E_eff = effective_young(m, m);
  REQUIRE(E_eff == Approx(m.young / (2 * (1 - m.poisson * m.poisson))).epsilon(1e-14));
  const double t_c = hertz_contact_time(m_eff, R_eff, E_eff, v);
  const double delta_max = hertz_max_overlap(m_eff, R_eff, E_eff, v);
  const Impact got = sphere_sphere(m, R, v, t_c / 500);
  CHECK(got.contact_time == Approx(t_c).epsilon(0.01));
  CHECK(got.max_overlap == Approx(delta_max).epsilon(0.01));
  CHECK(got.rebound_speed == Approx(v).epsilon(0.005));  // e_n = 1: elastic
}

TEST_CASE("elastic Hertz impact, sphere on rigid wall: contact time and overlap within 1%", "[hertz]") {
  const Material m = glass(1.0);
  const double R = 0.005, v = 2.0;
  Material rigid = m;
  rigid.young = std::numeric_limits<double>::infinity();
  const double E_eff = effective_young(m, rigid);
  REQUIRE(E_eff == Approx(m.young / (1 - m.poisson * m.poisson)).epsilon(1e-14));
  const double m_eff = sphere_mass(m.density, R), R_eff = R;
  const double t_c = hertz_contact_time(m_eff, R_eff, E_eff, v);
  const double delta_max = hertz_max_overlap(m_eff, R_eff, E_eff, v);
  const Impact got = sphere_wall(m, R, v, t_c / 500);
  CHECK(got.contact_time == Approx(t_c).epsilon(0.01));
  CHECK(got.max_overlap == Approx(delta_max).epsilon(0.01));
  CHECK(got.rebound_speed == Approx(v).epsilon(0.005));
}

TEST_CASE("restitution: measured rebound against the model's exact solution and against e_n", "[hertz]") {
  const double R = 0.005, v = 1.0;
  for (double e_n : {0.1, 0.5, 0.9}) {
    const Material m = glass(e_n);
    Material rigid = m;
    rigid.young = std::numeric_limits<double>::infinity();
    const double m_eff = sphere_mass(m.density, R), E_eff = effective_young(m, rigid);
    const double t_c = hertz_contact_time(m_eff, R, E_eff, v);
    const Impact got = sphere_wall(m, R, v, t_c / 500);
    const double e_measured = got.rebound_speed / v;
    const double e_exact = reference_restitution(m_eff, R, E_eff, e_n, v);
    INFO("e_n = " << e_n << ", measured " << e_measured << ", exact for the model " << e_exact);
    CHECK(e_measured == Approx(e_exact).epsilon(0.01));
    // The damping law reproduces e_n to within a few percent (docs report it).
    CHECK(e_measured == Approx(e_n).epsilon(0.1));
  }
}

TEST_CASE("restitution does not depend on impact speed", "[hertz]") {
  const Material m = glass(0.5);
  const double R = 0.005, dt = 2e-7;
  const double e1 = sphere_wall(m, R, 0.5, dt).rebound_speed / 0.5;
  const double e2 = sphere_wall(m, R, 2.0, dt).rebound_speed / 2.0;
  CHECK(e1 == Approx(e2).epsilon(0.01));
}

TEST_CASE("time-step estimates match their formulas", "[hertz]") {
  const Material m = glass(0.5);
  const double R = 0.001;
  CHECK(reference_dt(R, m) == Approx(R * std::sqrt(m.density * (1 - 0.09) / m.young)));
  // About 0.17 of the Rayleigh time for nu = 0.3 (docs/physics.md section 11).
  CHECK(reference_dt(R, m) / rayleigh_time(R, m) == Approx(0.17).epsilon(0.03));
}
