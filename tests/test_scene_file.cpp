// Scene files (scenes/scene_file/read_scene.cpp) and mesh files (scenes/mesh/read_mesh.cpp):
// valid input parses into the expected values, and every kind of bad input
// is an InputError whose one-line message names the file and the key or line.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "input_errors.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"
#include "solver/effects.hpp"
#include "scenes/mesh/read_mesh.hpp"

using namespace tinydem;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

using tinydem_test::TempDir;

using tinydem_test::check_message;
using tinydem_test::input_error;

// Replaces the first `from` in text (which must be there) by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// A minimal valid scene; the comments are the line numbers.
const std::string kRun =
    "[run]\n"                                // 1
    "duration = 0.01\n"                      // 2
    "frames = 2\n"                           // 3
    "domain = [[-1, -1, -1], [1, 1, 1]]\n";  // 4
const std::string kMaterial =
    "[material]\n"           // 5
    "density = 2500\n"       // 6
    "young = 1e7\n"          // 7
    "poisson = 0.3\n"        // 8
    "restitution = 0.5\n";   // 9
const std::string kBase = kRun + kMaterial;

const std::string kParticle = "[[particle]]\nposition = [0, 0, 0]\nradius = 0.01\n";

// Two triangles and a unit square, OFF.
const std::string kPlateOff =
    "OFF\n"
    "4 2 0\n"
    "0 0 0\n"
    "2 0 0\n"
    "2 2 0\n"
    "0 2 0\n"
    "3 0 1 2\n"
    "3 0 2 3\n";

const std::string kAsciiStl =
    "solid test\n"               // 1
    "  facet normal 0 0 1\n"     // 2
    "    outer loop\n"           // 3
    "      vertex 0 0 0\n"       // 4
    "      vertex 1 0 0\n"       // 5
    "      vertex 0 1 0\n"       // 6
    "    endloop\n"              // 7
    "  endfacet\n"               // 8
    "  facet normal 0 0 1\n"     // 9
    "    outer loop\n"           // 10
    "      vertex 1 0 0\n"       // 11
    "      vertex 1 1 0\n"       // 12
    "      vertex 0 1 0\n"       // 13
    "    endloop\n"              // 14
    "  endfacet\n"               // 15
    "endsolid test\n";           // 16

void put_u32(std::string& out, std::uint32_t u) {
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>((u >> (8 * b)) & 0xff));
}

void put_float(std::string& out, float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, sizeof u);
  put_u32(out, u);
}

// A binary STL; its header starts with "solid" like many exporters write it.
std::string binary_stl(const std::vector<std::array<float, 9>>& triangles) {
  std::string out = "solid binary";
  out.resize(80, '\0');
  put_u32(out, static_cast<std::uint32_t>(triangles.size()));
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c) put_float(out, c == 2 ? 1.f : 0.f);  // normal
    for (float x : t) put_float(out, x);
    out.append(2, '\0');  // attribute byte count
  }
  return out;
}

}  // namespace

// --- valid scenes ---

TEST_CASE("a minimal scene gets the documented defaults", "[scene]") {
  TempDir tmp;
  const std::string path = tmp.write("minimal.toml", kBase);
  const Scene s = read_scene(path);

  CHECK(s.file == path);
  CHECK(s.name == "minimal");
  CHECK(s.duration == 0.01);
  CHECK(s.frames == 2);
  CHECK(s.dt == 0);
  CHECK(s.gravity == Vec3{0, 0, -9.81});
  CHECK(s.skin == 0);
  CHECK(s.domain.lo == Vec3{-1, -1, -1});
  CHECK(s.domain.hi == Vec3{1, 1, 1});
  // All five effects by default; drag is cleared because the viscosity is 0.
  CHECK(s.effects == (kRotation | kSliding | kRolling | kTwisting));

  CHECK(s.material.density == 2500);  // an integer where a number is expected
  CHECK(s.material.young == 1e7);
  CHECK(s.material.poisson == 0.3);
  CHECK(s.material.restitution == 0.5);
  CHECK(s.material.sliding_friction == 0.3);
  CHECK(s.material.rolling_friction == 0.1);
  CHECK(s.material.twisting_friction == Approx(0.2));
  CHECK(s.material.viscosity == 0);

  CHECK(s.wall.rigid());
  CHECK(s.wall.young == std::numeric_limits<double>::infinity());
  CHECK(s.wall.restitution == s.material.restitution);
  CHECK(s.wall.sliding_friction == s.material.sliding_friction);
  CHECK(s.wall.density == s.material.density);

  CHECK(s.particles.empty());
  CHECK(s.spawns.empty());
  CHECK(s.mesh.elements.empty());
  CHECK(s.mesh.groups.empty());
  CHECK(s.group_names.empty());
}

