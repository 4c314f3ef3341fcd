// End-to-end tests of the `tinydem` executable, run as a child process: the
// files a run writes (CSV frames, energy.csv, VTK), its physics in the simplest
// case, thread-count independence, and the one-line, exit-code-2 contract for
// bad input of every kind.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.hpp"

using Catch::Contains;
using namespace tinydem_test;

namespace {


const char* const kParticleHeader = "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material";
const char* const kEnergyHeader = "time,kinetic,rotational,potential,elastic,particles,contacts,max_overlap_ratio,removed";

// --- files ---

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, sep);) fields.push_back(f);
  return fields;
}

// strtod of a whole field; a test failure if it is not a number.
double to_double(const std::string& field) {
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  INFO("field '" << field << "'");
  REQUIRE((!field.empty() && *end == '\0'));
  return x;
}

// A CSV file with a header: the header line and the rows as numbers.
struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

Csv read_csv(const fs::path& path) {
  INFO("reading " << path);
  REQUIRE(fs::is_regular_file(path));
  const std::vector<std::string> lines = lines_of(slurp(path));
  REQUIRE(!lines.empty());
  Csv csv{lines[0], {}};
  const std::size_t columns = split(csv.header).size();
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const std::string& f : split(lines[k])) row.push_back(to_double(f));
    REQUIRE(row.size() == columns);
    csv.rows.push_back(row);
  }
  return csv;
}

double column(const Csv& csv, std::size_t row, const std::string& name) {
  const std::vector<std::string> names = split(csv.header);
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return csv.rows.at(row).at(c);
  FAIL("no column '" << name << "' in " << csv.header);
  return 0;
}

std::string frame_file(const fs::path& dir, int frame, const char* ext = "csv") {
  char name[64];
  std::snprintf(name, sizeof name, "particles%06d.%s", frame, ext);
  return (dir / name).string();
}

// The names of the files in dir, sorted; empty when dir does not exist.
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::size_t count_with_extension(const fs::path& dir, const std::string& ext) {
  std::size_t n = 0;
  for (const std::string& name : files_in(dir))
    if (name.rfind("particles", 0) == 0 && fs::path(name).extension() == ext) ++n;
  return n;
}

// 1-based number of the first line of text that contains needle.
int line_of(const std::string& text, const std::string& needle) {
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].find(needle) != std::string::npos) return static_cast<int>(k + 1);
  FAIL("'" << needle << "' is not in the scene");
  return 0;
}

// Replaces the first `from` in text (which must be there) by `to`.
std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// --- running tinydem ---

// --- scenes ---

// Soft glass-like beads (as in the built-in "pour"); dt = 1e-5 s, 200 steps.
const std::string kMaterial =
    "[material]\n"
    "density = 2500\n"
    "young = 1e7\n"
    "poisson = 0.3\n"
    "restitution = 0.5\n"
    "sliding_friction = 0.4\n";

std::string run_section(int frames, const std::string& gravity = "[0, 0, -9.81]",
                        const std::string& domain = "[[-0.1, -0.1, -0.05], [0.1, 0.1, 1.5]]") {
  return "[run]\n"
         "duration = 0.002\n"
         "frames = " + std::to_string(frames) + "\n"
         "dt = 1e-5\n"
         "gravity = " + gravity + "\n"
         "domain = " + domain + "\n";
}

std::string particle(const std::string& position, double radius, const std::string& velocity = "[0, 0, 0]") {
  std::ostringstream os;
  os << "\n[[particle]]\nposition = " << position << "\nradius = " << radius << "\nvelocity = " << velocity
     << "\n";
  return os.str();
}

const std::string kFloor =
    "\n[[mesh]]\n"
    "group = \"floor\"\n"
    "shape = \"rectangle\"\n"
    "points = [[-0.05, -0.05, 0], [0.05, -0.05, 0], [0.05, 0.05, 0], [-0.05, 0.05, 0]]\n";

