// The settling benchmark (docs/performance.md): 5 mm spheres on a loose
// simple cubic lattice (12 mm spacing) in a closed box of six walls, each
// given a small random horizontal velocity (up to 2.5 cm/s, from a seed) so
// that the columns the lattice would fall into collapse into a bed of about
// 2.5 contacts per sphere; or (--from) a poured bed from a CSV frame.
// Settling phase, then bed phase.
//   bench_settle [nx ny nz] [steps] [options]
//     --effects LIST    comma-separated effects (default rotation,sliding,rolling,mesh;
//                       "all" = every effect, drag with water's viscosity)
//     --poly RMIN RMAX  radii from RMIN to RMAX (m) instead of 5 mm, lattice spacing 2.1 RMAX
//     --dt SECONDS      the time step (default 1.5e-4 s)
//     --plain           the straightforward per-pair and per-particle loops (WorldConfig::batched = false)
//     --no-orientation  do not track the spheres' orientations (WorldConfig::orientation = false), as
//                       LIGGGHTS' fix nve/sphere does not
//     --seed N          the seed of the horizontal velocities (default 1)
//     --materials N     N materials of the same values, sphere k of material k mod N: the same
//                       results, through the table of laws of several materials (its cost alone)
//     --at-rest         no velocities: the spheres fall as columns, one contact each (a degenerate bed)
//     --from CSV LX LY LZ  the particles of a tinydem CSV frame (x, R, v, w; a poured bed,
//                       bench/pour_bed.sh) in a box of walls from 0 to LX, LY, LZ instead of the lattice
//     --liggghts DIR    also write DIR/box.stl (the six walls), DIR/atoms.data (the particles
//                       with their velocities, type 1; the walls are type 2), DIR/box.in (box and
//                       skin) and DIR/model.in (the material and contact model of the effects on)
//                       for the LIGGGHTS twin (bench/liggghts/settle.in), then run as usual
//   SKIN=METRES       environment: the neighbour-list skin (default 1/4 of the smallest radius)
// Prints one line of key value pairs: particles, threads, million
// particle-steps per second of the settling and bed phases, rebuilds
// (settling+bed), pairs (candidates in the neighbour list), contacts (touching
// pairs and wall touches, at the end), the peak resident set (bytes, getrusage),
// the heap and the solver's memory by part (World::memory()), a hash of the
// final state (x, v, w, q bits), which is equal between runs exactly when the
// results are, and one of the motion alone (x, v, w: equal with and without
// --no-orientation), then touching (pairs in contact) and walls (wall touches).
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

#include "scenes/export/epsd3_rolling.hpp"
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
                       "[--dt S] [--seed N] [--materials N] [--at-rest] [--from CSV LX LY LZ] [--plain] [--no-orientation] [--liggghts DIR]\n", why);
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

// The horizontal velocity of sphere `index`: speed uniform in [0, 2.5 cm/s],
// direction uniform, from splitmix64 of (seed, index): the same in every run
// and in the LIGGGHTS data file.
std::uint64_t splitmix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}
Vec3 jitter_of(std::size_t index, std::uint64_t seed) {
  const std::uint64_t a = splitmix(seed * 0x100000001b3ull + 2 * index), b = splitmix(seed * 0x100000001b3ull + 2 * index + 1);
  const double u = double(a >> 11) * 0x1.0p-53, phi = 2 * M_PI * (double(b >> 11) * 0x1.0p-53);
  const double speed = 0.025 * u;
  return {speed * std::cos(phi), speed * std::sin(phi), 0};
}

struct Row {
  Vec3 x, v, w;
  double R = 0;
};

// A tinydem CSV frame (id,x,y,z,R,vx,vy,vz,q0..q3,wx,wy,wz[,species]): its rows.
std::vector<Row> read_frame(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "r");
  if (!f) usage(("cannot read " + path).c_str());
  std::vector<Row> rows;
  char line[1024];
  if (!std::fgets(line, sizeof line, f) || std::strncmp(line, "id,x,y,z,R,vx,vy,vz", 19) != 0)
    usage((path + ": expected a tinydem CSV frame (header id,x,y,z,R,vx,vy,vz,...)").c_str());
  while (std::fgets(line, sizeof line, f)) {
    double c[15];
    int n = 0;
    char* at = line;
    for (; n < 15; ++n) {
      char* end = nullptr;
      c[n] = std::strtod(at, &end);
      if (end == at) break;
      at = *end == ',' ? end + 1 : end;
    }
    if (n < 15) usage((path + ": a row with fewer than 15 numbers").c_str());
    rows.push_back({{c[1], c[2], c[3]}, {c[5], c[6], c[7]}, {c[12], c[13], c[14]}, c[4]});
  }
  std::fclose(f);
  return rows;
}

