// Species and per-particle values in runs: `species` on [[particle]],
// [[spawn]] and particles_file rows, kept by id through a run and a resume,
// written to the CSV frames (last column), the VTK frames and the probes;
// pictures coloured by species (the palette at each sphere's centre) and by
// render.value = "z" (viridis over the camera frame's height), and their
// redraws byte for byte; an unknown render.value, a species out of range
// and a restart file of the format before species are bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/png.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/output/picture_settings.hpp"
#include "scenes/output/restart_file.hpp"
#include "scenes/run/simulation.hpp"
#include "scenes/scene_file/scene.hpp"
#include "tests/csv_table.hpp"

using namespace tinydem;
using namespace tinydem_test;

namespace {

// Three beads that stay where they are (no gravity, at rest), each of its
// own radius and height: a [[particle]] of species 3 (R 5 mm at z 3 cm),
// spawn "low" of species 1 (R 4 mm at z 1 cm, placed at the first step) and
// spawn "high" of species 2 (R 6 mm at z 5 cm, started at 5 ms, after frame
// 2). Each spawn box is the bead's own cube (and half a micrometre), so it
// lands at the box centre.
std::string scene_text(const std::string& render) {
  return R"([run]
duration = 0.01
frames = 5
dt = 1e-5
gravity = [0, 0, 0]
domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]

[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.5

[[particle]]
position = [0, 0, 0.03]
radius = 0.005
species = 3

[[spawn]]
name = "low"
box = [[-0.0340005, -0.0040005, 0.0059995], [-0.0259995, 0.0040005, 0.0140005]]
count = 1
radius = 0.004
species = 1

[[spawn]]
name = "high"
box = [[0.0239995, -0.0060005, 0.0439995], [0.0360005, 0.0060005, 0.0560005]]
count = 1
radius = 0.006
species = 2

[[event]]
time = 0.005
action = "start_spawn"
spawn = "high"

[render]
size = [320, 240]
overlay = false
shadows = false
pattern = "plain"
)" + render;
}

// The species each bead was given, by its radius.
std::uint32_t species_of_radius(double R) {
  if (std::abs(R - 0.004) < 1e-12) return 1;
  if (std::abs(R - 0.006) < 1e-12) return 2;
  if (std::abs(R - 0.005) < 1e-12) return 3;
  return 999;
}

