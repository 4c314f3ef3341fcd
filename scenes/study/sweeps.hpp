// The sweeps of `tinydem study`. Each sweep is planned up front as
// a list of jobs with estimated run times (for the progress bar and the total
// estimate), then run, then finished: its tables written, its plots drawn,
// its findings (fitted orders, blow-up points) added to the summary.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "scenes/study/progress.hpp"

namespace tinydem::study {

struct Options {
  bool quick = false;  // reduced sizes: the whole study in well under a minute
};

// Seconds per unit of work, measured by a short calibration run.
struct Rates {
  double bed = 3e-7;          // per particle-step of a bed with friction and rotation
  double box = 5e-8;          // per particle-step of the frictionless box
  double impact = 2e-4;       // per impact (set-up dominated)
  double load = 1;            // wall time over CPU time during the calibration (other work on the machine)
};
Rates calibrate(const Options& o);

// Where a finished sweep leaves what it made.
struct Output {
  std::string dir;
  bool gnuplot = false;                // draw PNGs
  std::vector<std::string> summary;    // one line per finding
  std::vector<std::string> files;      // written, for the final listing
  void say(const std::string& line);   // adds to the summary and prints it
};

struct Job {
  std::string label;
  double estimate = 0;  // s
  std::function<void(const Progress&)> run;
};

struct Sweep {
  std::string name, title;
  std::vector<Job> jobs;
  std::function<void(Output&)> finish;
};

Sweep dt_sweep(const Options& o, const Rates& r);         // scenes/study/sweep_dt.cpp
Sweep stiffness_sweep(const Options& o, const Rates& r);  // scenes/study/sweep_stiffness.cpp
Sweep effects_sweep(const Options& o, const Rates& r);    // scenes/study/sweep_effects.cpp
Sweep skin_sweep(const Options& o, const Rates& r);       // scenes/study/sweep_skin.cpp
Sweep dials_sweep(const Options& o, const Rates& r);      // scenes/study/sweep_dials.cpp
Sweep scenes_sweep(const Options& o, const Rates& r);     // scenes/study/sweep_scenes.cpp: rows on scene files

// The sweeps in the order they run, by name: dt, stiffness, effects, skin, dials, scenes.
const std::vector<std::string>& sweep_names();
Sweep make_sweep(const std::string& name, const Options& o, const Rates& r);

// CPU seconds of the calling thread in f(): the runs are on one thread, and
// on a machine shared with other work this is the wall time it would take
// alone. wall_timed: wall-clock seconds (runs on several threads).
double timed(const std::function<void()>& f);
double wall_timed(const std::function<void()>& f);

}  // namespace tinydem::study
