#include "study_bed.hpp"

#include <algorithm>
#include <cmath>

#include "solver/timestep.hpp"
#include "study_worlds.hpp"

namespace tinydem::study {

namespace {

constexpr double kSpacing = 2.2 * kBeadRmax;  // lattice spacing, m
constexpr double kGravity = 9.81;

Material material(const BedSpec& s) {
  Material m = bead_material();
  m.young = s.young;
  m.viscosity = s.viscosity;
  return m;
}
int layers(const BedSpec& s) { return (s.n + s.per_side * s.per_side - 1) / (s.per_side * s.per_side); }
double width(const BedSpec& s) { return s.per_side * kSpacing; }
double mean_cube() {  // <R^3> for radii uniform in [a, b]
  const double a = kBeadRmin, b = kBeadRmax;
  return (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
}

}  // namespace

BedSpec bed_for(bool quick) {
  BedSpec s;
  s.n = quick ? 300 : 800;
  s.per_side = quick ? 5 : 7;
  s.duration = quick ? 0.3 : 0.4;
  return s;
}

double bed_reference_dt(const BedSpec& s) { return reference_dt(kBeadRmin, material(s)); }

double bed_contact_time(const BedSpec& s) {
  const Material m = material(s);
  Material wall = m;
  wall.young = std::numeric_limits<double>::infinity();
  const double v = std::sqrt(2 * kGravity * layers(s) * kSpacing);
  return hertz_contact_time(sphere_mass(m.density, kBeadRmin), kBeadRmin, effective_young(m, wall), v);
}

Box bed_region(const BedSpec& s) {
  const double margin = 2.5 * kBeadRmax, W = width(s);
  const double height = s.n * 4.0 / 3.0 * M_PI * mean_cube() / (0.6 * W * W);  // at a packing fraction of 0.6
  return {{margin, margin, margin}, {W - margin, W - margin, std::max(2 * margin, height - margin)}};
}

BedResult run_bed(const BedSpec& s, const Progress& progress) {
  const double W = width(s), H = (layers(s) + 1) * kSpacing;
  WorldConfig c;
  c.material = material(s);
  c.wall = c.material;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.gravity = {0, 0, -kGravity};
  c.dt = s.dt > 0 ? s.dt : bed_reference_dt(s);
  c.effects = s.effects | kMesh;
  c.domain = {{-0.2 * W, -0.2 * W, -0.2 * W}, {1.2 * W, 1.2 * W, 1.5 * H}};
  c.skin = s.skin;
  c.radius_min = kBeadRmin;
  c.radius_max = kBeadRmax;
  c.block_size = s.block_size;
  c.sort_interval = s.sort_interval;
  c.parallel_min = 0;  // the dials sweep checks these beds on two threads
  auto w = std::make_shared<World>(c, box_mesh({0, 0, 0}, {W, W, H}, false));
  Rng rng(s.seed);
  for (int k = 0; k < s.n; ++k) {
    const int i = k % s.per_side, j = (k / s.per_side) % s.per_side, l = k / (s.per_side * s.per_side);
    const double R = kBeadRmin + (kBeadRmax - kBeadRmin) * rng.uniform();
    const double jx = 0.05 * kSpacing * (2 * rng.uniform() - 1), jy = 0.05 * kSpacing * (2 * rng.uniform() - 1);
    const Vec3 v{0.05 * (2 * rng.uniform() - 1), 0.05 * (2 * rng.uniform() - 1), 0.05 * (2 * rng.uniform() - 1)};
    w->add_particle({(i + 0.5) * kSpacing + jx, (j + 0.5) * kSpacing + jy, (l + 0.5) * kSpacing}, R, v);
  }
  w->prepare();
  BedResult r;
  r.dt = c.dt;
  const std::int64_t total = std::max<std::int64_t>(1, std::llround(s.duration / c.dt));
  const std::int64_t every = std::max<std::int64_t>(1, std::llround(1e-3 / c.dt));
  bool finite = true;
  for (std::int64_t k = 0; k < total && finite; k += every) {
    const std::int64_t n = std::min(every, total - k);
    w->steps(n);
    const Energies e = w->energies();
    finite = std::isfinite(e.total());
    r.max_overlap = std::max(r.max_overlap, e.max_overlap_ratio);
    if (progress) progress(double(k + n) / double(total));
  }
  const Energies e = w->energies();
  const double m_mean = 4.0 / 3.0 * M_PI * c.material.density * mean_cube();
  const double R_mean = 0.5 * (kBeadRmin + kBeadRmax);
  r.final_overlap = e.max_overlap_ratio;
  r.contacts = e.contacts;
  r.kinetic = (e.kinetic + e.rotational) / (std::max<std::size_t>(1, e.particles) * m_mean * kGravity * R_mean);
  r.packing_fraction = packing_fraction(w->particles(), bed_region(s), kBeadRmin / 5);
  r.steps = w->step_count();
  r.rebuilds = w->rebuilds();
  r.removed = w->removed();
  r.tunnelling_steps = w->tunnelling_steps();
  r.ok = finite && r.removed == 0 && r.max_overlap < 0.5;
  if (s.keep_world) r.world = w;
  return r;
}

}  // namespace tinydem::study