// Five beads: two resting on the floor, one resting on one of those, two in flight.
std::string small_scene(int frames) {
  return run_section(frames) + kMaterial + kFloor + particle("[0, 0, 0.002]", 0.002) +
         particle("[0.01, 0, 0.002]", 0.002) + particle("[0.01, 0, 0.006]", 0.002) +
         particle("[-0.02, 0.01, 0.03]", 0.0025, "[0.1, 0, 0]") + particle("[0.02, -0.02, 0.05]", 0.0015);
}

// A scene that the reader accepts, as a base for the bad-input cases.
std::string good_scene() { return small_scene(2); }

// --- checks of a run's output ---

// DIR/particles000000.csv .. particles<frames>.csv and energy.csv as specified.
void check_run_output(const fs::path& out, int frames, std::size_t particles, double duration, double dt) {
  CHECK(count_with_extension(out, ".csv") == static_cast<std::size_t>(frames + 1));
  for (int k = 0; k <= frames; ++k) {
    INFO("frame " << k);
    const Csv frame = read_csv(frame_file(out, k));
    CHECK(frame.header == kParticleHeader);
    CHECK(frame.rows.size() == particles);
  }
  CHECK_FALSE(fs::exists(frame_file(out, frames + 1)));

  const Csv energy = read_csv(out / "energy.csv");
  CHECK(energy.header == kEnergyHeader);
  REQUIRE(energy.rows.size() == static_cast<std::size_t>(frames + 1));
  CHECK(column(energy, 0, "time") == 0);
  for (std::size_t k = 1; k < energy.rows.size(); ++k) CHECK(column(energy, k, "time") > column(energy, k - 1, "time"));
  CHECK(std::abs(column(energy, frames, "time") - duration) <= dt);
  for (std::size_t k = 0; k < energy.rows.size(); ++k) CHECK(column(energy, k, "particles") == particles);
}

}  // namespace

// --- 1. a good run ---

TEST_CASE("cli: a run writes frames 0..frames and energy.csv", "[cli]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", small_scene(4));
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("scene scene"));
  check_run_output(out, 4, 5, 0.002, 1e-5);
  // The beads, placed just touching, settle onto the floor and each other.
  CHECK(column(read_csv(out / "energy.csv"), 4, "contacts") == 3);
  // Only frames, energy.csv and the restart file: no temporary files are left behind.
  std::vector<std::string> expected{"energy.csv", "restart.bin"};
  for (int k = 0; k <= 4; ++k) expected.push_back(fs::path(frame_file(out, k)).filename().string());
  std::sort(expected.begin(), expected.end());
  CHECK(files_in(out) == expected);
}

TEST_CASE("cli: free fall matches semi-implicit Euler, and CSV values round-trip", "[cli]") {
  TempDir tmp;
  const double z0 = 1, g = 9.81, dt = 1e-5;
  const int frames = 4;
  const std::string scene =
      tmp.write("fall.toml", run_section(frames) + kMaterial + particle("[0, 0, 1]", 0.001));
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  check_run_output(out, frames, 1, 0.002, dt);

  const Csv energy = read_csv(out / "energy.csv");
  const Csv last = read_csv(frame_file(out, frames));
  const int n = 200;  // duration / dt steps
  const double t = column(energy, frames, "time");
  const double z = column(last, 0, "z"), vz = column(last, 0, "vz");

  // Within the first-order error of the integrator of the continuous solution...
  CHECK(std::abs(z - (z0 - 0.5 * g * t * t)) <= g * dt * t);
  // ...and the discrete one: v_n = -g dt n, z_n = z0 - g dt^2 n (n + 1) / 2.
  const double z_discrete = z0 - g * dt * dt * n * (n + 1) / 2.0;
  CHECK(std::abs(z - z_discrete) <= 1e-12 * std::abs(z_discrete));
  CHECK(std::abs(vz - (-g * dt * n)) <= 1e-12 * g * dt * n);

  // Round trip: the same operations in double precision (v += dt a, x += dt v,
  // t += dt; the build has no FMA contraction) give the very doubles the CSV
  // files hold, so %.17g and strtod lose nothing.
  double v_ref = 0, z_ref = z0, t_ref = 0;
  for (int k = 0; k < n; ++k) {
    v_ref += dt * -g;
    z_ref += dt * v_ref;
    t_ref += dt;
  }
  CHECK(z == z_ref);
  CHECK(vz == v_ref);
  CHECK(t == t_ref);
  CHECK(column(last, 0, "x") == 0);
  CHECK(column(last, 0, "y") == 0);
  CHECK(column(last, 0, "R") == 0.001);

  // The last frame read back as a particles_file is frame 0 of a new run, bit for bit.
  const std::string resumed = tmp.write(
      "resumed.toml", "[run]\nduration = 0.002\nframes = 1\ndt = 1e-5\n"
                      "domain = [[-0.1, -0.1, -0.05], [0.1, 0.1, 1.5]]\nparticles_file = \"out/particles000004.csv\"\n" +
                          kMaterial);
  const fs::path out2 = tmp.dir / "out2";
  const Run r2 = run_tinydem({"run", resumed, "--out", out2.string(), "--no-render"}, tmp.dir);
  INFO("stderr: " << r2.err);
  REQUIRE(r2.code == 0);
  CHECK(slurp(frame_file(out2, 0)) == slurp(frame_file(out, frames)));
}