TEST_CASE("a full scene parses into the expected values", "[scene]") {
  TempDir tmp;
  tmp.write("sub/meshes/plate.off", kPlateOff);
  const std::string path = tmp.write("sub/full.toml",
                                     "# a complete scene\n"
                                     "[run]\n"
                                     "duration = 0.002\n"
                                     "frames = 20\n"
                                     "dt = 1e-6\n"
                                     "gravity = [0, -1.5, -9.81]\n"
                                     "effects = [\"rotation\", \"sliding\", \"rolling\", \"twisting\", \"drag\"]\n"
                                     "domain = [[-1, -2, -3], [1, 2, 3.5]]\n"
                                     "skin = 0.001\n"
                                     "\n"
                                     "[material]\n"
                                     "density = 2600.0\n"
                                     "young = 1e8\n"
                                     "poisson = 0.25\n"
                                     "restitution = 1\n"
                                     "sliding_friction = 0.6\n"
                                     "rolling_friction = 0.05\n"
                                     "viscosity = 1e-3\n"
                                     "\n"
                                     "[wall_material]\n"
                                     "young = 2e11\n"
                                     "poisson = 0.28\n"
                                     "\n"
                                     "[[particle]]\n"
                                     "position = [0, 0, 0.01]\n"
                                     "radius = 0.01\n"
                                     "velocity = [0, 0, -1]\n"
                                     "angular_velocity = [1, 2, 3]\n"
                                     "orientation = [2, 0, 0, 0]\n"
                                     "\n"
                                     "[[particle]]\n"
                                     "position = [0.5, 0, 0.01]\n"
                                     "radius = 0.02\n"
                                     "\n"
                                     "[[spawn]]\n"
                                     "box = [[-0.1, -0.1, 0.3], [0.1, 0.1, 0.4]]\n"
                                     "count = 1000\n"
                                     "radius = [0.002, 0.01]\n"
                                     "velocity = [0, 0, -1]\n"
                                     "rate = 50\n"
                                     "seed = 7\n"
                                     "\n"
                                     "[[spawn]]\n"
                                     "box = [[0, 0, 0], [1, 1, 1]]\n"
                                     "count = 3\n"
                                     "radius = 0.005\n"
                                     "\n"
                                     "[[mesh]]\n"
                                     "shape = \"rectangle\"\n"
                                     "points = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]\n"
                                     "group = \"floor\"\n"
                                     "\n"
                                     "[[mesh]]\n"
                                     "file = \"meshes/plate.off\"\n"
                                     "radius = 0.002\n"
                                     "\n"
                                     "[[mesh]]\n"
                                     "shape = \"segment\"\n"
                                     "points = [[0, 0, 1], [0, 0, 2]]\n"
                                     "radius = 0.01\n");
  const Scene s = read_scene(path);

  CHECK(s.name == "full");
  CHECK(s.duration == 0.002);
  CHECK(s.frames == 20);
  CHECK(s.dt == 1e-6);
  CHECK(s.gravity == Vec3{0, -1.5, -9.81});
  CHECK(s.domain.lo == Vec3{-1, -2, -3});
  CHECK(s.domain.hi == Vec3{1, 2, 3.5});
  CHECK(s.skin == 0.001);
  CHECK(s.effects == (kRotation | kSliding | kRolling | kTwisting | kDrag | kMesh));

  CHECK(s.material.density == 2600);
  CHECK(s.material.young == 1e8);
  CHECK(s.material.poisson == 0.25);
  CHECK(s.material.restitution == 1);
  CHECK(s.material.sliding_friction == 0.6);
  CHECK(s.material.rolling_friction == 0.05);
  CHECK(s.material.twisting_friction == Approx(0.4));  // 2/3 of sliding
  CHECK(s.material.viscosity == 1e-3);

  CHECK_FALSE(s.wall.rigid());
  CHECK(s.wall.young == 2e11);
  CHECK(s.wall.poisson == 0.28);
  CHECK(s.wall.restitution == 1);
  CHECK(s.wall.sliding_friction == 0.6);

  REQUIRE(s.particles.size() == 2);
  CHECK(s.particles[0].x == Vec3{0, 0, 0.01});
  CHECK(s.particles[0].R == 0.01);
  CHECK(s.particles[0].v == Vec3{0, 0, -1});
  CHECK(s.particles[0].w == Vec3{1, 2, 3});
  CHECK(s.particles[0].q.w == 1);  // normalised
  CHECK(s.particles[1].R == 0.02);
  CHECK(s.particles[1].v == Vec3{});
  CHECK(s.particles[1].q.w == 1);

  REQUIRE(s.spawns.size() == 2);
  CHECK(s.spawns[0].box.lo == Vec3{-0.1, -0.1, 0.3});
  CHECK(s.spawns[0].box.hi == Vec3{0.1, 0.1, 0.4});
  CHECK(s.spawns[0].count == 1000);
  CHECK(s.spawns[0].r_min == 0.002);
  CHECK(s.spawns[0].r_max == 0.01);
  CHECK(s.spawns[0].velocity == Vec3{0, 0, -1});
  CHECK(s.spawns[0].rate == 50);
  CHECK(s.spawns[0].seed == 7);
  CHECK(s.spawns[1].r_min == 0.005);
  CHECK(s.spawns[1].r_max == 0.005);
  CHECK(s.spawns[1].rate == 100);
  CHECK(s.spawns[1].seed == 1);

  // One group per [[mesh]] entry, in order; the file's path is relative to the scene.
  REQUIRE(s.mesh.groups.size() == 3);
  CHECK(s.group_names == std::vector<std::string>{"floor", "mesh1", "mesh2"});
  REQUIRE(s.mesh.elements.size() == 4);
  const Element& floor = s.mesh.elements[0];
  CHECK(floor.shape == Shape::Rectangle);
  CHECK(floor.v[2] == Vec3{1, 1, 0});
  CHECK(floor.radius == 0);
  CHECK(floor.group == 0);
  CHECK(s.mesh.elements[1].shape == Shape::Triangle);
  CHECK(s.mesh.elements[1].radius == 0.002);
  CHECK(s.mesh.elements[1].group == 1);
  CHECK(s.mesh.elements[2].group == 1);
  CHECK(s.mesh.elements[3].shape == Shape::Segment);
  CHECK(s.mesh.elements[3].radius == 0.01);
  CHECK(s.mesh.elements[3].group == 2);
  CHECK(s.mesh.groups[0].centre == Vec3{0, 0, 0});
  CHECK(s.mesh.groups[1].centre == Vec3{1, 1, 0});  // distinct vertices, not per triangle
  CHECK(s.mesh.groups[2].centre == Vec3{0, 0, 1.5});
  for (const MeshGroup& g : s.mesh.groups) {
    CHECK(g.active);
    CHECK(g.velocity == Vec3{});
    CHECK(g.angular_velocity == Vec3{});
  }
}

