// Hostile input: scene files, particle files and meshes that used to hang a
// run, exhaust memory or run on silently with nonsense. Each is refused at
// the start with one line naming the file and the line or key (exit code 2,
// nothing written), warned about, or bounded (docs/stability.md, "Input
// checked at the start").
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/child_process.hpp"
#include "tests/input_errors.hpp"
#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/mesh/read_mesh.hpp"
#include "scenes/run/measure.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"
#include "tests/stability/stability.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TINYDEM_HOSTILE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TINYDEM_HOSTILE_ASAN 1
#endif
#endif

using namespace tinydem;
using Catch::Contains;
namespace fs = std::filesystem;
using tinydem_test::check_message;
using tinydem_test::check_one_line_error;
using tinydem_test::input_error;
using tinydem_test::run_tinydem;
using tinydem_test::TempDir;
using tinydem::stability::figure;

namespace {

#ifdef TINYDEM_HOSTILE_ASAN
constexpr double kSlow = 10;  // sanitizers slow everything down
#else
constexpr double kSlow = 1;
#endif

// A valid scene; the comments are the line numbers.
const std::string kRun =
    "[run]\n"                                // 1
    "duration = 0.01\n"                      // 2
    "frames = 2\n"                           // 3
    "dt = 1e-5\n"                            // 4
    "domain = [[-1, -1, -1], [1, 1, 1]]\n";  // 5
const std::string kMaterial =
    "[material]\n"           // 6
    "density = 2500\n"       // 7
    "young = 1e7\n"          // 8
    "poisson = 0.3\n"        // 9
    "restitution = 0.5\n";   // 10
const std::string kBase = kRun + kMaterial;

std::string particle(const std::string& position, double radius) {
  return "[[particle]]\nposition = " + position + "\nradius = " + std::to_string(radius) + "\n";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string csv_row(double x, double y, double z, double r) {
  char s[160];
  std::snprintf(s, sizeof s, "%.9g,%.9g,%.9g,%.9g,0,0,0,1,0,0,0,0,0,0\n", x, y, z, r);
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

// --- 1. nonsense in a scene file ---

TEST_CASE("hostile: a particle not inside the domain, or wider than it, is refused", "[hostile]") {
  TempDir tmp;
  // Centre inside, sphere across the face x = 1.
  const std::string across = tmp.write("across.toml", kBase + particle("[0.995, 0, 0]", 0.01));
  check_message(input_error([&] { read_scene(across); }),
                {"across.toml:12:", "particle[0].position", "not inside run.domain", "along x"});
  const std::string outside = tmp.write("outside.toml", kBase + particle("[0, 0, 5]", 0.01));
  check_message(input_error([&] { read_scene(outside); }), {"outside.toml:12:", "particle[0].position", "along z"});
  const std::string wide = tmp.write("wide.toml", kBase + particle("[0, 0, 0]", 1.5));
  check_message(input_error([&] { read_scene(wide); }),
                {"wide.toml:13:", "particle[0].radius", "wider than run.domain", "<= 1 m"});
  // Touching the walls is inside.
  CHECK_NOTHROW(read_scene(tmp.write("touching.toml", kBase + particle("[0.99, -0.99, 0]", 0.01))));
}

TEST_CASE("hostile: a particles_file row not inside the domain is refused, naming the row", "[hostile]") {
  TempDir tmp;
  tmp.write("state.csv", std::string(kParticleCsvHeaderWithoutId) + "\n" + csv_row(0, 0, 0, 0.01) + csv_row(0, 0, -1.2, 0.01));
  const std::string scene =
      tmp.write("scene.toml", with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"state.csv\"\n"));
  check_message(input_error([&] { read_scene(scene); }),
                {"scene.toml:5:", "run.particles_file", "'state.csv' row 2", "not inside run.domain"});
}

TEST_CASE("hostile: a spawn box not inside the domain, or narrower than its radius, is refused", "[hostile]") {
  TempDir tmp;
  const std::string spawn = "[[spawn]]\nbox = [[-0.5, -0.5, 0], [0.5, 0.5, 0.5]]\ncount = 50\nradius = [0.001, 0.002]\n";
  CHECK_NOTHROW(read_scene(tmp.write("ok.toml", kBase + spawn)));
  const std::string outside = tmp.write("outside.toml", kBase + with(spawn, "0.5]]", "1.5]]"));
  check_message(input_error([&] { read_scene(outside); }), {"outside.toml:12:", "spawn[0].box", "not inside run.domain", "along z"});
  // 2 r_max = 0.02 m against a box 0.01 m high: no sphere fits (today: 0 of 50 placed without a word).
  const std::string flat_text = kBase + with(spawn, "[0.5, 0.5, 0.5]", "[0.5, 0.5, 0.01]");
  const std::string flat = tmp.write("flat.toml", flat_text);
  const std::string thick = tmp.write("thick.toml", with(flat_text, "radius = [0.001, 0.002]", "radius = 0.01"));
  CHECK_NOTHROW(read_scene(flat));  // 2 r_max = 0.004 m fits in 0.01 m
  check_message(input_error([&] { read_scene(thick); }),
                {"thick.toml:14:", "spawn[0].radius", "does not fit the box", "along z", "<= 0.005 m"});
}

TEST_CASE("hostile: run.dt longer than a frame interval is refused", "[hostile]") {
  TempDir tmp;
  // dt = 0.5 s on a run of 0.01 s: it used to run on to t = 0.5 s.
  const std::string long_dt = tmp.write("long_dt.toml", with(kBase, "dt = 1e-5", "dt = 0.5") + particle("[0, 0, 0]", 0.01));
  check_message(input_error([&] { read_scene(long_dt); }),
                {"long_dt.toml:4:", "run.dt", "longer than one frame interval", "0.005 s"});
  // Through --set: the override is named.
  check_message(input_error([&] { read_scene(tmp.write("s.toml", kBase), {"run.dt=0.5"}); }),
                {"--set run.dt=0.5", "run.dt"});
  check_message(input_error([&] { read_scene(tmp.write("f.toml", kBase), {"run.frames=1000000000"}); }),
                {"--set run.frames=1000000000", "run.frames", "share steps", "run.frames <= 1000"});
  // The command line: exit 2, one line, nothing written.
  const std::string out = tmp.path("out");
  const tinydem_test::Run r = run_tinydem({"run", long_dt, "--out", out, "--no-render"}, tmp.dir);
  check_one_line_error(r, 2, {"long_dt.toml:4:", "run.dt"});
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("hostile: more frames than steps with the reference step is refused before the run", "[hostile]") {
  TempDir tmp;
  // No run.dt: the reference step of a 1 cm bead at E = 1e7 is about 1.5e-4 s,
  // some 70 steps in 0.01 s.
  const std::string base = with(kBase, "dt = 1e-5\n", "") + particle("[0, 0, 0]", 0.01);
  const std::string scene = tmp.write("scene.toml", base);
  CHECK_NOTHROW(Simulation(read_scene(scene)));
  const Scene many = read_scene(scene, {"run.frames=1000000000"});
  check_message(input_error([&] { Simulation sim(many); }),
                {"scene.toml", "run.frames", "1000000000 frames are more than the", "reference step", "run.frames <="});
  // A reference step longer than the whole run (frames = 1).
  const Scene brief = read_scene(scene, {"run.duration=1e-6", "run.frames=1"});
  check_message(input_error([&] { Simulation sim(brief); }),
                {"scene.toml", "run.frames", "reference step", "longer than one frame interval"});
  // The command line: exit 2 with one line (and, once `tinydem run` builds
  // the Simulation before it creates the output directory, nothing written).
  const tinydem_test::Run r =
      run_tinydem({"run", scene, "--out", tmp.path("out"), "--no-render", "--set", "run.frames=1000000000"}, tmp.dir);
  check_one_line_error(r, 2, {"scene.toml", "run.frames"});
}

TEST_CASE("hostile: rolling or twisting without rotation is refused", "[hostile]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", kBase);
  check_message(input_error([&] { read_scene(scene, {"run.effects=[\"sliding\", \"rolling\"]"}); }),
                {"run.effects", "rolling needs rotation", "add \"rotation\""});
  check_message(input_error([&] { read_scene(scene, {"run.effects=[\"twisting\"]"}); }),
                {"run.effects", "twisting needs rotation"});
  CHECK(read_scene(scene, {"run.effects=[\"sliding\"]"}).effects == kSliding);
  CHECK(read_scene(scene, {"run.effects=[\"rotation\", \"rolling\"]"}).effects == (kRotation | kRolling));
}

TEST_CASE("hostile: a coefficient of an effect that is off is warned about, not refused", "[hostile]") {
  TempDir tmp;
  const std::string scene = tmp.write(
      "scene.toml", kBase + "sliding_friction = 0.4\nrolling_friction = 0.1\ntwisting_friction = 0.2\nviscosity = 1e-3\n");
  CHECK(read_scene(scene).warnings.empty());  // all effects on
  const Scene s = read_scene(scene, {"run.effects=[\"rotation\", \"sliding\"]"});
  REQUIRE(s.warnings.size() == 3);
  check_message(s.warnings[0], {"scene.toml:12:", "material.rolling_friction", "rolling is off"});
  check_message(s.warnings[1], {"scene.toml:13:", "material.twisting_friction", "twisting is off"});
  check_message(s.warnings[2], {"scene.toml:14:", "material.viscosity", "drag is off"});
  // Without sliding: its coefficient is unused unless twisting takes 2/3 of it.
  const Scene no_sliding = read_scene(tmp.write("b.toml", kBase + "sliding_friction = 0.4\n"), {"run.effects=[\"rotation\", \"twisting\"]"});
  CHECK(no_sliding.warnings.empty());
  const Scene none = read_scene(tmp.write("c.toml", kBase + "sliding_friction = 0.4\n"), {"run.effects=[\"rotation\"]"});
  REQUIRE(none.warnings.size() == 1);
  CHECK_THAT(none.warnings[0], Contains("material.sliding_friction"));
  // Defaults never warn: only what the file sets.
  CHECK(read_scene(tmp.write("d.toml", kBase), {"run.effects=[]"}).warnings.empty());
  // The accuracy study switches rolling off on scenes that set rolling_friction.
  const Scene heap = read_scene(TINYDEM_SOURCE_DIR "/scenes/builtin/heap.toml", {"run.effects=[\"rotation\", \"sliding\"]"}, true);
  REQUIRE(heap.warnings.size() == 1);
  CHECK_THAT(heap.warnings[0], Contains("material.rolling_friction"));
}

TEST_CASE("hostile: particles deep inside each other at the start are refused, naming both", "[hostile]") {
  TempDir tmp;
  // Three coincident particles (at E = 1e9 they used to be blown out of the domain).
  const std::string three = tmp.write(
      "three.toml", kBase + particle("[0, 0, 0]", 0.01) + particle("[0, 0, 0]", 0.01) + particle("[0, 0, 0]", 0.01));
  check_message(input_error([&] { read_scene(three); }),
                {"three.toml:15:", "particle[1].position", "overlaps particle[0]", "200% of the smaller radius"});
  // 60% of the smaller radius is refused, 40% is not.
  const std::string deep = tmp.write("deep.toml", kBase + particle("[0, 0, 0]", 0.01) + particle("[0.012, 0, 0]", 0.008));
  check_message(input_error([&] { read_scene(deep); }), {"particle[1].position", "overlaps particle[0]", "75%"});
  CHECK_NOTHROW(read_scene(tmp.write("ok.toml", kBase + particle("[0, 0, 0]", 0.01) + particle("[0.0148, 0, 0]", 0.008))));
  // A small particle inside a large one (bands of radii a factor 1000 apart).
  const std::string inside = tmp.write("inside.toml", kBase + particle("[0.2, 0, 0]", 0.3) + particle("[0.3, 0.1, 0]", 0.0003));
  check_message(input_error([&] { read_scene(inside); }), {"particle[1].position", "overlaps particle[0]"});
  // Between an entry and a particles_file row, and between two rows.
  tmp.write("state.csv", std::string(kParticleCsvHeaderWithoutId) + "\n" + csv_row(0.5, 0, 0, 0.01) + csv_row(0.5, 0, 0.001, 0.01));
  const std::string with_file = with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"state.csv\"\n");
  check_message(input_error([&] { read_scene(tmp.write("rows.toml", with_file)); }),
                {"rows.toml:5:", "run.particles_file", "'state.csv' row 2", "overlaps 'state.csv' row 1"});
  check_message(input_error([&] { read_scene(tmp.write("mixed.toml", with_file + particle("[0.5, 0, 0.0005]", 0.01))); }),
                {"run.particles_file", "'state.csv' row 1", "overlaps particle[0]"});
}

TEST_CASE("hostile: the overlap check of 100,000 particles takes well under a second", "[hostile]") {
  TempDir tmp;
  // A lattice of spacing 2 mm with radii 0.6 to 1 mm (touching at most): no
  // overlap anywhere.
  std::ostringstream rows;
  rows << kParticleCsvHeaderWithoutId << "\n";
  std::size_t n = 0;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j)
      for (int k = 0; k < 40; ++k, ++n) {
        rows << csv_row(-0.05 + 0.002 * i, -0.05 + 0.002 * j, -0.04 + 0.002 * k, 0.0006 + 0.0004 * ((i + j + k) % 5) / 4);
      }
  REQUIRE(n == 100000);
  tmp.write("lattice.csv", rows.str());
  const std::string scene =
      tmp.write("scene.toml", with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"lattice.csv\"\n"));
  auto t0 = std::chrono::steady_clock::now();
  CHECK(read_particles_csv(tmp.path("lattice.csv")).size() == 100000);
  const double csv_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  CHECK(read_scene(scene).particles.size() == 100000);
  const double ok_seconds = seconds_since(t0);
  // The same with one pair of coincident particles at the end.
  std::string text = rows.str() + csv_row(0.01, 0.01, 0.012, 0.0006);
  tmp.write("lattice.csv", text);
  t0 = std::chrono::steady_clock::now();
  check_message(input_error([&] { read_scene(scene); }), {"'lattice.csv' row 100001", "overlaps"});
  const double bad_seconds = seconds_since(t0);
  // All 100,000 at one point: refused at the first pair.
  std::ostringstream pile;
  pile << kParticleCsvHeaderWithoutId << "\n";
  for (int i = 0; i < 100000; ++i) pile << csv_row(0, 0, 0, 0.001);
  tmp.write("lattice.csv", pile.str());
  t0 = std::chrono::steady_clock::now();
  check_message(input_error([&] { read_scene(scene); }), {"'lattice.csv' row 2", "overlaps 'lattice.csv' row 1"});
  const double pile_seconds = seconds_since(t0);
  INFO("read_scene of 100,000 rows: " << ok_seconds << " s valid, of which " << csv_seconds << " s reading the CSV; "
                                       << bad_seconds << " s with an overlap, " << pile_seconds
                                       << " s all coincident");
  figure("hostile input: 100,000 particles: read_scene %.3f s, of which the CSV %.3f s", ok_seconds, csv_seconds);
  CHECK(ok_seconds - csv_seconds < 0.5 * kSlow);  // the checks of the whole scene
  CHECK(ok_seconds < 1.0 * kSlow);
  CHECK(bad_seconds < 1.0 * kSlow);
  CHECK(pile_seconds < 1.0 * kSlow);
}

