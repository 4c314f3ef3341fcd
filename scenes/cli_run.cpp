// `tinydem run SCENE --out DIR [--threads N] [--set section.key=value ...] [--vtk] [--no-render] [--size WxH]`
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "../solver/effects.hpp"
#include "cli.hpp"
#include "frame_writer.hpp"
#include "input_error.hpp"
#include "pictures.hpp"
#include "simulation.hpp"

namespace tinydem {

namespace {

struct RunArgs {
  std::string scene, out;
  int threads = 0;
  bool vtk = false;
  bool render = true;               // DIR/frame%06d.png (pictures.hpp)
  std::array<int, 2> size{0, 0};    // --size; 0: the scene's render.size
  std::vector<std::string> overrides;
};

int parse_count(const std::string& flag, const std::string& text, int lo, int hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw InputError(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got '" + text + "'");
  return static_cast<int>(v);
}

RunArgs parse(const Args& args) {
  RunArgs r;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw InputError(a + ": expected a value after it");
      return args[++k];
    };
    if (a == "--out") r.out = value();
    else if (a == "--threads") r.threads = parse_count(a, value(), 1, 1024);
    else if (a == "--set") r.overrides.push_back(value());
    else if (a == "--vtk") r.vtk = true;
    else if (a == "--no-render") r.render = false;
    else if (a == "--size") r.size = parse_size(a, value());
    else if (!a.empty() && a[0] == '-') throw InputError("run: unknown option '" + a + "'");
    else if (r.scene.empty()) r.scene = a;
    else throw InputError("run: unexpected argument '" + a + "' (one scene per run)");
  }
  if (r.scene.empty()) throw InputError("run: expected a scene file or built-in scene name");
  return r;
}

volatile std::sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }

class Progress {
 public:
  explicit Progress(std::int64_t total) : total_(total), tty_(isatty(STDERR_FILENO)) {}
  void show(std::int64_t step, double t, std::size_t particles) {
    if (!tty_ || total_ <= 0) return;
    const double frac = double(step) / double(total_);
    const double elapsed = seconds();
    const double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0;
    const int width = 30, filled = static_cast<int>(frac * width);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %.4g s  %zu particles  ETA %.0f s ", filled,
                 "##############################", width - filled, "", static_cast<int>(100 * frac), t, particles,
                 eta);
    std::fflush(stderr);
  }
  void finish() {
    if (tty_) std::fputc('\n', stderr);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::int64_t total_;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

void print_header(const Simulation& sim, const std::string& out) {
  const StepEstimates& e = sim.estimates();
  const Scene& s = sim.scene();
  std::printf("tinydem: scene %s (%zu particles, %zu spawns, %zu mesh elements), effects %s\n", s.name.c_str(),
              s.particles.size(), s.spawns.size(), s.mesh.elements.size(),
              effects_to_string(sim.world().config().effects).c_str());
  std::printf("tinydem: dt = %.4g s (%s), Rayleigh time %.4g s, Hertz contact time %.4g s at %.3g m/s\n", e.dt,
              s.dt > 0 ? "from the scene" : "reference step", e.rayleigh, e.contact_time, e.impact_speed);
  std::printf("tinydem: %lld steps, %d frames after frame 0, into %s\n", static_cast<long long>(sim.total_steps()),
              s.frames, out.c_str());
  for (const std::string& w : e.warnings) std::fprintf(stderr, "tinydem: warning: %s\n", w.c_str());
}

}  // namespace

int cli_run(const Args& args) {
  const RunArgs a = parse(args);
  const Scene scene = read_scene(resolve_scene(a.scene), a.overrides);
  if (scene.dt <= 0 && scene.particles.empty() && scene.spawns.empty())
    throw InputError(scene.file + ": run.dt: required when the scene has no particles and no [[spawn]]");
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const std::string out = a.out.empty() ? "out/" + scene.name : a.out;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::runtime_error(out + ": cannot create output directory: " + ec.message());

  Simulation sim(scene);
  print_header(sim, out);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  FrameWriter writer(out, a.vtk);
  std::unique_ptr<RunPictures> pictures;  // rendered after each CSV frame, encoded on a worker thread
  if (a.render) pictures = std::make_unique<RunPictures>(out, scene, a.size);
  Progress progress(sim.total_steps());
  // Travel per step against the smallest radius: a particle that moves more
  // than a fair fraction of it per step can tunnel through a thin wall.
  const double travel_limit = 0.2 * sim.estimates().r_min;
  bool warned_travel = false;
  writer.write(0, sim);
  if (pictures) pictures->write(0, sim);
  for (int frame = 1; frame <= scene.frames; ++frame) {
    const std::int64_t target = sim.frame_step(frame);
    while (sim.world().step_count() < target) {
      sim.advance_to(std::min(target, sim.world().step_count() + 200));
      progress.show(sim.world().step_count(), sim.world().time(), sim.world().particles().size());
      const double travel = sim.world().max_speed() * sim.world().dt();
      if (!warned_travel && travel > travel_limit) {
        warned_travel = true;
        progress.finish();
        std::fprintf(stderr,
                     "tinydem: warning: at t = %g s a particle moves %.3g m per step, more than 0.2 of the "
                     "smallest radius: it may tunnel; use a smaller run.dt\n",
                     sim.world().time(), travel);
      }
      if (g_interrupted) {
        progress.finish();
        std::fprintf(stderr, "tinydem: interrupted at t = %g s; frames 0..%d in %s are complete\n",
                     sim.world().time(), frame - 1, out.c_str());
        return 130;
      }
    }
    writer.write(frame, sim);
    if (pictures) pictures->write(frame, sim);
  }
  progress.finish();
  if (pictures) pictures->finish();
  const World& w = sim.world();
  std::printf("tinydem: done in %.2f s: %zu particles, %zu removed (left the domain)%s, %lld neighbour rebuilds\n",
              progress.seconds(), w.particles().size(), w.removed(),
              w.removed_nonfinite() ? " of which some had non-finite state" : "",
              static_cast<long long>(w.rebuilds()));
  std::printf("tinydem: frames in %s/particles%%06d.csv, energies in %s/energy.csv\n", out.c_str(), out.c_str());
  if (pictures) std::printf("tinydem: pictures in %s/frame%%06d.png\n", out.c_str());
  return 0;
}

}  // namespace tinydem
