// The calibration behind a run's estimate: 1,500 beads of the scene's radii
// and materials (in turn, so that a scene of several runs the force loops
// that look each contact's law up) settling into an open box of five
// walls, with the scene's effects, step and skin, and one more bead
// crossing the space above them at the scene's impact speed; stepped 300
// times untimed so that contacts form, then 300 times timed. And one
// picture of the bed (after a first that compiles the shaders), drawn and
// encoded as a run draws its frames.
#include "scenes/cli/run_estimate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "render/png.hpp"
#include "render/renderer.hpp"
#include "solver/world.hpp"

namespace tinydem {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Element wall(const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  return e;
}

// An open box [lo, hi] of five rectangles.
Mesh open_box(const Vec3& lo, const Vec3& hi) {
  Mesh mesh;
  mesh.groups.push_back({});
  const Vec3 a{lo.x, lo.y, lo.z}, b{hi.x, lo.y, lo.z}, d{lo.x, hi.y, lo.z};
  mesh.elements.push_back(wall(a, b, d));
  mesh.elements.push_back(wall(a, d, {lo.x, lo.y, hi.z}));
  mesh.elements.push_back(wall({hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, lo.z}));
  mesh.elements.push_back(wall(a, {lo.x, lo.y, hi.z}, b));
  mesh.elements.push_back(wall({lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}));
  return mesh;
}

}  // namespace

RunSize run_size(const Simulation& sim) {
  const Scene& s = sim.scene();
  RunSize r;
  r.particles = s.particles.size();
  for (const SpawnSpec& sp : s.spawns) r.particles += static_cast<std::size_t>(std::max(0, sp.count));
  r.duration = s.duration;
  r.steps = sim.total_steps();
  r.frames = s.frames;
  return r;
}

MachineSpeed measure_machine_speed(const Simulation& sim, int width, int height) {
  const StepEstimates& e = sim.estimates();
  WorldConfig c = sim.world().config();
  const double r_lo = e.r_min > 0 ? e.r_min : 0.002, r_hi = std::max(r_lo, e.r_max);
  const double r = 0.5 * (r_lo + r_hi);
  const Vec3 lo{-14 * r, -14 * r, 0}, hi{14 * r, 14 * r, 36 * r};
  c.domain = {{-60 * r, -60 * r, -10 * r}, {60 * r, 60 * r, 80 * r}};
  c.radius_min = r_lo;
  c.radius_max = r_hi;
  c.dt = e.dt > 0 ? e.dt : c.dt;
  c.effects |= kMesh;
  World w(c, open_box(lo, hi));
  // The step is the scene's (estimate_steps: the smallest over its materials).
  const unsigned materials = static_cast<unsigned>(w.material_count());
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int placed = 0, tries = 0; placed < 1500 && tries < 200000; ++tries) {
    const double R = r_lo + (r_hi - r_lo) * u(rng);
    const Vec3 x{lo.x + R + (hi.x - lo.x - 2 * R) * u(rng), lo.y + R + (hi.y - lo.y - 2 * R) * u(rng),
                 lo.z + R + (hi.z - lo.z - 2 * R) * u(rng)};
    if (!w.is_free(x, R)) continue;
    w.add_particle(x, R, {0.1 * (2 * u(rng) - 1), 0.1 * (2 * u(rng) - 1), -0.2}, {}, {}, 0,
                   static_cast<unsigned>(placed) % materials);
    ++placed;
  }
  // The fastest bead: across the space above the box, as far as 600 steps take it.
  const double v = std::max(0.2, e.impact_speed);
  w.add_particle({-0.5 * v * 600 * c.dt, 0, hi.z + 10 * r}, r, {v, 0, 0}, {});
  w.prepare();
  w.steps(300);
  const std::int64_t timed = 300;
  auto t0 = std::chrono::steady_clock::now();
  w.steps(timed);
  MachineSpeed speed;
  speed.particle_steps_per_second = double(timed) * double(w.particles().size()) / std::max(1e-9, seconds_since(t0));

  render::RenderSettings s;
  s.width = width;
  s.height = height;
  s.camera.frame = {lo, hi};
  s.title = "calibration";
  const Mesh& mesh = w.mesh();
  render::Renderer renderer(s);  // once per run: not counted
  render::FrameInput f;
  const Particles& p = w.particles();
  f.x = p.x;
  f.R = p.R;
  f.q = p.q;
  f.v = p.v;
  f.id = p.id;
  f.mesh = &mesh;
  renderer.render(f);  // the first picture compiles the shaders
  t0 = std::chrono::steady_clock::now();
  const std::vector<std::uint8_t> png = render::encode_png(renderer.render(f));
  speed.seconds_per_picture = seconds_since(t0);
  return speed;
}

double estimate_seconds(const RunSize& size, const MachineSpeed& speed, bool pictures) {
  double t = 0;
  if (speed.particle_steps_per_second > 0)
    t += double(size.steps) * double(size.particles) / speed.particle_steps_per_second;
  if (pictures) t += (size.frames + 1) * speed.seconds_per_picture;
  return t;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 100) return std::to_string(std::max(1L, s)) + " s";
  return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
}

}  // namespace tinydem
