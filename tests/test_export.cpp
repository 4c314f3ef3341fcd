// tinydem export SCENE --liggghts DIR: the deck's contact model, materials,
// time step and meshes against the scene, its spawns' insertion (the radii
// and the rate of the spawn poured alone), the refusal of what LIGGGHTS has
// no counterpart for, the dump reader, and (when Debian's liggghts is
// installed) every built-in scene's deck run in LIGGGHTS and a deck that
// inserts its spawn's whole count.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "scenes/export/liggghts_deck.hpp"
#include "scenes/export/spawn_placement.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/liggghts_dump.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"

using namespace tinydem;
using namespace tinydem_test;

namespace {

// A scene with every kind of element: a floor (rectangle), a ramp (triangle),
// a rail (segment of radius 2 mm), two bumps (points), a spawn, a gate that
// an event removes and a paddle that turns.
const char* const kScene = R"(
[run]
duration = 0.02
frames = 4
dt = 2e-5
effects = ["rotation", "sliding", "rolling"]
domain = [[-0.2, -0.2, -0.1], [0.2, 0.2, 0.3]]

[material]
density = 2000
young = 5e6
poisson = 0.25
restitution = 0.4
sliding_friction = 0.35
rolling_friction = 0.08

[[spawn]]
box = [[-0.02, -0.02, 0.1], [0.02, 0.02, 0.14]]
count = 50
radius = [0.002, 0.003]
velocity = [0, 0, -0.3]

[[mesh]]
group = "floor"
shape = "rectangle"
points = [[-0.1, -0.1, 0], [0.1, -0.1, 0], [0.1, 0.1, 0], [-0.1, 0.1, 0]]

[[mesh]]
group = "ramp"
shape = "triangle"
points = [[0, 0, 0.05], [0.05, 0, 0.05], [0, 0.05, 0.06]]

[[mesh]]
group = "rail"
shape = "segment"
points = [[-0.05, 0.05, 0.01], [0.05, 0.05, 0.01]]
radius = 0.002

[[mesh]]
group = "bump"
shape = "point"
points = [[0.03, 0.03, 0]]
radius = 0.003

[[mesh]]
group = "gate"
shape = "rectangle"
points = [[-0.03, -0.03, 0.08], [0.03, -0.03, 0.08], [0.03, 0.03, 0.08], [-0.03, 0.03, 0.08]]

[[mesh]]
group = "paddle"
shape = "rectangle"
points = [[0.06, -0.01, 0.02], [0.09, -0.01, 0.02], [0.09, 0.01, 0.02], [0.06, 0.01, 0.02]]

[[event]]
time = 0.008
action = "remove"
group = "gate"

[[event]]
time = 0.01
action = "move"
group = "paddle"
axis = [0, 0, 1]
angle = 90
centre = [0.06, 0, 0.02]
duration = 0.004
)";

const LiggghtsDeck::File* find_file(const LiggghtsDeck& d, const std::string& path) {
  for (const LiggghtsDeck::File& f : d.files)
    if (f.path == path) return &f;
  return nullptr;
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& start) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(start, 0) == 0) out.push_back(l);
  return out;
}