// --- 2. --set and --threads ---

TEST_CASE("cli: --set run.frames changes the number of frames", "[cli]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", small_scene(4));
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--set", "run.frames=3", "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  check_run_output(out, 3, 5, 0.002, 1e-5);
}

TEST_CASE("cli: --threads 1 and --threads 2 write byte-identical files", "[cli]") {
  TempDir tmp;
  // 600 beads poured onto a floor inside four walls. The solver computes forces
  // in fixed blocks of 512 particles and runs the blocks in parallel, so more
  // than 512 particles are needed for two threads to share the work at all.
  const std::string wall_x_lo =
      "\n[[mesh]]\nshape = \"rectangle\"\n"
      "points = [[-0.05, -0.05, 0], [-0.05, 0.05, 0], [-0.05, 0.05, 0.05], [-0.05, -0.05, 0.05]]\n";
  const std::string wall_x_hi =
      "\n[[mesh]]\nshape = \"rectangle\"\n"
      "points = [[0.05, -0.05, 0], [0.05, -0.05, 0.05], [0.05, 0.05, 0.05], [0.05, 0.05, 0]]\n";
  const std::string wall_y_lo =
      "\n[[mesh]]\nshape = \"rectangle\"\n"
      "points = [[-0.05, -0.05, 0], [-0.05, -0.05, 0.05], [0.05, -0.05, 0.05], [0.05, -0.05, 0]]\n";
  const std::string wall_y_hi =
      "\n[[mesh]]\nshape = \"rectangle\"\n"
      "points = [[-0.05, 0.05, 0], [0.05, 0.05, 0], [0.05, 0.05, 0.05], [-0.05, 0.05, 0.05]]\n";
  const std::string spawn =
      "\n[[spawn]]\n"
      "box = [[-0.05, -0.05, 0], [0.05, 0.05, 0.02]]\n"
      "count = 600\n"
      "radius = [0.001, 0.0015]\n"
      "velocity = [0, 0, -1]\n"
      "rate = 100\n"
      "seed = 7\n";
  const std::string scene = tmp.write(
      "box.toml", run_section(3) + kMaterial + kFloor + wall_x_lo +
                      wall_x_hi + wall_y_lo + wall_y_hi + spawn);

  const fs::path one = tmp.dir / "one", two = tmp.dir / "two";
  const Run r1 = run_tinydem({"run", scene, "--out", one.string(), "--threads", "1", "--no-render"}, tmp.dir);
  const Run r2 = run_tinydem({"run", scene, "--out", two.string(), "--threads", "2", "--no-render"}, tmp.dir);
  INFO("stderr 1: " << r1.err << "stderr 2: " << r2.err);
  REQUIRE(r1.code == 0);
  REQUIRE(r2.code == 0);

  // Not a vacuous comparison: all beads are in, and they touch walls and each other.
  const Csv energy = read_csv(one / "energy.csv");
  CHECK(column(energy, 3, "particles") == 600);
  CHECK(column(energy, 3, "contacts") > 0);

  REQUIRE(files_in(one) == files_in(two));
  CHECK(files_in(one).size() == 6);  // 4 frames, energy.csv, restart.bin
  for (const std::string& name : files_in(one)) {
    INFO(name);
    CHECK(slurp(one / name) == slurp(two / name));
  }
}

