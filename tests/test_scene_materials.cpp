// Several named materials in a scene file, end to end: [[material]] and
// [[pair]] read into the Scene, the World built from it (its laws, each
// particle's and mesh group's material), a collision with the pair's
// restitution, the bad input, --set and [quick] on the new arrays, one
// [[material]] giving the bits of one [material], the default step of
// the stiffer material, and a restart of a run of two materials.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "solver/material.hpp"
#include "solver/particles.hpp"
#include "scenes/output/restart_file.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"
#include "tests/child_process.hpp"
#include "tests/input_errors.hpp"

using namespace tinydem;
using namespace tinydem_test;

namespace {

const std::string kRun = R"([run]
duration = 0.004
frames = 4
dt = 1e-6
domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]
)";

// glass (material 0) and rubber (material 1), whose pair rebounds with 0.6
// (the rule would give the smaller restitution, 0.8).
const std::string kMaterials = R"(
[[material]]
name = "glass"
density = 2500
young = 5e7
poisson = 0.25
restitution = 0.9
sliding_friction = 0.3

[[material]]
name = "rubber"
density = 1100
young = 1e7
poisson = 0.45
restitution = 0.8
sliding_friction = 0.7
)";

const std::string kPair = R"(
[[pair]]
materials = ["glass", "rubber"]
restitution = 0.6
)";

const std::string kOneMaterial = R"(
[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.5
)";

bool same_law(const ContactLaw& a, const ContactLaw& b) {
  return a.E_eff == b.E_eff && a.G_eff == b.G_eff && a.beta == b.beta && a.shear_damping == b.shear_damping &&
         a.mu_s == b.mu_s && a.mu_r == b.mu_r && a.mu_t == b.mu_t && a.F_n_min == b.F_n_min &&
         a.adhesion == b.adhesion;
}

// The material of each particle of the world, by id.
std::vector<unsigned> materials_by_id(const Simulation& sim) {
  std::vector<unsigned> out;
  for (const ParticleRow& row : sim.table()) {
    if (out.size() <= std::size_t(row.id)) out.resize(std::size_t(row.id) + 1, 99);
    out[std::size_t(row.id)] = row.material;
  }
  return out;
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A restart file of this version (TDMRST06, no measure files) as the format
// before materials (TDMRST05) wrote it: without the material count and the
// particles' materials.
std::string as_format_05(std::string b) {
  REQUIRE(b.rfind("TDMRST06", 0) == 0);
  std::size_t at = 8 + 8 + 4 + 1 + 4 + 4 + 1;  // magic, fingerprint, frame, pictures, size, vtk
  std::uint64_t files = 0;
  std::memcpy(&files, b.data() + at, 8);
  REQUIRE(files == 0);
  at += 8;
  b.erase(at, 4);  // the material count
  std::uint64_t n = 0;
  std::memcpy(&n, b.data() + at, 8);
  at += 3 * (8 + sizeof(Vec3) * n) + (8 + sizeof(Quat) * n) + 3 * (8 + 8 * n) + (8 + 4 * n);  // x v w, q, R inv_m inv_I, id
  std::uint64_t m = 0;
  std::memcpy(&m, b.data() + at, 8);
  REQUIRE(m == n);
  b.erase(at, 8 + n);  // the materials
  b[7] = '5';
  b.resize(b.size() - 8);
  const std::uint64_t sum = fnv1a(b);
  b.append(reinterpret_cast<const char*>(&sum), 8);
  return b;
}

}  // namespace