TEST_CASE("effects are canonicalised", "[scene]") {
  TempDir tmp;
  auto effects = [&](const std::string& extra_run, const std::string& extra) {
    return read_scene(tmp.write("fx.toml", with(kBase, "frames = 2\n", "frames = 2\n" + extra_run) + extra)).effects;
  };
  const std::string viscous = "viscosity = 0.01\n";
  const std::string plate = "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\nradius = 0.1\n";

  // Rolling and twisting need rotation: naming them without it is refused.
  CHECK_THROWS_AS(effects("effects = [\"rolling\", \"sliding\", \"twisting\"]\n", ""), InputError);
  // Drag is dropped when the viscosity is 0, kept otherwise.
  CHECK(effects("effects = [\"drag\"]\n", "") == 0u);
  CHECK(effects("effects = [\"drag\"]\n", viscous) == kDrag);
  CHECK(effects("", viscous) == (kRotation | kSliding | kRolling | kTwisting | kDrag));
  // Mesh is added when there are elements; "mesh" is also accepted by name.
  CHECK(effects("effects = []\n", plate) == kMesh);
  CHECK(effects("effects = [\"mesh\", \"rotation\"]\n", "") == (kMesh | kRotation));
}

TEST_CASE("overrides are applied before validation", "[scene]") {
  TempDir tmp;
  const std::string path = tmp.write("over.toml", kBase);
  const Scene s = read_scene(path, {"material.young=1e9", "run.effects=[\"rotation\"]", "run.frames=5",
                                    "run.gravity = [0, 0, -1]", "wall_material.young=2e11",
                                    "wall_material.poisson=0.2", "material.viscosity=0.5", "run.dt=1e-7"});
  CHECK(s.material.young == 1e9);
  CHECK(s.effects == kRotation);
  CHECK(s.frames == 5);
  CHECK(s.gravity == Vec3{0, 0, -1});
  CHECK(s.wall.young == 2e11);  // the section did not exist in the file
  CHECK(s.wall.poisson == 0.2);
  CHECK(s.material.viscosity == 0.5);
  CHECK(s.dt == 1e-7);
  // Later overrides win.
  CHECK(read_scene(path, {"run.frames=5", "run.frames=7"}).frames == 7);
}

