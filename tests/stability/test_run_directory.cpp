// The output directory of `tinydem run` (docs/stability.md, "The output
// directory"): one run writes it at a time, a new run replaces an earlier
// run's files and keeps the user's, a run is resumable from its first frame,
// a refusal is exit 2 and leaves nothing, and a run that warned ends with
// exit code 1. Each runs the executable on a scene of a few particles.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "tests/child_process.hpp"

using Catch::Contains;
using namespace tinydem_test;

namespace {

// Two beads at rest on a floor, and one that falls onto it; dt = 1e-5 s.
std::string scene_text(double duration, int frames, const std::string& extra = "", bool floor = true) {
  std::string s = "[run]\nduration = " + std::to_string(duration) + "\nframes = " + std::to_string(frames) +
                  "\ndt = 1e-5\ngravity = [0, 0, -9.81]\ndomain = [[-0.1, -0.1, -0.05], [0.1, 0.1, 0.5]]\n"
                  "\n[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n"
                  "sliding_friction = 0.4\n"
                  "\n[[particle]]\nposition = [0, 0, 0.002]\nradius = 0.002\n"
                  "\n[[particle]]\nposition = [0.01, 0, 0.002]\nradius = 0.002\n"
                  "\n[[particle]]\nposition = [0.02, 0, 0.01]\nradius = 0.002\n";
  if (floor)
    s += "\n[[mesh]]\nshape = \"rectangle\"\n"
         "points = [[-0.05, -0.05, 0], [0.05, -0.05, 0], [0.05, 0.05, 0], [-0.05, 0.05, 0]]\n";
  return s + extra;
}

const std::string kFlow = "\n[[measure]]\nname = \"discharge\"\ntype = \"flow\"\nbelow = 0.005\n";

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Waits (up to 20 s) until path exists or the child has exited; true if it exists.
bool wait_for(const fs::path& path, pid_t pid) {
  for (int k = 0; k < 20000; ++k) {
    if (fs::exists(path)) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // ended (and is collected)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

}  // namespace

TEST_CASE("rundir: a second run into a directory that a run is writing is refused", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(10.0, 2));
  const fs::path out = tmp.dir / "out";
  fs::create_directories(tmp.dir / "a");
  const pid_t first = start_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir / "a");
  REQUIRE(wait_for(out / "particles000000.csv", first));

  const Run second = run_tinydem({"run", scene, "--out", out.string(), "--no-render", "--vtk"}, tmp.dir);
  ::kill(first, SIGKILL);
  const Run killed = finish_tinydem(first, tmp.dir / "a");
  CHECK_FALSE(killed.exited);  // still running when the second one came
  check_one_line_error(second, 2, {out.string(), "another run (pid " + std::to_string(first) + ")"});
  CHECK(!fs::exists(out / "particles000000.vtp"));  // the second run wrote nothing
}

