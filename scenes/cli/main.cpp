// tinydem command line: dispatches to one function per subcommand (scenes/cli/*.cpp).
// Bad input of any kind ends with one line on stderr and exit code 2.
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"

namespace {

const char* const kUsage =
    "usage: tinydem <command> [options]\n"
    "  run SCENE [--out DIR] [--quick] [--threads N] [--set section.key=value ...] [--vtk] [--no-render] [--size WxH]\n"
    "      SCENE is a scene file or a built-in scene name; DIR defaults to out/<scene name>;\n"
    "      pictures DIR/frame%06d.png unless --no-render (see docs/rendering.md)\n"
    "  render DIR [--out DIR2] [--size WxH] [--set camera.key=value|render.key=value ...]\n"
    "      draw DIR/particles%06d.csv again as DIR2/frame%06d.png (DIR2 defaults to DIR)\n"
    "  compare A.png B.png [--tolerance T] [--max-pixels N]\n"
    "      pixels differing by more than T (0-255), largest difference, PSNR; exit 1 beyond N pixels\n"
    "  movie DIR [--fps F] [--out FILE.mp4]   DIR/frame%06d.png into an MP4 (needs ffmpeg)\n"
    "  check-mesh FILE [--radius R] [--particle-radius r] [--travel d]\n"
    "      check an OFF/STL/OBJ/PLY mesh: degenerate faces, self-intersections, orientation, thin faces\n"
    "      (R: element radius, r: smallest particle radius, d: largest step travel, all m); exit 1 on errors\n"
    "  study [--out DIR] [--quick] [--only dt,stiffness,effects,skin,dials,scenes]\n"
    "      accuracy against cost: CSV tables and PNG plots in DIR (default out/study; docs/accuracy.md)\n"
    "  scenes      list the built-in scenes\n"
    "  help        this text\n";

// OpenMP threads that spin while they wait take the core from the thread
// they wait for whenever the machine has other work: a 2-thread run at a
// load of 4 drops from 16.7 to 1.4 million particle-steps per second with
// libgomp's default spin of 300,000 rounds. Sleeping at once costs a wake-up
// per parallel loop instead: 22-24 against 29 with a short spin on an idle
// machine (bench_settle 20 20 25 2000, 2 threads). A spin of 10,000 rounds
// keeps both (docs/performance.md). The runtime reads its settings when it
// loads, before main, so tinydem starts itself again once with
// GOMP_SPINCOUNT=10000, unless the caller set it or OMP_WAIT_POLICY.
void spin_briefly(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  ::setenv("GOMP_SPINCOUNT", "10000", 1);
  ::execv("/proc/self/exe", argv);  // returns only if it failed: run on as we are
}

// glibc raises its mmap threshold each time a large block is freed, after
// which the solver's arrays (megabytes each) come from the heap and a freed
// one stays resident: the 100,000-sphere benchmark peaked at 55 MB instead
// of 47 MB. A fixed threshold keeps large arrays mapped and returns them
// when freed.
void return_large_blocks() {
#ifdef M_MMAP_THRESHOLD
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  spin_briefly(argv);
  return_large_blocks();
  if (argc < 2) {  // bad input too: one line, like every other error
    std::fputs("tinydem: expected a command: run, scenes or help (try: tinydem help)\n", stderr);
    return 2;
  }
  const std::string command = argv[1];
  const tinydem::Args args(argv + 2, argv + argc);
  try {
    if (command == "run") return tinydem::cli_run(args);
    if (command == "scenes") return tinydem::cli_scenes(args);
    if (command == "render") return tinydem::cli_render(args);
    if (command == "compare") return tinydem::cli_compare(args);
    if (command == "movie") return tinydem::cli_movie(args);
    if (command == "check-mesh") return tinydem::cli_check_mesh(args);
    if (command == "study") return tinydem::cli_study(args);
    if (command == "help" || command == "--help" || command == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    throw tinydem::InputError("unknown command '" + command + "' (try: tinydem help)");
  } catch (const tinydem::InputError& e) {
    std::fprintf(stderr, "tinydem: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tinydem: error: %s\n", e.what());
    return 1;
  }
}
