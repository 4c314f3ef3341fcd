#include "study_impact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/particles.hpp"
#include "solver/timestep.hpp"
#include "solver/world.hpp"

namespace tinydem::study {

namespace {

Material rigid_wall(const Material& m) {
  Material w = m;
  w.young = std::numeric_limits<double>::infinity();
  return w;
}

double mass(const ImpactSpec& s) { return sphere_mass(s.material.density, s.R); }
double m_eff(const ImpactSpec& s) { return s.wall ? mass(s) : mass(s) / 2; }
double R_eff(const ImpactSpec& s) { return s.wall ? s.R : s.R / 2; }
double E_eff(const ImpactSpec& s) {
  return s.wall ? effective_young(s.material, rigid_wall(s.material)) : effective_young(s.material, s.material);
}

}  // namespace

double closed_contact_time(const ImpactSpec& s) { return hertz_contact_time(m_eff(s), R_eff(s), E_eff(s), s.v_n); }
double closed_max_overlap(const ImpactSpec& s) { return hertz_max_overlap(m_eff(s), R_eff(s), E_eff(s), s.v_n); }
double closed_spin(const ImpactSpec& s) {
  return 2.5 * s.material.sliding_friction * (1 + s.material.restitution) * s.v_n / s.R;
}
double closed_tangential(const ImpactSpec& s) {
  return s.v_t - s.material.sliding_friction * (1 + s.material.restitution) * s.v_n;
}

ImpactResult run_impact(const ImpactSpec& s) {
  WorldConfig c;
  c.material = s.material;
  c.wall = rigid_wall(s.material);
  c.gravity = {0, 0, 0};
  c.dt = s.dt;
  c.effects = s.effects | (s.wall ? kMesh : 0u);
  c.domain = {{-1, -1, -1}, {1, 1, 1}};
  const double gap = 1e-3 * s.R + s.phase * s.v_n * s.dt;
  Mesh mesh;
  if (s.wall) {
    Element e;
    e.shape = Shape::Rectangle;
    e.v = {Vec3{-0.5, -0.5, 0}, Vec3{0.5, -0.5, 0}, Vec3{0.5, 0.5, 0}, Vec3{-0.5, 0.5, 0}};
    mesh.elements.push_back(e);
    mesh.groups.push_back({});
  }
  World w(c, mesh);
  if (s.wall) {
    w.add_particle({-0.2, 0, s.R + gap}, s.R, {s.v_t, 0, -s.v_n});
  } else {
    w.add_particle({0, 0, s.R + gap / 2}, s.R, {0, 0, -s.v_n / 2});
    w.add_particle({0, 0, -s.R - gap / 2}, s.R, {0, 0, s.v_n / 2});
  }
  const Particles& p = w.particles();
  auto upper = [&]() -> std::size_t { return p.id[0] == 0 ? 0 : 1; };  // the solver may reorder
  auto overlap = [&]() {
    return s.wall ? s.R - p.x[0].z : 2 * s.R - norm(p.x[0] - p.x[1]);
  };
  ImpactResult r;
  const double t_c = closed_contact_time(s);
  const std::int64_t max_steps = static_cast<std::int64_t>(std::ceil(20 * (t_c + gap / s.v_n) / s.dt)) + 100;
  double previous = overlap(), t_in = 0, t_out = 0;
  bool touched = false, separated = false, through = false;
  for (std::int64_t k = 0; k < max_steps && !separated; ++k) {
    w.step();
    const double d = overlap();
    if (!std::isfinite(d)) break;
    const double t = w.time();
    if (!touched && d > 0) {
      touched = true;
      t_in = t - s.dt * d / (d - previous);
    } else if (touched && d <= 0) {
      separated = true;
      t_out = t - s.dt * d / (d - previous);
    }
    r.max_overlap = std::max(r.max_overlap, d);
    if (s.wall && p.x[0].z < 0) through = true;
    previous = d;
  }
  r.steps = w.step_count();
  r.contact_time = t_out - t_in;
  if (s.wall) {
    r.restitution = p.v[0].z / s.v_n;
    r.spin = p.w[0].y;
    r.tangential = p.v[0].x;
  } else {
    const std::size_t a = upper(), b = 1 - a;
    r.restitution = (p.v[a].z - p.v[b].z) / s.v_n;
    r.spin = p.w[a].y;
  }
  r.ok = separated && !through && w.particles().size() == (s.wall ? 1u : 2u) &&
         std::isfinite(r.restitution + r.spin + r.tangential + r.max_overlap);
  return r;
}

ImpactResult exact_impact(const ImpactSpec& s) {
  const double m_star = m_eff(s), R_star = R_eff(s);
  const double k_coeff = 4.0 / 3.0 * E_eff(s) * std::sqrt(R_star);  // k_n = k_coeff sqrt(delta)
  const double beta = damping_ratio(s.material.restitution);
  const double mu = s.material.sliding_friction;
  auto force = [&](double d, double dd) {  // F_n along n; dd = d delta/dt
    if (d <= 0) return 0.0;
    const double k_n = k_coeff * std::sqrt(d);
    return k_n * d + beta * std::sqrt(5 * m_star * k_n) * dd;
  };
  const double h = closed_contact_time(s) / 200000;
  double d = 0, dd = s.v_n, t = 0;
  double impulse = 0, angular = 0;  // integral of |F_n| dt and of (R - delta/2) |F_n| dt
  ImpactResult r;
  for (int k = 0; k < 10000000; ++k) {
    const double F0 = std::fabs(force(d, dd)), arm0 = s.R - d / 2;
    const double k1x = dd, k1v = -force(d, dd) / m_star;
    const double k2x = dd + 0.5 * h * k1v, k2v = -force(d + 0.5 * h * k1x, dd + 0.5 * h * k1v) / m_star;
    const double k3x = dd + 0.5 * h * k2v, k3v = -force(d + 0.5 * h * k2x, dd + 0.5 * h * k2v) / m_star;
    const double k4x = dd + h * k3v, k4v = -force(d + h * k3x, dd + h * k3v) / m_star;
    const double d_new = d + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double dd_new = dd + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (d_new <= 0 && k > 0) {  // out of contact within this step: interpolate the crossing
      const double frac = d / (d - d_new);
      impulse += 0.5 * frac * h * F0;  // |F_n| -> 0 at delta = 0
      angular += 0.5 * frac * h * F0 * arm0;
      t += frac * h;
      dd = dd + frac * (dd_new - dd);
      break;
    }
    const double F1 = std::fabs(force(d_new, dd_new)), arm1 = s.R - d_new / 2;
    impulse += 0.5 * h * (F0 + F1);
    angular += 0.5 * h * (F0 * arm0 + F1 * arm1);
    d = d_new;
    dd = dd_new;
    t += h;
    r.max_overlap = std::max(r.max_overlap, d);
  }
  const double m = mass(s), I = 0.4 * m * s.R * s.R;
  r.contact_time = t;
  r.restitution = -dd / s.v_n;
  if (s.wall && s.v_t > 0) {
    r.spin = mu * angular / I;
    r.tangential = s.v_t - mu * impulse / m;
  }
  r.ok = true;
  return r;
}

}  // namespace tinydem::study
