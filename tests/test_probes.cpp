// What a student measures with: [[probe]] time series at their own
// interval, frames at the times the scene asks for, and the contacts of a
// frame. Checked against closed forms (free fall, a sphere at rest on a
// floor) and for one-line errors on bad keys.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/files/atomic_file.hpp"
#include "scenes/run/measure.hpp"
#include "scenes/run/run_loop.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"
#include "tests/child_process.hpp"
#include "tests/csv_table.hpp"
#include "tests/input_errors.hpp"

using namespace tinydem;
using tinydem_test::check_message;
using tinydem_test::input_error;
using tinydem_test::Csv;
using tinydem_test::read_csv;
using tinydem_test::TempDir;

namespace {

const std::string kBase =
    "[run]\n"
    "duration = 0.1\n"
    "frames = 4\n"
    "dt = 3e-5\n"
    "gravity = [0, 0, -9.81]\n"
    "effects = [\"rotation\", \"sliding\"]\n"
    "domain = [[-1, -1, -1], [1, 1, 1]]\n"
    "[material]\n"
    "density = 2500\n"
    "young = 1e7\n"
    "poisson = 0.3\n"
    "restitution = 0.5\n"
    "[[particle]]\n"
    "position = [0, 0, 0.5]\n"
    "radius = 0.005\n";


// Runs the scene in process into dir (measures and probes only).
void run(const Scene& scene, const std::string& dir) {
  Simulation sim(scene);
  Measurements measures(dir, sim, false);
  run_frames(sim, measures, 0, false, {});
  measures.finish(sim);
}

}  // namespace

TEST_CASE("frames fall at k duration / frames, with the step at or below the one asked for", "[probes]") {
  TempDir tmp;
  const Scene scene = read_scene(tmp.write("s.toml", kBase));
  Simulation sim(scene);
  // 0.025 s per frame at most 3e-5 s a step: 834 steps of 2.9976e-5 s.
  CHECK(sim.world().dt() <= 3e-5);
  CHECK(sim.world().dt() == Approx(0.025 / 834).epsilon(1e-15));
  for (int k = 1; k <= scene.frames; ++k) {
    sim.advance_to(sim.frame_step(k));
    CHECK(sim.world().time() == Approx(k * 0.025).epsilon(1e-12));
  }
  CHECK(sim.world().step_count() == sim.total_steps());
}

TEST_CASE("a particle probe samples at its interval: free fall against the closed form", "[probes]") {
  TempDir tmp;
  const std::string probe =
      "[[probe]]\nname = \"fall\"\ninterval = 0.005\nparticles = [0]\nquantities = [\"z\", \"vz\", \"speed\"]\n";
  run(read_scene(tmp.write("s.toml", kBase + probe)), tmp.dir.string());
  const Csv c = read_csv(tmp.path("fall.csv"));
  REQUIRE(c.columns == std::vector<std::string>{"step", "time", "id", "z", "vz", "speed"});
  // At the interval (rounded to whole steps) from step 0 on, never at the frames in between.
  REQUIRE(c.rows.size() >= 20);
  const double dt = 0.025 / 834;
  const double every = std::round(0.005 / dt) * dt;
  for (std::size_t k = 0; k < c.rows.size(); ++k) {
    const double t = c.rows[k][1];
    CHECK(t == Approx(double(k) * every).margin(1e-12));
    CHECK(c.rows[k][2] == 0);
    // Semi-implicit Euler: v_n = -g n dt exactly, z_n = z0 - g dt^2 n (n + 1) / 2.
    const double n = std::round(t / dt);
    CHECK(c.rows[k][4] == Approx(-9.81 * n * dt).epsilon(1e-9));
    CHECK(c.rows[k][3] == Approx(0.5 - 9.81 * dt * dt * n * (n + 1) / 2).epsilon(1e-9));
    CHECK(c.rows[k][5] == Approx(std::abs(c.rows[k][4])).epsilon(1e-12));
  }
}

