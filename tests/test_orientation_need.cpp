// A run tracks the spheres' orientations only when something it makes shows
// or reads them (orientation_needed, scenes/run/simulation.hpp): plain
// pictures do not; turning patterns, VTK frames and CSV frames left to be
// drawn later (--no-render) do; and the motion (x, v, w) is bit for bit the
// same either way.
#include <catch2/catch.hpp>

#include <cstring>
#include <string>

#include "child_process.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"

using namespace tinydem;
using tinydem_test::TempDir;

namespace {

// Three spinning beads dropped onto a rough floor and onto each other: they
// touch, slide and roll within the run, so their orientations change.
std::string scene_text(const std::string& pattern) {
  return R"([run]
duration = 0.05
frames = 2
dt = 2e-5
effects = ["rotation", "sliding", "rolling"]
domain = [[-0.05, -0.05, -0.01], [0.05, 0.05, 0.05]]

[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.5
sliding_friction = 0.5
rolling_friction = 0.1

[[particle]]
position = [0, 0, 0.0021]
radius = 0.002
velocity = [0.05, 0, 0]
angular_velocity = [0, 30, 5]

[[particle]]
position = [0.001, 0.0005, 0.0063]
radius = 0.002
angular_velocity = [-20, 0, 0]

[[particle]]
position = [-0.006, 0, 0.003]
radius = 0.0015
velocity = [0, 0.1, -0.2]
orientation = [0.6, 0.8, 0, 0]

[[mesh]]
shape = "rectangle"
points = [[-0.02, -0.02, 0], [0.02, -0.02, 0], [0.02, 0.02, 0], [-0.02, 0.02, 0]]

[render]
pattern = ")" + pattern + "\"\n";
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Quat& a, const Quat& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("orientation: plain pictures do not need it; turning patterns, VTK and CSV-only runs do", "[orientation]") {
  TempDir tmp;
  const Scene plain = read_scene(tmp.write("plain.toml", scene_text("plain")));
  const Scene checker = read_scene(tmp.write("checker.toml", scene_text("checker")));
  const Scene beachball = read_scene(tmp.write("beachball.toml", scene_text("beachball")));
  CHECK_FALSE(orientation_needed(plain, {true, false}));
  CHECK(orientation_needed(plain, {true, true}));     // VTK frames write q
  CHECK(orientation_needed(plain, {false, false}));   // CSV frames drawn later, with the default pattern
  CHECK(orientation_needed(checker, {true, false}));  // the pattern turns with q
  CHECK(orientation_needed(beachball, {true, false}));
  CHECK(orientation_needed(checker, {false, false}));
  CHECK(Simulation(plain, false).world().config().orientation == false);
  CHECK(Simulation(plain).world().config().orientation == true);
}

TEST_CASE("orientation: x, v and w are bit for bit the same with and without it", "[orientation]") {
  TempDir tmp;
  const Scene scene = read_scene(tmp.write("plain.toml", scene_text("plain")));
  Simulation with(scene, true), without(scene, false);
  with.advance_to(with.total_steps());
  without.advance_to(without.total_steps());
  const Particles &a = with.world().particles(), &b = without.world().particles();
  REQUIRE(a.size() == 3);
  REQUIRE(b.size() == 3);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("particle " << i);
    CHECK(same_bits(a.x[i], b.x[i]));
    CHECK(same_bits(a.v[i], b.v[i]));
    CHECK(same_bits(a.w[i], b.w[i]));
    // Without it, q stays as set: the scene's, the identity where it sets none.
    CHECK(same_bits(b.q[i], scene.particles[b.id[i]].q));
    // With it, q has turned (every bead spins).
    CHECK_FALSE(same_bits(a.q[i], b.q[i]));
  }
}

TEST_CASE("orientation: tinydem run decides from its outputs (plain pictures: CSV q as set; --no-render: turned)", "[orientation]") {
  TempDir tmp;
  const std::string file = tmp.write("plain.toml", scene_text("plain"));
  const Scene scene = read_scene(file);
  auto last_frame = [&](const std::string& dir) { return read_particles_csv(tmp.path(dir) + "/particles000002.csv"); };
  using tinydem_test::run_tinydem;
  REQUIRE(run_tinydem({"run", file, "--size", "32x18", "--out", tmp.path("plain")}, tmp.dir).code == 0);
  REQUIRE(run_tinydem({"run", file, "--no-render", "--out", tmp.path("csv")}, tmp.dir).code == 0);
  const ParticleTable plain = last_frame("plain"), tracked = last_frame("csv");
  REQUIRE(plain.size() == 3);
  REQUIRE(tracked.size() == 3);
  for (std::size_t k = 0; k < plain.size(); ++k) {
    INFO("row " << k);
    CHECK(same_bits(plain[k].x, tracked[k].x));
    CHECK(same_bits(plain[k].v, tracked[k].v));
    CHECK(same_bits(plain[k].w, tracked[k].w));
    CHECK(same_bits(plain[k].q, scene.particles[plain[k].id].q));
    CHECK_FALSE(same_bits(tracked[k].q, plain[k].q));
  }
}