TEST_CASE("bad overrides name the --set string", "[scene]") {
  TempDir tmp;
  const std::string path = tmp.write("over.toml", kBase + kParticle);
  struct Case {
    std::string text;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"material.young", {"expected section.key=value"}},
      {"young=1", {"expected section.key=value"}},
      {".young=1", {"expected section.key=value"}},
      {"material.=1", {"expected section.key=value"}},
      {"material.young=1e", {"malformed"}},
      {"material.young=", {"malformed"}},
      {"material.young=1\nx = 2", {}},
      {"particle.radius=1", {"array of tables"}},
      {"mesh.radius=1", {"array of tables"}},
      {"spam.x=1", {"unknown section 'spam'"}},
      // Accepted as TOML, rejected by validation: still located at the override.
      {"run.frames=0", {"run.frames", "integer >= 1"}},
      {"material.young=-1", {"material.young", "> 0"}},
      {"material.colour=1", {"material.colour", "unknown key"}},
      {"run.effects=[\"warp\"]", {"run.effects[0]", "warp"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string msg = input_error([&] { read_scene(path, {c.text}); });
    std::vector<std::string> parts = c.expect;
    parts.push_back("over.toml");
    parts.push_back("--set " + c.text.substr(0, c.text.find('\n')));
    check_message(msg, parts);
  }
}

// --- bad scenes ---

TEST_CASE("bad scene files throw InputError naming the file and the key or line", "[scene]") {
  TempDir tmp;
  struct Case {
    std::string text;
    std::vector<std::string> expect;
  };
  const std::string p = kBase + kParticle;  // the particle's table starts on line 10
  const std::vector<Case> cases = {
      // syntax, structure
      {"[run\nduration = 1\n", {"bad.toml:1:", "syntax"}},
      {kBase + "duration = 3\n", {"bad.toml:10:", "material.duration", "unknown key"}},
      {kBase + "[foo]\nx = 1\n", {"bad.toml:10:", "foo", "unknown section", "[[mesh]]"}},
      {"title = \"x\"\n" + kBase, {"bad.toml:1:", "title", "unknown section"}},
      {with(kBase, "frames = 2\n", "frames = 2\nspeed = 3\n"),
       {"bad.toml:4:", "run.speed", "unknown key", "duration", "particles_file"}},
      {p + "colour = \"red\"\n", {"bad.toml:13:", "particle[0].colour", "unknown key", "orientation"}},
      {p + kParticle + "colour = \"red\"\n", {"particle[1].colour", "unknown key"}},
      {"[[run]]\nduration = 1\n" + kMaterial, {"bad.toml:1:", "run", "expected a table"}},
      {kBase + "[particle]\nradius = 1\n", {"bad.toml:10:", "particle", "array of tables"}},
      // types
      {with(kBase, "density = 2500", "density = \"heavy\""), {"bad.toml:6:", "material.density", "expected a number"}},
      {with(kBase, "density = 2500", "density = true"), {"material.density", "expected a number"}},
      {with(kBase, "frames = 2\n", "frames = 2\ngravity = [0, 0]\n"), {"run.gravity", "expected an array of 3 numbers"}},
      {with(kBase, "frames = 2\n", "frames = 2\ngravity = [0, \"a\", 1]\n"),
       {"run.gravity", "expected an array of 3 numbers"}},
      {with(kBase, "frames = 2\n", "frames = 2\ngravity = -9.81\n"), {"run.gravity", "expected an array of 3 numbers"}},
      {with(kBase, "frames = 2", "frames = 2.5"), {"bad.toml:3:", "run.frames", "integer"}},
      {with(kBase, "frames = 2", "frames = 0"), {"bad.toml:3:", "run.frames", "integer >= 1"}},
      {with(kBase, "frames = 2\n", "frames = 2\neffects = \"rotation\"\n"), {"run.effects", "expected an array"}},
      {with(kBase, "frames = 2\n", "frames = 2\neffects = [\"rotation\", \"warp\"]\n"),
       {"bad.toml:4:", "run.effects[1]", "unknown effect 'warp'", "rotation"}},
      {with(kBase, "frames = 2\n", "frames = 2\neffects = [1]\n"), {"run.effects[0]", "expected a string"}},
      {with(kBase, "frames = 2\n", "frames = 2\nparticles_file = 3\n"), {"run.particles_file", "expected a string"}},
      {with(kBase, "domain = [[-1, -1, -1], [1, 1, 1]]", "domain = [0, 0, 0]"), {"bad.toml:4:", "run.domain"}},
      {with(kBase, "domain = [[-1, -1, -1], [1, 1, 1]]", "domain = [[0, 0, 0], [1, 0, 1]]"),
       {"bad.toml:4:", "run.domain", "lo < hi"}},
      // not finite
      {with(kBase, "young = 1e7", "young = nan"), {"bad.toml:7:", "material.young", "finite"}},
      {with(kBase, "young = 1e7", "young = inf"), {"material.young", "finite"}},
      {with(kBase, "frames = 2\n", "frames = 2\ngravity = [0, 0, -inf]\n"), {"bad.toml:4:", "run.gravity", "finite"}},
      {with(p, "position = [0, 0, 0]", "position = [0, nan, 0]"), {"particle[0].position", "finite"}},
      {with(kBase, "domain = [[-1, -1, -1], [1, 1, 1]]", "domain = [[-1, -1, -1], [1, 1, inf]]"),
       {"run.domain", "finite"}},
      // ranges
      {with(kBase, "duration = 0.01", "duration = 0"), {"bad.toml:2:", "run.duration", "> 0"}},
      {with(kBase, "frames = 2\n", "frames = 2\ndt = -1e-6\n"), {"run.dt", "> 0"}},
      {with(kBase, "frames = 2\n", "frames = 2\nskin = -0.1\n"), {"run.skin", ">= 0"}},
      {with(p, "radius = 0.01", "radius = 0"), {"bad.toml:12:", "particle[0].radius", "> 0"}},
      {p + with(kParticle, "radius = 0.01", "radius = -0.01"), {"particle[1].radius", "> 0"}},
      {with(kBase, "density = 2500", "density = 0"), {"bad.toml:6:", "material.density", "> 0"}},
      {with(kBase, "young = 1e7", "young = -1"), {"material.young", "> 0"}},
      {with(kBase, "restitution = 0.5", "restitution = 0"), {"bad.toml:9:", "material.restitution", "(0, 1]"}},
      {with(kBase, "restitution = 0.5", "restitution = 1.5"), {"material.restitution", "(0, 1]"}},
      {with(kBase, "poisson = 0.3", "poisson = 0.5"), {"bad.toml:8:", "material.poisson", "(-1, 0.5)"}},
      {with(kBase, "poisson = 0.3", "poisson = -1"), {"material.poisson", "(-1, 0.5)"}},
      {kBase + "sliding_friction = -0.1\n", {"material.sliding_friction", ">= 0"}},
      {kBase + "rolling_friction = -0.1\n", {"material.rolling_friction", ">= 0"}},
      {kBase + "twisting_friction = -0.1\n", {"material.twisting_friction", ">= 0"}},
      {kBase + "viscosity = -1\n", {"material.viscosity", ">= 0"}},
      {p + "orientation = [0, 0, 0, 0]\n", {"bad.toml:13:", "particle[0].orientation", "nonzero"}},
      {p + "orientation = [1, 0, 0]\n", {"particle[0].orientation", "array of 4 numbers"}},
      // missing keys and tables
      {with(kBase, "density = 2500\n", ""), {"bad.toml:5:", "[material]", "missing key 'density'"}},
      {with(kBase, "restitution = 0.5\n", ""), {"[material]", "missing key 'restitution'"}},
      {with(kBase, "duration = 0.01\n", ""), {"bad.toml:1:", "[run]", "missing key 'duration'"}},
      {with(kBase, "domain = [[-1, -1, -1], [1, 1, 1]]\n", ""), {"[run]", "missing key 'domain'"}},
      {kMaterial, {"bad.toml", "[run]", "missing"}},
      {kRun, {"bad.toml", "[material]", "missing"}},
      {with(p, "radius = 0.01\n", ""), {"bad.toml:10:", "particle[0]", "missing key 'radius'"}},
      {with(p, "position = [0, 0, 0]\n", ""), {"particle[0]", "missing key 'position'"}},
      // [wall_material]
      {kBase + "[wall_material]\nyoung = 0\npoisson = 0.3\n", {"bad.toml:11:", "wall_material.young", "> 0"}},
      {kBase + "[wall_material]\nyoung = 1e9\n", {"bad.toml:10:", "[wall_material]", "missing key 'poisson'"}},
      {kBase + "[wall_material]\nyoung = 1e9\npoisson = 0.3\ndensity = 1\n",
       {"wall_material.density", "unknown key", "young, poisson"}},
      // [[spawn]]
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = [0.02, 0.01]\n",
       {"bad.toml:13:", "spawn[0].radius", "min <= max"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = [0, 0.01]\n",
       {"spawn[0].radius", "0 < min"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = 0\n", {"spawn[0].radius", "> 0"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = \"big\"\n",
       {"spawn[0].radius", "[min, max]"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 0\nradius = 0.01\n",
       {"bad.toml:12:", "spawn[0].count", "integer >= 1"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = 0.01\nrate = 0\n",
       {"spawn[0].rate", "integer >= 1"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\ncount = 5\nradius = 0.01\nseed = -1\n",
       {"spawn[0].seed", "integer >= 0"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, -1, 1]]\ncount = 5\nradius = 0.01\n",
       {"bad.toml:11:", "spawn[0].box", "lo < hi"}},
      {kBase + "[[spawn]]\nbox = [[0, 0, 0], [1, 1, 1]]\nradius = 0.01\n",
       {"bad.toml:10:", "spawn[0]", "missing key 'count'"}},
      // [[mesh]]
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\nfile = \"a.off\"\n", {"mesh[0]", "not both"}},
      {kBase + "[[mesh]]\nradius = 0.1\n", {"bad.toml:10:", "mesh[0]", "'shape' or 'file'"}},
      {kBase + "[[mesh]]\nshape = \"circle\"\npoints = [[0, 0, 0]]\n",
       {"bad.toml:11:", "mesh[0].shape", "unknown shape 'circle'", "rectangle"}},
      {kBase + "[[mesh]]\nshape = \"triangle\"\npoints = [[0, 0, 0], [1, 0, 0]]\n",
       {"bad.toml:12:", "mesh[0].points", "3 points"}},
      {kBase + "[[mesh]]\nshape = \"triangle\"\n", {"mesh[0]", "missing key 'points'"}},
      {kBase + "[[mesh]]\nshape = \"rectangle\"\npoints = [[0, 0, 0], [1, 0, 0], [1, 1, 0.1], [0, 1, 0]]\n",
       {"bad.toml:12:", "mesh[0].points", "parallelogram"}},
      {kBase + "[[mesh]]\nshape = \"rectangle\"\npoints = [[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 0]]\n",
       {"mesh[0].points", "zero area"}},
      {kBase + "[[mesh]]\nshape = \"segment\"\npoints = [[1, 1, 1], [1, 1, 1]]\n", {"mesh[0].points", "zero length"}},
      {kBase + "[[mesh]]\nshape = \"triangle\"\npoints = [[0, 0, 0], [1, 1, 1], [2, 2, 2]]\n",
       {"mesh[0].points", "zero area"}},
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, nan]]\n", {"mesh[0].points[0]", "finite"}},
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\nradius = -1\n", {"mesh[0].radius", ">= 0"}},
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\nradii = [1]\n", {"mesh[0].radii", "'file'"}},
      {kBase + "[[mesh]]\nfile = \"a.off\"\npoints = [[0, 0, 0]]\n", {"mesh[0].points", "'shape'"}},
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\ngroup = 3\n", {"mesh[0].group", "expected a string"}},
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\ngroup = \"gate\"\n" +
           "[[mesh]]\nshape = \"point\"\npoints = [[1, 0, 0]]\ngroup = \"gate\"\n",
       {"bad.toml:17:", "mesh[1].group", "duplicate group name 'gate'"}},
      // A chosen name may clash with the default name of a later entry.
      {kBase + "[[mesh]]\nshape = \"point\"\npoints = [[0, 0, 0]]\ngroup = \"mesh1\"\n" +
           "[[mesh]]\nshape = \"point\"\npoints = [[1, 0, 0]]\n",
       {"mesh[1].group", "duplicate group name 'mesh1'"}},
      // files the scene refers to
      {with(kBase, "frames = 2\n", "frames = 2\nparticles_file = \"nope.csv\"\n"),
       {"bad.toml:4:", "run.particles_file", "nope.csv", "no such file"}},
      {kBase + "[[mesh]]\nfile = \"nope.off\"\n", {"bad.toml:11:", "mesh[0].file", "nope.off", "no such file"}},
      {kBase + "[[mesh]]\nfile = \"sub\"\n", {"mesh[0].file", "directory"}},
  };
  fs::create_directories(tmp.dir / "sub");
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string path = tmp.write("bad.toml", c.text);
    check_message(input_error([&] { read_scene(path); }), c.expect);
  }
}