TEST_CASE("scene materials: [[material]], [[pair]] and material keys make the World's materials and laws",
          "[scene_materials]") {
  TempDir tmp;
  const std::string path = tmp.write("two.toml", kRun + kMaterials + kPair + R"(
[[particle]]
position = [0, 0, 0.02]
radius = 0.005
material = "rubber"

[[particle]]
position = [0.03, 0, 0.02]
radius = 0.005

[[spawn]]
box = [[-0.02, -0.02, 0.04], [0.02, 0.02, 0.06]]
count = 3
radius = 0.004
material = "rubber"

[[spawn]]
box = [[-0.02, -0.02, -0.06], [0.02, 0.02, -0.04]]
count = 2
radius = 0.004

[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, -0.08], [0.05, -0.05, -0.08], [0.05, 0.05, -0.08], [-0.05, 0.05, -0.08]]
material = "glass"

[[mesh]]
builder = "box"
group = "box"
lo = [-0.09, -0.09, -0.09]
hi = [0.09, 0.09, 0.09]
material = "rubber"

[[mesh]]
shape = "triangle"
points = [[0.06, 0.06, 0], [0.08, 0.06, 0], [0.06, 0.08, 0]]
)");
  const Scene s = read_scene(path);
  REQUIRE(s.materials.size() == 2);
  CHECK(s.material_names == std::vector<std::string>{"glass", "rubber"});
  CHECK(s.materials[0].young == 5e7);
  CHECK(s.materials[1].density == 1100);
  CHECK(s.materials[1].twisting_friction == Approx(2.0 / 3.0 * 0.7));  // the [material] default
  CHECK(s.material.young == 5e7);  // the first
  REQUIRE(s.pair_overrides.size() == 1);
  CHECK(s.pair_overrides[0].a == 0);
  CHECK(s.pair_overrides[0].b == 1);
  CHECK(s.pair_overrides[0].restitution == 0.6);
  CHECK(s.pair_overrides[0].sliding < 0);
  CHECK(s.pair_overrides[0].rolling < 0);
  CHECK(s.pair_overrides[0].twisting < 0);
  REQUIRE(s.particles.size() == 2);
  CHECK(s.particles[0].material == 1);
  CHECK(s.particles[1].material == 0);
  CHECK(s.spawns[0].material == 1);
  CHECK(s.spawns[1].material == 0);
  // Group 0 the glass plate, then the box's walls (rubber), then the triangle (the wall material).
  REQUIRE(s.mesh.groups.size() >= 3);
  CHECK(s.mesh.groups.front().material == 1);
  for (std::size_t g = 1; g + 1 < s.mesh.groups.size(); ++g) CHECK(s.mesh.groups[g].material == 2);
  CHECK(s.mesh.groups.back().material == 0);

  Simulation sim(s);
  const World& w = sim.world();
  REQUIRE(w.material_count() == 2);
  CHECK(w.several_laws());
  CHECK(w.pair_law(0, 1).beta == damping_ratio(0.6));
  CHECK(w.pair_law(1, 0).beta == damping_ratio(0.6));
  CHECK(w.pair_law(0, 1).mu_s == 0.3);  // not overridden: the smaller
  CHECK(same_law(w.pair_law(0, 0), make_contact_law(s.materials[0], s.materials[0])));
  CHECK(same_law(w.pair_law(1, 1), make_contact_law(s.materials[1], s.materials[1])));
  // A rubber particle on the glass plate: the pair's law, override included;
  // on the triangle: the legacy wall law.
  CHECK(same_law(w.wall_law(1, 1), w.pair_law(1, 0)));
  CHECK(same_law(w.wall_law(1, 0), make_contact_law(s.materials[1], s.wall)));
  for (std::size_t g = 0; g < s.mesh.groups.size(); ++g) CHECK(w.mesh().groups[g].material == s.mesh.groups[g].material);
  CHECK(materials_by_id(sim) == std::vector<unsigned>{1, 0});
  sim.advance_to(1);  // the spawns place their particles at the first step: rubber, then glass
  CHECK(materials_by_id(sim) == std::vector<unsigned>{1, 0, 1, 1, 1, 0, 0});

  // A pair of one material against itself.
  const Scene self = read_scene(tmp.write("self.toml", kRun + kMaterials + R"(
[[pair]]
materials = ["rubber", "rubber"]
sliding_friction = 0.05

[[particle]]
position = [0, 0, 0]
radius = 0.005
)"));
  REQUIRE(self.pair_overrides.size() == 1);
  CHECK(self.pair_overrides[0].a == 1);
  CHECK(self.pair_overrides[0].b == 1);
  const Simulation self_sim(self);
  CHECK(self_sim.world().pair_law(1, 1).mu_s == 0.05);
  CHECK(self_sim.world().pair_law(1, 1).beta == damping_ratio(0.8));  // not overridden
  CHECK(same_law(self_sim.world().pair_law(0, 0), make_contact_law(self.materials[0], self.materials[0])));
}