Run ok(const Run& r) {
  INFO("stdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  return r;
}

std::string numbered(const char* stem, int k, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%06d.%s", stem, k, ext);
  return name;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The number k of a numbered run file stem%06d.ext, or -1.
int number_of(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot < 6) return -1;
  const std::string digits = name.substr(dot - 6, 6);
  if (digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoi(digits);
}

// The pictures' settings as a redraw takes them, from the run's render.toml.
render::RenderSettings run_settings(const fs::path& dir, const ParticleTable& frame) {
  const PictureKeys keys = read_picture_keys((dir / "render.toml").string());
  return picture_settings(keys, data_defaults({&frame}, Mesh{}, "run"), {0, 0}, "render.toml");
}

// The pixel at the picture of p, as 0..255 floats.
glm::vec3 pixel_at(const render::Image& img, const render::RenderSettings& s, const Vec3& p) {
  const render::View v = render::camera_view(s, 0);
  const glm::dvec3 px = render::project(v, img.width, img.height, {p.x, p.y, p.z});
  REQUIRE(px.x >= 0);
  REQUIRE(px.y >= 0);
  REQUIRE(px.x < img.width);
  REQUIRE(px.y < img.height);
  const std::uint8_t* c = img.pixel(static_cast<int>(px.x), static_cast<int>(px.y));
  return {c[0], c[1], c[2]};
}

// A lit sphere's pixel is its base colour times the light plus some white
// (render/shaders.cpp): its deviation from its own grey has the base
// colour's direction. The cosine between the two directions.
double hue_match(const glm::vec3& pixel, const glm::vec3& base) {
  const glm::vec3 a = pixel - glm::vec3((pixel.r + pixel.g + pixel.b) / 3);
  const glm::vec3 b = base - glm::vec3((base.r + base.g + base.b) / 3);
  return glm::dot(a, b) / (glm::length(a) * glm::length(b));
}

// The species of the palette whose colour the pixel shows best.
std::uint32_t palette_species(const glm::vec3& pixel) {
  std::uint32_t best = 0;
  for (std::uint32_t s = 1; s < 9; ++s)
    if (hue_match(pixel, render::species_color(s)) > hue_match(pixel, render::species_color(best))) best = s;
  return best;
}

// Where along viridis the pixel's colour lies, to 1/1000.
double viridis_position(const glm::vec3& pixel) {
  double best = 0, match = -2;
  for (int k = 0; k <= 1000; ++k) {
    const double m = hue_match(pixel, render::viridis(k / 1000.0));
    if (m > match) match = m, best = k / 1000.0;
  }
  return best;
}

}  // namespace

TEST_CASE("species: spawns and particles keep theirs by id in the CSV and VTK frames, and through a resume",
          "[species]") {
  TempDir tmp;
  const std::string scene = tmp.write("beads.toml", scene_text("color_by = \"species\"\n"));
  const fs::path whole = tmp.dir / "whole", cut = tmp.dir / "cut";
  const std::vector<std::string> flags{"--vtk", "--size", "160x120"};
  auto args = [&](const std::string& flag, const fs::path& dir) {
    std::vector<std::string> a{"run", scene, flag, dir.string()};
    a.insert(a.end(), flags.begin(), flags.end());
    return a;
  };
  ok(run_tinydem(args("--out", whole), tmp.dir));

  // Frame 0 holds the [[particle]] only; "low" is placed at the first step,
  // "high" once its start event has fired (frames 3 to 5). Ids in the order
  // the particles came, each with its species as a last column.
  const std::map<int, std::vector<std::uint32_t>> expected{
      {0, {3}}, {1, {3, 1}}, {2, {3, 1}}, {3, {3, 1, 2}}, {5, {3, 1, 2}}};
  for (const auto& [k, species] : expected) {
    INFO("frame " << k);
    const std::string path = (whole / numbered("particles", k, "csv")).string();
    CHECK(slurp(path).rfind("id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material\n", 0) == 0);
    const ParticleTable rows = read_particles_csv(path);
    REQUIRE(rows.size() == species.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      CHECK(rows[i].id == std::int64_t(i));
      CHECK(rows[i].species == species[i]);
      CHECK(rows[i].species == species_of_radius(rows[i].R));
    }
  }
  // The VTK frames carry them as point data "species", in the same order.
  const std::string vtp = slurp(whole / "particles000005.vtp");
  const std::size_t at = vtp.find("Name=\"species\"");
  REQUIRE(at != std::string::npos);
  const std::size_t begin = vtp.find('>', at) + 1;
  std::istringstream values(vtp.substr(begin, vtp.find("</DataArray>", begin) - begin));
  std::vector<int> vtk_species;
  for (int s; values >> s;) vtk_species.push_back(s);
  CHECK(vtk_species == std::vector<int>{3, 1, 2});

  // A run continued from frame 2 (its restart file written here as the
  // run writes it, the frames after it taken away) writes every file of
  // the whole run again, species of the particles placed before and after
  // the restart included.
  fs::create_directories(cut);
  for (const std::string& name : names_in(whole))
    if (name != "restart.bin" && number_of(name) <= 2 && name != "stdout.txt" && name != "stderr.txt")
      fs::copy_file(whole / name, cut / name);
  {
    const Scene s = read_scene(scene);
    Simulation sim(s);
    sim.advance_to(sim.frame_step(2));
    REQUIRE(sim.species_by_id() == std::vector<std::uint32_t>{3, 1});
    RestartRun run;
    run.size = {160, 120};
    run.vtk = true;
    write_restart((cut / "restart.bin").string(), encode_restart(sim, 2, scene_fingerprint(scene, {}), run));
  }
  const Run resumed = ok(run_tinydem(args("--resume", cut), tmp.dir));
  CHECK_THAT(resumed.out, Catch::Contains("resuming at frame 2"));
  REQUIRE(names_in(cut) == names_in(whole));
  for (const std::string& name : names_in(cut)) {
    INFO(name);
    CHECK(slurp(cut / name) == slurp(whole / name));
  }
}

TEST_CASE("species: each sphere is drawn in its species' palette colour, and the redraw is the same bytes",
          "[species]") {
  TempDir tmp;
  const std::string scene = tmp.write("beads.toml", scene_text("color_by = \"species\"\n"));
  const fs::path run = tmp.dir / "run", again = tmp.dir / "again";
  ok(run_tinydem({"run", scene, "--out", run.string()}, tmp.dir));
  const ParticleTable rows = read_particles_csv((run / "particles000005.csv").string());
  REQUIRE(rows.size() == 3);
  const render::RenderSettings s = run_settings(run, rows);
  CHECK(s.color_by == render::ColorBy::Species);
  const render::Image img = render::read_png_rgba((run / "frame000005.png").string());
  for (const ParticleRow& p : rows) {
    const glm::vec3 c = pixel_at(img, s, p.x);
    INFO("particle " << p.id << " of species " << p.species << ": pixel " << c.r << " " << c.g << " " << c.b);
    CHECK(palette_species(c) == p.species);
    CHECK(hue_match(c, render::species_color(p.species)) > 0.98);
  }
  ok(run_tinydem({"render", run.string(), "--out", again.string()}, tmp.dir));
  for (int k = 0; k <= 5; ++k) {
    INFO("frame " << k);
    CHECK(slurp(again / numbered("frame", k, "png")) == slurp(run / numbered("frame", k, "png")));
  }
}

TEST_CASE("value: render.value = \"z\" maps the height over the camera frame's z extent to viridis, redrawn "
          "the same",
          "[species]") {
  TempDir tmp;
  const std::string scene = tmp.write(
      "beads.toml", scene_text("color_by = \"value\"\nvalue = \"z\"\n") + R"(
[[probe]]
name = "kinds"
interval = 0.005
particles = [0, 1]
quantities = ["species", "z"]
)");
  const fs::path run = tmp.dir / "run", again = tmp.dir / "again";
  ok(run_tinydem({"run", scene, "--out", run.string()}, tmp.dir));

  // render.toml keeps the quantity, its label and the range: the frame's height.
  const PictureKeys keys = read_picture_keys((run / "render.toml").string());
  CHECK(keys.render.value == "z");
  REQUIRE(keys.render.value_name);
  CHECK(*keys.render.value_name == "z (m)");
  REQUIRE(keys.render.range);
  REQUIRE(keys.camera.frame);
  CHECK((*keys.render.range)[0] == keys.camera.frame->lo.z);
  CHECK((*keys.render.range)[1] == keys.camera.frame->hi.z);
  // What the scene shows: from the low bead's box (1 cm - 2 * 4 mm) to the
  // top of the high one's (5 cm + 2 * 6 mm).
  CHECK((*keys.render.range)[0] == Approx(0.002).margin(1e-6));
  CHECK((*keys.render.range)[1] == Approx(0.062).margin(1e-6));

  const ParticleTable rows = read_particles_csv((run / "particles000005.csv").string());
  REQUIRE(rows.size() == 3);
  const render::RenderSettings s = run_settings(run, rows);
  CHECK(s.color_by == render::ColorBy::Value);
  const render::Image img = render::read_png_rgba((run / "frame000005.png").string());
  std::map<double, double> along;  // z -> where the pixel lies along viridis
  for (const ParticleRow& p : rows) {
    const double expected = (p.x.z - s.range_lo) / (s.range_hi - s.range_lo);
    const glm::vec3 c = pixel_at(img, s, p.x);
    const double found = viridis_position(c);
    INFO("particle " << p.id << " at z = " << p.x.z << ": pixel " << c.r << " " << c.g << " " << c.b << ", "
                     << found << " along viridis, expected " << expected);
    CHECK(std::abs(found - expected) < 0.05);
    along[p.x.z] = found;
  }
  REQUIRE(along.size() == 3);
  CHECK(std::is_sorted(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.second < b.second; }));

  ok(run_tinydem({"render", run.string(), "--out", again.string()}, tmp.dir));
  for (int k = 0; k <= 5; ++k) {
    INFO("frame " << k);
    CHECK(slurp(again / numbered("frame", k, "png")) == slurp(run / numbered("frame", k, "png")));
  }

  // Redrawn by another quantity, with that quantity's own range: the beads
  // of species 1, 2, 3 over [0, 3] take other colours than their heights.
  const fs::path by_species = tmp.dir / "by_species";
  ok(run_tinydem({"render", run.string(), "--out", by_species.string(), "--set", "render.value=\"species\""}, tmp.dir));
  CHECK(slurp(by_species / "frame000005.png") != slurp(run / "frame000005.png"));
  const render::Image redrawn = render::read_png_rgba((by_species / "frame000005.png").string());
  for (const ParticleRow& p : rows) {
    const double found = viridis_position(pixel_at(redrawn, s, p.x));
    INFO("particle " << p.id << " of species " << p.species << ": " << found << " along viridis");
    CHECK(std::abs(found - p.species / 3.0) < 0.05);
  }

  // A probe of particles takes species as a quantity too: the [[particle]]
  // (id 0) is of species 3, the bead of "low" (id 1) of species 1.
  const Csv probe = read_csv((run / "kinds.csv").string());
  REQUIRE(probe.columns == std::vector<std::string>{"step", "time", "id", "species", "z"});
  REQUIRE(probe.rows.size() >= 4);  // both at 5 ms and 10 ms
  for (const auto& row : probe.rows) CHECK(row[probe.col("species")] == (row[probe.col("id")] == 0 ? 3 : 1));
}

