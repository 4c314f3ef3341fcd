// The settling benchmark (docs/performance.md): 5 mm spheres at rest on a
// loose simple cubic lattice (12 mm spacing) in a closed box of six walls,
// settling into columns, then resting; about one contact per sphere.
//   bench_settle [nx ny nz] [steps] [options]
//     --effects LIST    comma-separated effects (default rotation,sliding,rolling,mesh;
//                       "all" = every effect, drag with water's viscosity)
//     --poly RMIN RMAX  radii from RMIN to RMAX (m) instead of 5 mm, lattice spacing 2.1 RMAX
//     --dt SECONDS      the time step (default 1.5e-4 s)
//     --plain           the straightforward per-pair and per-particle loops (WorldConfig::batched = false)
//     --no-orientation  do not track the spheres' orientations (WorldConfig::orientation = false), as
//                       LIGGGHTS' fix nve/sphere does not
//     --liggghts DIR    also write DIR/box.stl (the six walls) and DIR/atoms.data (the lattice)
//                       for the LIGGGHTS twin (bench/liggghts/settle.in), then run as usual
//   SKIN=METRES       environment: the neighbour-list skin (default 1/4 of the smallest radius)
// Prints one line of key value pairs: particles, threads, million
// particle-steps per second of the settling and bed phases, rebuilds
// (settling+bed), pairs, contacts, the peak resident set (bytes, getrusage),
// the heap and the solver's memory by part (World::memory()), a hash of the
// final state (x, v, w, q bits), which is equal between runs exactly when the
// results are, and one of the motion alone (x, v, w: equal with and without
// --no-orientation).
#include <omp.h>
#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "solver/world.hpp"

using namespace tinydem;

namespace {

Element rect(const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  return e;
}

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "bench_settle: %s\nusage: bench_settle [nx ny nz] [steps] [--effects LIST] [--poly RMIN RMAX] "
                       "[--dt S] [--plain] [--no-orientation] [--liggghts DIR]\n", why);
  std::exit(2);
}

unsigned parse_effects(const std::string& list) {
  if (list == "all") return kAllEffects;
  unsigned e = 0;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string name = list.substr(pos, comma - pos);
    const unsigned bit = effect_from_name(name);
    if (!bit) usage(("unknown effect '" + name + "'").c_str());
    e |= bit;
    pos = comma + 1;
  }
  return e;
}

// Radii between r_min and r_max by a golden-ratio sequence over the lattice
// index: spread evenly, the same in every run and in the LIGGGHTS data file.
double radius_of(std::size_t index, double r_min, double r_max) {
  const double phi = 0.6180339887498949;
  const double u = std::fmod(double(index) * phi, 1.0);
  return r_min + (r_max - r_min) * u;
}

void write_stl(const std::string& path, const Mesh& mesh) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) usage(("cannot write " + path).c_str());
  std::fprintf(f, "solid box\n");
  for (const Element& e : mesh.elements) {
    const Vec3 n = face_normal(e);
    const int tri[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (const auto& t : tri) {
      std::fprintf(f, " facet normal %.17g %.17g %.17g\n  outer loop\n", n.x, n.y, n.z);
      for (int k : t) std::fprintf(f, "   vertex %.17g %.17g %.17g\n", e.v[k].x, e.v[k].y, e.v[k].z);
      std::fprintf(f, "  endloop\n endfacet\n");
    }
  }
  std::fprintf(f, "endsolid box\n");
  std::fclose(f);
}

