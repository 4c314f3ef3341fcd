// `tinydem run SCENE [--out DIR] [--quick] [--threads N] [--set section.key=value ...] [--vtk] [--no-render] [--size WxH]`
// `tinydem run SCENE --resume DIR [...]`: continue an interrupted run from its last complete frame.
#include <omp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "solver/effects.hpp"
#include "scenes/files/atomic_file.hpp"
#include "scenes/files/run_directory.hpp"
#include "scenes/cli/commands.hpp"
#include "scenes/cli/options.hpp"
#include "scenes/cli/run_estimate.hpp"
#include "scenes/cli/run_progress.hpp"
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
  std::fflush(stdout);
  for (const std::string& w : e.warnings) std::fprintf(stderr, "tinydem: warning: %s\n", w.c_str());
}

// A run of more than a few seconds says, before it starts, about how long
// it will take on this machine (scenes/cli/run_estimate.hpp).
void say_how_long(const Simulation& sim, const RunArgs& a, int first) {
  RunSize size = run_size(sim);
  size.steps -= sim.frame_step(first);
  size.frames -= first;
  if (double(size.steps) * double(size.particles) < 2e7 && (a.no_render || size.frames < 60)) return;
  const Scene& s = sim.scene();
  std::array<int, 2> wh = a.size[0] > 0 ? a.size : s.render.size.value_or(std::array<int, 2>{1280, 720});
  const double t = estimate_seconds(size, measure_machine_speed(sim, wh[0], wh[1]), !a.no_render);
  std::printf("tinydem: about %s on this machine (%zu particles, %lld steps, %d pictures)%s\n",
              format_duration(t).c_str(), size.particles, static_cast<long long>(size.steps),
              a.no_render ? 0 : size.frames + 1, t > 120 ? ": a long run" : "");
  std::fflush(stdout);  // before the progress lines on stderr, in a log that holds both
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

// The scene argument as a file: a path, or a built-in scene's. A path that
// names something other than a file (a directory) says what it is.
std::string scene_path(const std::string& name) {
  try {
    return resolve_scene(name);
  } catch (const InputError& e) {
    struct stat st {};
    if (::stat(name.c_str(), &st) != 0 || S_ISREG(st.st_mode)) throw;
    if (S_ISDIR(st.st_mode)) throw InputError(name + ": is a directory, expected a scene file");
    if (std::string(e.what()).find("no such scene file") == std::string::npos) throw;  // said what it is
    const char* kind = S_ISCHR(st.st_mode)    ? "a character device"
                       : S_ISBLK(st.st_mode)  ? "a block device"
                       : S_ISFIFO(st.st_mode) ? "a FIFO"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "not a regular file";
    throw InputError(name + ": is " + kind + ", expected a scene file");
  }
}

// More threads than cores take turns on them: a run of 1000 threads on 2
// cores ran 51 times slower than one of 2.
void warn_about_threads(int threads) {
  const int cores = omp_get_num_procs();
  if (threads > cores)
    std::fprintf(stderr,
                 "tinydem: warning: --threads %d is more than the %d cores of this machine: the threads will take "
                 "turns, and the run will be slower than with --threads %d\n",
                 threads, cores, cores);
}

std::string size_text(const std::array<int, 2>& size) {
  return size[0] > 0 ? std::to_string(size[0]) + "x" + std::to_string(size[1]) : std::string();
}

// A resumed run draws the same pictures as the interrupted one, or none:
// pictures (or VTK files) of the resumed frames only would be a directory
// of two runs. The restart file records the interrupted run's flags.
void refuse_other_pictures(const RestartRun& was, const RunArgs& a) {
  auto refuse = [&](const std::string& then, const std::string& now, const std::string& fix) {
    throw InputError("--resume: " + a.out + " was run " + then + " and this run " + now + ": " + fix +
                     " (the picture flags of the run it continues)");
  };
  const std::string size = size_text(a.size), size_was = size_text(was.size);
  if (!was.pictures && !a.no_render) refuse("with --no-render", "draws pictures", "add --no-render");
  if (was.pictures && a.no_render) refuse("with pictures", "has --no-render", "leave --no-render out");
  if (was.pictures && size_was != size)
    refuse(size_was.empty() ? "without --size" : "with --size " + size_was,
           size.empty() ? "without" : "with --size " + size,
           size_was.empty() ? "leave --size out" : "give --size " + size_was);
  if (was.vtk != a.vtk)
    refuse(was.vtk ? "with --vtk" : "without --vtk", a.vtk ? "with it" : "without",
           was.vtk ? "add --vtk" : "leave --vtk out");
}

// What --resume needs before it reads anything: the directory and its restart file.
void refuse_nothing_to_resume(const RunDirectory& dir, const std::string& restart_path) {
  const char* again = "nothing to resume from: start the run again without --resume";
  if (!dir.existed()) throw InputError(restart_path + ": cannot open: no such directory; " + again);
  std::error_code ec;
  if (!std::filesystem::exists(restart_path, ec))
    throw InputError(restart_path +
                     ": cannot open: No such file (the run ended before its first frame was complete); " + again);
}

// The files of an earlier run in dir that a new run removes beyond those of
// every run (is_run_file_name), when dir holds a run: its restart file, or
// (a run that ended before its first restart file, or of an older version)
// its energy.csv. None when dir holds no run: nothing is removed.
std::optional<std::vector<std::string>> earlier_run_files(const std::string& dir) {
  if (const std::optional<RestartRun> run = read_restart_run(dir + "/restart.bin")) return run->files;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(dir + "/energy.csv", ec)) return std::nullopt;  // no FIFO opened
  std::FILE* f = std::fopen((dir + "/energy.csv").c_str(), "rb");
  if (!f) return std::nullopt;
  char head[32] = {};
  const std::size_t n = std::fread(head, 1, sizeof head - 1, f);
  std::fclose(f);
  if (std::string(head, n).rfind("time,kinetic,rotational,", 0) != 0) return std::nullopt;
  return std::vector<std::string>{};
}