TEST_CASE("species: particles_file rows take a species column; a frame without one reads as species 0",
          "[species]") {
  TempDir tmp;
  tmp.write("beads.csv", std::string(kParticleCsvHeaderWithoutMaterial) +
                             "\n0,0,0.05,0.02,0.005,0,0,0,1,0,0,0,0,0,0,7\n1,0.02,0.05,0.02,0.005,0,0,0,1,0,0,0,0,0,0,0\n");
  tmp.write("old.csv", std::string(kParticleCsvHeaderWithoutSpecies) + "\n4,0,0,0.02,0.005,0,0,0,1,0,0,0,0,0,0\n");
  std::string text = scene_text("");
  text.replace(text.find("dt = 1e-5\n"), 10, "dt = 1e-5\nparticles_file = \"beads.csv\"\n");
  const Scene s = read_scene(tmp.write("file.toml", text));
  // The [[particle]] entry first, then the file's rows with their species.
  REQUIRE(s.particles.size() == 3);
  CHECK(s.particles[0].species == 3);
  CHECK(s.particles[1].species == 7);
  CHECK(s.particles[2].species == 0);
  CHECK(s.spawns.at(0).species == 1);
  CHECK(s.spawns.at(1).species == 2);
  Simulation sim(s);
  const ParticleTable table = sim.table();
  REQUIRE(table.size() == 3);
  CHECK(table[1].species == 7);

  const ParticleTable old = read_particles_csv(tmp.path("old.csv"));
  REQUIRE(old.size() == 1);
  CHECK(old[0].id == 4);
  CHECK(old[0].species == 0);
}