TEST_CASE("rundir: a new run replaces the files of an earlier run, and keeps the user's", "[rundir]") {
  TempDir tmp;
  const std::string with_all = tmp.write("a.toml", scene_text(0.004, 4, kFlow));
  const std::string bare = tmp.write("b.toml", scene_text(0.002, 2, "", false));
  const fs::path out = tmp.dir / "out";
  const Run a = run_tinydem({"run", with_all, "--out", out.string(), "--size", "32x24", "--vtk"}, tmp.dir);
  INFO("first run: " << a.err);
  REQUIRE(a.code == 0);
  const std::vector<std::string> before = names_in(out);
  for (const char* name : {"mesh000000.csv", "discharge.csv", "summary.csv", "frame000004.png", "particles000004.csv",
                           "particles000004.vtp", "particles.pvd", "render.toml", "restart.bin"})
    CHECK(has(before, name));
  write_text(out / "notes.txt", "the user's own file\n");
  write_text(out / "results.csv", "a,b\n1,2\n");

  const Run b = run_tinydem({"run", bare, "--out", out.string(), "--no-render"}, tmp.dir);
  INFO("second run: " << b.err);
  REQUIRE(b.code == 0);
  const std::vector<std::string> after = names_in(out);
  INFO("after: " << Catch::Detail::stringify(after));
  for (const char* name : {"mesh000000.csv", "discharge.csv", "summary.csv", "frame000000.png", "particles000003.csv",
                           "particles000004.csv", "particles000000.vtp", "particles.pvd", "render.toml"})
    CHECK(!has(after, name));
  for (const char* name : {"particles000000.csv", "particles000002.csv", "energy.csv", "restart.bin", "notes.txt",
                           "results.csv"})
    CHECK(has(after, name));

  // A directory of other files only is written into, and they all stay.
  const fs::path mine = tmp.dir / "mine";
  fs::create_directories(mine);
  write_text(mine / "notes.txt", "mine\n");
  write_text(mine / "discharge.csv", "not from a run\n");
  REQUIRE(run_tinydem({"run", bare, "--out", mine.string(), "--no-render"}, tmp.dir).code == 0);
  CHECK(slurp(mine / "notes.txt") == "mine\n");
  CHECK(slurp(mine / "discharge.csv") == "not from a run\n");
  CHECK(fs::exists(mine / "particles000002.csv"));
}

TEST_CASE("rundir: a run killed before its second frame can be resumed", "[rundir]") {
  TempDir tmp;
  // Frame 1 is 150,000 steps away: the run is killed long before it.
  const std::string scene = tmp.write("scene.toml", scene_text(1.5, 1));
  const fs::path out = tmp.dir / "out";
  const std::vector<std::string> pictures{"--size", "32x24"};
  std::vector<std::string> args{"run", scene, "--out", out.string()};
  args.insert(args.end(), pictures.begin(), pictures.end());
  const pid_t pid = start_tinydem(args, tmp.dir);
  const bool restart = wait_for(out / "restart.bin", pid);
  const bool frame1 = fs::exists(out / "particles000001.csv");
  ::kill(pid, SIGKILL);
  if (restart) finish_tinydem(pid, tmp.dir);
  CHECK(restart);
  CHECK_FALSE(frame1);  // restart.bin was there before frame 1 was due
  REQUIRE(fs::exists(out / "frame000000.png"));

  std::vector<std::string> resume{"run", scene, "--resume", out.string()};
  resume.insert(resume.end(), pictures.begin(), pictures.end());
  const Run resumed = run_tinydem(resume, tmp.dir);
  INFO("resume: " << resumed.err);
  CHECK(resumed.code == 0);
  CHECK_THAT(resumed.out, Contains("resuming at frame 0"));
  CHECK(fs::exists(out / "particles000001.csv"));
  CHECK(fs::exists(out / "frame000001.png"));
}

TEST_CASE("rundir: nothing to resume from says to start again without --resume", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(0.002, 2));
  const fs::path empty = tmp.dir / "empty", missing = tmp.dir / "missing";
  fs::create_directories(empty);
  check_one_line_error(run_tinydem({"run", scene, "--resume", empty.string()}, tmp.dir), 2,
                       {"restart.bin", "cannot open", "start the run again without --resume"});
  CHECK(names_in(empty).empty());
  check_one_line_error(run_tinydem({"run", scene, "--resume", missing.string()}, tmp.dir), 2,
                       {"restart.bin", "start the run again without --resume"});
  CHECK(!fs::exists(missing));
}

