// tinydem export of a scene of several materials: the restitution and
// friction of each pair by tinydem's rule (against the World's own laws),
// the deck's atom types, property matrices, particles, spawns and meshes
// against the rule computed here from the scene's numbers, a scene of one
// [[material]] exported as its [material] form, and the refusal of a
// rolling friction LIGGGHTS' one rollingStiffness cannot give every pair;
// when Debian's liggghts is installed, a deck of two materials run in
// LIGGGHTS rebounds with each pair's restitution, as tinydem's run does.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "scenes/export/liggghts_deck.hpp"
#include "scenes/export/pair_coefficients.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/liggghts_dump.hpp"
#include "scenes/run/simulation.hpp"

using namespace tinydem;
using namespace tinydem_test;

namespace {

// Two materials and a [[pair]] of them; particles of both, a spawn of
// rubber, a floor of glass, a ramp of [wall_material] and a bump (a point)
// of rubber.
const char* const kTwo = R"(
[run]
duration = 0.004
frames = 2
dt = 2e-5
effects = ["rotation", "sliding", "rolling"]
domain = [[-0.2, -0.2, -0.1], [0.2, 0.2, 0.3]]

[[material]]
name = "glass"
density = 2500
young = 5e7
poisson = 0.25
restitution = 0.9
sliding_friction = 0.3
rolling_friction = 0.05

[[material]]
name = "rubber"
density = 1100
young = 1e7
poisson = 0.45
restitution = 0.8
sliding_friction = 0.7
rolling_friction = 0.05

[[pair]]
materials = ["glass", "rubber"]
restitution = 0.6
sliding_friction = 0.5

[wall_material]
young = 2e9
poisson = 0.3

[[particle]]
position = [-0.05, -0.05, 0.01]
radius = 0.004
material = "rubber"

[[particle]]
position = [-0.06, -0.05, 0.03]
radius = 0.004

[[particle]]
position = [-0.05, -0.07, 0.03]
radius = 0.003
material = "rubber"

[[spawn]]
box = [[-0.02, -0.02, 0.1], [0.02, 0.02, 0.14]]
count = 20
radius = [0.002, 0.003]
material = "rubber"

[[mesh]]
group = "floor"
shape = "rectangle"
points = [[-0.1, -0.1, 0], [0.1, -0.1, 0], [0.1, 0.1, 0], [-0.1, 0.1, 0]]
material = "glass"

[[mesh]]
group = "ramp"
shape = "triangle"
points = [[0, 0, 0.05], [0.05, 0, 0.05], [0, 0.05, 0.06]]

[[mesh]]
group = "bump"
shape = "point"
points = [[0.03, 0.03, 0]]
radius = 0.003
material = "rubber"
)";

// The same scene's numbers, for the rule computed here.
struct Mat {
  double density, young, poisson, e, mu_s, mu_r;
};
const Mat kGlass{2500, 5e7, 0.25, 0.9, 0.3, 0.05}, kRubber{1100, 1e7, 0.45, 0.8, 0.7, 0.05};

const LiggghtsDeck::File& file(const LiggghtsDeck& d, const std::string& path) {
  for (const LiggghtsDeck::File& f : d.files)
    if (f.path == path) return f;
  FAIL("no file " << path);
  throw;
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& start) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(start, 0) == 0) out.push_back(l);
  return out;
}

std::vector<double> numbers_after(const std::string& text, const std::string& prefix) {
  const std::vector<std::string> l = lines_starting(text, prefix);
  REQUIRE(l.size() == 1);
  std::istringstream in(l[0].substr(prefix.size()));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// A peratomtypepair line: its size n, then n x n values, row by row.
std::vector<std::vector<double>> matrix(const std::string& text, const std::string& name) {
  const std::vector<double> v = numbers_after(text, "fix " + name + " peratomtypepair");
  REQUIRE(!v.empty());
  const std::size_t n = std::size_t(v[0]);
  REQUIRE(v.size() == 1 + n * n);
  std::vector<std::vector<double>> m(n, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) m[i][j] = v[1 + i * n + j];
  return m;
}

double beta_of(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(l * l + M_PI * M_PI);
}

}  // namespace