TEST_CASE("scene materials: two spheres of two materials collide with their pair's restitution",
          "[scene_materials]") {
  // Rubber falls onto glass, both in free fall: gravity changes nothing of
  // their relative motion, which turns from 1 m/s closing to e_n m/s apart.
  const std::string spheres = R"(
[[particle]]
position = [0, 0, 0]
radius = 0.005

[[particle]]
position = [0, 0, 0.0115]
radius = 0.005
velocity = [0, 0, -1]
material = "rubber"
)";
  TempDir tmp;
  for (const auto& [pair, e] : {std::pair<std::string, double>{kPair, 0.6}, {"", 0.8}}) {
    INFO((pair.empty() ? "the pair rule: the smaller restitution" : "the [[pair]]"));
    Simulation sim(read_scene(tmp.write("drop.toml", kRun + kMaterials + pair + spheres)));
    sim.advance_to(sim.total_steps());
    const ParticleTable rows = sim.table();
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].material == 0);
    CHECK(rows[1].material == 1);
    CHECK(norm(rows[1].x - rows[0].x) > 0.0101);  // apart again
    // The damped Hertz contact rebounds with exactly e_n (docs/physics.md
    // section 4.3); 1,000 steps a contact resolve it far better than this.
    CHECK(rows[1].v.z - rows[0].v.z == Approx(e).epsilon(1e-4));
  }
}