// --- 2. files read without bounds ---

TEST_CASE("hostile: a FIFO, a device or a huge file is refused before it is read", "[hostile]") {
  TempDir tmp;
  const std::string fifo_csv = tmp.path("fifo.csv"), fifo_off = tmp.path("fifo.off"), fifo_toml = tmp.path("fifo.toml");
  for (const std::string& p : {fifo_csv, fifo_off, fifo_toml}) REQUIRE(::mkfifo(p.c_str(), 0600) == 0);
  fs::create_symlink("/dev/zero", tmp.path("zero.stl"));
  fs::create_symlink("/dev/zero", tmp.path("zero.toml"));
  // A sparse file one byte over 1 GiB: refused by its size, never read.
  const std::string huge = tmp.path("huge.csv");
  std::ofstream(huge).close();
  fs::resize_file(huge, kMaxInputFileBytes + 1);

  // The readers themselves.
  check_message(input_error([&] { read_particles_csv(fifo_csv); }), {"fifo.csv", "not a regular file (a FIFO)"});
  check_message(input_error([&] { read_particles_csv("/dev/zero"); }), {"/dev/zero", "not a regular file (a character device)"});
  check_message(input_error([&] { read_particles_csv(huge); }), {"huge.csv", "larger than 1 GiB"});
  check_message(input_error([&] { read_mesh_file(fifo_off, 0, {}, 0); }), {"fifo.off", "a FIFO"});
  check_message(input_error([&] { read_mesh_file(tmp.path("zero.stl"), 0, {}, 0); }), {"zero.stl", "a character device"});
  check_message(input_error([&] { read_scene(fifo_toml); }), {"fifo.toml", "a FIFO"});
  check_message(input_error([&] { read_scene(tmp.path("zero.toml")); }), {"zero.toml", "a character device"});
  // The bound holds for what is read, too.
  const std::string small = tmp.write("small.txt", std::string(100, 'x'));
  check_message(input_error([&] { read_file(small, 64); }), {"small.txt", "larger than 64 bytes"});
  CHECK(read_file(small, 100).size() == 100);

  // Through a scene: the key is named.
  const std::string scene_csv = tmp.write("a.toml", with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"/dev/urandom\"\n"));
  check_message(input_error([&] { read_scene(scene_csv); }), {"a.toml:5:", "run.particles_file", "character device"});
  const std::string scene_fifo = tmp.write("b.toml", with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"fifo.csv\"\n"));
  check_message(input_error([&] { read_scene(scene_fifo); }), {"b.toml:5:", "run.particles_file", "a FIFO"});
  const std::string scene_mesh = tmp.write("c.toml", kBase + "[[mesh]]\nfile = \"fifo.off\"\n");
  check_message(input_error([&] { read_scene(scene_mesh); }), {"c.toml:12:", "mesh[0].file", "a FIFO"});
  const std::string scene_huge = tmp.write("d.toml", with(kBase, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"huge.csv\"\n"));
  check_message(input_error([&] { read_scene(scene_huge); }), {"d.toml:5:", "run.particles_file", "larger than 1 GiB"});

  // The command line: exit 2 with one line, no output directory.
  const std::string out = tmp.path("out");
  check_one_line_error(run_tinydem({"run", scene_csv, "--out", out, "--no-render"}, tmp.dir), 2, {"run.particles_file"});
  check_one_line_error(run_tinydem({"run", fifo_toml, "--out", out, "--no-render"}, tmp.dir), 2, {"fifo.toml", "FIFO"});
  check_one_line_error(run_tinydem({"check-mesh", fifo_off}, tmp.dir), 2, {"fifo.off", "FIFO"});
  CHECK_FALSE(fs::exists(out));
}