// The numbers after `prefix` on the one line that starts with it.
std::vector<double> numbers_after(const std::string& text, const std::string& prefix) {
  const std::vector<std::string> l = lines_starting(text, prefix);
  REQUIRE(l.size() == 1);
  std::istringstream in(l[0].substr(prefix.size()));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

int facets(const std::string& stl) {
  int n = 0;
  for (std::size_t at = stl.find("facet normal"); at != std::string::npos; at = stl.find("facet normal", at + 1)) ++n;
  return n;
}

bool has_liggghts() { return std::system("command -v liggghts >/dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("export: the deck's contact model, materials, time step and gravity are the scene's", "[export]") {
  TempDir t;
  const Scene scene = read_scene(t.write("s.toml", kScene));
  const LiggghtsDeck d = liggghts_deck(scene);
  const LiggghtsDeck::File* in = find_file(d, "in.tinydem");
  REQUIRE(in);
  const std::string& s = in->text;
  CHECK(lines_starting(s, "pair_style      gran model hertz tangential history rolling_friction epsd3").size() == 1);
  CHECK(lines_starting(s, "fix walls all wall/gran model hertz tangential history rolling_friction epsd3 mesh").size() >= 1);
  CHECK(numbers_after(s, "fix m1 all property/global youngsModulus peratomtype") == std::vector<double>{5e6, 5e9});
  CHECK(numbers_after(s, "fix m2 all property/global poissonsRatio peratomtype") == std::vector<double>{0.25, 0.25});
  CHECK(numbers_after(s, "fix m3 all property/global coefficientRestitution peratomtypepair") ==
        std::vector<double>{2, 0.4, 0.4, 0.4, 0.4});
  CHECK(numbers_after(s, "fix m4 all property/global coefficientFriction peratomtypepair") ==
        std::vector<double>{2, 0.35, 0.35, 0.35, 0.35});
  CHECK(numbers_after(s, "fix m5 all property/global coefficientRollingFriction peratomtypepair") ==
        std::vector<double>{2, 0.08, 0.08, 0.08, 0.08});
  // epsd3's k_r = rollingStiffness k_n mu_r^2 R*^2 is tinydem's k_n R*^2.
  CHECK(numbers_after(s, "fix m6 all property/global rollingStiffness scalar")[0] == Approx(1 / (0.08 * 0.08)));
  // Its dashpot eta 2 sqrt(I_r k_r) is tinydem's c_n R*^2, c_n = beta sqrt(5 m* k_n):
  // on a wall I_r = 1.4 m R^2, m* = m; between equal spheres I_r = 0.7 m R^2, R* = R/2, m* = m/2.
  const double beta = -std::log(0.4) / std::sqrt(std::log(0.4) * std::log(0.4) + M_PI * M_PI);
  const double eta_wall = beta * std::sqrt(5.0) / (2 * std::sqrt(1.4));
  const double eta_pair = beta * std::sqrt(5 * 0.5) * 0.25 / (2 * std::sqrt(0.7 * 0.25));
  const std::vector<double> eta = numbers_after(s, "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair");
  REQUIRE(eta.size() == 5);
  CHECK(eta[1] == Approx(eta_pair).epsilon(1e-8));
  CHECK(eta[2] == Approx(eta_wall).epsilon(1e-8));
  CHECK(numbers_after(s, "timestep")[0] == 2e-5);
  CHECK(numbers_after(s, "fix gravi all gravity") == std::vector<double>{9.81});
  CHECK(lines_starting(s, "fix gravi all gravity 9.81 vector 0 0 -1").size() == 1);
  // A frame every 0.02 / 4 / 2e-5 = 250 steps, 1000 steps in all.
  CHECK(lines_starting(s, "dump dmp all custom 250 post/particles*.dump id x y z radius vx vy vz omegax omegay omegaz").size() == 1);
  int steps = 0;
  for (const std::string& l : lines_starting(s, "run ")) steps += std::stoi(l.substr(4));
  CHECK(steps == 1000);
  // The gate goes at 0.008 s (step 400): the wall fix is defined again without it;
  // the paddle turns by 90 degrees over 0.004 s about its centre (period 0.016 s).
  CHECK(s.find("run 400\n# t = 0.008 s (step 400): remove 'gate'\nunfix walls\n") != std::string::npos);
  const std::vector<std::string> mv = lines_starting(s, "fix mv5 all move/mesh mesh m5_paddle rotate origin 0.06 0 0.02 axis 0 0 1 period ");
  REQUIRE(mv.size() == 1);
  CHECK(std::stod(mv[0].substr(mv[0].rfind(' '))) == Approx(0.016).epsilon(1e-12));
  CHECK(lines_starting(s, "unfix mv5").size() == 1);
  // The spawn: radii in at most 8 classes within [2, 3] mm, their shares
  // summing to 1, its count and velocity. Its box (4 cm wide) holds all 50
  // at once, so tinydem's 100 attempts place them in the first step: LIGGGHTS
  // inserts them at 50 per step, in one insertion, whole spheres inside the box.
  const std::vector<std::string> pt = lines_starting(s, "fix pt0_");
  REQUIRE(pt.size() >= 1);
  REQUIRE(pt.size() <= 8);
  for (const std::string& l : pt) {
    const double r = std::stod(l.substr(l.rfind(' ')));
    CHECK(r >= 0.002);
    CHECK(r <= 0.003);
  }
  const std::vector<std::string> pd = lines_starting(s, "fix pd0 all particledistribution/discrete/numberbased");
  REQUIRE(pd.size() == 1);
  std::istringstream shares(pd[0]);
  double sum = 0;
  for (std::string w; shares >> w;)
    if (w.rfind("pt0_", 0) == 0 && shares >> w) sum += std::stod(w);
  CHECK(sum == Approx(1).epsilon(1e-9));
  const std::vector<std::string> ins = lines_starting(s, "fix ins0 all insert/rate/region");
  REQUIRE(ins.size() == 1);
  CHECK_THAT(ins[0], Catch::Contains("nparticles 50 ") && Catch::Contains("vel constant 0 0 -0.3 ") &&
                         Catch::Contains("particlerate 2500000 ") && Catch::Contains("insert_every 1 ") &&
                         Catch::Contains("all_in yes "));
  CHECK(lines_starting(s, "region sp0 block -0.02 0.02 -0.02 0.02 0.1 0.14 units box").size() == 1);
  CHECK(s.find("run 300\nprint           \"inserted: spawn 'spawn0' ${n_ins0} of 50\"\n") != std::string::npos);
  // The bump is a frozen sphere of type 2 in the data file, left out of the dump.
  const LiggghtsDeck::File* data = find_file(d, "particles.data");
  REQUIRE(data);
  CHECK_THAT(data->text, Catch::Contains("1 atoms\n2 atom types\n"));
  // id type diameter density x y z: 1000 times the particles' density, so that m* is the particle's mass.
  CHECK(numbers_after(data->text, "1 2 ") == std::vector<double>{0.006, 2e6, 0.03, 0.03, 0});
  CHECK(lines_starting(s, "fix frozen bumps freeze").size() == 1);
  CHECK(lines_starting(s, "dump_modify dmp sort id thresh type == 1").size() == 1);
  // Each difference is one line, in the README too.
  const LiggghtsDeck::File* readme = find_file(d, "README");
  REQUIRE(readme);
  REQUIRE(!d.differences.empty());
  for (const std::string& line : d.differences) {
    CHECK(line.find('\n') == std::string::npos);
    CHECK_THAT(readme->text, Catch::Contains("- " + line + "\n"));
  }
  CHECK_THAT(readme->text, Catch::Contains("mpirun -np"));
}

namespace {

std::string wall(const std::string& points) {
  return "\n[[mesh]]\nshape = \"rectangle\"\npoints = " + points + "\n";
}

// A spawn with a box of its own, an open box of walls below it (8 cm wide,
// 3 cm high), gravity along -z.
std::string spawn_scene(const std::string& box, int count, const std::string& radius, int rate,
                        const std::string& velocity, double duration = 0.02) {
  return "[run]\nduration = " + std::to_string(duration) +
         "\nframes = 5\ndt = 2e-5\neffects = [\"rotation\", \"sliding\"]\n"
         "domain = [[-0.1, -0.1, -0.01], [0.1, 0.1, 0.1]]\n\n"
         "[material]\ndensity = 2500\nyoung = 5e6\npoisson = 0.3\nrestitution = 0.3\nsliding_friction = 0.4\n\n"
         "[[spawn]]\nname = \"s\"\nbox = " + box + "\ncount = " + std::to_string(count) + "\nradius = " + radius +
         "\nrate = " + std::to_string(rate) + "\nvelocity = " + velocity +
         "\n\n[[mesh]]\ngroup = \"floor\"\nshape = \"rectangle\"\n"
         "points = [[-0.04, -0.04, 0], [0.04, -0.04, 0], [0.04, 0.04, 0], [-0.04, 0.04, 0]]\n" +
         wall("[[-0.04, -0.04, 0], [-0.04, 0.04, 0], [-0.04, 0.04, 0.03], [-0.04, -0.04, 0.03]]") +
         wall("[[0.04, -0.04, 0], [0.04, -0.04, 0.03], [0.04, 0.04, 0.03], [0.04, 0.04, 0]]") +
         wall("[[-0.04, -0.04, 0], [-0.04, -0.04, 0.03], [0.04, -0.04, 0.03], [0.04, -0.04, 0]]") +
         wall("[[-0.04, 0.04, 0], [0.04, 0.04, 0], [0.04, 0.04, 0.03], [-0.04, 0.04, 0.03]]");
}

// The radii classes' shares and radii from the deck's lines for spawn 0.
std::vector<std::pair<double, double>> deck_classes(const std::string& in) {
  std::map<std::string, double> radius;
  for (const std::string& l : lines_starting(in, "fix pt0_"))
    radius[l.substr(4, l.find(' ', 4) - 4)] = std::stod(l.substr(l.rfind(' ')));
  std::vector<std::pair<double, double>> out;
  std::istringstream words(lines_starting(in, "fix pd0 ").at(0));
  for (std::string w, share; words >> w;)
    if (radius.count(w) && words >> share) out.emplace_back(std::stod(share), radius[w]);
  return out;
}

}  // namespace

TEST_CASE("export: a spawn poured alone places `rate` a step where its box holds them all", "[export]") {
  TempDir t;
  // 20 beads of 1 mm in a box of 20 cm: no attempt fails, 5 a step.
  const Scene scene = read_scene(t.write(
      "s.toml", spawn_scene("[[-0.1, -0.1, 0.0], [0.1, 0.1, 0.1]]", 20, "0.001", 5, "[0, 0, 0]")));
  const SpawnPlacement p = place_spawn_alone(scene, 0, 2e-5, 1000);
  REQUIRE(p.radii.size() == 20);
  CHECK(p.complete);
  for (std::size_t k = 0; k < 20; ++k) CHECK(p.steps[k] == std::int64_t(k / 5));
  CHECK(p.rate(2e-5) == Approx(20 / (4 * 2e-5)).epsilon(1e-12));
  // Steps stop where the count is in.
  CHECK(p.steps_run == 4);
}

TEST_CASE("export: LIGGGHTS gets the radii and the rate tinydem's spawn places in a full box", "[export]") {
  TempDir t;
  // The mouth of a stream: 2 x 2 x 2 cm, radii 2-3 mm, 10 attempts a step:
  // the box fills and the stream runs at the rate it clears.
  const Scene scene = read_scene(t.write(
      "s.toml", spawn_scene("[[-0.01, -0.01, 0.07], [0.01, 0.01, 0.09]]", 300, "[0.002, 0.003]", 10,
                            "[0, 0, -0.2]", 0.4)));
  const LiggghtsDeck d = liggghts_deck(scene);
  const std::string& in = find_file(d, "in.tinydem")->text;
  const SpawnPlacement p = place_spawn_alone(scene, 0, d.dt, d.steps);
  REQUIRE(p.complete);
  REQUIRE(p.radii.size() == 300);
  // The classes keep the number and the volume of the placed radii.
  double share = 0, volume = 0, placed = 0;
  for (const auto& [s, r] : deck_classes(in)) {
    share += s;
    volume += s * r * r * r;
  }
  for (double r : p.radii) placed += r * r * r / 300;
  CHECK(share == Approx(1).epsilon(1e-9));
  CHECK(volume == Approx(placed).epsilon(1e-8));
  // The rate: the count over the steps it took, in batches of about 2.5.
  const double rate = 300 / (double(p.steps.back() + 1) * d.dt);
  const std::vector<std::string> ins = lines_starting(in, "fix ins0 all insert/rate/region");
  REQUIRE(ins.size() == 1);
  const std::string tail = ins[0].substr(ins[0].find("particlerate ") + 13);
  CHECK(std::stod(tail) == Approx(rate).epsilon(1e-9));
  const long long every = std::stoll(ins[0].substr(ins[0].find("insert_every ") + 13));
  CHECK(every == std::llround(2.5 / (rate * d.dt)));
  // The difference line says what tinydem placed.
  bool said = false;
  for (const std::string& l : d.differences) said |= l.rfind("spawn 's': LIGGGHTS inserts what tinydem's spawn places", 0) == 0;
  CHECK(said);
}

TEST_CASE("scene export: a deck inserts its spawn's count in LIGGGHTS, as tinydem places it", "[export]") {
  if (!has_liggghts()) {
    WARN("skipped: liggghts not installed (scripts/test.sh installs it: apt-get install liggghts openmpi-bin)");
    std::printf("skipped: liggghts not installed\n");
    return;
  }
  TempDir t;
  // 40 beads through a 2 cm mouth that holds some 20 at a time, onto a floor.
  const std::string file = t.write(
      "s.toml", spawn_scene("[[-0.01, -0.01, 0.05], [0.01, 0.01, 0.065]]", 40, "[0.0015, 0.0025]", 10,
                            "[0, 0, -0.5]", 0.2));
  const std::string dir = t.path("deck");
  const Run e = run_tinydem({"export", file, "--liggghts", dir}, t.dir);
  INFO(e.err);
  REQUIRE(e.code == 0);
  const std::string cmd = "cd '" + dir +
                          "' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 stdbuf -o0 liggghts "
                          "-in in.tinydem -log none > liggghts.txt 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string log = slurp(dir + "/liggghts.txt");
  INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
  REQUIRE(rc == 0);
  CHECK(log.find("inserted: spawn 's' 40 of 40") != std::string::npos);
  const auto frames = particle_frames(dir + "/post");
  REQUIRE(frames.size() == 6);
  CHECK(read_liggghts_dump(frames.back().second).size() == 40);
  // tinydem's own run of the scene ends with the same 40.
  const Run r = run_tinydem({"run", file, "--out", t.path("run"), "--no-render", "--threads", "1"}, t.dir);
  INFO(r.err);
  REQUIRE(r.code == 0);
  std::istringstream energy(slurp(t.path("run") + "/energy.csv"));
  std::string last;
  for (std::string l; std::getline(energy, l);)
    if (!l.empty()) last = l;
  std::vector<std::string> cells;
  std::istringstream row(last);
  for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
  REQUIRE(cells.size() == 9);  // time,kinetic,rotational,potential,elastic,particles,contacts,max_overlap_ratio,removed
  CHECK(std::stoi(cells[5]) == 40);
}

TEST_CASE("export: each mesh group's STL holds its faces, rails as prisms at the rail's radius", "[export]") {
  TempDir t;
  const Scene scene = read_scene(t.write("s.toml", kScene));
  const LiggghtsDeck d = liggghts_deck(scene);
  // A rectangle is two triangles, a triangle one, a segment a 12-sided prism
  // with closed ends (24 sides, 2 x 10 caps); the point has no STL.
  const std::vector<std::pair<std::string, int>> expected = {
      {"meshes/floor.stl", 2}, {"meshes/ramp.stl", 1}, {"meshes/rail.stl", 24 + 20}, {"meshes/gate.stl", 2},
      {"meshes/paddle.stl", 2}};
  for (const auto& [path, n] : expected) {
    INFO(path);
    const LiggghtsDeck::File* f = find_file(d, path);
    REQUIRE(f);
    CHECK(facets(f->text) == n);
  }
  CHECK(find_file(d, "meshes/bump.stl") == nullptr);
  // Every vertex of the rail's prism is at r / cos(pi/12) from its axis (y = 0.05, z = 0.01).
  const std::string& rail = find_file(d, "meshes/rail.stl")->text;
  std::istringstream in(rail);
  int vertices = 0;
  for (std::string w; in >> w;)
    if (w == "vertex") {
      double x, y, z;
      in >> x >> y >> z;
      CHECK(std::hypot(y - 0.05, z - 0.01) == Approx(0.002 / std::cos(M_PI / 12)).epsilon(1e-9));
      CHECK(std::fabs(std::fabs(x) - 0.05) < 1e-12);
      ++vertices;
    }
  CHECK(vertices == 3 * 44);
  // The floor's two triangles cover its corners.
  const std::string& floor = find_file(d, "meshes/floor.stl")->text;
  CHECK_THAT(floor, Catch::Contains("vertex 0.10000000000000001 0.10000000000000001 0\n"));
  CHECK_THAT(floor, Catch::Contains("vertex -0.10000000000000001 -0.10000000000000001 0\n"));
}

TEST_CASE("export: a feature LIGGGHTS has no counterpart for is one line, exit 2, nothing written", "[export]") {
  TempDir t;
  std::string drag = kScene;
  drag.replace(drag.find("effects = [\"rotation\", \"sliding\", \"rolling\"]"), 44,
               "effects = [\"rotation\", \"sliding\", \"rolling\", \"drag\"]");
  drag.replace(drag.find("rolling_friction = 0.08"), 23, "rolling_friction = 0.08\nviscosity = 0.001");
  const std::string scene = t.write("drag.toml", drag);
  const std::string dir = t.path("deck");
  check_one_line_error(run_tinydem({"export", scene, "--liggghts", dir}, t.dir), 2,
                       {"drag.toml", "effect drag", "cannot be exported to LIGGGHTS"});
  CHECK(!fs::exists(dir));

  // A group whose points would have to move.
  std::string moving = kScene;
  moving.replace(moving.find("group = \"paddle\"\naxis"), 16, "group = \"bump\"");
  check_one_line_error(run_tinydem({"export", t.write("moving.toml", moving), "--liggghts", dir}, t.dir), 2,
                       {"mesh group 'bump'", "cannot be exported to LIGGGHTS"});
  CHECK(!fs::exists(dir));
  check_one_line_error(run_tinydem({"export", t.write("ok.toml", kScene)}, t.dir), 2, {"--liggghts"});

  // Cohesion: LIGGGHTS has no DMT law.
  std::string sticky = kScene;
  sticky.replace(sticky.find("effects = [\"rotation\", \"sliding\", \"rolling\"]"), 44,
                 "effects = [\"rotation\", \"sliding\", \"rolling\", \"cohesion\"]");
  sticky.replace(sticky.find("rolling_friction = 0.08"), 23, "rolling_friction = 0.08\nsurface_energy = 0.05");
  check_one_line_error(run_tinydem({"export", t.write("sticky.toml", sticky), "--liggghts", dir}, t.dir), 2,
                       {"sticky.toml", "effect cohesion", "cannot be exported to LIGGGHTS"});
  CHECK(!fs::exists(dir));
}

TEST_CASE("scene export: every built-in scene exports, the differences printed and in DIR/README", "[export]") {
  TempDir t;
  for (const std::string& name : builtin_scenes()) {
    INFO(name);
    const std::string dir = t.path(name);
    const Run r = run_tinydem({"export", name, "--liggghts", dir}, t.dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    for (const char* f : {"in.tinydem", "particles.data", "README", "post/render.toml", "post/mesh000000.csv"})
      CHECK(fs::exists(dir + "/" + f));
    const std::string readme = slurp(dir + "/README");
    int printed = 0;
    std::istringstream out(r.out);
    for (std::string l; std::getline(out, l);)
      if (l.rfind("tinydem: export: differs: ", 0) == 0) {
        ++printed;
        CHECK_THAT(readme, Catch::Contains("- " + l.substr(26) + "\n"));
      }
    CHECK(printed > 0);
    // Each mesh/surface names an STL file that is there.
    for (const std::string& l : lines_starting(slurp(dir + "/in.tinydem"), "fix ")) {
      const std::size_t at = l.find(" mesh/surface file ");
      if (at == std::string::npos) continue;
      const std::string file = l.substr(at + 19, l.find(' ', at + 19) - at - 19);
      CHECK(fs::exists(dir + "/" + file));
    }
  }
}

TEST_CASE("export: a LIGGGHTS dump reads as the particle table, and tinydem render draws it", "[export]") {
  TempDir t;
  const std::string dump =
      "ITEM: TIMESTEP\n500\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-0.1 0.1\n-0.1 0.1\n-0.1 0.3\n"
      "ITEM: ATOMS id x y z radius vx vy vz omegax omegay omegaz \n"
      "7 0.01 0.02 0.03 0.002 1 2 3 4 5 6 \n3 -0.01 0 0.05 0.0025 0 0 -1 0 0 0 \n";
  const std::string dir = t.path("post");
  fs::create_directories(dir);
  write_text(dir + "/particles0.dump", dump);
  write_text(dir + "/particles500.dump", dump);
  const ParticleTable rows = read_liggghts_dump(dir + "/particles500.dump");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].id == 2);  // LIGGGHTS' 3, in id order
  CHECK(rows[1].id == 6);
  CHECK(rows[1].x.z == 0.03);
  CHECK(rows[1].R == 0.002);
  CHECK(rows[1].v.y == 2);
  CHECK(rows[1].w.z == 6);
  CHECK(rows[1].q.w == 1);
  const auto frames = particle_frames(dir);
  REQUIRE(frames.size() == 2);
  CHECK(frames[1].first == 1);
  CHECK(frames[1].second == dir + "/particles500.dump");

  write_text(dir + "/particles1000.dump", dump.substr(0, dump.find("ITEM: ATOMS")) + "ITEM: ATOMS id x y z vx\n");
  try {
    read_liggghts_dump(dir + "/particles1000.dump");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("particles1000.dump:9") && Catch::Contains("radius"));
  }
  fs::remove(dir + "/particles1000.dump");

  const Run r = run_tinydem({"render", dir, "--size", "64x48"}, t.dir);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(fs::exists(dir + "/frame000000.png"));
  CHECK(fs::exists(dir + "/frame000001.png"));
}

