// `tinydem run SCENE --resume DIR` after a SIGKILL: the resumed run's files
// are the bytes of a run that was never interrupted.
#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

#include "child_process.hpp"

using namespace tinydem_test;

namespace {

const char* const kScene = R"(# beads poured into a box with a moving wall
[run]
duration = 0.06
frames = 30
dt = 1e-5
domain = [[-0.05, -0.05, -0.01], [0.05, 0.05, 0.1]]

[material]
density = 2500
young = 1e7
poisson = 0.3
restitution = 0.5
sliding_friction = 0.4
rolling_friction = 0.05

[[spawn]]
box = [[-0.02, -0.02, 0.01], [0.02, 0.02, 0.05]]
count = 300
radius = [0.0015, 0.0025]
velocity = [0, 0, -0.5]
rate = 5

[[mesh]]
shape = "rectangle"
points = [[-0.03, -0.03, 0], [0.03, -0.03, 0], [0.03, 0.03, 0], [-0.03, 0.03, 0]]
)";

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("resume after SIGKILL: bitwise identical frames, energies, pictures", "[resume]") {
  TempDir tmp;
  write_text(tmp.dir / "scene.toml", kScene);
  const std::string scene = tmp.path("scene.toml");
  const std::vector<std::string> opts{"--size", "160x120"};
  auto args = [&](const std::string& flag, const std::string& dir) {
    std::vector<std::string> a{"run", scene, flag, dir};
    a.insert(a.end(), opts.begin(), opts.end());
    return a;
  };

  const Run whole = run_tinydem(args("--out", tmp.path("whole")), tmp.dir);
  REQUIRE(whole.code == 0);

  // Kill the second run once a few frames are out, at no particular point of a step.
  const fs::path cut = tmp.dir / "cut";
  const pid_t pid = start_tinydem(args("--out", cut.string()), tmp.dir);
  for (int k = 0; k < 20000 && !fs::exists(cut / "particles000004.csv"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  const Run killed = finish_tinydem(pid, tmp.dir);
  const bool interrupted = !killed.exited;
  INFO("the run was " << (interrupted ? "killed part-way" : "already finished when killed"));
  CHECK(interrupted);

  const Run resumed = run_tinydem(args("--resume", cut.string()), tmp.dir);
  INFO("resume stderr: " << resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK_THAT(resumed.out, Catch::Contains("resuming at frame"));

  REQUIRE(names_in(cut) == names_in(tmp.dir / "whole"));
  for (const std::string& name : names_in(cut)) {
    INFO(name);
    CHECK(slurp(cut / name) == slurp(tmp.dir / "whole" / name));
  }
}

TEST_CASE("resume refuses a missing, damaged or foreign restart file", "[resume]") {
  TempDir tmp;
  write_text(tmp.dir / "scene.toml", kScene);
  const std::string scene = tmp.path("scene.toml");
  const std::string dir = tmp.path("out");
  const std::vector<std::string> short_run{"--set", "run.duration=0.002", "--set", "run.frames=2", "--no-render"};
  auto run = [&](std::vector<std::string> a) {
    a.insert(a.end(), short_run.begin(), short_run.end());
    return run_tinydem(a, tmp.dir);
  };

  check_one_line_error(run({"run", scene, "--resume", dir}), 2, {"restart.bin", "cannot open"});
  REQUIRE(run({"run", scene, "--out", dir}).code == 0);

  // Another scene (an override changes it) is not continued.
  std::vector<std::string> other{"run", scene, "--resume", dir, "--set", "material.young=2e7"};
  check_one_line_error(run(other), 2, {"restart.bin", "another scene"});

  // A damaged file is refused, not trusted.
  const fs::path restart = fs::path(dir) / "restart.bin";
  std::string bytes = slurp(restart);
  bytes[bytes.size() / 2] ^= 0x5a;
  write_text(restart, bytes);
  check_one_line_error(run({"run", scene, "--resume", dir}), 2, {"restart.bin", "damaged"});
  write_text(restart, bytes.substr(0, 20));
  check_one_line_error(run({"run", scene, "--resume", dir}), 2, {"restart.bin"});
}

// A run killed between writing "<file>.tmp<pid>" and renaming it leaves that
// file behind (the SIGKILL test above met it under load); the next run into
// the directory removes it, and only it.
TEST_CASE("a run removes the temporary files a killed run left", "[resume]") {
  TempDir tmp;
  write_text(tmp.dir / "scene.toml", kScene);
  const std::string dir = tmp.path("out");
  const std::vector<std::string> run{"run", tmp.path("scene.toml"), "--out", dir, "--no-render",
                                     "--set", "run.duration=0.002", "--set", "run.frames=2"};
  REQUIRE(run_tinydem(run, tmp.dir).code == 0);
  const pid_t gone = ::fork();  // a process id that no longer runs
  if (gone == 0) ::_exit(0);
  REQUIRE(gone > 0);
  ::waitpid(gone, nullptr, 0);
  const fs::path stale = fs::path(dir) / ("energy.csv.tmp" + std::to_string(gone));
  const fs::path live = fs::path(dir) / ("energy.csv.tmp" + std::to_string(::getpid()));
  const fs::path other = fs::path(dir) / "notes.tmp";
  for (const fs::path& p : {stale, live, other}) write_text(p, "half a file");
  std::vector<std::string> resume = run;
  resume[2] = "--resume";
  REQUIRE(run_tinydem(resume, tmp.dir).code == 0);
  CHECK(!fs::exists(stale));
  CHECK(fs::exists(live));   // its writer still runs
  CHECK(fs::exists(other));  // not a name write_file_atomically makes
}