TEST_CASE("rundir: a temporary file of a killed run that is a zombie is removed", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(0.002, 2));
  const fs::path out = tmp.dir / "out";
  REQUIRE(run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir).code == 0);
  const pid_t zombie = ::fork();  // exits, and stays a zombie until collected below
  if (zombie == 0) ::_exit(0);
  REQUIRE(zombie > 0);
  for (int k = 0; k < 5000; ++k) {  // until it has exited
    const std::string stat = slurp("/proc/" + std::to_string(zombie) + "/stat");
    if (stat.find(") Z") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const fs::path stale = out / ("energy.csv.tmp" + std::to_string(zombie));
  write_text(stale, "half a file");
  const Run resumed = run_tinydem({"run", scene, "--resume", out.string(), "--no-render"}, tmp.dir);
  ::waitpid(zombie, nullptr, 0);
  INFO("resume: " << resumed.err);
  CHECK(resumed.code == 0);
  CHECK(!fs::exists(stale));
}

TEST_CASE("rundir: an output directory that cannot be taken is exit 2, and a refusal leaves nothing", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(0.002, 2));
  const std::string file = tmp.write("file.txt", "a regular file\n");
  check_one_line_error(run_tinydem({"run", scene, "--out", file, "--no-render"}, tmp.dir), 2,
                       {file, "not a directory"});
  check_one_line_error(run_tinydem({"run", scene, "--out", file + "/sub", "--no-render"}, tmp.dir), 2,
                       {file + "/sub", "cannot create the output directory"});
  const std::string long_name = tmp.path(std::string(300, 'x'));
  check_one_line_error(run_tinydem({"run", scene, "--out", long_name, "--no-render"}, tmp.dir), 2,
                       {"cannot create the output directory", "too long"});

  // A refusal after the scene is read (a step that tunnels) creates no directory.
  const std::string fast = tmp.write(
      "fast.toml", scene_text(0.002, 2, "\n[[particle]]\nposition = [0, 0, 0.1]\nradius = 0.002\nvelocity = [0, 0, -300]\n"));
  const fs::path nested = tmp.dir / "new" / "deeper";
  check_one_line_error(run_tinydem({"run", fast, "--out", nested.string(), "--no-render"}, tmp.dir), 2, {"run.dt"});
  CHECK(!fs::exists(tmp.dir / "new"));
  // Nor does a refused resume (a foreign restart file) write into its directory.
  const fs::path out = tmp.dir / "out";
  REQUIRE(run_tinydem({"run", scene, "--out", out.string(), "--no-render"}, tmp.dir).code == 0);
  const std::vector<std::string> before = names_in(out);
  check_one_line_error(
      run_tinydem({"run", scene, "--resume", out.string(), "--no-render", "--set", "material.young=2e7"}, tmp.dir), 2,
      {"restart.bin", "another scene"});
  CHECK(names_in(out) == before);
}

TEST_CASE("rundir: a directory or a device given as the scene says what it is", "[rundir]") {
  TempDir tmp;
  fs::create_directories(tmp.dir / "scenes");
  check_one_line_error(run_tinydem({"run", tmp.path("scenes"), "--out", tmp.path("out")}, tmp.dir), 2,
                       {tmp.path("scenes"), "is a directory, expected a scene file"});
  check_one_line_error(run_tinydem({"run", "/dev/null", "--out", tmp.path("out")}, tmp.dir), 2,
                       {"/dev/null", "character device"});
  CHECK(!fs::exists(tmp.dir / "out"));
}

TEST_CASE("rundir: more threads than cores is a warning", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(0.002, 2));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (cores >= 1024) return;  // --threads goes to 1024
  const Run r = run_tinydem(
      {"run", scene, "--out", tmp.path("out"), "--no-render", "--threads", std::to_string(cores + 1)}, tmp.dir);
  INFO("stderr: " << r.err);
  CHECK(r.code == 0);
  CHECK_THAT(r.err, Contains("warning: --threads " + std::to_string(cores + 1)) && Contains("cores"));
  const Run fine = run_tinydem({"run", scene, "--out", tmp.path("out"), "--no-render", "--threads", "1"}, tmp.dir);
  CHECK(fine.code == 0);
  CHECK_THAT(fine.err, !Contains("--threads"));
}

