// `tinydem render DIR` draws a run's pictures again from the files the run
// left (CSV frames, render.toml, mesh%06d.csv, contacts%06d.csv, energy.csv):
// a small scene with a removed gate, a turning paddle, a camera cue, an
// orbit, the force network and colours by force. The built-in scenes' quick
// runs are redrawn in test_render_framing.cpp, from the runs it makes.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "test_render_util.hpp"
#include "tests/moving_walls_scene.hpp"

using namespace render_test;

namespace {

Run ok(const Run& r) {
  INFO("stdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  return r;
}

// The moving walls (tests/moving_walls_scene.hpp), a camera cue with a
// transition at 0.1 s over an orbiting camera, the force network and
// colours by force.
const std::string kScene = moving_walls_scene(R"(
[[event]]
time = 0.1
action = "camera"
transition = 0.04
camera = { position = [0.1, -0.15, 0.08], target = [0, 0, 0.01] }

[camera]
orbit = 60

[render]
size = [160, 120]
force_network = true
color_by = "force"
)");

}  // namespace

TEST_CASE("render redraw: moving and removed walls, a camera cue, the force network and colours by force",
          "[redraw]") {
  TempDir tmp;
  const std::string scene = tmp.write("paddle.toml", kScene);
  const fs::path run = tmp.dir / "run", again = tmp.dir / "again";
  ok(run_tinydem({"run", scene, "--out", run.string(), "--threads", "2"}, tmp.dir));
  REQUIRE(numbers_of(run, "frame", "png").size() == 11);
  // The walls are written on frame 0 and on the frames where they changed;
  // the contacts (pictures with the force network) on every frame.
  CHECK(numbers_of(run, "mesh", "csv") == std::set<int>{0, 2, 4, 5, 6, 7});
  CHECK(numbers_of(run, "contacts", "csv").size() == 11);
  CHECK(slurp(run / "contacts000000.csv").find("\n0,1,-1,") != std::string::npos);  // the stacked pair

  ok(run_tinydem({"render", run.string(), "--out", again.string()}, tmp.dir));
  CHECK(differing_frames(run, again).empty());

  // What the redraw reads makes the difference: without the contacts it
  // draws no network (and says so); with the walls of frame 4 on frame 5,
  // frame 5 differs.
  const fs::path partial = tmp.dir / "partial";
  fs::create_directories(partial);
  for (const auto& e : fs::directory_iterator(run))
    if (e.path().filename().string().rfind("contacts", 0) != 0) fs::copy_file(e.path(), partial / e.path().filename());
  const Run without = ok(run_tinydem({"render", partial.string(), "--out", (tmp.dir / "no_contacts").string()}, tmp.dir));
  CHECK_THAT(without.err, Catch::Contains("no contacts"));
  CHECK(differing_frames(run, tmp.dir / "no_contacts").size() == 11);
  fs::remove(partial / "mesh000005.csv");
  for (int k = 0; k <= 10; ++k) fs::copy_file(run / frame_name("contacts", k, "csv"), partial / frame_name("contacts", k, "csv"));
  ok(run_tinydem({"render", partial.string(), "--out", (tmp.dir / "no_mesh5").string()}, tmp.dir));
  CHECK(differing_frames(run, tmp.dir / "no_mesh5") == std::vector<int>{5});
}
