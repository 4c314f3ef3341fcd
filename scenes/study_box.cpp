#include "study_box.hpp"

#include <algorithm>
#include <cmath>

#include "solver/timestep.hpp"
#include "solver/world.hpp"
#include "study_worlds.hpp"

namespace tinydem::study {

namespace {
Material elastic(const BoxSpec& s) {
  Material m = bead_material();
  m.young = s.young;
  m.restitution = 1.0;
  m.sliding_friction = m.rolling_friction = m.twisting_friction = 0;
  return m;
}
constexpr double kRmean = 0.5 * (kBeadRmin + kBeadRmax);
}  // namespace

double box_contact_time(const BoxSpec& s) {
  const Material m = elastic(s);
  return hertz_contact_time(sphere_mass(m.density, kRmean) / 2, kRmean / 2, effective_young(m, m),
                            std::sqrt(2.0) * s.speed);
}

BoxResult run_box(const BoxSpec& s, const Progress& progress) {
  // <R^3> of radii uniform in [a, b] is (b^4 - a^4) / (4 (b - a)).
  const double a = kBeadRmin, b = kBeadRmax;
  const double solid = s.n * 4.0 / 3.0 * M_PI * (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
  const double L = std::cbrt(solid / s.solid_fraction);
  WorldConfig c;
  c.material = elastic(s);
  c.wall = c.material;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.gravity = {0, 0, 0};
  c.dt = s.dt;
  c.effects = kMesh;  // frictionless: rotation would never be driven
  c.domain = {{-0.1 * L, -0.1 * L, -0.1 * L}, {1.1 * L, 1.1 * L, 1.1 * L}};
  c.radius_min = a;
  c.radius_max = b;
  World w(c, box_mesh({0, 0, 0}, {L, L, L}, true));
  Rng rng(s.seed);
  for (int placed = 0, tries = 0; placed < s.n && tries < 1000 * s.n; ++tries) {
    const double R = a + (b - a) * rng.uniform();
    const Vec3 x{R + (L - 2 * R) * rng.uniform(), R + (L - 2 * R) * rng.uniform(), R + (L - 2 * R) * rng.uniform()};
    // A random direction: uniform in z and in azimuth.
    const double cz = 2 * rng.uniform() - 1, phi = 2 * M_PI * rng.uniform(), sz = std::sqrt(1 - cz * cz);
    if (!w.is_free(x, R)) continue;
    w.add_particle(x, R, s.speed * Vec3{sz * std::cos(phi), sz * std::sin(phi), cz});
    ++placed;
  }
  w.prepare();
  const double E0 = w.energies().total();
  const std::int64_t total = std::max<std::int64_t>(1, std::llround(s.duration / s.dt));
  const std::int64_t every = std::max<std::int64_t>(1, total / 1000);
  const double t_c = box_contact_time(s);
  BoxResult r;
  double E = E0, contact_time_sum = 0;
  bool finite = true;
  for (std::int64_t k = 0; k < total && finite; k += every) {
    const std::int64_t n = std::min(every, total - k);
    w.steps(n);
    const Energies e = w.energies();
    E = e.total();
    finite = std::isfinite(E);
    r.max_error = std::max(r.max_error, std::fabs(E - E0) / E0);
    contact_time_sum += double(e.contacts) * n * s.dt;
    if (progress) progress(double(k + n) / double(total));
  }
  r.final_error = (E - E0) / E0;
  r.collisions = contact_time_sum / t_c;
  r.steps = w.step_count();
  r.removed = w.removed();
  r.tunnelling_steps = w.tunnelling_steps();
  r.ok = finite && r.removed == 0 && std::isfinite(r.max_error);
  if (!r.ok) r.max_error = r.final_error = std::numeric_limits<double>::infinity();
  return r;
}

}  // namespace tinydem::study