TEST_CASE("scene export: every built-in scene's deck runs in LIGGGHTS for 200 steps", "[export]") {
  if (!has_liggghts()) {
    WARN("skipped: liggghts not installed (scripts/test.sh installs it: apt-get install liggghts openmpi-bin)");
    std::printf("skipped: liggghts not installed\n");
    return;
  }
  TempDir t;
  for (const std::string& name : builtin_scenes()) {
    INFO(name);
    const std::string dir = t.path(name);
    // The quick form where the scene has one.
    Run r = run_tinydem({"export", name, "--quick", "--liggghts", dir}, t.dir);
    if (r.code != 0) r = run_tinydem({"export", name, "--liggghts", dir}, t.dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    // Every run between the events shortened, so that each event's commands
    // run too, 200 steps in all.
    std::istringstream in(slurp(dir + "/in.tinydem"));
    std::vector<std::string> lines;
    int runs = 0;
    for (std::string l; std::getline(in, l);) {
      lines.push_back(l);
      runs += l.rfind("run ", 0) == 0;
    }
    REQUIRE(runs > 0);
    std::string deck;
    for (const std::string& l : lines)
      deck += (l.rfind("run ", 0) == 0 ? "run " + std::to_string(std::max(1, 200 / runs)) : l) + "\n";
    write_text(dir + "/in.short", deck);
    const std::string cmd = "cd '" + dir +
                            "' && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 stdbuf -o0 liggghts "
                            "-in in.short -log none > liggghts.txt 2>&1";
    const int rc = std::system(cmd.c_str());
    const std::string log = slurp(dir + "/liggghts.txt");
    INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
    CHECK(rc == 0);
    CHECK(log.find("ERROR") == std::string::npos);
    CHECK(log.find("Loop time of") != std::string::npos);
    REQUIRE(fs::exists(dir + "/post/particles0.dump"));
    // The dump of frame 0 reads and draws with the scene's camera and mesh.
    read_liggghts_dump(dir + "/post/particles0.dump");
    const Run drawn = run_tinydem({"render", dir + "/post", "--size", "64x48"}, t.dir);
    INFO(drawn.err);
    CHECK(drawn.code == 0);
    CHECK(fs::exists(dir + "/post/frame000000.png"));
  }
}
