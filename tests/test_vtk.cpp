// `tinydem run --vtk`: the particle frames carry ids, the walls are written
// as mesh%06d.vtp on the frames where they change (a removed gate, a turning
// paddle, checked against the rotation), and scene.pvd ties particles,
// walls and contacts to each frame's time; a resumed run writes the same files.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>

#include "tests/child_process.hpp"
#include "tests/csv_table.hpp"
#include "tests/moving_walls_scene.hpp"
#include "tests/test_render_util.hpp"

using namespace tinydem_test;
using render_test::numbers_of;

namespace {

// The moving walls (tests/moving_walls_scene.hpp), with the contacts written.
const std::string kScene = moving_walls_scene(R"(
[output]
contacts = true
)");

const double kPaddle[3][3] = {{0.02, 0.0, 0.03}, {0.045, 0.0, 0.03}, {0.03, 0.015, 0.05}};
const double kFloor[4][3] = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};

std::string numbered(const char* stem, int k, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s%06d.%s", stem, k, ext);
  return name;
}

// --- a little XML: enough to check that tags nest and to read attributes and arrays ---

// Every element closed in order (declarations and self-closing tags aside).
void check_well_formed(const std::string& xml, const std::string& what) {
  INFO(what);
  std::vector<std::string> open;
  std::size_t at = 0;
  REQUIRE(xml.rfind("<?xml", 0) == 0);
  while ((at = xml.find('<', at)) != std::string::npos) {
    const std::size_t end = xml.find('>', at);
    REQUIRE(end != std::string::npos);
    const std::string tag = xml.substr(at + 1, end - at - 1);
    at = end + 1;
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      REQUIRE(!open.empty());
      CHECK(tag.substr(1) == open.back());
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    open.push_back(tag.substr(0, tag.find_first_of(" \n")));
  }
  CHECK(open.empty());
}

// The text of each tag <name ...> in xml, in order.
std::vector<std::string> tags(const std::string& xml, const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t at = 0; (at = xml.find("<" + name + " ", at)) != std::string::npos; ++at)
    out.push_back(xml.substr(at, xml.find('>', at) - at + 1));
  return out;
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const std::size_t from = at + name.size() + 3;
  return tag.substr(from, tag.find('"', from) - from);
}

long count_of(const std::string& xml, const std::string& name) {
  const std::vector<std::string> piece = tags(xml, "Piece");
  REQUIRE(piece.size() == 1);
  const std::string v = attribute(piece[0], name);
  REQUIRE(!v.empty());
  return std::stol(v);
}

