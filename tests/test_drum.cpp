// The rotating drum: the drum builder's surface, the segregation measure on
// hand-made beds with closed-form figures, and a run of the built-in drum in
// which the small beads gather in the core.
#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "input_errors.hpp"
#include "scenes/builders/builders.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/run/measure_segregation.hpp"
#include "scenes/run/run_loop.hpp"
#include "scenes/scene_file/builder_args.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"

using namespace tinydem;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<BuiltPart> drum(const std::string& keys) {
  const toml::table table = toml::parse(keys, std::string("t.toml"));
  const TomlBuilderArgs args(table, "t.toml", "mesh[0]", {"builder", "group"});
  return build("drum", args);
}

// n points evenly round a circle of radius r about c, in the x-z plane
// (the axis along y), starting at angle phase.
void ring(std::vector<Vec3>& x, std::vector<double>& R, std::vector<std::uint32_t>& s, const Vec3& c, double r, int n,
          double radius, std::uint32_t species, double phase = 0) {
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * kPi * k / n;
    x.push_back(c + Vec3{r * std::cos(a), 0.001 * k, r * std::sin(a)});  // y is along the axis: it must not count
    R.push_back(radius);
    s.push_back(species);
  }
}

}  // namespace

TEST_CASE("drum builder: a closed cylinder about the axis, outward normals", "[drum][builders]") {
  const auto parts = drum("drum_radius = 0.04\ndepth = 0.012\nsegments = 64\naxis = [1, 1, 0]\ncentre = [0.1, 0.2, 0.3]\n");
  REQUIRE(parts.size() == 1);
  std::vector<Element> elements = parts[0].elements;
  for (Element& e : elements) e.group = 0;
  const MeshReport r = check_mesh(elements, 1, {});
  CHECK(r.errors.empty());
  CHECK(r.warnings.empty());
  REQUIRE(r.group.size() == 1);
  CHECK(r.group[0].closed);
  // The inscribed 64-gon prism: (n/2) r^2 sin(2 pi / n) depth, positive (outward normals).
  CHECK(r.group[0].volume == Approx(32 * 0.04 * 0.04 * std::sin(2 * kPi / 64) * 0.012).epsilon(1e-9));
  // Every vertex lies at drum_radius from the axis (or on it) and within depth / 2 of the centre along it.
  const Vec3 c{0.1, 0.2, 0.3}, a = (1 / std::sqrt(2.0)) * Vec3{1, 1, 0};
  for (const Element& e : elements)
    for (int k = 0; k < vertex_count(e.shape); ++k) {
      const Vec3 v = e.v[k] - c;
      const double along = dot(v, a), across = norm(v - along * a);
      CHECK(std::abs(std::abs(along) - 0.006) < 1e-12);
      CHECK((across < 1e-12 || std::abs(across - 0.04) < 1e-12));
    }
  CHECK(norm(parts[0].centre - c) == 0);
  for (const char* axis : {"[0, 0, 1]", "[0, 0, -1]"}) {  // along z, and against it
    std::vector<Element> z = drum(std::string("axis = ") + axis + "\n")[0].elements;
    for (Element& e : z) e.group = 0;
    const MeshReport rz = check_mesh(z, 1, {});
    CAPTURE(axis);
    CHECK(rz.errors.empty());
    CHECK(rz.group[0].volume > 0);
  }
  tinydem_test::check_message(tinydem_test::input_error([] { drum("axis = [0, 0, 0]\n"); }), {"mesh[0].axis", "nonzero"});
  tinydem_test::check_message(tinydem_test::input_error([] { drum("depth = 0\n"); }), {"mesh[0].depth", "> 0"});
}

