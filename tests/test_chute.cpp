// The built-in scene chute: a layer of beads flows down a rough incline,
// periodic along and across the flow. It must reach a steady state, and
// its time-averaged velocity profile must have Bagnold's shape
// u(z) ~ h^(3/2) - (h - z)^(3/2) (Bagnold 1954; Silbert et al., Phys. Rev.
// E 64, 051302, 2001), which fits it better than a straight line. The run
// takes the whole scene (12 s simulated, about 80,000 steps of 540 beads),
// hence the name "scene ...".
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scenes/files/input_error.hpp"
#include "scenes/run/measure.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"

using namespace tinydem;

namespace {

// Runs the scene frame by frame, sampling its measures at every frame;
// returns their summary by quantity.
std::map<std::string, double> run_chute(Simulation& sim) {
  const Scene& scene = sim.scene();
  std::vector<std::unique_ptr<Probe>> probes;
  std::vector<std::vector<std::vector<double>>> rows(scene.measures.size());
  for (const MeasureSpec& m : scene.measures) probes.push_back(make_probe(m));
  auto sample = [&] {
    for (std::size_t k = 0; k < probes.size(); ++k)
      for (std::vector<double> row : probes[k]->sample(sim)) {
        row.insert(row.begin(), {double(sim.world().step_count()), sim.world().time()});
        rows[k].push_back(row);
      }
  };
  sample();
  for (int f = 1; f <= scene.frames; ++f) {
    sim.advance_to(sim.frame_step(f));
    sample();
  }
  std::map<std::string, double> out;
  for (std::size_t k = 0; k < probes.size(); ++k)
    for (const SummaryRow& r : probes[k]->summarize(rows[k], sim)) out[r.quantity] = r.value;
  return out;
}

}  // namespace

TEST_CASE("scene chute: a steady flow down the rough incline, with Bagnold's velocity profile", "[scenes][chute]") {
  const std::string path = (std::filesystem::path(TINYDEM_SOURCE_DIR) / "scenes" / "builtin" / "chute.toml").string();
  Simulation sim(read_scene(path));
  REQUIRE(sim.scene().periodic == (kPeriodicX | kPeriodicY));
  std::map<std::string, double> s = run_chute(sim);
  for (const auto& [q, v] : s) INFO(q << " = " << v);
  const World& w = sim.world();
  CHECK(w.particles().size() == 540);
  CHECK(w.removed() == 0);         // nothing leaves: x and y are periodic, and the base holds
  CHECK(w.tunnelling_steps() == 0);
  REQUIRE(s.count("bagnold_r2"));
  INFO("speed " << s["mean_speed"] << " m/s, change " << s["speed_change"] << "; kinetic change "
                << s["kinetic_change"] << "; depth " << s["depth"] << " d; Bagnold R^2 " << s["bagnold_r2"]
                << ", linear R^2 " << s["linear_r2"] << ", best exponent " << s["best_exponent"] << ", A "
                << s["bagnold_A"]);
  // Steady: the mean downslope speed of the last 3 s within 10% of the 3 s
  // before, the kinetic energy within 25% (it fluctuates more).
  CHECK(s["mean_speed"] > 0.2);
  CHECK(std::fabs(s["speed_change"]) < 0.10);
  CHECK(std::fabs(s["kinetic_change"]) < 0.25);
  // Deep enough to flow at 24 degrees (a layer thinner than some 5 d stops).
  CHECK(s["depth"] > 8);
  CHECK(s["depth"] < 13);
  // Bagnold's shape: a close fit, closer than a straight line's, and the
  // best exponent of h^p - (h - z)^p near 3/2.
  CHECK(s["bagnold_r2"] > 0.98);
  CHECK(s["bagnold_r2"] > s["linear_r2"]);
  CHECK(s["best_exponent"] > 1.25);
  CHECK(s["best_exponent"] < 2.0);
  CHECK(s["bagnold_A"] > 0);
}

TEST_CASE("periodic scenes: run.periodic is read and checked, and the rough base repeats with the period",
          "[periodic][scene_file]") {
  const std::string path = (std::filesystem::path(TINYDEM_SOURCE_DIR) / "scenes" / "builtin" / "chute.toml").string();
  const Scene scene = read_scene(path);
  // The base: grains a period apart along x or y stand at the same height.
  const Mesh& m = scene.mesh;
  std::size_t pairs = 0;
  for (const Element& a : m.elements)
    for (const Element& b : m.elements) {
      const Vec3 d = b.v[0] - a.v[0];
      const bool along_x = std::fabs(d.x - 0.08) < 1e-12 && std::fabs(d.y) < 1e-12;
      const bool along_y = std::fabs(d.y - 0.06) < 1e-12 && std::fabs(d.x) < 1e-12;
      if (!along_x && !along_y) continue;
      ++pairs;
      CHECK(a.v[0].z == b.v[0].z);
    }
  CHECK(pairs > 80);  // 12 x 10 grains: 4 x 10 pairs along x, 12 x 4 along y
  CHECK_THROWS_AS(read_scene(path, {"run.periodic=[\"x\", \"q\"]"}), InputError);
  CHECK_THROWS_AS(read_scene(path, {"run.periodic=[\"x\", \"x\"]"}), InputError);
  CHECK_THROWS_AS(read_scene(path, {"run.periodic=\"x\""}), InputError);
  // A period shorter than 2 (2 r_max + skin).
  try {
    read_scene(path, {"run.domain=[[-0.01, -0.03, -0.02], [0.01, 0.03, 0.3]]",
                      "spawn[0].box=[[-0.01, -0.03, 0.012], [0.01, 0.03, 0.28]]"});
    FAIL("a period of 0.02 m was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("run.periodic") != std::string::npos);
    CHECK(std::string(e.what()).find("period along x") != std::string::npos);
  }
  // The base must reach 2 r_max + skin past the periodic faces.
  CHECK_THROWS_AS(read_scene(path, {"mesh[0].margin=0.005"}), InputError);
  CHECK_NOTHROW(read_scene(path, {"mesh[0].margin=0.015"}));
}
