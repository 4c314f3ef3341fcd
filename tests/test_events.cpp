// Scripted events ([[event]], scenes/run/simulation.cpp): they fire at their
// times, a turn by an angle ends exactly at that angle, spawns wait for their
// start, and a bad event is an input error naming its key.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "child_process.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/run/simulation.hpp"

using namespace tinydem;
using Catch::Contains;
using tinydem_test::TempDir;

namespace {

// Beads poured onto a gate 5 cm above a floor; events are appended.
const std::string kScene = R"(
[run]
duration = 0.4
frames = 4
dt = 2e-5
effects = ["rotation", "sliding"]
domain = [[-0.1, -0.1, -0.05], [0.1, 0.1, 0.3]]

[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.3

[[spawn]]
name = "hopper"
box = [[-0.02, -0.02, 0.06], [0.02, 0.02, 0.1]]
count = 60
radius = 0.003

[[mesh]]
group = "gate"
shape = "rectangle"
points = [[-0.05, -0.05, 0.05], [0.05, -0.05, 0.05], [0.05, 0.05, 0.05], [-0.05, 0.05, 0.05]]

[[mesh]]
group = "floor"
shape = "rectangle"
points = [[-0.05, -0.05, 0], [0.05, -0.05, 0], [0.05, 0.05, 0], [-0.05, 0.05, 0]]

[[mesh]]
group = "paddle"
shape = "segment"
points = [[0.06, 0, 0.2], [0.09, 0, 0.2]]
)";

std::string input_error(const std::string& path) {
  try {
    read_scene(path);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return {};
}

double lowest(const World& w) {
  double z = 1e9;
  for (const Vec3& x : w.particles().x) z = std::min(z, x.z);
  return z;
}

}  // namespace

TEST_CASE("a gate removed at t lets the first particle through only after t", "[events]") {
  TempDir tmp;
  const double t_open = 0.1;
  Simulation sim(read_scene(tmp.write("gate.toml", kScene + R"(
[[event]]
time = 0.1
action = "remove"
group = "gate"
)")));
  World& w = sim.world();
  const std::int64_t open_step = sim.event_step(t_open);
  CHECK(open_step == 5000);
  bool passed_early = false;
  std::int64_t first_through = -1;
  double lowest_at_open = 0;
  while (w.step_count() < sim.frame_step(4)) {
    sim.advance_to(w.step_count() + 1);
    if (w.step_count() == open_step) lowest_at_open = lowest(w);
    const bool through = !w.particles().x.empty() && lowest(w) < 0.05;
    if (through && w.step_count() <= open_step) passed_early = true;
    if (through && first_through < 0) first_through = w.step_count();
    CHECK(w.mesh().groups[0].active == (w.step_count() < open_step));
  }
  CHECK_FALSE(passed_early);
  REQUIRE(first_through > open_step);
  // Until then the beads rest on the gate (centres a radius above it, less a small overlap).
  CHECK(lowest_at_open > 0.05 + 0.9 * 0.003);
}

TEST_CASE("a move by an angle over a duration ends at exactly that angle", "[events]") {
  TempDir tmp;
  Simulation sim(read_scene(tmp.write("turn.toml", kScene + R"(
[[event]]
time = 0.05
action = "move"
group = "paddle"
centre = [0.06, 0, 0.2]
axis = [0, 0, 2]
angle = 90
duration = 0.1
)")));
  World& w = sim.world();
  sim.advance_to(sim.event_step(0.05));
  CHECK(norm(w.mesh().groups[2].angular_velocity) > 0);
  sim.advance_to(sim.event_step(0.15) + 10);
  const Element& e = w.mesh().elements[2];
  CHECK(norm(w.mesh().groups[2].angular_velocity) == 0);  // stopped by the move's end
  // Turned 90 degrees about +z through its first end: (0.09, 0) -> (0.06, 0.03).
  CHECK(std::abs(e.v[0].x - 0.06) < 1e-12);
  CHECK(std::abs(e.v[1].x - 0.06) < 1e-9);
  CHECK(std::abs(e.v[1].y - 0.03) < 1e-9);
  CHECK(std::abs(e.v[1].z - 0.2) < 1e-12);
}

TEST_CASE("a spawn started by an event places nothing before it", "[events]") {
  TempDir tmp;
  Simulation sim(read_scene(tmp.write("spawn.toml", kScene + R"(
[[event]]
time = 0.02
action = "start_spawn"
spawn = "hopper"

[[event]]
time = 0.03
action = "stop_spawn"
spawn = "hopper"
)")));
  World& w = sim.world();
  sim.advance_to(sim.event_step(0.02) - 1);
  CHECK(w.particles().size() == 0);
  sim.advance_to(sim.event_step(0.02) + 5);
  const std::size_t started = w.particles().size();
  CHECK(started > 0);
  sim.advance_to(sim.event_step(0.03));
  const std::size_t stopped = w.particles().size();
  sim.advance_to(sim.event_step(0.03) + 2000);
  CHECK(w.particles().size() == stopped);
}

TEST_CASE("bad events are input errors naming the key", "[events]") {
  TempDir tmp;
  struct Case {
    std::string event;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"time = 0.1\naction = \"remove\"\ngroup = \"lid\"\n", {"event[0].group", "unknown mesh group 'lid'", "gate"}},
      {"time = 0.5\naction = \"remove\"\ngroup = \"gate\"\n", {"event[0].time", "after the end"}},
      {"time = -1\naction = \"remove\"\ngroup = \"gate\"\n", {"event[0].time", ">= 0"}},
      {"time = 0.1\naction = \"explode\"\n", {"event[0].action", "unknown value 'explode'"}},
      {"action = \"remove\"\ngroup = \"gate\"\n", {"event[0]", "missing key 'time'"}},
      {"time = 0.1\naction = \"start_spawn\"\nspawn = \"tap\"\n", {"event[0].spawn", "unknown spawn 'tap'", "hopper"}},
      {"time = 0.1\naction = \"move\"\ngroup = \"paddle\"\naxis = [0, 0, 1]\nangle = 90\n",
       {"event[0].angle", "duration"}},
      {"time = 0.1\naction = \"move\"\ngroup = \"paddle\"\nangular_velocity = [0, 0, 1]\nduration = 1\n",
       {"event[0].duration", "past the end"}},
      {"time = 0.1\naction = \"remove\"\ngroup = \"gate\"\nvelocity = [1, 0, 0]\n", {"event[0].velocity", "unknown key"}},
      {"time = 0.1\naction = \"camera\"\ncamera = 3\n", {"event[0].camera", "inline table"}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.event);
    const std::string msg = input_error(tmp.write("bad.toml", kScene + "[[event]]\n" + c.event));
    CAPTURE(msg);
    CHECK(msg.find('\n') == std::string::npos);
    CHECK_THAT(msg, Contains("bad.toml:"));
    for (const std::string& p : c.expect) CHECK_THAT(msg, Contains(p));
  }
  const std::string order = input_error(tmp.write(
      "order.toml", kScene + "[[event]]\ntime = 0.2\naction = \"remove\"\ngroup = \"gate\"\n[[event]]\ntime = 0.1\n"
                             "action = \"add\"\ngroup = \"gate\"\n"));
  CHECK_THAT(order, Contains("event[1].time") && Contains("time order"));
}

#include "render/camera.hpp"

TEST_CASE("a camera event switches the view at its time, blended over its transition", "[events]") {
  render::RenderSettings s;
  s.width = 200;
  s.height = 100;
  s.camera.automatic = false;
  s.camera.position = {1, 0, 0};
  s.camera.target = {0, 0, 0};
  render::CameraCue cue;
  cue.time = 1.0;
  cue.transition = 0.5;
  cue.camera = s.camera;
  cue.camera.position = {0, 3, 0};
  cue.camera.target = {0, 0, 1};
  s.cues.push_back(cue);
  auto eye = [&](double t) { return render::camera_view(s, t).eye; };
  CHECK(eye(0.99).x == Approx(1));
  CHECK(eye(1.0).x == Approx(1));  // the blend starts from the view before
  CHECK(eye(1.5).y == Approx(3));  // and ends at the new camera
  CHECK(eye(2.0).y == Approx(3));
  CHECK(render::camera_view(s, 2.0).target.z == Approx(1));
  // Half way through, the smoothstep weight is 1/2.
  CHECK(eye(1.25).x == Approx(0.5));
  CHECK(eye(1.25).y == Approx(1.5));
}

TEST_CASE("camera events of a run are kept in render.toml for tinydem render", "[events]") {
  TempDir tmp;
  const std::string scene = tmp.write("cam.toml", kScene + R"(
[[event]]
time = 0.2
action = "camera"
transition = 0.1
camera = { position = [0.3, -0.3, 0.2], target = [0, 0, 0.05] }
)");
  const auto run = tinydem_test::run_tinydem({"run", scene, "--out", tmp.path("out"), "--size", "64x48"}, tmp.dir);
  INFO(run.err);
  REQUIRE(run.code == 0);
  const PictureKeys keys = read_picture_keys(tmp.path("out/render.toml"));
  REQUIRE(keys.camera_events.size() == 1);
  CHECK(keys.camera_events[0].time == 0.2);
  CHECK(keys.camera_events[0].transition == Approx(0.1));
  REQUIRE(keys.camera_events[0].camera.position);
  CHECK(keys.camera_events[0].camera.position->x == Approx(0.3));
}