TEST_CASE("missing, empty and unreadable scene files", "[scene]") {
  TempDir tmp;
  check_message(input_error([&] { read_scene(tmp.path("nope.toml")); }), {"nope.toml", "no such file"});
  check_message(input_error([&] { read_scene(tmp.write("empty.toml", "")); }), {"empty.toml", "empty"});
  check_message(input_error([&] { read_scene(tmp.write("blank.toml", "# nothing\n\n")); }), {"blank.toml", "empty"});
  fs::create_directories(tmp.dir / "dir.toml");
  check_message(input_error([&] { read_scene(tmp.path("dir.toml")); }), {"dir.toml", "directory"});

  const std::string locked = tmp.write("locked.toml", kBase);
  fs::permissions(locked, fs::perms::none);
  if (::geteuid() != 0)  // root reads it anyway
    check_message(input_error([&] { read_scene(locked); }), {"locked.toml", "cannot open"});
}

TEST_CASE("errors in a mesh file name the scene key and the mesh file's line", "[scene]") {
  TempDir tmp;
  tmp.write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  const std::string path = tmp.write("scene.toml", kBase + "[[mesh]]\nfile = \"bad.off\"\n");
  check_message(input_error([&] { read_scene(path); }),
                {"scene.toml:11:", "mesh[0].file", "bad.off:6:", "face 0", "out of range"});
  // Radii are validated in the scene file.
  const std::string neg = tmp.write("neg.toml", kBase + "[[mesh]]\nfile = \"bad.off\"\nradii = [0.1, -1]\n");
  check_message(input_error([&] { read_scene(neg); }), {"neg.toml:12:", "mesh[0].radii[1]", ">= 0"});
}