TEST_CASE("scene materials: bad materials, pairs and material keys are input errors naming the key",
          "[scene_materials]") {
  TempDir tmp;
  const std::string named = kRun + kMaterials;
  const std::string particle = "\n[[particle]]\nposition = [0, 0, 0]\nradius = 0.005\n";
  const std::string plate =
      "\n[[mesh]]\nshape = \"rectangle\"\n"
      "points = [[-0.05, -0.05, -0.05], [0.05, -0.05, -0.05], [0.05, 0.05, -0.05], [-0.05, 0.05, -0.05]]\n";
  std::string many = kRun;
  for (unsigned k = 0; k <= kMaxMaterials; ++k)
    many += "[[material]]\nname = \"m" + std::to_string(k) + "\"\ndensity = 1\nyoung = 1\npoisson = 0\nrestitution = 1\n";
  struct Case {
    const char* what;
    std::string text;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"unknown material of a particle", named + particle + "material = \"steel\"\n",
       {"bad.toml:", "particle[0].material", "unknown material 'steel'", "glass, rubber"}},
      {"unknown material of a spawn",
       named + "\n[[spawn]]\nbox = [[0, 0, 0], [0.05, 0.05, 0.05]]\ncount = 2\nradius = 0.004\nmaterial = \"steel\"\n",
       {"bad.toml:", "spawn[0].material", "unknown material 'steel'"}},
      {"unknown material of a mesh", named + plate + "material = \"steel\"\n",
       {"bad.toml:", "mesh[0].material", "unknown material 'steel'"}},
      {"unknown material of a builder's mesh",
       named + "\n[[mesh]]\nbuilder = \"box\"\nlo = [-0.05, -0.05, -0.05]\nhi = [0.05, 0.05, 0.05]\nmaterial = \"wood\"\n",
       {"mesh[0].material", "unknown material 'wood'"}},
      {"a duplicate name", kRun + kMaterials + "[[material]]\nname = \"glass\"\ndensity = 1\nyoung = 1\npoisson = 0\nrestitution = 1\n",
       {"bad.toml:", "material[2].name", "duplicate material name 'glass'"}},
      {"a missing name", kRun + "[[material]]\ndensity = 1\nyoung = 1\npoisson = 0\nrestitution = 1\n",
       {"material[0]", "missing key 'name'"}},
      {"an empty name", kRun + "[[material]]\nname = \"\"\ndensity = 1\nyoung = 1\npoisson = 0\nrestitution = 1\n",
       {"material[0].name", "non-empty"}},
      {"an unknown key", named + "[[material]]\nname = \"x\"\ncolour = 1\n", {"material[2].colour", "unknown key"}},
      {"a missing key", kRun + "[[material]]\nname = \"x\"\ndensity = 1\nyoung = 1\npoisson = 0\n",
       {"material[0]", "missing key 'restitution'"}},
      {"too many", many, {"material[" + std::to_string(kMaxMaterials) + "]", "at most"}},
      {"both [material] and [[material]]", kRun + kOneMaterial + kMaterials,
       {"bad.toml:", "material", "both [material] and [[material]]"}},
      {"neither", kRun, {"[material]: missing table", "[[material]]"}},
      {"a material key without named materials", kRun + kOneMaterial + particle + "material = \"glass\"\n",
       {"particle[0].material", "no named materials"}},
      {"a mesh's material key without named materials", kRun + kOneMaterial + plate + "material = \"glass\"\n",
       {"mesh[0].material", "no named materials"}},
      {"a pair of an unknown material", named + "[[pair]]\nmaterials = [\"glass\", \"steel\"]\nrestitution = 0.5\n",
       {"bad.toml:", "pair[0].materials[1]", "unknown material 'steel'"}},
      {"a pair of one name", named + "[[pair]]\nmaterials = [\"glass\"]\nrestitution = 0.5\n",
       {"pair[0].materials", "two material names"}},
      {"a pair of a number", named + "[[pair]]\nmaterials = [\"glass\", 3]\nrestitution = 0.5\n",
       {"pair[0].materials[1]", "expected a string"}},
      {"a pair without values", named + "[[pair]]\nmaterials = [\"glass\", \"rubber\"]\n",
       {"pair[0]", "at least one of restitution, sliding_friction"}},
      {"a pair out of range", named + "[[pair]]\nmaterials = [\"glass\", \"rubber\"]\nrestitution = 1.5\n",
       {"pair[0].restitution", "(0, 1]"}},
      {"a pair twice", named + kPair + "[[pair]]\nmaterials = [\"rubber\", \"glass\"]\nsliding_friction = 0.1\n",
       {"pair[1].materials", "also pair[0]"}},
      {"a pair without named materials", kRun + kOneMaterial + "[[pair]]\nmaterials = [\"a\", \"a\"]\nrestitution = 0.5\n",
       {"pair[0].materials", "no named materials"}},
      {"an unknown key of a pair", named + kPair + "young = 1\n", {"pair[0].young", "unknown key"}},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    check_message(input_error([&] { read_scene(tmp.write("bad.toml", c.text)); }), c.says);
  }

  // A particles_file row of a material the scene does not have: the file and the row.
  const std::string header = "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material\n";
  tmp.write("rows.csv", header + "0,0,0,0,0.005,0,0,0,1,0,0,0,0,0,0,0,1\n1,0,0,0.02,0.005,0,0,0,1,0,0,0,0,0,0,0,2\n");
  check_message(input_error([&] { read_scene(tmp.write("bad.toml", kRun + "particles_file = \"rows.csv\"\n" + kMaterials)); }),
                {"bad.toml:", "run.particles_file", "'rows.csv' row 2", "material 2", "0..1"});
  check_message(input_error([&] { read_scene(tmp.write("bad.toml", kRun + "particles_file = \"rows.csv\"\n" + kOneMaterial)); }),
                {"run.particles_file", "'rows.csv' row 1", "material 1", "one material"});
  // Rows of the scene's materials are theirs.
  tmp.write("good.csv", header + "0,0,0,0,0.005,0,0,0,1,0,0,0,0,0,0,0,1\n1,0,0,0.02,0.005,0,0,0,1,0,0,0,0,0,0,0,0\n");
  const Scene good = read_scene(tmp.write("good.toml", kRun + "particles_file = \"good.csv\"\n" + kMaterials));
  REQUIRE(good.particles.size() == 2);
  CHECK(good.particles[0].material == 1);
  CHECK(good.particles[1].material == 0);
  CHECK(materials_by_id(Simulation(good)) == std::vector<unsigned>{1, 0});

  // --set on the arrays: entries that are not there, and the wrong form.
  const std::string two = tmp.write("two.toml", named + particle);
  const std::string one = tmp.write("one.toml", kRun + kOneMaterial + particle);
  check_message(input_error([&] { read_scene(two, {"material[2].restitution=0.5"}); }),
                {"--set material[2].restitution=0.5", "2 [[material]] entries"});
  check_message(input_error([&] { read_scene(two, {"material.young=1e6"}); }),
                {"--set material.young=1e6", "material[0].young="});
  check_message(input_error([&] { read_scene(one, {"material[0].young=1e6"}); }),
                {"--set material[0].young=1e6", "one [material] table"});
  check_message(input_error([&] { read_scene(two, {"material[1].restitution=2"}); }),
                {"--set material[1].restitution=2", "material[1].restitution"});
  check_message(input_error([&] { read_scene(two, {"pair[0].restitution=0.5"}); }), {"no pair[0]"});

  // Nothing is written on bad input.
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", tmp.write("bad.toml", named + particle + "material = \"steel\"\n"), "--out",
                             out.string(), "--no-render"},
                            tmp.dir);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("particle[0].material"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("scene materials: --set and [quick] reach [[material]] and [[pair]] entries", "[scene_materials]") {
  TempDir tmp;
  const std::string path = tmp.write(
      "two.toml", kRun + kMaterials + kPair + "\n[[particle]]\nposition = [0, 0, 0]\nradius = 0.005\n" +
                      "\n[quick]\nset = [\"material[0].density=3000\", \"pair[0].sliding_friction=0.2\"]\n");
  const Scene s = read_scene(path, {"material[1].restitution=0.5", "pair[0].restitution=0.7"});
  CHECK(s.materials[1].restitution == 0.5);
  CHECK(s.pair_overrides[0].restitution == 0.7);
  CHECK(s.materials[0].density == 2500);
  const Scene q = read_scene(path, {}, true);
  CHECK(q.materials[0].density == 3000);
  CHECK(q.material.density == 3000);
  CHECK(q.pair_overrides[0].sliding == 0.2);
  CHECK(q.pair_overrides[0].restitution == 0.6);
}

TEST_CASE("scene materials: coefficients a run does not use are warnings", "[scene_materials]") {
  TempDir tmp;
  const std::string text = kRun + "effects = [\"rotation\", \"sliding\"]\n" + kMaterials +
                           "rolling_friction = 0.2\nviscosity = 1e-3\n" +
                           "[[material]]\nname = \"unused\"\ndensity = 1\nyoung = 1\npoisson = 0\nrestitution = 1\n" +
                           "[[pair]]\nmaterials = [\"glass\", \"rubber\"]\ntwisting_friction = 0.1\n" +
                           "\n[[particle]]\nposition = [0, 0, 0]\nradius = 0.005\nmaterial = \"rubber\"\n" +
                           "\n[[particle]]\nposition = [0, 0, 0.02]\nradius = 0.005\n";
  const Scene s = read_scene(tmp.write("warn.toml", text));
  std::string all;
  for (const std::string& w : s.warnings) all += w + "\n";
  CAPTURE(all);
  CHECK_THAT(all, Catch::Contains("material[1].rolling_friction: set, but rolling is off"));
  CHECK_THAT(all, Catch::Contains("material[1].viscosity: set, but the fluid"));
  CHECK_THAT(all, Catch::Contains("pair[0].twisting_friction: set, but twisting is off"));
  CHECK_THAT(all, Catch::Contains("material[2]: no particle, spawn or mesh is of material 'unused'"));
  CHECK(s.warnings.size() == 4);
}

TEST_CASE("scene materials: one [[material]] gives the World of the same [material], bit for bit",
          "[scene_materials]") {
  const std::string body = R"(
[[particle]]
position = [0, 0, 0.01]
radius = 0.004
velocity = [0.3, 0, -0.5]
angular_velocity = [0, 20, 0]

[[spawn]]
box = [[-0.03, -0.03, 0.0], [0.03, 0.03, 0.04]]
count = 60
radius = [0.002, 0.004]
velocity = [0, 0, -0.5]
rate = 5

[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, -0.01], [0.05, -0.05, -0.01], [0.05, 0.05, -0.01], [-0.05, 0.05, -0.01]]
)";
  const std::string run = R"([run]