TEST_CASE("export materials: each pair's restitution and friction give the World's own laws", "[export_materials]") {
  TempDir t;
  // Three materials, one floored, two [[pair]]s (one of a material against
  // itself), meshes of [wall_material] and of each material.
  const std::string scene_text = R"(
[run]
duration = 0.001
frames = 1
effects = ["rotation", "sliding", "rolling", "twisting"]
domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]
[[material]]
name = "a"
density = 2500
young = 1e8
poisson = 0.3
restitution = 0.3
sliding_friction = 0.2
rolling_friction = 0.4
twisting_friction = 0.1
[[material]]
name = "b"
density = 1000
young = 1e7
poisson = 0.45
restitution = 0.6
sliding_friction = 0.5
rolling_friction = 0.1
twisting_friction = 0.3
normal_force = "floored"
[[material]]
name = "c"
density = 8000
young = 1e9
poisson = 0.2
restitution = 0.9
sliding_friction = 0.1
rolling_friction = 0.2
twisting_friction = 0.05
[[pair]]
materials = ["c", "a"]
restitution = 0.75
rolling_friction = 0.3
[[pair]]
materials = ["b", "b"]
sliding_friction = 0.9
[[particle]]
position = [0, 0, 0.05]
radius = 0.005
material = "b"
[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, 0], [0.05, -0.05, 0], [0.05, 0.05, 0], [-0.05, 0.05, 0]]
[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, -0.01], [0.05, -0.05, -0.01], [0.05, 0.05, -0.01], [-0.05, 0.05, -0.01]]
material = "a"
[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, -0.02], [0.05, -0.05, -0.02], [0.05, 0.05, -0.02], [-0.05, 0.05, -0.02]]
material = "b"
[[mesh]]
shape = "rectangle"
points = [[-0.05, -0.05, -0.03], [0.05, -0.05, -0.03], [0.05, 0.05, -0.03], [-0.05, 0.05, -0.03]]
material = "c"
)";
  const Scene scene = read_scene(t.write("three.toml", scene_text));
  const Simulation sim(scene);
  const World& w = sim.world();
  REQUIRE(w.material_count() == 3);
  const bool floored[3] = {false, true, false};
  for (unsigned a = 0; a < 3; ++a) {
    for (unsigned b = 0; b < 3; ++b) {
      INFO("pair " << a << " " << b);
      const PairCoefficients c = pair_coefficients(scene, a, b);
      const ContactLaw& law = w.pair_law(a, b);
      const bool f = floored[a] || floored[b];
      CHECK(law.beta == (f ? floored_damping_ratio(c.restitution) : damping_ratio(c.restitution)));
      CHECK(law.mu_s == c.sliding);
      CHECK(law.mu_r == c.rolling);
      CHECK(law.mu_t == c.twisting);
    }
    for (unsigned slot = 0; slot <= 3; ++slot) {
      INFO("material " << a << " against wall slot " << slot);
      const PairCoefficients c = wall_coefficients(scene, a, slot);
      const ContactLaw& law = w.wall_law(a, slot);
      const bool f = floored[a] || (slot > 0 && floored[slot - 1]);
      CHECK(law.beta == (f ? floored_damping_ratio(c.restitution) : damping_ratio(c.restitution)));
      CHECK(law.mu_s == c.sliding);
      CHECK(law.mu_r == c.rolling);
      CHECK(law.mu_t == c.twisting);
    }
  }
  // The rule from the scene's numbers: the smaller of the two, a [[pair]]'s
  // own where it sets one, the particle material's own against [wall_material].
  CHECK(pair_coefficients(scene, 0, 1).restitution == 0.3);
  CHECK(pair_coefficients(scene, 1, 2).sliding == 0.1);
  CHECK(pair_coefficients(scene, 0, 2).restitution == 0.75);  // [[pair]] c, a
  CHECK(pair_coefficients(scene, 2, 0).rolling == 0.3);
  CHECK(pair_coefficients(scene, 2, 0).sliding == 0.1);       // not set: the rule's
  CHECK(pair_coefficients(scene, 2, 0).override_index == 0);
  CHECK(pair_coefficients(scene, 1, 1).sliding == 0.9);       // [[pair]] b, b
  CHECK(pair_coefficients(scene, 1, 1).restitution == 0.6);
  CHECK(wall_coefficients(scene, 2, 0).restitution == 0.9);
  CHECK(wall_coefficients(scene, 2, 0).sliding == 0.1);
  CHECK(wall_coefficients(scene, 2, 1).restitution == 0.75);  // c against a mesh of a: the [[pair]]
  CHECK(wall_coefficients(scene, 1, 3).twisting == 0.05);
  CHECK_THROWS_AS(pair_coefficients(scene, 0, 3), std::out_of_range);
  CHECK_THROWS_AS(wall_coefficients(scene, 0, 4), std::out_of_range);
}