TEST_CASE("a mesh file with radius indices in a scene", "[scene]") {
  TempDir tmp;
  tmp.write("m/two.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 1 1\n1 3\n");
  const Scene s = read_scene(tmp.write("m.toml", kBase + "[[mesh]]\nfile = \"m/two.off\"\nradius = 0.5\n"
                                                         "radii = [0.001, 0.004]\ngroup = \"rods\"\n"));
  REQUIRE(s.mesh.elements.size() == 2);
  CHECK(s.mesh.elements[0].radius == 0.004);
  CHECK(s.mesh.elements[1].radius == 0.5);
  CHECK(s.group_names == std::vector<std::string>{"rods"});
  CHECK((s.effects & kMesh) != 0);
}

// Needs read_particles_csv / write_particles_csv from scenes/files/particles_csv.cpp.
TEST_CASE("particles_file rows follow the [[particle]] entries", "[scene][csv]") {
  TempDir tmp;
  ParticleRow row;
  row.x = {0.1, 0.2, 0.3};
  row.R = 0.004;
  row.v = {1, 0, 0};
  row.w = {0, 0, 2};
  ParticleTable rows{row, row};
  rows[1].x = {0.5, 0.5, 0.5};
  fs::create_directories(tmp.dir / "data");
  write_particles_csv(tmp.path("data/state.csv"), rows);

  const Scene s = read_scene(
      tmp.write("csv.toml", with(kBase, "frames = 2\n", "frames = 2\nparticles_file = \"data/state.csv\"\n") + kParticle));
  REQUIRE(s.particles.size() == 3);
  CHECK(s.particles[0].R == 0.01);
  CHECK(s.particles[1].x == Vec3{0.1, 0.2, 0.3});
  CHECK(s.particles[1].R == 0.004);
  CHECK(s.particles[1].v == Vec3{1, 0, 0});
  CHECK(s.particles[1].w == Vec3{0, 0, 2});
  CHECK(s.particles[2].x == Vec3{0.5, 0.5, 0.5});

  // A bad row is reported with the scene key in front of the CSV reader's message.
  tmp.write("data/bad.csv", std::string(kParticleCsvHeader) + "\n1,2,3\n");
  const std::string bad =
      tmp.write("csvbad.toml", with(kBase, "frames = 2\n", "frames = 2\nparticles_file = \"data/bad.csv\"\n"));
  check_message(input_error([&] { read_scene(bad); }), {"csvbad.toml:4:", "run.particles_file", "bad.csv"});
}