TEST_CASE("segregation measure: a segregated and a mixed bed give the closed-form index", "[drum]") {
  const Vec3 c{0.01, 0, -0.02};
  const Vec3 axis{0, 1, 0};
  SECTION("segregated: the small beads on a circle of radius 1, the large ones on one of radius 3") {
    // Equal counts: the mean distance of all beads is 2, so small = 1/2,
    // large = 3/2 and the index is 1. The centre of mass is c: each ring is
    // symmetric about it.
    std::vector<Vec3> x;
    std::vector<double> R;
    std::vector<std::uint32_t> s;
    ring(x, R, s, c, 1.0, 60, 0.001, 0);
    ring(x, R, s, c, 3.0, 60, 0.002, 1);
    const SegregationFigures f = segregation_figures(x, R, s, axis);
    CHECK(f.particles == 120);
    CHECK(norm(f.centre - Vec3{c.x, 0, c.z}) < 1e-12);
    CHECK(f.small_species == 0);
    CHECK(f.large_species == 1);
    CHECK(f.small == Approx(0.5).epsilon(1e-12));
    CHECK(f.large == Approx(1.5).epsilon(1e-12));
    CHECK(f.index == Approx(1.0).epsilon(1e-12));
    // Distances 1 and 3 half each: sigma^2 = 1, N = 120, n_s = n_l = 60:
    // sd = sqrt(120/119 (2/60)) / 2.
    CHECK(f.random_sd == Approx(std::sqrt(120.0 / 119 * (2.0 / 60)) / 2).epsilon(1e-12));
    // The species numbers do not decide which is small: the radii do.
    for (auto& v : s) v = v == 0 ? 7 : 3;
    const SegregationFigures g = segregation_figures(x, R, s, axis);
    CHECK(g.small_species == 7);
    CHECK(g.index == Approx(1.0).epsilon(1e-12));
  }
  SECTION("mixed: each species half on each circle") {
    std::vector<Vec3> x;
    std::vector<double> R;
    std::vector<std::uint32_t> s;
    ring(x, R, s, c, 1.0, 30, 0.001, 0);
    ring(x, R, s, c, 1.0, 30, 0.002, 1, kPi / 30);
    ring(x, R, s, c, 3.0, 30, 0.001, 0);
    ring(x, R, s, c, 3.0, 30, 0.002, 1, kPi / 30);
    const SegregationFigures f = segregation_figures(x, R, s, axis);
    CHECK(norm(f.centre - Vec3{c.x, 0, c.z}) < 1e-12);
    CHECK(f.small == Approx(1.0).epsilon(1e-12));
    CHECK(f.large == Approx(1.0).epsilon(1e-12));
    CHECK(std::abs(f.index) < 1e-12);
  }
  SECTION("one species: no index") {
    std::vector<Vec3> x;
    std::vector<double> R;
    std::vector<std::uint32_t> s;
    ring(x, R, s, c, 1.0, 10, 0.001, 0);
    const SegregationFigures f = segregation_figures(x, R, s, axis);
    CHECK(std::isnan(f.index));
    CHECK(std::isnan(f.random_sd));
    CHECK(std::isnan(segregation_figures({}, {}, {}, axis).index));
  }
}

TEST_CASE("segregation measure: random_sd is the spread of the index over random labellings", "[drum]") {
  // Positions spread over a disc, 300 labels of one species and 60 of the
  // other dealt at random many times: the standard deviation of the index
  // over the deals matches the closed form to the Monte Carlo error
  // (4000 deals: about 1.1% on a standard deviation; 5% allowed), and the
  // mean index is 0 to within 4 standard errors.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> x;
  while (x.size() < 360) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    if (p.x * p.x + p.z * p.z < 1) x.push_back(p);
  }
  std::vector<std::uint32_t> s(360, 0);
  for (int i = 0; i < 60; ++i) s[i] = 1;
  std::vector<double> R(360, 0.001);  // one radius, so that the centre does not depend on the labels
  const double sd = segregation_figures(x, R, s, {0, 1, 0}).random_sd;
  double sum = 0, sum2 = 0;
  const int deals = 4000;
  for (int k = 0; k < deals; ++k) {
    std::shuffle(s.begin(), s.end(), rng);
    const double index = segregation_figures(x, R, s, {0, 1, 0}).index;
    sum += index, sum2 += index * index;
  }
  const double mean = sum / deals, spread = std::sqrt(sum2 / deals - mean * mean);
  CHECK(spread == Approx(sd).epsilon(0.05));
  CHECK(std::abs(mean) < 4 * sd / std::sqrt(double(deals)));
}