// LIGGGHTS read_data, atom_style granular: id type diameter density x y z.
void write_atoms(const std::string& path, const Particles& p, const Box& domain, double density) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) usage(("cannot write " + path).c_str());
  std::fprintf(f, "tinydem bench_settle lattice\n\n%zu atoms\n1 atom types\n\n", p.size());
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", domain.lo.x,
               domain.hi.x, domain.lo.y, domain.hi.y, domain.lo.z, domain.hi.z);
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2 * p.R[i], density, p.x[i].x, p.x[i].y,
                 p.x[i].z);
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);  // as the tinydem executable does: large arrays stay mapped
  std::vector<std::string> pos;
  unsigned effects = kRotation | kSliding | kRolling | kMesh;
  double r_min = 0.005, r_max = 0.005;
  bool batched = true, orientation = true;
  double dt = 1.5e-4;
  std::string liggghts_dir;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--effects" && a + 1 < argc) {
      effects = parse_effects(argv[++a]);
    } else if (arg == "--poly" && a + 2 < argc) {
      r_min = std::atof(argv[++a]);
      r_max = std::atof(argv[++a]);
      if (!(r_min > 0 && r_max >= r_min)) usage("--poly needs 0 < RMIN <= RMAX");
    } else if (arg == "--dt" && a + 1 < argc) {
      dt = std::atof(argv[++a]);
      if (!(dt > 0)) usage("--dt needs a positive step");
    } else if (arg == "--plain") {
      batched = false;
    } else if (arg == "--no-orientation") {
      orientation = false;
    } else if (arg == "--liggghts" && a + 1 < argc) {
      liggghts_dir = argv[++a];
    } else if (!arg.empty() && arg[0] != '-') {
      pos.push_back(arg);
    } else {
      usage(("unknown option " + arg).c_str());
    }
  }
  if (pos.size() != 0 && pos.size() != 3 && pos.size() != 4) usage("give nx ny nz, optionally steps");
  const int nx = pos.size() >= 3 ? std::atoi(pos[0].c_str()) : 20, ny = pos.size() >= 3 ? std::atoi(pos[1].c_str()) : 20,
            nz = pos.size() >= 3 ? std::atoi(pos[2].c_str()) : 25;
  const int steps = pos.size() == 4 ? std::atoi(pos[3].c_str()) : 5000;
  if (nx < 1 || ny < 1 || nz < 1 || steps < 1) usage("nx, ny, nz and steps must be positive");

  const double spacing = r_max == r_min ? 0.012 : 2.1 * r_max;  // 12 mm for the default 5 mm spheres
  WorldConfig c;
  c.material.density = 1000;
  c.material.young = 1e6;
  c.material.poisson = 0.3;
  c.material.restitution = 0.5;
  c.material.sliding_friction = 0.3;
  c.material.rolling_friction = 0.3;
  c.material.twisting_friction = 0.2;
  if (effects & kDrag) c.material.viscosity = 1e-3;  // water
  c.wall = c.material;
  c.wall.young = std::numeric_limits<double>::infinity();
  c.dt = dt;
  c.effects = effects;
  c.batched = batched;
  c.orientation = orientation;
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
  std::size_t index = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        w.add_particle({(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing},
                       radius_of(index++, r_min, r_max));
  w.prepare();  // the first list build (and the skin) before the clock starts
  if (!liggghts_dir.empty()) {
    write_stl(liggghts_dir + "/box.stl", mesh);
    write_atoms(liggghts_dir + "/atoms.data", w.particles(), c.domain, c.material.density);
    FILE* f = std::fopen((liggghts_dir + "/box.in").c_str(), "w");
    if (!f) usage("cannot write box.in");
    std::fprintf(f, "variable lx equal %.17g\nvariable ly equal %.17g\nvariable lz equal %.17g\n"
                    "variable skin equal %.17g\n", hi.x, hi.y, hi.z, w.skin());
    std::fclose(f);
  }

  const double n = double(w.particles().size());
  auto time = [&](int s) {
    const auto t0 = std::chrono::steady_clock::now();
    w.steps(s);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const double t_settle = time(steps);
  const std::int64_t rebuilds_settle = w.rebuilds();
  const double t_bed = time(steps);
  const Energies rested = w.energies();
  const World::Memory mem = w.memory();
  rusage usage_now{};
  getrusage(RUSAGE_SELF, &usage_now);
  std::printf("particles %.0f threads %d settle %.3f bed %.3f rebuilds %lld+%lld pairs %zu contacts %zu "
              "removed %zu kinetic %.4g rss %ld heap %zu solver %zu (particles %zu lists %zu springs %zu bins %zu blocks %zu scratch %zu) hash %016llx motion %016llx\n",
              n, omp_get_max_threads(), n * steps / t_settle * 1e-6, n * steps / t_bed * 1e-6,
              (long long)rebuilds_settle, (long long)(w.rebuilds() - rebuilds_settle), w.pair_count(),
              rested.contacts, w.removed(), rested.kinetic + rested.rotational, usage_now.ru_maxrss * 1024L,
              std::size_t(mallinfo2().uordblks + mallinfo2().hblkhd), mem.total(), mem.particles, mem.pair_lists,
              mem.springs, mem.bins, mem.blocks, mem.rebuild_scratch, (unsigned long long)state_hash(w.particles()),
              (unsigned long long)state_hash(w.particles(), false));
  return 0;
}