TEST_CASE("a probe over all particles sums energies and the force on a wall", "[probes]") {
  TempDir tmp;
  // A sphere at rest on a floor: the floor carries its weight.
  std::string scene = kBase;
  scene.replace(scene.find("position = [0, 0, 0.5]"), 22, "position = [0, 0, 0.00499]");
  scene +=
      "[[mesh]]\ngroup = \"floor\"\nshape = \"rectangle\"\n"
      "points = [[-0.1, -0.1, 0], [0.1, -0.1, 0], [0.1, 0.1, 0], [-0.1, 0.1, 0]]\n"
      "[[probe]]\nname = \"bed\"\ninterval = 0.01\nmesh = \"floor\"\n"
      "quantities = [\"count\", \"contacts\", \"kinetic\", \"wall_fz\", \"com_z\"]\n";
  run(read_scene(tmp.write("s.toml", scene)), tmp.dir.string());
  const Csv c = read_csv(tmp.path("bed.csv"));
  REQUIRE(c.columns == std::vector<std::string>{"step", "time", "count", "contacts", "kinetic", "wall_fz", "com_z"});
  const double m = 2500 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);
  const std::vector<double>& last = c.rows.back();
  CHECK(last[2] == 1);
  CHECK(last[3] == 1);
  CHECK(last[5] == Approx(-m * 9.81).epsilon(1e-3));  // pushed down by the weight, once settled
  CHECK(last[4] < 1e-12);
}

TEST_CASE("a bad probe is one line naming its key", "[probes]") {
  TempDir tmp;
  const std::string head = kBase + "[[probe]]\nname = \"p\"\n";
  struct Case {
    std::string body;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases = {
      {"interval = 0.01\nparticles = [3]\nquantities = [\"z\"]\n", {"probe[0].particles[0]", "no particle has id 3"}},
      {"interval = 0.01\nquantities = [\"z\"]\n", {"probe[0].quantities[0]", "unknown quantity 'z'"}},
      {"interval = 0.01\nparticles = [0]\nquantities = [\"wobble\"]\n", {"probe[0].quantities[0]", "unknown quantity"}},
      {"interval = 0.01\nquantities = [\"wall_fz\"]\n", {"probe[0].quantities", "mesh"}},
      {"interval = 0.01\nquantities = [\"wall_fz\"]\nmesh = \"nope\"\n", {"probe[0].mesh", "no mesh group 'nope'"}},
      {"interval = -1\nquantities = [\"count\"]\n", {"probe[0].interval"}},
      {"interval = 0.01\nquantities = [\"count\"]\ncolour = 1\n", {"probe[0].colour", "unknown key"}},
  };
  for (const Case& c : cases) {
    INFO(c.body);
    check_message(input_error([&] { read_scene(tmp.write("s.toml", head + c.body)); }), c.expect);
  }
  // An interval below the step is known once the step is.
  const Scene fine = read_scene(tmp.write("s.toml", head + "interval = 1e-6\nquantities = [\"count\"]\n"));
  check_message(input_error([&] { Simulation sim(fine); }), {"probe 'p'.interval", "shorter than the time step"});
}

TEST_CASE("tinydem run writes ids in the frames and the contacts of each frame", "[probes][cli]") {
  TempDir tmp;
  std::string scene = kBase;
  scene.replace(scene.find("position = [0, 0, 0.5]"), 22, "position = [0, 0, 0.00499]");
  scene +=
      "[[particle]]\nposition = [0, 0, 0.01497]\nradius = 0.005\n"
      "[[mesh]]\ngroup = \"floor\"\nshape = \"rectangle\"\n"
      "points = [[-0.1, -0.1, 0], [0.1, -0.1, 0], [0.1, 0.1, 0], [-0.1, 0.1, 0]]\n"
      "[output]\ncontacts = true\n";
  const auto r = tinydem_test::run_tinydem({"run", tmp.write("s.toml", scene), "--out", tmp.path("out"), "--no-render",
                                            "--vtk"},
                                           tmp.dir);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  const Csv frame = read_csv(tmp.path("out/particles000004.csv"));
  REQUIRE(frame.columns.at(0) == "id");
  REQUIRE(frame.rows.size() == 2);
  CHECK(frame.rows[0][0] == 0);
  CHECK(frame.rows[1][0] == 1);
  const Csv contacts = read_csv(tmp.path("out/contacts000004.csv"));
  REQUIRE(contacts.columns.at(0) == "id_i");
  REQUIRE(contacts.rows.size() == 2);  // the lower sphere on the floor, the upper one on it
  const double m = 2500 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);
  for (const std::vector<double>& c : contacts.rows) {
    if (c[1] < 0) CHECK(c[4] == Approx(2 * m * 9.81).epsilon(0.02));  // the floor carries both
    else CHECK(c[4] == Approx(m * 9.81).epsilon(0.02));               // the lower carries the upper
  }
  CHECK(read_file(tmp.path("out/contacts000004.vtp")).find("normal_force") != std::string::npos);
}
