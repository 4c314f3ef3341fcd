// `tinydem run SCENE [--out DIR] [--quick] [--threads N] [--set section.key=value ...] [--vtk] [--no-render] [--size WxH]`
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
#include "scenes/files/atomic_file.hpp"
#include "scenes/cli/commands.hpp"
#include "scenes/cli/options.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"
#include "scenes/output/frame_writer.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/run/measure.hpp"
#include "scenes/run/run_loop.hpp"
#include "scenes/mesh/check.hpp"
#include "scenes/output/pictures.hpp"
#include "scenes/output/restart_file.hpp"
#include "scenes/run/simulation.hpp"

namespace tinydem {

namespace {

struct RunArgs {
  std::string scene, out;
  std::string resume_dir;           // --resume DIR: continue the run in DIR
  bool resume = false;
  int threads = 0;
  bool vtk = false;
  bool quick = false;               // --quick: the scene's [quick] overrides (a short run)
  bool no_render = false;           // no DIR/frame%06d.png (pictures.hpp)
  std::array<int, 2> size{0, 0};    // --size; 0: the scene's render.size
  std::vector<std::string> overrides;
};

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

int run(const RunArgs& a) {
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
  if (!a.no_render) pictures = std::make_unique<RunPictures>(out, scene, a.size);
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
  auto write_frame = [&](int frame) {  // the measures have sampled the frame
    flush_restart();
    writer.write(frame, sim);
    if (pictures) pictures->write(frame, sim);
    pending_restart = encode_restart(sim, frame, fingerprint);
  };

  Progress progress(sim.total_steps());
  // Travel per step against the smallest radius: a particle that moves more
  // than a fair fraction of it per step can tunnel through a thin wall.
  const double travel_limit = 0.2 * sim.estimates().r_min;
  bool warned_travel = false;
  int last_frame = first;
  RunHooks hooks;
  hooks.frame = [&](int frame) {
    write_frame(frame);
    last_frame = frame;
  };
  hooks.keep_going = [&] {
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
    return !g_interrupted;
  };
  if (run_frames(sim, measures, first, a.resume, hooks) == RunEnd::stopped) {
    progress.finish();
    flush_restart();
    std::fprintf(stderr,
                 "tinydem: interrupted at t = %g s; frames 0..%d in %s are complete (continue with --resume %s)\n",
                 sim.world().time(), last_frame, out.c_str(), out.c_str());
    return 130;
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

}  // namespace

Command add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run a scene: CSV frames, pictures, measures, a restart file");
  cmd->add_option("SCENE", a->scene, "a scene file or a built-in scene name (tinydem scenes lists them)");
  cmd->add_option("--out", a->out, "the output directory (default out/<scene name>)")->option_text("DIR");
  cmd->add_option("--resume", a->resume_dir, "continue the interrupted run in DIR from its last complete frame")
      ->option_text("DIR");
  cmd->add_flag("--quick", a->quick, "the scene's [quick] settings: a short run");
  add_integer(*cmd, "--threads", a->threads, 1, 1024, "solver threads, 1 to 1024 (default: OpenMP's)");
  add_set(*cmd, a->overrides, "change a key of the scene, as TOML (repeatable)");
  cmd->add_flag("--vtk", a->vtk, "VTK files too: DIR/particles%06d.vtp and particles.pvd");
  cmd->add_flag("--no-render", a->no_render, "no pictures DIR/frame%06d.png, CSV only");
  add_size(*cmd, a->size, "the pictures' size in pixels (default: the scene's render.size)");
  cmd->callback([a] {  // what needs more than one option
    if (a->scene.empty()) throw InputError("expected a scene file or built-in scene name");
    if (!a->resume_dir.empty() && !a->out.empty() && a->out != a->resume_dir)
      throw InputError("--resume: names another directory ('" + a->resume_dir + "') than --out ('" + a->out +
                       "'); give one, or both the same");
    a->resume = !a->resume_dir.empty();
    if (a->resume) a->out = a->resume_dir;
  });
  return [a] { return run(*a); };
}

}  // namespace tinydem