TEST_CASE("value: an unknown render.value, or a species out of range, is one line and exit 2, nothing written",
          "[species]") {
  TempDir tmp;
  struct Case {
    std::string render, says;
  };
  const std::vector<Case> cases{
      {"color_by = \"value\"\nvalue = \"pressure\"\n", "render.value"},
      {"color_by = \"species\"\n", "spawn[1].species"},
  };
  for (const Case& c : cases) {
    std::string text = scene_text(c.render);
    if (c.says == "spawn[1].species") text.replace(text.find("species = 2"), 11, "species = 256");
    const std::string scene = tmp.write("bad.toml", text);
    const fs::path out = tmp.dir / "out";
    const Run r = run_tinydem({"run", scene, "--out", out.string()}, tmp.dir);
    INFO(r.err);
    CHECK(r.exited);
    CHECK(r.code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::Contains(c.says));
    CHECK_FALSE(fs::exists(out));
    if (c.says == "render.value") {
      CHECK_THAT(r.err, Catch::Contains("'pressure'"));
      CHECK_THAT(r.err, Catch::Contains("x, y, z, vx, vy, vz, wx, wy, wz, speed, spin, species"));
    } else {
      CHECK_THAT(r.err, Catch::Contains("255"));
    }
  }
  // The redraw refuses it too, before drawing anything.
  const fs::path run = tmp.dir / "run";
  ok(run_tinydem({"run", tmp.write("good.toml", scene_text("")), "--out", run.string(), "--no-render"}, tmp.dir));
  const Run r = run_tinydem({"render", run.string(), "--set", "render.value=\"pressure\""}, tmp.dir);
  CHECK(r.code == 2);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_THAT(r.err, Catch::Contains("render.value"));
  CHECK_FALSE(fs::exists(run / "frame000000.png"));

  // A restart file of the format before species is refused, saying so.
  std::string bytes = slurp(run / "restart.bin");
  REQUIRE(bytes.rfind("TDMRST06", 0) == 0);
  bytes[7] = '4';
  write_text(run / "restart.bin", bytes);
  const std::string before = slurp(run / "particles000005.csv");
  const Run old = run_tinydem({"run", tmp.path("good.toml"), "--resume", run.string(), "--no-render"}, tmp.dir);
  INFO(old.err);
  CHECK(old.code == 2);
  CHECK(std::count(old.err.begin(), old.err.end(), '\n') == 1);
  CHECK_THAT(old.err, Catch::Contains("restart.bin: restart file is of format 04"));
  CHECK_THAT(old.err, Catch::Contains("without --resume"));
  CHECK(slurp(run / "particles000005.csv") == before);
}