TEST_CASE("segregation measure: scene keys", "[drum]") {
  const std::string dir = (std::filesystem::path(TINYDEM_SOURCE_DIR) / "scenes" / "builtin").string();
  const Scene scene = read_scene(dir + "/drum.toml", {"measure[0].start=0.5", "measure[0].axis=[0, 0, 2]"});
  REQUIRE(scene.measures.size() == 1);
  CHECK(scene.measures[0].type == MeasureType::Segregation);
  CHECK(scene.measures[0].start == 0.5);
  CHECK(norm(scene.measures[0].axis - Vec3{0, 0, 2}) == 0);
  tinydem_test::check_message(
      tinydem_test::input_error([&] { read_scene(dir + "/drum.toml", {"measure[0].axis=[0, 0, 0]"}); }),
      {"measure[0].axis", "nonzero"});
  tinydem_test::check_message(
      tinydem_test::input_error([&] { read_scene(dir + "/drum.toml", {"measure[0].start=-1"}); }),
      {"measure[0].start"});
}

// The statistic: the segregation index, averaged over the last four frames
// (0.6 s: the core breathes as the flowing layer does), against the index of
// random labellings of the same positions with the same counts: mean 0 and
// standard deviation random_sd (the closed form checked above). A mixture's
// index lies within 3 random_sd of 0 but for 3 cases in 1,000; the test asks
// for 6 random_sd (odds under 1e-9 for a mixture) and for a rise of 4 random_sd
// over the index of the bed the fill leaves (which, poured, is not quite mixed).
TEST_CASE("scene drum: the small beads gather in the core", "[drum][scenes]") {
  const std::string path = resolve_scene("drum");
  // The quick form's fill, then 1.6 s of turning at twice the scene's speed,
  // 3 rad/s (0.76 turns; Froude number 0.037, still rolling), without
  // pictures: the index reaches about 8 random_sd.
  Simulation sim(read_scene(path, {"run.duration=2.4", "run.frames=12", "event[4].angular_velocity=[0, 3, 0]"}, true));
  Measurements measures("", sim, false);
  int beads = 0;
  for (const SpawnSpec& s : sim.scene().spawns) beads += s.count;
  std::vector<double> index, sd;
  RunHooks hooks;
  hooks.frame = [&](int) {
    CHECK(sim.world().removed() == 0);
    const Particles& p = sim.world().particles();
    if (p.size() < std::size_t(beads)) return;
    std::vector<Vec3> x(p.x.begin(), p.x.end());
    std::vector<double> R(p.R.begin(), p.R.end());
    std::vector<std::uint32_t> species;
    for (std::size_t i = 0; i < p.size(); ++i) species.push_back(sim.species(p.id[i]));
    const SegregationFigures f = segregation_figures(x, R, species, {0, 1, 0});
    index.push_back(f.index);
    sd.push_back(f.random_sd);
  };
  REQUIRE(run_frames(sim, measures, 0, false, hooks) == RunEnd::finished);
  std::map<std::string, double> summary;
  for (const SummaryRow& r : measures.finish(sim)) summary[r.quantity] = r.value;
  REQUIRE(index.size() >= 8);
  CHECK(summary.at("index_end") == index.back());  // the measure's figure is the function's
  double late = 0, spread = 0;
  for (std::size_t k = index.size() - 4; k < index.size(); ++k) late += index[k] / 4, spread += sd[k] / 4;
  const double start = summary.at("index_start");
  INFO("index at the start " << start << ", over the last four frames " << late << ", random labels' sd " << spread);
  CHECK(spread > 0);
  CHECK(late > 6 * spread);
  CHECK(late > start + 4 * spread);
  CHECK(summary.at("small_end") < 1);
  CHECK(summary.at("large_end") > 1);
}