duration = 0.004
frames = 4
dt = 1e-5
domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]
)";
  const std::string keys = "density = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\nsliding_friction = 0.4\n";
  TempDir tmp;
  const Scene old_form = read_scene(tmp.write("one.toml", run + "[material]\n" + keys + body));
  const Scene named = read_scene(tmp.write("named.toml", run + "[[material]]\nname = \"beads\"\n" + keys + body));
  REQUIRE(named.materials.size() == 1);
  CHECK(old_form.materials.empty());
  Simulation a(old_form), b(named);
  CHECK(a.estimates().dt == b.estimates().dt);
  CHECK(same_law(a.world().pair_law(0, 0), b.world().pair_law(0, 0)));
  CHECK(same_law(a.world().wall_law(0, 0), b.world().wall_law(0, 0)));
  CHECK_FALSE(b.world().several_laws());
  a.advance_to(a.total_steps());
  b.advance_to(b.total_steps());
  REQUIRE(a.world().particles().size() > 30);
  CHECK(a.world().particles().size() == b.world().particles().size());
  CHECK(state_hash(a.world().particles()) == state_hash(b.world().particles()));
}

TEST_CASE("scene materials: the default step is that of the stiffer or lighter material", "[scene_materials]") {
  TempDir tmp;
  // dt_ref = R_min sqrt(rho (1 - nu^2) / E), then the step that divides the frame interval.
  auto ref = [](double R, double rho, double E, double nu) { return R * std::sqrt(rho * (1 - nu * nu) / E); };
  auto rayleigh = [](double R, double rho, double E, double nu) {
    return M_PI * R * std::sqrt(rho * 2 * (1 + nu) / E) / (0.1631 * nu + 0.8766);
  };
  const double interval = 0.01 / 5;
  auto on_frames = [&](double dt) { return interval / std::ceil(interval / dt); };
  const std::string run =
      "[run]\nduration = 0.01\nframes = 5\ndomain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]\n";
  const std::string particles =
      "[[particle]]\nposition = [0, 0, 0]\nradius = 0.005\nmaterial = \"a\"\n"
      "[[particle]]\nposition = [0, 0, 0.02]\nradius = 0.004\nmaterial = \"b\"\n";
  auto material = [](const char* name, double rho, double E, double nu) {
    return "[[material]]\nname = \"" + std::string(name) + "\"\ndensity = " + std::to_string(rho) +
           "\nyoung = " + std::to_string(E) + "\npoisson = " + std::to_string(nu) + "\nrestitution = 0.5\n";
  };
  SECTION("stiffer, listed second") {
    const Simulation sim(read_scene(
        tmp.write("s.toml", run + material("a", 1000, 1e6, 0.4) + material("b", 2500, 1e9, 0.3) + particles)));
    const double stiff = ref(0.004, 2500, 1e9, 0.3), soft = ref(0.004, 1000, 1e6, 0.4);
    REQUIRE(stiff < soft / 10);
    CHECK(sim.estimates().dt == Approx(on_frames(stiff)).epsilon(1e-12));
    CHECK(sim.world().dt() == Approx(on_frames(stiff)).epsilon(1e-12));
    CHECK(sim.estimates().rayleigh == Approx(rayleigh(0.004, 2500, 1e9, 0.3)).epsilon(1e-12));
  }
  SECTION("lighter, listed second, of the larger particle") {
    const Simulation sim(read_scene(
        tmp.write("s.toml", run + material("b", 2500, 1e8, 0.3) + material("a", 200, 1e8, 0.3) + particles)));
    const double light = ref(0.004, 200, 1e8, 0.3);  // R_min of the scene, whichever material holds it
    REQUIRE(light < ref(0.004, 2500, 1e8, 0.3) / 3);
    CHECK(sim.estimates().dt == Approx(on_frames(light)).epsilon(1e-12));
  }
}

