// Each particle's material in what a run writes and draws: the material
// column of the CSV frames (round trip, the formats without it, bad values),
// the "material" point array of the VTK frames, and pictures coloured by
// material (the palette colour at each sphere's centre, the legend naming
// each material), from FrameInput and from CSV frames as `tinydem render`
// draws them.
#include <catch2/catch.hpp>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/overlay.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "solver/material.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/output/picture_settings.hpp"
#include "scenes/output/pictures.hpp"
#include "scenes/output/vtk_writer.hpp"
#include "scenes/scene_file/scene.hpp"
#include "tests/child_process.hpp"

using namespace tinydem;
using namespace tinydem_test;

namespace {

// A row of the CSV columns after the id: x,y,z,R,vx,vy,vz,q0..q3,wx,wy,wz.
const std::string kState = "1,2,3,0.5,4,5,6,1,0,0,0,7,8,9";

ParticleRow bead(std::int64_t id, double x, std::uint32_t species, std::uint32_t material) {
  ParticleRow r;
  r.id = id;
  r.x = {x, 0, 0};
  r.R = 0.5;
  r.species = species;
  r.material = material;
  return r;
}

// The InputError message of reading path, or "" when it reads.
std::string read_error(const std::string& path) {
  try {
    read_particles_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The whole numbers of the DataArray named name.
std::vector<long long> int_array(const std::string& xml, const std::string& name) {
  const std::size_t at = xml.find("Name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  const std::size_t begin = xml.find('>', at) + 1;
  std::istringstream in(xml.substr(begin, xml.find("</DataArray>", begin) - begin));
  std::vector<long long> out;
  for (long long v; in >> v;) out.push_back(v);
  return out;
}

// Three spheres along x, seen from -y: the eye at (0, -8, 0), no overlay,
// no shadows, plain spheres (a sphere's centre pixel shows its base colour lit).
render::RenderSettings side_view() {
  render::RenderSettings s;
  s.width = 240;
  s.height = 160;
  s.camera.automatic = false;
  s.camera.position = {0, -8, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.frame = {{-2, -1, -1}, {2, 1, 1}};
  s.overlay = false;
  s.shadows = false;
  s.pattern = render::Pattern::Plain;
  s.color_by = render::ColorBy::Material;
  return s;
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

// The entry of the palette (materials 0..8) whose colour the pixel shows best.
std::uint32_t palette_material(const glm::vec3& pixel) {
  std::uint32_t best = 0;
  for (std::uint32_t m = 1; m < 9; ++m)
    if (hue_match(pixel, render::material_color(m)) > hue_match(pixel, render::material_color(best))) best = m;
  return best;
}

// Checks the picture of spheres at x of the given materials: each centre
// shows its material's palette colour; spheres of one material one hue,
// spheres of two materials two hues.
void check_material_colours(const render::Image& img, const render::RenderSettings& s, const std::vector<Vec3>& x,
                            const std::vector<std::uint32_t>& material) {
  std::vector<glm::vec3> c;
  for (std::size_t i = 0; i < x.size(); ++i) {
    c.push_back(pixel_at(img, s, x[i]));
    INFO("sphere " << i << " of material " << material[i] << ": pixel " << c[i].r << " " << c[i].g << " " << c[i].b);
    CHECK(palette_material(c[i]) == material[i]);
    CHECK(hue_match(c[i], render::material_color(material[i])) > 0.98);
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      INFO("spheres " << i << " and " << j << " of materials " << material[i] << " and " << material[j]);
      // Lit from one direction, two spheres of one colour differ in
      // brightness, not in hue.
      const double match = hue_match(c[i], c[j]);
      if (material[i] == material[j]) CHECK(match > 0.98);
      else CHECK(match < 0.9);
    }
}

}  // namespace

TEST_CASE("material output: CSV frames keep each particle's material, after its species", "[material_output]") {
  TempDir tmp;
  const std::string path = tmp.path("frame.csv");
  CHECK(std::string(kParticleCsvHeader) == "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material");
  const ParticleTable rows{bead(0, 0, 3, 0), bead(1, 1, 0, 5), bead(2, 2, 255, kMaxMaterials - 1)};
  write_particles_csv(path, rows);
  const std::string text = slurp(path);
  CHECK(text.rfind(std::string(kParticleCsvHeader) + "\n", 0) == 0);
  CHECK(text.find(",0,0,0,3,0\n") != std::string::npos);
  CHECK(text.find(",0,0,0,0,5\n") != std::string::npos);
  CHECK(text.find(",0,0,0,255," + std::to_string(kMaxMaterials - 1) + "\n") != std::string::npos);
  const ParticleTable back = read_particles_csv(path);
  REQUIRE(back.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("row " << i);
    CHECK(back[i].id == rows[i].id);
    CHECK(back[i].x == rows[i].x);
    CHECK(back[i].species == rows[i].species);
    CHECK(back[i].material == rows[i].material);
  }
  write_particles_csv(path, back);
  CHECK(slurp(path) == text);
}

TEST_CASE("material output: CSV frames without the material column read as material 0", "[material_output]") {
  TempDir tmp;
  // The format with the species and without the material.
  CHECK(std::string(kParticleCsvHeaderWithoutMaterial) == "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species");
  const std::string with_species =
      tmp.write("species.csv", std::string(kParticleCsvHeaderWithoutMaterial) + "\n5," + kState + ",7\n");
  ParticleTable rows = read_particles_csv(with_species);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].id == 5);
  CHECK(rows[0].species == 7);
  CHECK(rows[0].material == 0);
  CHECK(rows[0].w == Vec3{7, 8, 9});
  // The formats before it: without the species, without the id.
  rows = read_particles_csv(tmp.write("ids.csv", std::string(kParticleCsvHeaderWithoutSpecies) + "\n4," + kState + "\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].id == 4);
  CHECK(rows[0].material == 0);
  rows = read_particles_csv(tmp.write("old.csv", std::string(kParticleCsvHeaderWithoutId) + "\n" + kState + "\n"));
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].material == 0);
  CHECK(rows[0].x == Vec3{1, 2, 3});
  // A row of the format without the material under the header with it is a column count error.
  const std::string short_row = tmp.write("short.csv", std::string(kParticleCsvHeader) + "\n5," + kState + ",7\n");
  CHECK_THAT(read_error(short_row), Catch::Contains("short.csv:2: expected 17 columns"));
}

TEST_CASE("material output: a material that is not a whole number in 0..kMaxMaterials-1 is bad input naming the line",
          "[material_output]") {
  TempDir tmp;
  const std::string expected = "column 17 (material): expected a whole number in 0.." + std::to_string(kMaxMaterials - 1);
  for (const std::string& bad : {std::to_string(kMaxMaterials), std::string("-1"), std::string("1.5"), std::string(""),
                                std::string("x"), std::string("99999999999999999999")}) {
    INFO("material '" << bad << "'");
    const std::string path = tmp.write("bad.csv", std::string(kParticleCsvHeader) + "\n0," + kState + ",0,1\n1," +
                                                      kState + ",0,1\n\n2," + kState + ",0," + bad + "\n");
    const std::string message = read_error(path);
    CHECK_THAT(message, Catch::Contains(path + ":5: " + expected));
  }
  // The largest material reads.
  const std::string last =
      tmp.write("last.csv", std::string(kParticleCsvHeader) + "\n0," + kState + ",0," +
                                std::to_string(kMaxMaterials - 1) + "\n");
  CHECK(read_particles_csv(last).at(0).material == kMaxMaterials - 1);
}

TEST_CASE("material output: VTK frames carry the material as an Int32 point array beside the species",
          "[material_output]") {
  TempDir tmp;
  const ParticleTable rows{bead(0, 0, 1, 2), bead(4, 1, 1, 0), bead(9, 2, 3, kMaxMaterials - 1), bead(10, 3, 0, 1)};
  const std::string path = tmp.path("particles.vtp");
  write_particles_vtp(path, rows);
  const std::string xml = slurp(path);
  INFO(xml);
  const std::size_t at = xml.find("Name=\"material\"");
  REQUIRE(at != std::string::npos);
  const std::size_t tag = xml.rfind("<DataArray", at);
  CHECK(xml.substr(tag, at - tag).find("type=\"Int32\"") != std::string::npos);
  CHECK(xml.find("NumberOfComponents=\"1\"", at) < xml.find('>', at));
  CHECK(xml.find("Name=\"species\"") < at);  // next to it, inside the point data
  CHECK(at < xml.find("</PointData>"));
  CHECK(int_array(xml, "material") == std::vector<long long>{2, 0, kMaxMaterials - 1, 1});
  CHECK(int_array(xml, "species") == std::vector<long long>{1, 1, 3, 0});
}

TEST_CASE("material output: colours by material, one palette colour per material", "[material_output]") {
  const render::RenderSettings s = side_view();
  CHECK(std::string(render::color_by_name(render::ColorBy::Material)) == "material");
  CHECK(render::material_color(0) != render::material_color(1));
  const std::vector<Vec3> x{{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  const std::vector<double> R{0.45, 0.45, 0.45};
  const std::vector<Quat> q(3);
  const std::vector<std::uint8_t> material{2, 4, 2};
  const std::vector<std::uint32_t> species{0, 0, 1};  // not what colours by material show
  render::FrameInput f;
  f.x = x;
  f.R = R;
  f.q = q;
  f.species = species;
  f.material = material;
  render::Renderer renderer(s);
  const render::Image img = renderer.render(f);
  check_material_colours(img, s, x, {2, 4, 2});

  // Without a material column every sphere is of material 0.
  render::FrameInput none = f;
  none.material = {};
  check_material_colours(renderer.render(none), s, x, {0, 0, 0});
}

TEST_CASE("material output: the legend lists each material with its name and colour", "[material_output]") {
  render::RenderSettings s = side_view();
  s.overlay = true;
  const std::vector<Vec3> x(3);
  const std::vector<std::uint8_t> material{0, 2, 2};
  render::FrameInput f;
  f.x = x;
  f.material = material;

  // Without names: each material of the frame, as "material k".
  std::vector<render::LegendEntry> e = render::material_legend_entries(s, f);
  REQUIRE(e.size() == 2);
  CHECK(e[0].material == 0);
  CHECK(e[0].name == "material 0");
  CHECK(e[1].material == 2);
  CHECK(e[1].name == "material 2");
  // With names: every named material, and any other of the frame by number.
  s.material_names = {"glass", "a name longer than twenty-four characters"};
  e = render::material_legend_entries(s, f);
  REQUIRE(e.size() == 3);
  CHECK(e[0].name == "glass");
  CHECK(e[1].material == 1);
  CHECK(e[1].name == "a name longer than tw...");
  CHECK(e[1].name.size() == 24);
  CHECK(e[2].name == "material 2");
  // A frame without the material column: material 0.
  render::FrameInput no_column = f;
  no_column.material = {};
  s.material_names.clear();
  e = render::material_legend_entries(s, no_column);
  REQUIRE(e.size() == 1);
  CHECK(e[0].name == "material 0");

  // The overlay draws a square of each listed material's colour; other
  // colourings draw no legend.
  s.material_names = {"glass", "steel"};
  auto squares_of = [&](std::uint32_t m) {
    const std::vector<render::OverlayVertex> v = render::overlay_geometry(s, f, s.width, s.height, 1);
    const glm::vec3 c = render::material_color(m);
    int n = 0;
    for (const render::OverlayVertex& p : v)
      n += p.color[0] == c.r && p.color[1] == c.g && p.color[2] == c.b && p.color[3] == 1;
    return n;
  };
  for (std::uint32_t m : {0u, 1u, 2u}) {
    INFO("material " << m);
    CHECK(squares_of(m) == 6);  // one quad: two triangles
  }
  CHECK(squares_of(3) == 0);
  CHECK(render::color_bar_label(s).empty());
  const std::size_t with_legend = render::overlay_geometry(s, f, s.width, s.height, 1).size();
  s.color_by = render::ColorBy::Species;
  CHECK(render::overlay_geometry(s, f, s.width, s.height, 1).size() < with_legend);
  s.color_by = render::ColorBy::Material;
  s.overlay = false;
  CHECK(render::overlay_geometry(s, f, s.width, s.height, 1).empty());
}

TEST_CASE("material output: CSV frames draw by their material column, as tinydem render draws them",
          "[material_output]") {
  TempDir tmp;
  // color_by = "material" reads as a [render] key and into the settings, and
  // the names of the defaults reach the legend.
  const std::string keys_file = tmp.write("render.toml", "[render]\ncolor_by = \"material\"\n");
  const PictureKeys keys = read_picture_keys(keys_file);
  CHECK(keys.render.color_by == "material");
  ParticleTable rows{bead(0, -1, 0, 1), bead(1, 0, 0, 0), bead(2, 1, 0, 1)};
  for (ParticleRow& r : rows) r.R = 0.45;
  PictureDefaults d = data_defaults({&rows}, Mesh{}, "frames");
  d.material_names = {"glass", "steel"};
  const render::RenderSettings from_keys = picture_settings(keys, d, {240, 160}, keys_file);
  CHECK(from_keys.color_by == render::ColorBy::Material);
  CHECK(from_keys.material_names == std::vector<std::string>{"glass", "steel"});
  // Written back (render.toml of a run), the colouring reads again.
  write_picture_keys(tmp.path("again.toml"), from_keys);
  CHECK(read_picture_keys(tmp.path("again.toml")).render.color_by == "material");

  // The material column of a CSV frame reaches the spheres' colours.
  const std::string path = tmp.path("particles000000.csv");
  write_particles_csv(path, rows);
  const ParticleColumns columns(read_particles_csv(path));
  CHECK(columns.material == std::vector<std::uint8_t>{1, 0, 1});
  const render::FrameInput f = columns.input();
  REQUIRE(f.material.size == 3);
  const render::RenderSettings s = side_view();
  check_material_colours(render::Renderer(s).render(f), s, {rows[0].x, rows[1].x, rows[2].x}, {1, 0, 1});
}

TEST_CASE("material output: tinydem render colours CSV frames by their material column", "[material_output][cli]") {
  TempDir tmp;
  const fs::path frames = tmp.dir / "frames", out = tmp.dir / "pictures";
  fs::create_directories(frames);
  ParticleTable rows{bead(0, -0.02, 0, 3), bead(1, 0, 0, 0), bead(2, 0.02, 0, 3)};
  for (ParticleRow& r : rows) r.R = 0.008;
  write_particles_csv((frames / "particles000000.csv").string(), rows);
  // Seen from -y, as the test's own view computes where each centre falls.
  const std::vector<std::string> sets{"camera.position=[0, -0.3, 0]", "camera.target=[0, 0, 0]", "camera.up=[0, 0, 1]",
                                      "camera.frame=[[-0.04, -0.02, -0.02], [0.04, 0.02, 0.02]]",
                                      "render.color_by=\"material\"", "render.overlay=false", "render.shadows=false",
                                      "render.pattern=\"plain\""};
  std::vector<std::string> args{"render", frames.string(), "--out", out.string(), "--size", "240x160"};
  for (const std::string& k : sets) args.insert(args.end(), {"--set", k});
  const Run r = run_tinydem(args, tmp.dir);
  INFO("stdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);

  // The settings the command drew with: the same overrides on no render.toml.
  const PictureKeys read = read_picture_keys(tmp.write("none.toml", ""), sets);
  const render::RenderSettings s = picture_settings(read, data_defaults({&rows}, Mesh{}, "frames"), {240, 160}, "keys");
  const render::Image img = render::read_png_rgba((out / "frame000000.png").string());
  check_material_colours(img, s, {rows[0].x, rows[1].x, rows[2].x}, {3, 0, 3});
}

TEST_CASE("material output: a run coloured by material, and its redraw the same bytes", "[material_output][cli]") {
  TempDir tmp;
  // Two beads at rest without gravity, of the one material (material 0).
  const std::string scene = tmp.write("beads.toml", R"([run]
duration = 0.002
frames = 2
dt = 1e-5
gravity = [0, 0, 0]
domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]

[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.5

[[particle]]
position = [-0.02, 0, 0]
radius = 0.008

[[particle]]
position = [0.02, 0, 0]
radius = 0.008
species = 2

[render]
size = [240, 160]
color_by = "material"
shadows = false
pattern = "plain"
)");
  const fs::path run = tmp.dir / "run", again = tmp.dir / "again";
  Run r = run_tinydem({"run", scene, "--out", run.string(), "--vtk"}, tmp.dir);
  INFO("stdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  const ParticleTable rows = read_particles_csv((run / "particles000002.csv").string());
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].material == 0);
  CHECK(rows[1].material == 0);
  CHECK(int_array(slurp(run / "particles000002.vtp"), "material") == std::vector<long long>{0, 0});
  const PictureKeys keys = read_picture_keys((run / "render.toml").string());
  CHECK(keys.render.color_by == "material");
  const render::RenderSettings s = picture_settings(keys, data_defaults({&rows}, Mesh{}, "run"), {0, 0}, "render.toml");
  CHECK(s.color_by == render::ColorBy::Material);
  check_material_colours(render::read_png_rgba((run / "frame000002.png").string()), s, {rows[0].x, rows[1].x}, {0, 0});

  r = run_tinydem({"render", run.string(), "--out", again.string()}, tmp.dir);
  REQUIRE(r.code == 0);
  for (const char* name : {"frame000000.png", "frame000001.png", "frame000002.png"}) {
    INFO(name);
    CHECK(slurp(again / name) == slurp(run / name));
  }
}