TEST_CASE("rundir: an empty --out or --resume is refused", "[rundir]") {
  TempDir tmp;
  // The scene's name is its file's: a run into the default would write out/rundir_empty_out/.
  const std::string scene = tmp.write("rundir_empty_out.toml", scene_text(0.002, 2));
  const fs::path fallback = fs::path("out") / "rundir_empty_out";
  check_one_line_error(run_tinydem({"run", scene, "--out", "", "--no-render"}, tmp.dir), 2, {"--out", "''"});
  check_one_line_error(run_tinydem({"run", scene, "--resume", "", "--no-render"}, tmp.dir), 2, {"--resume", "''"});
  const bool wrote = fs::exists(fallback);
  std::error_code ec;
  fs::remove_all(fallback, ec);
  CHECK_FALSE(wrote);
}

TEST_CASE("rundir: a resume with other picture flags than the run is refused", "[rundir]") {
  TempDir tmp;
  const std::string scene = tmp.write("scene.toml", scene_text(0.002, 2));
  const fs::path csv = tmp.dir / "csv", pictures = tmp.dir / "pictures";
  REQUIRE(run_tinydem({"run", scene, "--out", csv.string(), "--no-render"}, tmp.dir).code == 0);
  REQUIRE(run_tinydem({"run", scene, "--out", pictures.string(), "--size", "32x24"}, tmp.dir).code == 0);
  const std::vector<std::string> before = names_in(csv);

  check_one_line_error(run_tinydem({"run", scene, "--resume", csv.string(), "--size", "32x24"}, tmp.dir), 2,
                       {"--resume", "--no-render"});
  CHECK(names_in(csv) == before);  // no pictures of the resumed frames only
  check_one_line_error(run_tinydem({"run", scene, "--resume", pictures.string(), "--no-render"}, tmp.dir), 2,
                       {"--resume", "--no-render"});
  check_one_line_error(run_tinydem({"run", scene, "--resume", pictures.string(), "--size", "64x48"}, tmp.dir), 2,
                       {"--resume", "--size 32x24"});
  check_one_line_error(run_tinydem({"run", scene, "--resume", pictures.string()}, tmp.dir), 2, {"--resume", "--size"});
  check_one_line_error(run_tinydem({"run", scene, "--resume", csv.string(), "--no-render", "--vtk"}, tmp.dir), 2,
                       {"--resume", "--vtk"});
  CHECK(run_tinydem({"run", scene, "--resume", csv.string(), "--no-render"}, tmp.dir).code == 0);
  CHECK(run_tinydem({"run", scene, "--resume", pictures.string(), "--size", "32x24"}, tmp.dir).code == 0);
}

TEST_CASE("rundir: a particle too fast for a step between two checks is warned about, exit 1", "[rundir]") {
  TempDir tmp;
  // No gravity; at 30 m/s the bead moves 0.3 of its radius per step and
  // leaves the domain after 34 steps, long before step 200.
  const std::string scene = tmp.write(
      "escape.toml",
      "[run]\nduration = 0.002\nframes = 2\ndt = 1e-5\ngravity = [0, 0, 0]\n"
      "domain = [[-0.1, -0.1, -0.1], [0.1, 0.1, 0.1]]\n"
      "\n[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\nsliding_friction = 0.4\n"
      "\n[[particle]]\nposition = [0, 0, 0]\nradius = 0.001\n"
      "\n[[particle]]\nposition = [0.09, 0, 0]\nradius = 0.001\nvelocity = [30, 0, 0]\n");
  const Run r = run_tinydem({"run", scene, "--out", tmp.path("out"), "--no-render"}, tmp.dir);
  INFO("stderr: " << r.err);
  INFO("stdout: " << r.out);
  REQUIRE(r.exited);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Contains("more than 0.2 of the smallest radius: it may tunnel"));
  CHECK_THAT(r.err, Contains("the run was not clean"));
  CHECK(fs::exists(tmp.dir / "out" / "particles000002.csv"));  // the files are complete
}