TEST_CASE("export materials: a deck of two materials has a type for each, the pair rule's matrices", "[export_materials]") {
  TempDir t;
  const Scene scene = read_scene(t.write("two.toml", kTwo));
  const LiggghtsDeck d = liggghts_deck(scene);
  const std::string& in = file(d, "in.tinydem").text;
  const std::string& data = file(d, "particles.data").text;

  // Types: 1 glass, 2 rubber, 3 [wall_material], 4 meshes of glass, 5 of rubber.
  CHECK_THAT(data, Catch::Contains("\n5 atom types\n"));
  enum Kind { GlassP, RubberP, Wall, GlassW, RubberW };
  const Kind kind[5] = {GlassP, RubberP, Wall, GlassW, RubberW};
  const Mat* of[5] = {&kGlass, &kRubber, nullptr, &kGlass, &kRubber};
  const std::vector<double> E = numbers_after(in, "fix m1 all property/global youngsModulus peratomtype");
  const std::vector<double> nu = numbers_after(in, "fix m2 all property/global poissonsRatio peratomtype");
  CHECK(E == std::vector<double>{5e7, 1e7, 2e9, 5e7, 1e7});
  CHECK(nu == std::vector<double>{0.25, 0.45, 0.3, 0.25, 0.45});

  // The rule, from the scene's numbers: between two particle materials (or a
  // particle and a mesh of a material) the smaller value, or the [[pair]]'s
  // for glass-rubber; against [wall_material] the particle's own.
  auto particle = [&](int k) { return kind[k] == GlassP || kind[k] == RubberP; };
  auto expected = [&](int i, int j, double Mat::*v, double pair_value) {
    if (!particle(i)) std::swap(i, j);
    if (kind[j] == Wall) return of[i]->*v;
    if (of[i] != of[j]) return pair_value;
    return std::min(of[i]->*v, of[j]->*v);
  };
  const auto e = matrix(in, "m3 all property/global coefficientRestitution");
  const auto mu = matrix(in, "m4 all property/global coefficientFriction");
  const auto mur = matrix(in, "m5 all property/global coefficientRollingFriction");
  const auto eta = matrix(in, "m7 all property/global coefficientRollingViscousDamping");
  REQUIRE(e.size() == 5);
  REQUIRE(mu.size() == 5);
  REQUIRE(mur.size() == 5);
  REQUIRE(eta.size() == 5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      INFO("types " << i + 1 << " " << j + 1);
      CHECK(e[i][j] == e[j][i]);
      CHECK(mu[i][j] == mu[j][i]);
      CHECK(e[i][j] > 0.05);  // LIGGGHTS' range, the pairs of walls too
      CHECK(e[i][j] <= 1);
      if (!particle(i) && !particle(j)) continue;  // two walls never touch
      CHECK(e[i][j] == expected(i, j, &Mat::e, 0.6));
      CHECK(mu[i][j] == expected(i, j, &Mat::mu_s, 0.5));
      CHECK(mur[i][j] == 0.05);
      // epsd3's dashpot from the pair's restitution: tinydem's c_n R*^2
      // (between equal spheres I_r = 0.7 m R^2, R* = R/2, m* = m/2; on a wall I_r = 1.4 m R^2, m* = m).
      const double beta = beta_of(e[i][j]);
      const double want = particle(i) && particle(j) ? beta * std::sqrt(5 * 0.5) * 0.25 / (2 * std::sqrt(0.7 * 0.25))
                                                     : beta * std::sqrt(5.0) / (2 * std::sqrt(1.4));
      CHECK(eta[i][j] == Approx(want).epsilon(1e-8));
    }
  CHECK(numbers_after(in, "fix m6 all property/global rollingStiffness scalar")[0] == Approx(1 / (0.05 * 0.05)));

  // Each mesh the type of its material; the frozen bump its mesh's, excluded from itself.
  CHECK(lines_starting(in, "fix m0_floor all mesh/surface file meshes/floor.stl type 4 ").size() == 1);
  CHECK(lines_starting(in, "fix m1_ramp all mesh/surface file meshes/ramp.stl type 3 ").size() == 1);
  CHECK(lines_starting(in, "neigh_modify    delay 0 exclude type 5 5").size() == 1);
  CHECK(lines_starting(in, "group bumps type 5").size() == 1);
  CHECK(lines_starting(in, "dump_modify dmp sort id thresh type <= 2").size() == 1);

  // The spawn's templates: rubber's type and density.
  const std::vector<std::string> pt = lines_starting(in, "fix pt0_");
  REQUIRE(!pt.empty());
  for (const std::string& l : pt) CHECK_THAT(l, Catch::Contains(" atom_type 2 density constant 1100 radius constant "));

  // The atoms: id type diameter density x y z, each particle its material's
  // type and density, the bump its mesh's type, 1000 times the heaviest particles' density.
  CHECK(numbers_after(data, "1 2 ") == std::vector<double>{0.008, 1100, -0.05, -0.05, 0.01});
  CHECK(numbers_after(data, "2 1 ") == std::vector<double>{0.008, 2500, -0.06, -0.05, 0.03});
  CHECK(numbers_after(data, "3 2 ") == std::vector<double>{0.006, 1100, -0.05, -0.07, 0.03});
  CHECK(numbers_after(data, "4 5 ") == std::vector<double>{0.006, 2.5e6, 0.03, 0.03, 0});
  CHECK_THAT(data, Catch::Contains("\n4 atoms\n"));
}

