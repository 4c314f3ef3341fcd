// `tinydem study [--out DIR] [--quick] [--only NAME,...]`: the accuracy-versus-
// cost study (docs/accuracy.md). Runs the sweeps of
// scenes/study/sweeps.hpp on one thread, with a total time estimate up front and a
// progress bar, and leaves CSV tables, gnuplot scripts and PNG plots in DIR.
#include <omp.h>
#include <unistd.h>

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

StudyArgs parse(const Args& args) {
  StudyArgs a;
  const std::vector<std::string>& names = study::sweep_names();
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ",") + n;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& w = args[k];
    auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size() || args[k + 1].empty()) throw InputError("study: " + w + ": expected a value after it");
      return args[++k];
    };
    if (w == "--out") {
      a.out = value();
    } else if (w == "--quick") {
      a.options.quick = true;
    } else if (w == "--only") {
      const std::string list = value();
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        if (std::find(names.begin(), names.end(), name) == names.end())
          throw InputError("study: --only: unknown sweep '" + name + "'; expected a comma-separated list of " + known);
        if (std::find(a.only.begin(), a.only.end(), name) == a.only.end()) a.only.push_back(name);
        start = comma + 1;
      }
    } else {
      throw InputError("study: unknown argument '" + w + "'; expected --out DIR, --quick or --only " + known);
    }
  }
  if (a.only.empty()) a.only = names;
  return a;
}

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

}  // namespace

int cli_study(const Args& args) {
  const StudyArgs a = parse(args);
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

}  // namespace tinydem
