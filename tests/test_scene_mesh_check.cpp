// tinydem run puts the scene's meshes through the mesh checks before it
// starts: a broken mesh stops the run, naming the group and the faces,
// unless its [[mesh]] entry accepts that kind of problem.
#include <catch2/catch.hpp>

#include "child_process.hpp"

using namespace tinydem_test;

namespace {

// Two triangles of one OFF file crossing each other.
const char* kCrossing =
    "OFF\n6 2 0\n"
    "-0.05 0 0\n0.05 0 0\n0 0.05 0\n"
    "0 0.02 -0.03\n0 0.02 0.03\n0 -0.04 0\n"
    "3 0 1 2\n3 3 4 5\n";

std::string scene(const std::string& mesh_extra) {
  return "[run]\nduration = 0.001\nframes = 1\ndt = 1e-5\ndomain = [[-1, -1, -1], [1, 1, 1]]\n"
         "[material]\ndensity = 1000\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n"
         "[[particle]]\nposition = [0, 0, 0.5]\nradius = 0.01\n"
         "[[mesh]]\ngroup = \"blades\"\nfile = \"crossing.off\"\n" +
         mesh_extra;
}

}  // namespace

TEST_CASE("a self-intersecting mesh stops the run, naming its group and faces", "[mesh_check]") {
  TempDir tmp;
  tmp.write("crossing.off", kCrossing);
  const std::string path = tmp.write("s.toml", scene(""));
  const Run r = run_tinydem({"run", path, "--no-render", "--out", tmp.path("out")}, tmp.dir);
  check_one_line_error(r, 2, {"s.toml", "mesh group 'blades'", "faces 0 and 1", "self_intersection", "accept"});
  CHECK_FALSE(fs::exists(tmp.path("out/particles000000.csv")));
}

TEST_CASE("a mesh entry that accepts the problem runs", "[mesh_check]") {
  TempDir tmp;
  tmp.write("crossing.off", kCrossing);
  const std::string path = tmp.write("s.toml", scene("accept = [\"self_intersection\"]\n"));
  const Run r = run_tinydem({"run", path, "--no-render", "--out", tmp.path("out")}, tmp.dir);
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(fs::exists(tmp.path("out/particles000001.csv")));
  const std::string bad = tmp.write("b.toml", scene("accept = [\"cracks\"]\n"));
  check_one_line_error(run_tinydem({"run", bad, "--no-render", "--out", tmp.path("out2")}, tmp.dir), 2,
                       {"b.toml:", "mesh[0].accept[0]", "unknown problem kind 'cracks'", "self_intersection"});
}