// --- 3. --vtk ---

TEST_CASE("cli: --vtk writes a .vtp per frame and a .pvd listing them", "[cli]") {
  TempDir tmp;
  const int frames = 3;
  const std::string scene = tmp.write("scene.toml", small_scene(frames));
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--vtk", "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
  check_run_output(out, frames, 5, 0.002, 1e-5);

  CHECK(count_with_extension(out, ".vtp") == static_cast<std::size_t>(frames + 1));
  for (int k = 0; k <= frames; ++k) {
    INFO("frame " << k);
    const std::string vtp = slurp(frame_file(out, k, "vtp"));
    CHECK_THAT(vtp, Contains("<VTKFile type=\"PolyData\""));
    CHECK_THAT(vtp, Contains("NumberOfPoints=\"5\""));
  }
  // The collection lists every frame once, in order, with increasing times.
  const std::string pvd = slurp(out / "particles.pvd");
  CHECK_THAT(pvd, Contains("<VTKFile type=\"Collection\""));
  std::vector<std::string> listed;
  std::vector<double> times;
  for (const std::string& line : lines_of(pvd)) {
    const auto file = line.find("file=\""), time = line.find("timestep=\"");
    if (file == std::string::npos) continue;
    REQUIRE(time != std::string::npos);
    listed.push_back(line.substr(file + 6, line.find('"', file + 6) - file - 6));
    times.push_back(to_double(line.substr(time + 10, line.find('"', time + 10) - time - 10)));
  }
  REQUIRE(listed.size() == static_cast<std::size_t>(frames + 1));
  for (int k = 0; k <= frames; ++k) {
    CHECK(listed[k] == fs::path(frame_file(out, k, "vtp")).filename().string());
    if (k > 0) CHECK(times[k] > times[k - 1]);
  }
}

// --- 4. particles leaving the domain ---

TEST_CASE("cli: a particle that leaves the domain is removed and counted", "[cli]") {
  TempDir tmp;
  // No gravity; the second bead crosses x = 0.1 after about 50 of the 200 steps
  // (at 20 m/s it moves 0.2 of its radius per step: fast, but no tunnelling risk).
  const std::string scene = tmp.write(
      "escape.toml", run_section(2, "[0, 0, 0]", "[[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]") + kMaterial +
                         particle("[0, 0, 0]", 0.001) + particle("[0.09, 0, 0]", 0.001, "[20, 0, 0]"));
  const fs::path out = tmp.dir / "out";
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);

  const Csv energy = read_csv(out / "energy.csv");
  REQUIRE(energy.rows.size() == 3);
  CHECK(column(energy, 0, "particles") == 2);
  CHECK(column(energy, 0, "removed") == 0);
  CHECK(column(energy, 2, "particles") == 1);
  CHECK(column(energy, 2, "removed") == 1);
  const Csv last = read_csv(frame_file(out, 2));
  REQUIRE(last.rows.size() == 1);
  CHECK(column(last, 0, "x") == 0);  // the one at rest stays
  CHECK_THAT(r.out, Contains("1 removed"));
}

// --- 5. bad input ---