// The numbers of the DataArray named `name`, after `section` (a tag such as "<CellData").
std::vector<double> array_of(const std::string& xml, const std::string& name, const std::string& section = "") {
  const std::size_t from = section.empty() ? 0 : xml.find(section);
  REQUIRE(from != std::string::npos);
  const std::size_t tag = xml.find("Name=\"" + name + "\"", from);
  REQUIRE(tag != std::string::npos);
  const std::size_t begin = xml.find('>', tag) + 1, end = xml.find("</DataArray>", begin);
  std::istringstream in(xml.substr(begin, end - begin));
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Run ok(const Run& r) {
  INFO("stdout: " << r.out << "stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  return r;
}

}  // namespace

TEST_CASE("vtk: particles with ids, the walls on the frames where they move, scene.pvd with every frame", "[vtk]") {
  TempDir tmp;
  const std::string scene = tmp.write("paddle.toml", kScene);
  const fs::path out = tmp.dir / "out";
  ok(run_tinydem({"run", scene, "--out", out.string(), "--vtk", "--no-render"}, tmp.dir));
  const Csv energy = read_csv((out / "energy.csv").string());
  const std::vector<double> times = energy.column("time");
  REQUIRE(times.size() == 11);

  // Particles: a point and a vertex cell per particle, the CSV's ids.
  for (int k = 0; k <= 10; ++k) {
    INFO("frame " << k);
    const std::string vtp = slurp(out / numbered("particles", k, "vtp"));
    check_well_formed(vtp, numbered("particles", k, "vtp"));
    const Csv rows = read_csv((out / numbered("particles", k, "csv")).string());
    CHECK(count_of(vtp, "NumberOfPoints") == static_cast<long>(rows.rows.size()));
    CHECK(count_of(vtp, "NumberOfVerts") == static_cast<long>(rows.rows.size()));
    CHECK(array_of(vtp, "id") == rows.column("id"));
    CHECK(array_of(vtp, "radius") == rows.column("R"));
  }

  // Walls: written at frame 0, when the gate goes (frame 2) and while the paddle turns (4 to 7).
  REQUIRE(numbers_of(out, "mesh", "vtp") == std::set<int>{0, 2, 4, 5, 6, 7});
  const std::string first = slurp(out / "mesh000000.vtp");
  check_well_formed(first, "mesh000000.vtp");
  CHECK(count_of(first, "NumberOfPoints") == 2 + 4 + 3);
  CHECK(count_of(first, "NumberOfLines") == 1);
  CHECK(count_of(first, "NumberOfPolys") == 2);
  CHECK(count_of(first, "NumberOfVerts") == 0);
  // Cells in VTK's order (lines, then polygons): the gate (element 2), the floor, the paddle.
  CHECK(array_of(first, "element", "<CellData") == std::vector<double>{2, 0, 1});
  CHECK(array_of(first, "group", "<CellData") == std::vector<double>{2, 0, 1});
  CHECK(array_of(first, "radius", "<CellData") == std::vector<double>{0.002, 0, 0});
  for (int k : {2, 4, 5, 6, 7}) {
    INFO("walls of frame " << k);
    const std::string vtp = slurp(out / numbered("mesh", k, "vtp"));
    check_well_formed(vtp, numbered("mesh", k, "vtp"));
    CHECK(count_of(vtp, "NumberOfPoints") == 4 + 3);
    CHECK(count_of(vtp, "NumberOfLines") == 0);
    CHECK(count_of(vtp, "NumberOfPolys") == 2);
    CHECK(array_of(vtp, "element", "<CellData") == std::vector<double>{0, 1});
    const std::vector<double> p = array_of(vtp, "position");
    REQUIRE(p.size() == 3 * 7);
    for (int v = 0; v < 4; ++v)
      for (int c = 0; c < 3; ++c) CHECK(p[3 * v + c] == kFloor[v][c]);  // the floor stays put, bit for bit
    const double angle = (3.14159265358979323846 / 2) * std::max(0, k - 3) / 4;
    for (int v = 0; v < 3; ++v) {
      const double* q = kPaddle[v];
      const double* got = &p[3 * (4 + v)];
      CHECK(std::abs(got[0] - (std::cos(angle) * q[0] - std::sin(angle) * q[1])) < 1e-12);
      CHECK(std::abs(got[1] - (std::sin(angle) * q[0] + std::cos(angle) * q[1])) < 1e-12);
      CHECK(std::abs(got[2] - q[2]) < 1e-12);
    }
  }

  // Contacts: a line per contact of the CSV.
  for (int k = 0; k <= 10; ++k) {
    const std::string vtp = slurp(out / numbered("contacts", k, "vtp"));
    check_well_formed(vtp, numbered("contacts", k, "vtp"));
    CHECK(count_of(vtp, "NumberOfLines") == static_cast<long>(read_csv((out / numbered("contacts", k, "csv")).string()).rows.size()));
  }

  // scene.pvd: at each frame's time the particles, the walls last written and the contacts.
  const std::string pvd = slurp(out / "scene.pvd");
  check_well_formed(pvd, "scene.pvd");
  std::map<double, std::map<std::string, std::string>> listed;  // time -> part -> file
  for (const std::string& d : tags(pvd, "DataSet")) {
    const double t = std::strtod(attribute(d, "timestep").c_str(), nullptr);
    const std::string part = attribute(d, "part");
    CHECK(listed[t].count(part) == 0);
    listed[t][part] = attribute(d, "file");
    CHECK(attribute(d, "name") == (part == "0" ? "particles" : part == "1" ? "walls" : "contacts"));
  }
  REQUIRE(listed.size() == 11);
  int walls = 0;
  for (int k = 0; k <= 10; ++k) {
    INFO("frame " << k);
    CHECK(std::abs(times[k] - 0.02 * k) < 1e-12);
    REQUIRE(listed.count(times[k]) == 1);
    if (k == 2 || (k >= 4 && k <= 7)) walls = k;
    const std::map<std::string, std::string> expected{{"0", numbered("particles", k, "vtp")},
                                                      {"1", numbered("mesh", walls, "vtp")},
                                                      {"2", numbered("contacts", k, "vtp")}};
    CHECK(listed[times[k]] == expected);
  }
  CHECK(tags(slurp(out / "particles.pvd"), "DataSet").size() == 11);
}

TEST_CASE("vtk: a resumed run writes the walls and collections of an uninterrupted run", "[vtk]") {
  TempDir tmp;
  const std::string scene = tmp.write("paddle.toml", kScene);
  auto args = [&](const std::string& flag, const fs::path& dir) {
    return std::vector<std::string>{"run", scene, flag, dir.string(), "--vtk", "--no-render", "--set", "run.dt=1e-6"};
  };
  const fs::path whole = tmp.dir / "whole", cut = tmp.dir / "cut";
  ok(run_tinydem(args("--out", whole), tmp.dir));
  // Killed after the turn (frame 7): the resumed run compares its walls with mesh000007.vtp.
  const pid_t pid = start_tinydem(args("--out", cut), tmp.dir);
  for (int k = 0; k < 60000 && !fs::exists(cut / "particles000008.csv"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  const Run killed = finish_tinydem(pid, tmp.dir);
  INFO("the run was " << (killed.exited ? "already finished when killed" : "killed part-way"));
  CHECK_FALSE(killed.exited);
  const Run resumed = ok(run_tinydem(args("--resume", cut), tmp.dir));
  CHECK_THAT(resumed.out, Catch::Contains("resuming at frame"));
  REQUIRE(names_in(cut) == names_in(whole));
  for (const std::string& name : names_in(cut)) {
    INFO(name);
    CHECK(slurp(cut / name) == slurp(whole / name));
  }
}