TEST_CASE("scene materials: a restart of a run of two materials keeps them and the bits", "[scene_materials][restart]") {
  TempDir tmp;
  const std::string path = tmp.write("two.toml", R"([run]
duration = 0.01
frames = 5
dt = 1e-5
domain = [[-0.05, -0.05, -0.02], [0.05, 0.05, 0.08]]
)" + kMaterials + kPair + R"(
[[particle]]
position = [0, 0, 0.01]
radius = 0.004
velocity = [0, 0, -0.5]
material = "rubber"

[[spawn]]
box = [[-0.02, -0.02, 0.0], [0.02, 0.02, 0.03]]
count = 40
radius = [0.002, 0.003]
velocity = [0, 0, -0.5]
rate = 4

[[spawn]]
name = "late"
box = [[-0.02, -0.02, 0.03], [0.02, 0.02, 0.05]]
count = 20
radius = 0.0025
velocity = [0, 0, -0.5]
material = "rubber"

[[event]]
time = 0.006
action = "start_spawn"
spawn = "late"

[[mesh]]
shape = "rectangle"
points = [[-0.04, -0.04, -0.01], [0.04, -0.04, -0.01], [0.04, 0.04, -0.01], [-0.04, 0.04, -0.01]]
material = "glass"
)");
  const std::uint64_t print = scene_fingerprint(path, {});
  Simulation whole(read_scene(path));
  whole.advance_to(whole.total_steps());

  const std::string file = tmp.path("restart.bin");
  std::vector<unsigned> at_cut;
  {
    Simulation cut(read_scene(path));
    cut.advance_to(cut.frame_step(2));
    at_cut = materials_by_id(cut);
    write_restart(file, encode_restart(cut, 2, print, RestartRun{}));
  }
  REQUIRE(at_cut.size() > 20);
  Simulation resumed(read_scene(path));
  CHECK(read_restart(file, resumed, print) == 2);
  CHECK(materials_by_id(resumed) == at_cut);
  resumed.advance_to(resumed.total_steps());
  const std::vector<unsigned> final_materials = materials_by_id(whole);
  CHECK(materials_by_id(resumed) == final_materials);
  CHECK(std::count(final_materials.begin(), final_materials.end(), 1u) == 21);  // the particle and "late"
  CHECK(resumed.world().particles().size() == whole.world().particles().size());
  CHECK(state_hash(resumed.world().particles()) == state_hash(whole.world().particles()));

  // Another scene of another number of materials (its fingerprint matched
  // here on purpose): refused, naming the restart file.
  const std::string one = tmp.write("one.toml", R"([run]
duration = 0.01
frames = 5
dt = 1e-5
domain = [[-0.05, -0.05, -0.02], [0.05, 0.05, 0.08]]
)" + kOneMaterial + R"(
[[spawn]]
box = [[-0.02, -0.02, 0.0], [0.02, 0.02, 0.03]]
count = 40
radius = [0.002, 0.003]
velocity = [0, 0, -0.5]
rate = 4

[[mesh]]
shape = "rectangle"
points = [[-0.04, -0.04, -0.01], [0.04, -0.04, -0.01], [0.04, 0.04, -0.01], [-0.04, 0.04, -0.01]]
)");
  {
    Simulation other(read_scene(one));
    check_message(input_error([&] { read_restart(file, other, print); }),
                  {file, "restart file", "2 materials", "this scene has 1"});
  }

  // A file of the format before materials reads as of one material.
  const std::uint64_t one_print = scene_fingerprint(one, {});
  Simulation one_whole(read_scene(one));
  one_whole.advance_to(one_whole.total_steps());
  {
    Simulation cut(read_scene(one));
    cut.advance_to(cut.frame_step(2));
    write_restart(file, as_format_05(encode_restart(cut, 2, one_print, RestartRun{})));
  }
  Simulation old(read_scene(one));
  CHECK(read_restart(file, old, one_print) == 2);
  old.advance_to(old.total_steps());
  CHECK(state_hash(old.world().particles()) == state_hash(one_whole.world().particles()));
  // ... and into a scene of two materials it is refused.
  Simulation two(read_scene(path));
  check_message(input_error([&] { read_restart(file, two, one_print); }), {file, "1 material,", "this scene has 2"});
}