TEST_CASE("export materials: one [[material]] exports as the [material] form of the same scene", "[export_materials]") {
  // The two-material scene of one material: a [material] table, and the same as one named entry.
  std::string one = kTwo;
  const std::size_t from = one.find("[[material]]"), to = one.find("[wall_material]");
  const std::string materials =
      "[material]\ndensity = 2500\nyoung = 5e7\npoisson = 0.25\nrestitution = 0.9\nsliding_friction = 0.3\n"
      "rolling_friction = 0.05\n\n";
  one.replace(from, to - from, materials);
  std::string named = one;
  named.replace(named.find("[material]"), std::string("[material]").size(), "[[material]]\nname = \"glass\"");
  // No material keys in the [material] form; in the named one the meshes
  // of [wall_material] as there, the particles and the spawn "glass".
  auto keys = [](const std::string& text, bool named_particles) {
    std::string out, table;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) {
      if (l.rfind("[", 0) == 0) table = l;
      if (l.rfind("material = ", 0) != 0) out += l + "\n";
      else if (named_particles && table != "[[mesh]]") out += "material = \"glass\"\n";
    }
    return out;
  };
  const std::string plain = keys(one, false), glass = keys(named, true);
  REQUIRE(glass.find("material = \"glass\"") != std::string::npos);

  TempDir a, b;
  const LiggghtsDeck da = liggghts_deck(read_scene(a.write("one.toml", plain)));
  const LiggghtsDeck db = liggghts_deck(read_scene(b.write("one.toml", glass)));
  REQUIRE(da.files.size() == db.files.size());
  for (std::size_t k = 0; k < da.files.size(); ++k) {
    INFO(da.files[k].path);
    CHECK(da.files[k].path == db.files[k].path);
    CHECK(da.files[k].text == db.files[k].text);
  }
  CHECK(da.differences == db.differences);
  // Types 1 and 2, the words of one material.
  const std::string& text = file(da, "in.tinydem").text;
  CHECK_THAT(file(da, "particles.data").text, Catch::Contains("\n2 atom types\n"));
  CHECK(lines_starting(text, "# materials: type 1 the particles, type 2 the walls").size() == 1);
  CHECK(lines_starting(text, "neigh_modify    delay 0 exclude type 2 2").size() == 1);
  CHECK(lines_starting(text, "dump_modify dmp sort id thresh type == 1").size() == 1);
  CHECK(numbers_after(text, "fix m3 all property/global coefficientRestitution peratomtypepair") ==
        std::vector<double>{2, 0.9, 0.9, 0.9, 0.9});
}