// LIGGGHTS read_data, atom_style granular: Atoms (id type diameter density x y z)
// and Velocities (id vx vy vz omegax omegay omegaz).
void write_atoms(const std::string& path, const Particles& p, const Box& domain, double density) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) usage(("cannot write " + path).c_str());
  std::fprintf(f, "tinydem bench_settle lattice\n\n%zu atoms\n2 atom types\n\n", p.size());
  std::fprintf(f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n", domain.lo.x,
               domain.hi.x, domain.lo.y, domain.hi.y, domain.lo.z, domain.hi.z);
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2 * p.R[i], density, p.x[i].x, p.x[i].y,
                 p.x[i].z);
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i)
    std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, p.v[i].x, p.v[i].y, p.v[i].z, p.w[i].x,
                 p.w[i].y, p.w[i].z);
  std::fclose(f);
}

// LIGGGHTS' material and model for the same physics (docs/performance.md,
// "Equal physics"), as variables and fixes for settle.in: particles are
// type 1, the walls type 2 and rigid (a Young's modulus a billion times the
// particles': LIGGGHTS takes no infinity). Sliding: Hertz with tangential
// history (mu_s 0 without sliding). Rolling: epsd3, the rolling model with a
// spring carried from step to step, as tinydem's, with tinydem's stiffness
// and dashpot (scenes/export/epsd3_rolling.hpp, as the exported decks take
// them); docs/physics.md 15.6 says where the two rolling models still differ.
void write_model(const std::string& path, const WorldConfig& c) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) usage(("cannot write " + path).c_str());
  const Material& m = c.material;
  const bool sliding = c.effects & kSliding, rolling = c.effects & kRolling;
  const double mu_s = sliding ? m.sliding_friction : 0.0, mu_r = m.rolling_friction;
  auto pairs = [&](const char* fix, const char* name, double particles, double walls) {
    std::fprintf(f, "fix %s all property/global %s peratomtypepair 2 %.17g %.17g %.17g %.17g\n", fix, name, particles,
                 walls, walls, walls);
  };
  std::fprintf(f, "fix m1 all property/global youngsModulus peratomtype %.17g %.17g\n", m.young, m.young * 1e9);
  std::fprintf(f, "fix m2 all property/global poissonsRatio peratomtype %.17g %.17g\n", m.poisson, m.poisson);
  pairs("m3", "coefficientRestitution", m.restitution, m.restitution);
  pairs("m4", "coefficientFriction", mu_s, mu_s);
  if (rolling) {
    const double beta = damping_ratio(m);
    pairs("m5", "coefficientRollingFriction", mu_r, mu_r);
    std::fprintf(f, "fix m6 all property/global rollingStiffness scalar %.17g\n", epsd3_rolling_stiffness(mu_r));
    pairs("m7", "coefficientRollingViscousDamping", epsd3_rolling_damping(beta, false), epsd3_rolling_damping(beta, true));
  }
  std::fprintf(f, "variable model string \"hertz tangential history%s\"\n", rolling ? " rolling_friction epsd3" : "");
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
  std::string liggghts_dir, from;
  std::uint64_t seed = 1;
  bool at_rest = false;
  int materials = 1;
  Vec3 box;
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
    } else if (arg == "--seed" && a + 1 < argc) {
      seed = std::strtoull(argv[++a], nullptr, 10);
    } else if (arg == "--materials" && a + 1 < argc) {
      materials = std::atoi(argv[++a]);
      if (materials < 1 || materials > int(kMaxMaterials)) usage("--materials needs 1 to 32");
    } else if (arg == "--at-rest") {
      at_rest = true;
    } else if (arg == "--from" && a + 4 < argc) {
      from = argv[++a];
      box = {std::atof(argv[a + 1]), std::atof(argv[a + 2]), std::atof(argv[a + 3])};
      a += 3;
      if (!(box.x > 0 && box.y > 0 && box.z > 0)) usage("--from needs a positive box LX LY LZ");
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
  if (!liggghts_dir.empty() && (effects & (kTwisting | kDrag | kCohesion)))
    usage("--liggghts: the twin has no twisting, drag or cohesion (turn them off with --effects)");
  if (!liggghts_dir.empty() && (!(effects & kRotation) || !(effects & kMesh)))
    usage("--liggghts: the twin has rotation (fix nve/sphere) and the walls (keep rotation and mesh in --effects)");
  const int nx = pos.size() >= 3 ? std::atoi(pos[0].c_str()) : 20, ny = pos.size() >= 3 ? std::atoi(pos[1].c_str()) : 20,
            nz = pos.size() >= 3 ? std::atoi(pos[2].c_str()) : 25;
  const int steps = pos.size() == 4 ? std::atoi(pos[3].c_str()) : 5000;
  if (nx < 1 || ny < 1 || nz < 1 || steps < 1) usage("nx, ny, nz and steps must be positive");

  const double spacing = r_max == r_min ? 0.012 : 2.1 * r_max;  // 12 mm for the default 5 mm spheres
  std::vector<Row> rows;
  if (!from.empty()) {
    rows = read_frame(from);
    if (rows.empty()) usage((from + ": no particles").c_str());
    r_min = r_max = rows[0].R;
    for (const Row& r : rows) r_min = std::min(r_min, r.R), r_max = std::max(r_max, r.R);
  }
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
  if (materials > 1) c.materials.assign(std::size_t(materials), c.material);
  c.dt = dt;
  c.effects = effects;
  c.batched = batched;
  c.orientation = orientation;
  if (const char* skin = std::getenv("SKIN")) c.skin = std::atof(skin);
  const Vec3 hi = from.empty() ? Vec3{nx * spacing, ny * spacing, nz * spacing * 1.05} : box;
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
  if (!from.empty()) {
    for (const Row& r : rows) w.add_particle(r.x, r.R, r.v, r.w, {}, 0, unsigned(index++ % unsigned(materials)));
  } else {
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i, ++index)
          w.add_particle({(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing},
                         radius_of(index, r_min, r_max), at_rest ? Vec3{} : jitter_of(index, seed), {}, {}, 0,
                         unsigned(index % unsigned(materials)));
  }
  w.prepare();  // the first list build (and the skin) before the clock starts
  if (!liggghts_dir.empty()) {
    write_stl(liggghts_dir + "/box.stl", mesh);
    write_atoms(liggghts_dir + "/atoms.data", w.particles(), c.domain, c.material.density);
    FILE* f = std::fopen((liggghts_dir + "/box.in").c_str(), "w");
    if (!f) usage("cannot write box.in");
    std::fprintf(f, "variable lx equal %.17g\nvariable ly equal %.17g\nvariable lz equal %.17g\n"
                    "variable skin equal %.17g\n", hi.x, hi.y, hi.z, w.skin());
    std::fclose(f);
    write_model(liggghts_dir + "/model.in", c);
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
  // The peak resident set of the set-up and the steps: taken before the
  // energies and the contact list below, which this program alone makes
  // (the contact list is a copy of every contact).
  rusage usage_now{};
  getrusage(RUSAGE_SELF, &usage_now);
  const Energies rested = w.energies();
  const World::Memory mem = w.memory();
  std::size_t touching = 0, wall_touching = 0;  // contacts between particles, and with the walls
  for (const ContactReport& r : w.contacts()) ++(r.id_j >= 0 ? touching : wall_touching);
  std::printf("particles %.0f threads %d settle %.3f bed %.3f rebuilds %lld+%lld pairs %zu contacts %zu "
              "removed %zu kinetic %.4g rss %ld heap %zu solver %zu (particles %zu lists %zu springs %zu bins %zu blocks %zu scratch %zu) hash %016llx motion %016llx touching %zu walls %zu\n",
              n, omp_get_max_threads(), n * steps / t_settle * 1e-6, n * steps / t_bed * 1e-6,
              (long long)rebuilds_settle, (long long)(w.rebuilds() - rebuilds_settle), w.pair_count(),
              rested.contacts, w.removed(), rested.kinetic + rested.rotational, usage_now.ru_maxrss * 1024L,
              std::size_t(mallinfo2().uordblks + mallinfo2().hblkhd), mem.total(), mem.particles, mem.pair_lists,
              mem.springs, mem.bins, mem.blocks, mem.rebuild_scratch, (unsigned long long)state_hash(w.particles()),
              (unsigned long long)state_hash(w.particles(), false), touching, wall_touching);
  return 0;
}