// --- mesh files ---

TEST_CASE("OFF files: all face sizes, comments, radius indices", "[scene]") {
  TempDir tmp;
  const std::string off =
      "# a comment before the header\n"
      "OFF\n"
      "# counts\n"
      "6 4 0\n"
      "\n"
      "0 0 0\n"
      "1 0 0\n"
      "1 1 0\n"
      "0 1 0   # trailing comment\n"
      "0 0 1\n"
      "2e0 0 1.5\n"
      "1 4\n"
      "2 0 4 1\n"
      "3 0 1 2 0\n"
      "4 0 1 2 3 2\n";
  const std::string path = tmp.write("all.off", off);
  const std::vector<Element> e = read_mesh_file(path, 0.25, {0.001, 0.002, 0.004}, 3);
  REQUIRE(e.size() == 4);
  CHECK(e[0].shape == Shape::Point);
  CHECK(e[0].v[0] == Vec3{0, 0, 1});
  CHECK(e[0].radius == 0.25);  // no index: the default radius
  CHECK(e[1].shape == Shape::Segment);
  CHECK(e[1].v[1] == Vec3{0, 0, 1});
  CHECK(e[1].radius == 0.002);
  CHECK(e[2].shape == Shape::Triangle);
  CHECK(e[2].v[2] == Vec3{1, 1, 0});
  CHECK(e[2].radius == 0.001);
  CHECK(e[3].shape == Shape::Rectangle);
  CHECK(e[3].v[3] == Vec3{0, 1, 0});
  CHECK(e[3].radius == 0.004);
  for (const Element& x : e) CHECK(x.group == 3);

  // Without radii, trailing tokens (colours) are ignored; the extension is case-insensitive.
  const std::string colours = tmp.write("colours.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0\n");
  const std::vector<Element> c = read_mesh_file(colours, 0.1, {}, 0);
  REQUIRE(c.size() == 1);
  CHECK(c[0].radius == 0.1);
}