TEST_CASE("export materials: a rolling friction one rollingStiffness cannot give every pair is refused", "[export_materials]") {
  TempDir t;
  const std::string path = t.write("two.toml", kTwo);
  auto refusal = [&](const std::vector<std::string>& set) {
    try {
      liggghts_deck(read_scene(path, set));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Glass-glass 0.1, glass-rubber 0.05: two values of mu_r that touch.
  const std::string differing = refusal({"material[0].rolling_friction=0.1"});
  CHECK_THAT(differing, Catch::StartsWith(path + ": material[1].rolling_friction: cannot be exported to LIGGGHTS: "));
  CHECK_THAT(differing, Catch::Contains("rollingStiffness"));
  // A [[pair]] that sets it.
  CHECK_THAT(refusal({"pair[0].rolling_friction=0.02"}),
             Catch::StartsWith(path + ": pair[0].rolling_friction: cannot be exported to LIGGGHTS: "));
  CHECK_THAT(refusal({"material[0].rolling_friction=2", "material[1].rolling_friction=2"}),
             Catch::Contains("rolling_friction: cannot be exported to LIGGGHTS: LIGGGHTS' epsd3 model needs "
                             "rolling_friction <= 1"));
  // A pair of mu_r = 0 has no rolling torque: any stiffness will do.
  CHECK(refusal({"pair[0].rolling_friction=0"}).empty());
  // Without the effect rolling: nothing to refuse.
  CHECK(refusal({"material[0].rolling_friction=0.1", "run.effects=[\"rotation\", \"sliding\"]"}).empty());
}

namespace {

// Three spheres at 1 m/s onto two floors, without gravity: glass and
// rubber onto a floor of glass (the pair rule's 0.9, the [[pair]]'s 0.6),
// rubber onto one of [wall_material] (rubber's own 0.8).
const char* const kDrop = R"(
[run]
duration = 0.004
frames = 2
dt = 5e-6
gravity = [0, 0, 0]
effects = ["rotation", "sliding"]
domain = [[-0.1, -0.1, -0.05], [0.1, 0.1, 0.05]]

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

[[pair]]
materials = ["glass", "rubber"]
restitution = 0.6

[wall_material]
young = 2e9
poisson = 0.3

[[particle]]
position = [-0.06, 0, 0.005]
radius = 0.004
velocity = [0, 0, -1]
material = "glass"

[[particle]]
position = [-0.02, 0, 0.005]
radius = 0.004
velocity = [0, 0, -1]
material = "rubber"

[[particle]]
position = [0.06, 0, 0.005]
radius = 0.004
velocity = [0, 0, -1]
material = "rubber"

[[mesh]]
group = "glass_floor"
shape = "rectangle"
points = [[-0.09, -0.05, 0], [0.0, -0.05, 0], [0.0, 0.05, 0], [-0.09, 0.05, 0]]
material = "glass"

[[mesh]]
group = "wall_floor"
shape = "rectangle"
points = [[0.03, -0.05, 0], [0.09, -0.05, 0], [0.09, 0.05, 0], [0.03, 0.05, 0]]
)";

}  // namespace

TEST_CASE("export materials: in LIGGGHTS each pair rebounds with its restitution, as in tinydem", "[export_materials]") {
  if (std::system("command -v liggghts >/dev/null 2>&1") != 0) {
    WARN("skipped: liggghts not installed");
    return;
  }
  TempDir t;
  const std::string scene = t.write("drop.toml", kDrop);
  const Run exported = run_tinydem({"export", scene, "--liggghts", t.path("deck")}, t.dir);
  INFO(exported.err);
  REQUIRE(exported.code == 0);
  const Run ran = run_tinydem({"run", scene, "--out", t.path("run")}, t.dir);
  INFO(ran.err);
  REQUIRE(ran.code == 0);
  const std::string cmd = "cd '" + t.path("deck") +
                          "' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 liggghts -in in.tinydem "
                          "-log none > liggghts.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string log = slurp(t.path("deck/liggghts.txt"));
  INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
  REQUIRE(rc == 0);
  // The last frame (step 800), after every rebound.
  const ParticleTable liggghts = read_liggghts_dump(t.path("deck/post/particles800.dump"));
  const ParticleTable tinydem = read_particle_frame(t.path("run/particles000002.csv"));
  REQUIRE(liggghts.size() == 3);
  REQUIRE(tinydem.size() == 3);
  const double e[3] = {0.9, 0.6, 0.8};
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("particle " << k);
    CHECK(liggghts[k].v.z == Approx(e[k]).margin(2e-3));
    CHECK(tinydem[k].v.z == Approx(e[k]).margin(2e-3));
    CHECK(liggghts[k].v.z == Approx(tinydem[k].v.z).margin(1e-4));
  }
}
