// The settling benchmark of the performance issue: spheres on a loose simple
// cubic lattice in a closed box of six walls, settling, then resting.
//   bench_settle [nx ny nz] [steps] [effects: all|no-rolling|...]
// Prints million particle-steps per second for the settling and bed phases.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "solver/world.hpp"

using namespace tinydem;

namespace {
Element rect(const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  return e;
}
}  // namespace

int main(int argc, char** argv) {
  const int nx = argc > 3 ? std::atoi(argv[1]) : 20, ny = argc > 3 ? std::atoi(argv[2]) : 20,
            nz = argc > 3 ? std::atoi(argv[3]) : 25;
  const int steps = argc > 4 ? std::atoi(argv[4]) : 5000;
  const double R = 0.005, spacing = 0.012;
  WorldConfig c;
  c.material.density = 1000;
  c.material.young = 1e6;
  c.material.poisson = 0.3;
  c.material.restitution = 0.5;
  c.material.sliding_friction = 0.3;
  c.material.rolling_friction = 0.3;
  c.wall = c.material;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.dt = 1.5e-4;
  c.effects = kRotation | kSliding | kRolling | kMesh;
  if (const char* skin = std::getenv("SKIN")) c.skin = std::atof(skin);
  const Vec3 hi{nx * spacing, ny * spacing, nz * spacing * 1.05};
  c.domain = {{-0.01, -0.01, -0.01}, hi + Vec3{0.01, 0.01, 0.01}};
  Mesh mesh;
  mesh.groups.push_back({});
  const Vec3 o{0, 0, 0};
  mesh.elements.push_back(rect(o, {hi.x, 0, 0}, {0, hi.y, 0}));
  mesh.elements.push_back(rect({0, 0, hi.z}, {0, hi.y, hi.z}, {hi.x, 0, hi.z}));
  mesh.elements.push_back(rect(o, {0, hi.y, 0}, {0, 0, hi.z}));
  mesh.elements.push_back(rect({hi.x, 0, 0}, {hi.x, 0, hi.z}, {hi.x, hi.y, 0}));
  mesh.elements.push_back(rect(o, {0, 0, hi.z}, {hi.x, 0, 0}));
  mesh.elements.push_back(rect({0, hi.y, 0}, {hi.x, hi.y, 0}, {0, hi.y, hi.z}));
  World w(c, mesh);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        w.add_particle({(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing}, R);
  const double n = double(w.particles().size());
  auto time = [&](int s) {
    const auto t0 = std::chrono::steady_clock::now();
    w.steps(s);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const double t_settle = time(steps);
  const std::int64_t rebuilds_settle = w.rebuilds();
  const Energies settled = w.energies();
  const double t_bed = time(steps);
  const Energies rested = w.energies();
  std::printf("kinetic energy after settling %.4g J, after the bed phase %.4g J; %zu particles left, %zu removed\n",
              settled.kinetic + settled.rotational, rested.kinetic + rested.rotational, w.particles().size(),
              w.removed());
  std::printf("particles %.0f threads %d  settling %.2f Mps/s  bed %.2f Mps/s  rebuilds %lld + %lld  pairs %zu\n", n,
              omp_get_max_threads(), n * steps / t_settle * 1e-6, n * steps / t_bed * 1e-6,
              (long long)rebuilds_settle, (long long)(w.rebuilds() - rebuilds_settle), w.pair_count());
  return 0;
}