int run(const RunArgs& a) {
  if (a.threads > 0) warn_about_threads(a.threads);
  const Scene scene = read_scene(scene_path(a.scene), a.overrides, a.quick);
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "tinydem: warning: %s\n", w.c_str());
  if (scene.dt <= 0 && scene.particles.empty() && scene.spawns.empty())
    throw InputError(scene.file + ": run.dt: required when the scene has no particles and no [[spawn]]");
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const std::string out = a.out.empty() ? "out/" + scene.name : a.out;

  // Every check that can refuse the run comes before anything is written
  // (the output directory is created last): a refused run leaves nothing.
  Simulation sim(scene, orientation_needed(scene, {!a.no_render, a.vtk}));
  refuse_tunnelling_step(sim);
  check_scene_mesh(sim);
  RunDirectory dir(out);  // refuses a file in the way, or a directory another run is writing
  std::vector<std::string> settings = a.overrides;
  if (a.quick) settings.insert(settings.begin(), "--quick");
  const std::uint64_t fingerprint = scene_fingerprint(scene.file, settings);
  const std::string restart_path = out + "/restart.bin";
  FrameWriter writer(out, a.vtk);
  std::unique_ptr<RunPictures> pictures;  // rendered after each CSV frame, encoded on a worker thread
  if (!a.no_render) pictures = std::make_unique<RunPictures>(out, scene, a.size);
  RestartRun this_run;
  this_run.pictures = !a.no_render;
  this_run.size = a.size;
  this_run.vtk = a.vtk;
  for (const MeasureSpec& m : scene.measures) this_run.files.push_back(m.name + ".csv");
  int first = 0;
  if (a.resume) {
    refuse_nothing_to_resume(dir, restart_path);
    if (const std::optional<RestartRun> was = read_restart_run(restart_path)) refuse_other_pictures(*was, a);
    first = read_restart(restart_path, sim, fingerprint);
    writer.resume(first);
    if (pictures) pictures->resume(sim);
  }

  dir.take();  // creates and locks the directory
  if (!a.resume)  // a run owns its directory: no file of another run stays
    if (const std::optional<std::vector<std::string>> earlier = earlier_run_files(out)) {
      std::vector<std::string> names = *earlier;
      names.insert(names.end(), this_run.files.begin(), this_run.files.end());
      dir.clear_earlier_run(names);
    }
  Measurements measures(out, sim, a.resume);  // a new run's: removes the measures' files
  try {
    if (a.resume) measures.resume(sim.frame_step(first));
  } catch (const InputError&) {
    dir.give_back();
    throw;
  }
  remove_stale_temporaries(out);
  if (pictures) pictures->start();
  print_header(sim, out);
  if (a.resume) std::printf("tinydem: resuming at frame %d (t = %g s)\n", first, sim.world().time());
  say_how_long(sim, a, first);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  // A frame's restart file is written once all its other files are: the
  // pictures are encoded on a worker, so it waits until the next frame is due
  // (by then the worker is long done) or the end of the run. The first frame
  // of a run waits for its picture instead, so that a run killed before its
  // second frame can be resumed; without pictures every frame's is written at once.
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
    pending_restart = encode_restart(sim, frame, fingerprint, this_run);
    if (!pictures || frame == first) flush_restart();
  };

  RunProgress progress(sim.total_steps(), sim.frame_step(first), isatty(STDERR_FILENO));
  // Travel per step against the smallest radius: a particle that moves more
  // than a fair fraction of it per step can tunnel through a thin wall. The
  // largest speed is the World's after each step, so keep_going is called
  // after every step (a comparison; the progress bar is drawn every 200).
  const double travel_limit = 0.2 * sim.estimates().r_min;
  double travel_warned_at = -1;  // the time of the warning, or -1
  std::int64_t shown_at = -1;
  int last_frame = first;
  RunHooks hooks;
  hooks.chunk = 1;
  hooks.frame = [&](int frame) {
    write_frame(frame);
    last_frame = frame;
  };
  hooks.keep_going = [&] {
    const World& w = sim.world();
    if (shown_at < 0 || w.step_count() - shown_at >= 200) {
      shown_at = w.step_count();
      progress.show(w.step_count(), w.time(), w.particles().size());
    }
    const double travel = w.max_speed() * w.dt();
    if (travel_warned_at < 0 && travel > travel_limit) {
      travel_warned_at = w.time();
      progress.finish();
      std::fprintf(stderr,
                   "tinydem: warning: at t = %g s a particle moves %.3g m per step, more than 0.2 of the "
                   "smallest radius: it may tunnel; use a smaller run.dt\n",
                   w.time(), travel);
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

  // Complete files of a run that may be wrong: exit code 1, and say why.
  std::string unclean;
  if (travel_warned_at >= 0) {
    char text[160];
    std::snprintf(text, sizeof text, "a particle moved more than 0.2 of the smallest radius per step (from t = %g s)",
                  travel_warned_at);
    unclean = text;
  }
  if (w.removed_nonfinite() > 0)
    unclean += (unclean.empty() ? "" : "; ") + std::to_string(w.removed_nonfinite()) +
               " particles were removed for non-finite state";
  if (!unclean.empty()) {
    std::fflush(stdout);
    std::fprintf(stderr, "tinydem: the run was not clean: %s; its files are complete, but check them\n",
                 unclean.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run a scene: CSV frames, pictures, measures, a restart file");
  cmd->add_option("SCENE", a->scene, "a scene file or a built-in scene name (tinydem scenes lists them)");
  CLI::Option* out = cmd->add_option("--out", a->out,
                                     "the output directory (default out/<scene name>); a new run replaces the "
                                     "files a tinydem run left there, and keeps all others")
                         ->option_text("DIR");
  CLI::Option* resume = cmd->add_option("--resume", a->resume_dir,
                                        "continue the interrupted run in DIR from its last complete frame, with the "
                                        "same picture flags (--no-render, --size, --vtk)")
                            ->option_text("DIR");
  cmd->add_flag("--quick", a->quick, "the scene's [quick] settings: a short run");
  add_integer(*cmd, "--threads", a->threads, 1, 1024,
              "solver threads, 1 to 1024 (default: OpenMP's); more than the cores is slower (a warning)");
  add_set(*cmd, a->overrides, "change a key of the scene, as TOML (repeatable)");
  cmd->add_flag("--vtk", a->vtk, "VTK files too: DIR/particles%06d.vtp, the walls mesh%06d.vtp and scene.pvd (all of it over time, for ParaView)");
  cmd->add_flag("--no-render", a->no_render, "no pictures DIR/frame%06d.png, CSV only");
  add_size(*cmd, a->size, "the pictures' size in pixels (default: the scene's render.size)");
  cmd->footer(
      "The output directory: one run writes it at a time (it is locked); a new run removes the files an "
      "earlier tinydem run wrote there (frames, pictures, meshes, energy.csv, the measures' CSVs, restart.bin, "
      "render.toml) and keeps every other file; --resume continues the run instead.\n"
      "Exit codes: 0 a clean run; 1 the run failed, or was not clean (a particle moved more than 0.2 of the "
      "smallest radius in a step, or particles were removed for non-finite state); 2 bad input, nothing "
      "written; 130 interrupted (continue with --resume).");
  cmd->callback([a, out, resume] {  // what needs more than one option
    if (a->scene.empty()) throw InputError("expected a scene file or built-in scene name");
    if (out->count() > 0 && a->out.empty()) throw InputError("--out: expected a directory, got ''");
    if (resume->count() > 0 && a->resume_dir.empty()) throw InputError("--resume: expected a directory, got ''");
    if (!a->resume_dir.empty() && !a->out.empty() && a->out != a->resume_dir)
      throw InputError("--resume: names another directory ('" + a->resume_dir + "') than --out ('" + a->out +
                       "'); give one, or both the same");
    a->resume = !a->resume_dir.empty();
    if (a->resume) a->out = a->resume_dir;
  });
  return [a] { return run(*a); };
}

}  // namespace tinydem
