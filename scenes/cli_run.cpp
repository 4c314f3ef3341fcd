// `tinydem run SCENE --out DIR [--quick] [--threads N] [--set section.key=value ...] [--vtk] [--no-render] [--size WxH]`
// `tinydem run SCENE --resume DIR [...]`: continue an interrupted run from its last complete frame.
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "solver/effects.hpp"
#include "atomic_file.hpp"
#include "cli.hpp"
#include "frame_writer.hpp"
#include "input_error.hpp"
#include "measure.hpp"
#include "mesh_check.hpp"
#include "pictures.hpp"
#include "restart_file.hpp"
#include "simulation.hpp"

namespace tinydem {

namespace {

struct RunArgs {
  std::string scene, out;
  bool resume = false;              // --resume DIR: continue the run in DIR
  int threads = 0;
  bool vtk = false;
  bool quick = false;               // --quick: the scene's [quick] overrides (a short run)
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
    if (a == "--out" || a == "--resume") {
      const std::string dir = value();
      if (!r.out.empty() && r.out != dir) throw InputError(a + ": names another directory than --out/--resume");
      r.out = dir;
      r.resume |= a == "--resume";
    }
    else if (a == "--threads") r.threads = parse_count(a, value(), 1, 1024);
    else if (a == "--set") r.overrides.push_back(value());
    else if (a == "--vtk") r.vtk = true;
    else if (a == "--quick") r.quick = true;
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

// A step that moves the fastest initial particle more than half the smallest
// radius can carry it through a thin wall in one step: refuse to start, and
// say which step would do.
void refuse_tunnelling_step(const Simulation& sim) {
  const StepEstimates& e = sim.estimates();
  if (e.r_min <= 0 || e.impact_speed <= 0) return;
  const double travel = e.impact_speed * e.dt;
  if (travel <= 0.5 * e.r_min) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "run.dt: %.4g s moves a particle at %.4g m/s %.3g smallest radii per step, it may tunnel through "
                "walls; expected run.dt <= %.3g s",
                e.dt, e.impact_speed, travel / e.r_min, 0.2 * e.r_min / e.impact_speed);
  throw InputError(sim.scene().file + ": " + text);
}

// The scene's meshes through the mesh checks (docs/mesh-check.md): an error
// stops the run unless the [[mesh]] entry accepts its kind; warnings (thin
// faces) are printed.
void check_scene_mesh(const Simulation& sim) {
  const Scene& s = sim.scene();
  if (s.mesh.elements.empty()) return;
  const StepEstimates& e = sim.estimates();
  MeshCheckOptions options;
  options.particle_radius_min = e.r_min;
  options.step_travel = e.impact_speed * e.dt;
  const MeshReport report = check_mesh(s.mesh.elements, s.mesh.groups.size(), options);
  auto group_of = [&](const MeshProblem& p) { return s.mesh.elements[p.element].group; };
  for (const MeshProblem& p : report.errors) {
    const int g = group_of(p);
    const std::vector<std::string>& accepted = s.group_accepts.at(g);
    if (std::find(accepted.begin(), accepted.end(), p.kind) != accepted.end()) continue;
    throw InputError(s.file + ": mesh group '" + s.group_names[g] + "': " + format_problem(p) +
                     " (to run anyway, add accept = [\"" + p.kind + "\"] to its [[mesh]] entry)");
  }
  std::size_t shown = 0;
  for (const MeshProblem& p : report.warnings)
    if (shown++ < 3)
      std::fprintf(stderr, "tinydem: warning: mesh group '%s': %s\n", s.group_names[group_of(p)].c_str(),
                   format_problem(p).c_str());
  if (shown > 3) std::fprintf(stderr, "tinydem: warning: %zu more mesh warnings (tinydem check-mesh lists them)\n", shown - 3);
}

}  // namespace

int cli_run(const Args& args) {
  const RunArgs a = parse(args);
  const Scene scene = read_scene(resolve_scene(a.scene), a.overrides, a.quick);
  if (scene.dt <= 0 && scene.particles.empty() && scene.spawns.empty())
    throw InputError(scene.file + ": run.dt: required when the scene has no particles and no [[spawn]]");
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const std::string out = a.out.empty() ? "out/" + scene.name : a.out;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::runtime_error(out + ": cannot create output directory: " + ec.message());
  remove_stale_temporaries(out);

  Simulation sim(scene);
  refuse_tunnelling_step(sim);
  check_scene_mesh(sim);
  print_header(sim, out);
  std::vector<std::string> settings = a.overrides;
  if (a.quick) settings.insert(settings.begin(), "--quick");
  const std::uint64_t fingerprint = scene_fingerprint(scene.file, settings);
  const std::string restart_path = out + "/restart.bin";
  int first = 0;
  if (a.resume) {
    first = read_restart(restart_path, sim, fingerprint);
    std::printf("tinydem: resuming at frame %d (t = %g s)\n", first, sim.world().time());
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  FrameWriter writer(out, a.vtk, a.resume);
  Measurements measures(out, sim, a.resume);
  std::unique_ptr<RunPictures> pictures;  // rendered after each CSV frame, encoded on a worker thread
  if (a.render) pictures = std::make_unique<RunPictures>(out, scene, a.size);
  if (a.resume) {
    writer.resume(first);
    measures.resume(sim.frame_step(first));
    if (pictures) pictures->resume(sim);
  }
  // A frame's restart file is written once all its other files are: the
  // pictures are encoded on a worker, so it waits until the next frame is due
  // (by then the worker is long done) or the end of the run.
  std::string pending_restart;
  auto flush_restart = [&]() {
    if (pending_restart.empty()) return;
    if (pictures) pictures->finish();
    write_restart(restart_path, pending_restart);
    pending_restart.clear();
  };
  auto write_frame = [&](int frame) {
    flush_restart();
    writer.write(frame, sim);
    measures.sample(sim, true);
    if (pictures) pictures->write(frame, sim);
    pending_restart = encode_restart(sim, frame, fingerprint);
  };

  Progress progress(sim.total_steps());
  // Travel per step against the smallest radius: a particle that moves more
  // than a fair fraction of it per step can tunnel through a thin wall.
  const double travel_limit = 0.2 * sim.estimates().r_min;
  bool warned_travel = false;
  if (!a.resume) write_frame(0);
  for (int frame = first + 1; frame <= scene.frames; ++frame) {
    const std::int64_t target = sim.frame_step(frame);
    while (sim.world().step_count() < target) {
      const std::int64_t sample = measures.next_sample(sim.world().step_count());
      sim.advance_to(std::min({target, sim.world().step_count() + 200, sample}));
      if (sim.world().step_count() == sample && sample < target) measures.sample(sim, false);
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
        flush_restart();
        std::fprintf(stderr,
                     "tinydem: interrupted at t = %g s; frames 0..%d in %s are complete (continue with --resume %s)\n",
                     sim.world().time(), frame - 1, out.c_str(), out.c_str());
        return 130;
      }
    }
    write_frame(frame);
  }
  flush_restart();
  progress.finish();
  if (pictures) pictures->finish();
  const World& w = sim.world();
  std::printf("tinydem: done in %.2f s: %zu particles, %zu removed (left the domain)%s, %lld neighbour rebuilds\n",
              progress.seconds(), w.particles().size(), w.removed(),
              w.removed_nonfinite() ? " of which some had non-finite state" : "",
              static_cast<long long>(w.rebuilds()));
  std::printf("tinydem: frames in %s/particles%%06d.csv, energies in %s/energy.csv\n", out.c_str(), out.c_str());
  if (pictures) std::printf("tinydem: pictures in %s/frame%%06d.png\n", out.c_str());
  for (const SummaryRow& r : measures.finish(sim))
    std::printf("tinydem: %s %s = %.6g %s\n", r.measure.c_str(), r.quantity.c_str(), r.value, r.unit.c_str());
  if (!measures.empty()) std::printf("tinydem: measures in %s/summary.csv\n", out.c_str());
  return 0;
}

}  // namespace tinydem