// --- 3. meshes whose checks grew with the square of the faces ---

TEST_CASE("hostile: thousands of copies of one triangle are checked quickly and counted", "[hostile]") {
  const int copies = 3000;
  std::vector<Element> elements;
  for (int k = 0; k < copies; ++k) {
    Element e;
    e.shape = Shape::Triangle;
    e.v[0] = {0, 0, 0};
    e.v[1] = {0.01, 0, 0};
    e.v[2] = {0, 0.01, 0};
    elements.push_back(e);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const MeshReport r = check_mesh(elements, 1, {});
  const double seconds = seconds_since(t0);
  INFO(copies << " copies checked in " << seconds << " s");
  figure("hostile input: %d copies of one triangle checked in %.3f s", copies, seconds);
  CHECK(seconds < 2.0 * kSlow);
  CHECK(r.group[0].self_intersections == copies - 1);  // each copy against the first
  CHECK(r.group[0].self_intersections_complete);
  std::size_t listed = 0;
  for (const MeshProblem& p : r.errors)
    if (p.kind == "self_intersection") {
      ++listed;
      CHECK(p.element == 0);
      CHECK_THAT(p.what, Contains("coincide"));
    }
  CHECK(listed == kMaxSelfIntersectionsListed);
  CHECK(r.self_intersections_not_listed == copies - 1 - kMaxSelfIntersectionsListed);
  const std::string text = format_report(r, "copies.off");
  CHECK_THAT(text, Contains("2999 self_intersection"));
  CHECK_THAT(text, Contains("more\n"));

  // `tinydem check-mesh` on the OFF file: exit 1 (errors), quickly, with the count.
  TempDir tmp;
  std::ostringstream off;
  off << "OFF\n3 " << copies << " 0\n0 0 0\n0.01 0 0\n0 0.01 0\n";
  for (int k = 0; k < copies; ++k) off << "3 0 1 2\n";
  const std::string path = tmp.write("copies.off", off.str());
  const tinydem_test::Run run = run_tinydem({"check-mesh", path}, tmp.dir);
  CHECK(run.code == 1);
  CHECK_THAT(run.out, Contains("2999 self_intersection"));
}

TEST_CASE("hostile: a thousand faces that all cross each other are counted, the first hundred kept", "[hostile]") {
  // Triangles in planes through the z axis, each turned a little about it:
  // every pair crosses along the axis, and no two share a vertex.
  const int n = 1000;
  std::vector<Element> elements;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < n; ++k) {
    const double a = pi * k / n, c = std::cos(a), s = std::sin(a);
    Element e;
    e.shape = Shape::Triangle;
    e.v[0] = {0.01 * c, 0.01 * s, -0.01};
    e.v[1] = {0.01 * c, 0.01 * s, 0.01};
    e.v[2] = {-0.01 * c, -0.01 * s, 0.0};
    elements.push_back(e);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const MeshReport r = check_mesh(elements, 1, {});
  const double seconds = seconds_since(t0);
  INFO("checked in " << seconds << " s");
  figure("hostile input: %d faces crossing each other checked in %.3f s", n, seconds);
  CHECK(seconds < 10.0 * kSlow);
  CHECK(r.group[0].self_intersections == std::size_t(n) * (n - 1) / 2);
  std::size_t listed = 0;
  for (const MeshProblem& p : r.errors) listed += p.kind == "self_intersection";
  CHECK(listed == kMaxSelfIntersectionsListed);
  CHECK(r.errors.front().element == 0);  // the first by element index
  CHECK_THAT(format_report(r, "fan"), Contains("499500 self_intersection"));
}

// --- 4. the flow measure's summary ---

TEST_CASE("hostile: the flow summary has no undefined rows", "[hostile]") {
  Scene s;
  s.file = "flow.toml";
  s.duration = 1;
  s.frames = 2;
  s.dt = 1e-3;
  s.domain = {{-1, -1, -1}, {1, 1, 1}};
  s.material.density = 1000;
  s.material.young = 1e6;
  s.material.poisson = 0.3;
  s.material.restitution = 0.5;
  ParticleRow bead;
  bead.x = {0, 0, 0.5};
  bead.R = 0.01;
  s.particles.push_back(bead);
  const Simulation sim(s);
  MeasureSpec spec;
  spec.type = MeasureType::Flow;
  spec.below = 0;
  const auto probe = make_flow_probe(spec);
  auto quantities = [&](const std::vector<std::vector<double>>& rows) {
    std::vector<std::string> q;
    for (const SummaryRow& r : probe->summarize(rows, sim)) {
      INFO(r.quantity << " = " << r.value);
      CHECK(std::isfinite(r.value));
      q.push_back(r.quantity);
    }
    return q;
  };
  using V = std::vector<std::string>;
  // Nothing passed: no first passage, no rate.
  CHECK(quantities({{0, 0, 0, 0}, {500, 0.5, 0, 0}, {1000, 1, 0, 0}}) == V{"passed", "passed_mass"});
  // The mass jumps from 10% to 60% between two samples: the early half of the
  // window (20% to 50%) holds no sample (it printed rate_early = nan).
  CHECK(quantities({{0, 0, 0, 0}, {100, 0.1, 1, 0.1}, {200, 0.2, 6, 0.6}, {300, 0.3, 7, 0.7}, {400, 0.4, 10, 1.0}}) ==
        V{"passed", "passed_mass", "first_passage", "rate", "rate_late"});
  // Sampled often enough: every row.
  CHECK(quantities({{0, 0, 0, 0}, {100, 0.1, 3, 0.3}, {200, 0.2, 4, 0.4}, {300, 0.3, 6, 0.6}, {400, 0.4, 7, 0.7},
                    {500, 0.5, 10, 1.0}}) == V{"passed", "passed_mass", "first_passage", "rate", "rate_early", "rate_late"});
}