TEST_CASE("bad OFF files name the file and the line", "[scene]") {
  TempDir tmp;
  const std::string head = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";  // faces start on line 7
  struct Case {
    std::string text;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {head + "3 0 1 4\n", {"bad.off:7:", "face 0", "vertex index 4 out of range"}},
      {head + "3 0 -1 2\n", {"bad.off:7:", "out of range"}},
      {head + "3 0 1 x\n", {"bad.off:7:", "malformed vertex index"}},
      {head + "4 0 1 3 2\n", {"bad.off:7:", "face 0", "parallelogram"}},
      {head + "3 0 1 2 3\n", {"bad.off:7:", "radius index '3'"}},
      {head + "3 0 1 2 1.5\n", {"bad.off:7:", "radius index"}},
      {head + "3 0 1 2 0 0\n", {"bad.off:7:", "at most one radius index"}},
      {head + "5 0 1 2 3 0\n", {"bad.off:7:", "1 to 4"}},
      {head + "0\n", {"bad.off:7:", "1 to 4"}},
      {head + "3 0 1\n", {"bad.off:7:", "3 vertex indices"}},
      {"OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n", {"bad.off:7:", "file ends early", "2 faces"}},
      {"OFF\n4 1 0\n0 0 0\n1 0 0\n", {"bad.off:4:", "file ends early", "4 vertices"}},
      {"OFF\n4 1 0\n0 0 0\n1 0 0.5x\n1 1 0\n0 1 0\n1 0\n", {"bad.off:4:", "malformed number '0.5x'"}},
      {"OFF\n4 1 0\n0 0 0\n1 0 nan\n1 1 0\n0 1 0\n1 0\n", {"bad.off:4:", "finite"}},
      {"OFF\n4 1 0\n0 0 0\n1 0 inf\n1 1 0\n0 1 0\n1 0\n", {"bad.off:4:", "finite"}},
      {"OFF\n4 1 0\n0 0 0\n1 0\n1 1 0\n0 1 0\n1 0\n", {"bad.off:4:", "3 numbers"}},
      {"OFF\n4 0 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n", {"bad.off:2:", "zero faces"}},
      {"OFF\n4 x 0\n", {"bad.off:2:", "counts"}},
      {"OFF\n", {"bad.off:1:", "file ends early", "counts"}},
      {"\n# comment\n4 1 0\n", {"bad.off:3:", "header 'OFF'"}},
      {"", {"bad.off", "empty"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string path = tmp.write("bad.off", c.text);
    check_message(input_error([&] { read_mesh_file(path, 0.1, {0.01, 0.02, 0.03}, 0); }), c.expect);
  }
  check_message(input_error([&] { read_mesh_file(tmp.path("nope.off"), 0, {}, 0); }), {"nope.off", "no such file"});
  check_message(input_error([&] { read_mesh_file(tmp.write("mesh.dae", head), 0, {}, 0); }),
                {"mesh.dae", "expected .off, .stl, .obj or .ply", "'.dae'"});
  check_message(input_error([&] { read_mesh_file(tmp.write("noext", head), 0, {}, 0); }),
                {"noext", "expected .off, .stl, .obj or .ply"});
}

TEST_CASE("ASCII STL files", "[scene]") {
  TempDir tmp;
  const std::vector<Element> e = read_mesh_file(tmp.write("a.stl", kAsciiStl), 0.01, {}, 2);
  REQUIRE(e.size() == 2);
  CHECK(e[0].shape == Shape::Triangle);
  CHECK(e[0].v[1] == Vec3{1, 0, 0});
  CHECK(e[1].v[1] == Vec3{1, 1, 0});
  CHECK(e[1].radius == 0.01);
  CHECK(e[1].group == 2);
  // Two solids in one file, upper-case keywords, CRLF line ends.
  std::string crlf = with(kAsciiStl, "facet normal", "FACET NORMAL") + kAsciiStl;
  for (std::size_t at = 0; (at = crlf.find('\n', at)) != std::string::npos; at += 2) crlf.insert(at, "\r");
  CHECK(read_mesh_file(tmp.write("b.STL", crlf), 0, {}, 0).size() == 4);

  struct Case {
    std::string text;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {with(kAsciiStl, "      vertex 0 1 0\n    endloop\n  endfacet\n  facet", "    endloop\n  endfacet\n  facet"),
       {"bad.stl:2:", "facet has 2 vertices"}},
      {with(kAsciiStl, "      vertex 0 1 0\n    endloop\n  endfacet\n  facet",
            "      vertex 0 1 0\n      vertex 0 1 1\n    endloop\n  endfacet\n  facet"),
       {"bad.stl:2:", "facet has 4 vertices"}},
      {with(kAsciiStl, "vertex 1 1 0", "vertex 1 zz 0"), {"bad.stl:12:", "malformed number 'zz'"}},
      {with(kAsciiStl, "vertex 1 1 0", "vertex 1 nan 0"), {"bad.stl:12:", "finite"}},
      {with(kAsciiStl, "outer loop", "outer"), {"bad.stl:", "expected 'loop'"}},
      {kAsciiStl.substr(0, kAsciiStl.find("  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0")),
       {"bad.stl:8:", "file ends early", "endsolid"}},
      {kAsciiStl.substr(0, kAsciiStl.find("      vertex 1 1 0")), {"bad.stl:11:", "file ends early"}},
      {"solid empty\nendsolid empty\n", {"bad.stl:", "zero faces"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string path = tmp.write("bad.stl", c.text);
    check_message(input_error([&] { read_mesh_file(path, 0, {}, 0); }), c.expect);
  }
}

TEST_CASE("binary STL files", "[scene]") {
  TempDir tmp;
  const std::string data = binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0.5f, 1, 0.25f}});
  REQUIRE(data.size() == 84 + 2 * 50);
  const std::vector<Element> e = read_mesh_file(tmp.write("b.stl", data), 0.003, {}, 1);
  REQUIRE(e.size() == 2);
  CHECK(e[0].shape == Shape::Triangle);
  CHECK(e[0].v[1] == Vec3{1, 0, 0});
  CHECK(e[1].v[2] == Vec3{0.5, 1, 0.25});
  CHECK(e[1].radius == 0.003);
  CHECK(e[1].group == 1);

  check_message(input_error([&] { read_mesh_file(tmp.write("t.stl", data.substr(0, data.size() - 10)), 0, {}, 0); }),
                {"t.stl", "2 triangles", "184 bytes", "truncated"});
  check_message(input_error([&] { read_mesh_file(tmp.write("h.stl", data.substr(0, 40)), 0, {}, 0); }),
                {"h.stl", "truncated", "84-byte header"});
  check_message(input_error([&] { read_mesh_file(tmp.write("z.stl", binary_stl({})), 0, {}, 0); }),
                {"z.stl", "zero faces"});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  check_message(input_error([&] {
                  read_mesh_file(tmp.write("n.stl", binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, nan, 0, 0, 1, 0}})),
                                 0, {}, 0);
                }),
                {"n.stl", "triangle 1", "finite"});
  check_message(input_error([&] { read_mesh_file(tmp.write("e.stl", ""), 0, {}, 0); }), {"e.stl", "truncated"});
}