namespace {

// One bad-input case: `tinydem <args>` (with "{scene}" replaced by the path of
// the scene written from `scene`, unless that is empty) must exit with code 2,
// print one line containing every part (with "{scene}" replaced likewise), and
// leave the output directory without any file.
struct BadCase {
  const char* name;
  std::string scene;                 // the content of scene.toml; empty: do not write one
  std::vector<std::string> args;     // "--out DIR" is added after the command
  std::vector<std::string> parts;    // what the message must say
  std::vector<std::pair<std::string, std::string>> extra_files = {};  // name, content
};

std::string substituted(const std::string& s, const std::string& scene) {
  const auto at = s.find("{scene}");
  return at == std::string::npos ? s : std::string(s).replace(at, 7, scene);
}

void check_bad_case(const BadCase& c) {
  INFO("case: " << c.name);
  TempDir tmp;
  const std::string scene = tmp.path("scene.toml");
  if (!c.scene.empty()) tmp.write("scene.toml", c.scene);
  for (const auto& [name, content] : c.extra_files) tmp.write(name, content);
  const fs::path out = tmp.dir / "out";
  // "--out DIR" right after the command, so that it cannot be taken as the
  // value of a flag that lacks one (`--threads` at the end).
  std::vector<std::string> args;
  for (const std::string& a : c.args) {
    args.push_back(substituted(a, scene));
    if (args.size() == 1) {
      args.push_back("--out");
      args.push_back(out.string());
    }
  }
  std::vector<std::string> parts;
  for (const std::string& p : c.parts) parts.push_back(substituted(p, scene));

  const Run r = run_tinydem(args, tmp.dir);
  check_one_line_error(r, 2, parts);
  // Nothing written: at most an empty output directory.
  CHECK(files_in(out).empty());
}

std::string at_line(const std::string& scene_text, const std::string& needle) {
  return "{scene}:" + std::to_string(line_of(scene_text, needle)) + ":";
}

}  // namespace

TEST_CASE("cli: bad command lines exit 2 with one line naming the problem", "[cli]") {
  const std::string good = good_scene();
  const std::vector<BadCase> cases = {
      {"nonexistent scene file", "", {"run", "{scene}"}, {"{scene}", "no such scene file"}},
      {"unknown command", good, {"frobnicate"}, {"unknown command 'frobnicate'"}},
      {"run without a scene", good, {"run"}, {"run:", "scene"}},
      {"unknown option", good, {"run", "{scene}", "--frobnicate"}, {"--frobnicate"}},
      {"--threads 0", good, {"run", "{scene}", "--threads", "0"}, {"--threads", "'0'"}},
      {"--threads abc", good, {"run", "{scene}", "--threads", "abc"}, {"--threads", "'abc'"}},
      {"--threads without a value", good, {"run", "{scene}", "--threads"}, {"--threads", "expected a value"}},
      {"--set without a key", good, {"run", "{scene}", "--set", "nokey"}, {"{scene}", "--set nokey", "section.key=value"}},
  };
  for (const BadCase& c : cases) check_bad_case(c);

  TempDir tmp;
  check_one_line_error(run_tinydem({}, tmp.dir), 2, {"expected a command"});
}

