// `tinydem study [--out DIR] [--quick] [--only NAME,...]`: the accuracy-versus-
// cost study (docs/accuracy.md). Runs the sweeps of
// scenes/study/sweeps.hpp on one thread, with a total time estimate up front and a
// progress bar, and leaves CSV tables, gnuplot scripts and PNG plots in DIR.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "scenes/files/atomic_file.hpp"
#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/study/plot.hpp"
#include "scenes/study/sweeps.hpp"

namespace tinydem {

namespace {

struct StudyArgs {
  std::string out = "out/study";
  study::Options options;
  std::vector<std::string> only;
};

std::string clock_text(double s) {
  char t[32];
  const long r = long(s + 0.5);
  if (r >= 60)
    std::snprintf(t, sizeof t, "%ld min %02ld s", r / 60, r % 60);
  else
    std::snprintf(t, sizeof t, "%.1f s", s);
  return t;
}

// A one-line bar on stderr when it is a terminal, redrawn at most 5 times a second.
class Bar {
 public:
  explicit Bar(double total) : total_(total), tty_(isatty(STDERR_FILENO)) {}
  void show(double done_estimate, const std::string& what) {
    if (!tty_) return;
    const double now = elapsed();
    if (now - last_ < 0.2 && done_estimate < total_) return;
    last_ = now;
    const double frac = std::min(1.0, done_estimate / total_);
    // Estimated seconds left, corrected by how the estimate has fared so far.
    const double left = done_estimate > 0 ? (total_ - done_estimate) * now / done_estimate : total_;
    const int width = 28, filled = int(frac * width);
    std::fprintf(stderr, "\r\033[K[%.*s%*s] %3d%%  %s left  %s", filled, "############################",
                 width - filled, "", int(100 * frac), clock_text(left).c_str(), what.substr(0, 50).c_str());
    std::fflush(stderr);
  }
  void clear() {
    if (tty_) std::fputs("\r\033[K", stderr);
  }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double total_, last_ = -1;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

int study_run(const StudyArgs& a) {
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec || !std::filesystem::is_directory(a.out))
    throw InputError("study: --out " + a.out + ": cannot create the directory" + (ec ? ": " + ec.message() : ""));
  study::Output out;
  out.dir = a.out;
  out.gnuplot = study::gnuplot_available();
  if (!out.gnuplot)
    std::fprintf(stderr, "tinydem: study: gnuplot with the pngcairo terminal not found (install gnuplot-nox): "
                         "writing the CSV tables only\n");

  const int threads_before = omp_get_max_threads();
  omp_set_num_threads(1);  // wall times on one thread; the dials sweep sets its own
  std::printf("tinydem: study: calibrating ...\n");
  std::fflush(stdout);
  study::Rates rates;
  const double t_cal = study::wall_timed([&] { rates = study::calibrate(a.options); });
  std::vector<study::Sweep> sweeps;
  double total = 0;
  std::size_t jobs = 0;
  std::string names;
  for (const std::string& name : a.only) {
    sweeps.push_back(study::make_sweep(name, a.options, rates));
    for (study::Job& j : sweeps.back().jobs) total += j.estimate *= rates.load;  // CPU seconds -> wall
    jobs += sweeps.back().jobs.size();
    names += (names.empty() ? "" : ", ") + name;
  }
  std::printf("tinydem: study%s: %zu runs in %zu sweeps (%s), estimated %s (calibrated in %.1f s), into %s\n",
              a.options.quick ? " --quick" : "", jobs, sweeps.size(), names.c_str(), clock_text(total).c_str(), t_cal,
              a.out.c_str());
  std::fflush(stdout);

  Bar bar(total > 0 ? total : 1);
  double done = 0;
  for (study::Sweep& sw : sweeps) {
    if (!isatty(STDERR_FILENO)) std::fprintf(stderr, "tinydem: study: sweep %s (%s) ...\n", sw.name.c_str(), sw.title.c_str());
    const double sweep_start = bar.elapsed(), sweep_done = done;
    for (study::Job& job : sw.jobs) {
      const std::string what = sw.name + ": " + job.label;
      bar.show(done, what);
      job.run([&](double f) { bar.show(done + f * job.estimate, what); });
      done += job.estimate;
    }
    bar.clear();
    sw.finish(out);
    char line[160];
    std::snprintf(line, sizeof line, "study: sweep %s took %s (estimated %s)", sw.name.c_str(),
                  clock_text(bar.elapsed() - sweep_start).c_str(), clock_text(done - sweep_done).c_str());
    out.say(line);
  }
  omp_set_num_threads(threads_before);
  const double elapsed = bar.elapsed() + t_cal;
  out.say("study: done in " + clock_text(elapsed) + " (estimated " + clock_text(total + t_cal) + ")");
  const std::string summary = a.out + "/summary.txt";
  write_file_atomically(summary, [&](std::FILE* f) {
    for (const std::string& line : out.summary) put(f, "%s\n", line.c_str());
  });
  std::printf("tinydem: study: %zu files in %s (findings in %s)\n", out.files.size() + 1, a.out.c_str(),
              summary.c_str());
  return 0;
}

}  // namespace

Command add_study(CLI::App& app) {
  auto a = std::make_shared<StudyArgs>();
  const std::vector<std::string>& names = study::sweep_names();
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ",") + n;
  auto is_sweep = [names, known](std::string& name) -> std::string {
    if (std::find(names.begin(), names.end(), name) != names.end()) return {};
    return "unknown sweep '" + name + "'; expected a comma-separated list of " + known;
  };
  CLI::App* cmd = app.add_subcommand("study", "accuracy against cost: CSV tables and PNG plots (docs/accuracy.md)");
  cmd->add_option("--out", a->out, "the output directory (default out/study)")->option_text("DIR");
  cmd->add_flag("--quick", a->options.quick, "shorter sweeps (tests, CI)");
  cmd->add_option("--only", a->only, "only these sweeps (default all: " + known + ")")
      ->option_text("NAME,...")
      ->delimiter(',')
      ->take_all()
      ->allow_extra_args(false)
      ->check(CLI::Validator(is_sweep, ""));
  cmd->callback([a, names] {
    if (a->out.empty()) throw InputError("--out: expected a value after it");
    std::vector<std::string> only;  // each once, in the order given
    for (const std::string& n : a->only)
      if (std::find(only.begin(), only.end(), n) == only.end()) only.push_back(n);
    a->only = only.empty() ? names : only;
  });
  return [a] { return study_run(*a); };
}

}  // namespace tinydem