TEST_CASE("cli: bad scene files exit 2 with one line naming the file and the key or line", "[cli]") {
  const std::string good = good_scene();
  const std::string unknown_key = with(good, "density = 2500\n", "density = 2500\nstickiness = 3\n");
  const std::string heavy = with(good, "density = 2500", "density = \"heavy\"");
  const std::string negative = with(good, "radius = 0.0015", "radius = -0.0015");
  const std::string bouncy = with(good, "restitution = 0.5", "restitution = 1.5");
  const std::string poisson = with(good, "poisson = 0.3", "poisson = 0.5");
  const std::string nan = with(good, "position = [0.01, 0, 0.006]", "position = [nan, 0, 0]");
  const std::string no_duration = with(good, "duration = 0.002\n", "");

  // A particles_file whose third line has 3 columns instead of 17.
  const std::string with_csv =
      with(good, "dt = 1e-5\n", "dt = 1e-5\nparticles_file = \"beads.csv\"\n");
  const std::string csv = std::string(kParticleHeader) + "\n0,0,0,0.01,0.001,0,0,0,1,0,0,0,0,0,0,0,0\n1,2,3\n";
  // A mesh file whose only face refers to vertex 5 of 3.
  const std::string with_off = good + "\n[[mesh]]\nfile = \"ramp.off\"\n";
  const std::string off = "OFF\n3 1 0\n0 0 0\n0.01 0 0\n0 0.01 0\n3 0 1 5\n";

  const std::vector<BadCase> cases = {
      {"unknown key in [material]", unknown_key, {"run", "{scene}"},
       {at_line(unknown_key, "stickiness"), "material.stickiness", "unknown key"}},
      {"wrong type", heavy, {"run", "{scene}"}, {at_line(heavy, "heavy"), "material.density", "number"}},
      {"negative radius", negative, {"run", "{scene}"}, {at_line(negative, "-0.0015"), "radius", "> 0"}},
      {"restitution 1.5", bouncy, {"run", "{scene}"}, {at_line(bouncy, "restitution"), "material.restitution"}},
      {"poisson 0.5", poisson, {"run", "{scene}"}, {at_line(poisson, "poisson"), "material.poisson"}},
      {"nan position", nan, {"run", "{scene}"}, {at_line(nan, "nan"), "position", "finite"}},
      {"missing duration", no_duration, {"run", "{scene}"}, {"{scene}", "[run]", "duration"}},
      {"particles_file with a malformed row", with_csv, {"run", "{scene}"},
       {at_line(with_csv, "particles_file"), "run.particles_file", "beads.csv:3:"}, {{"beads.csv", csv}}},
      {"mesh file index out of range", with_off, {"run", "{scene}"},
       {at_line(with_off, "ramp.off"), "mesh[1].file", "ramp.off:6:", "5"}, {{"ramp.off", off}}},
      {"empty scene file", " \n", {"run", "{scene}"}, {"{scene}", "empty"}},
  };
  for (const BadCase& c : cases) check_bad_case(c);
}

// --- 6. scenes and help ---

TEST_CASE("cli: `scenes` lists the built-in scenes, `help` prints the usage", "[cli]") {
  TempDir tmp;
  const Run scenes = run_tinydem({"scenes"}, tmp.dir);
  REQUIRE(scenes.exited);
  CHECK(scenes.code == 0);
  CHECK_THAT(scenes.out, Contains("pour"));
  CHECK(scenes.err.empty());

  const Run help = run_tinydem({"help"}, tmp.dir);
  REQUIRE(help.exited);
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Contains("usage: tinydem"));
  CHECK(help.err.empty());
}

// --- 7. unwritable output ---

TEST_CASE("cli: an unwritable output directory fails with one line naming it", "[cli]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", small_scene(2));
  tmp.write("file.txt", "a regular file\n");

  for (const std::string& out : {std::string("/proc/forbidden/x"), tmp.path("file.txt") + "/sub"}) {
    INFO("--out " << out);
    const Run r = run_tinydem({"run", scene, "--out", out}, tmp.dir);
    INFO("stderr: " << r.err);
    REQUIRE(r.exited);  // not killed by a signal
    CHECK(r.code != 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Contains(out));
  }

  // A frame that cannot be written mid-run (its name is taken by a directory)
  // ends the run with an error naming it, after the frames before it. This run
  // gets past the scene, so stderr may also hold time-step warnings: only the
  // last line is the error.
  const fs::path out = tmp.dir / "out";
  fs::create_directories(out / "particles000002.csv");
  const Run r = run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  CHECK(r.code != 0);
  const std::vector<std::string> err = lines_of(r.err);
  REQUIRE(!err.empty());
  for (std::size_t k = 0; k + 1 < err.size(); ++k) CHECK_THAT(err[k], Contains("warning"));
  CHECK_THAT(err.back(), Contains("particles000002.csv"));
  CHECK(fs::is_regular_file(frame_file(out, 1)));
}
