#include "scenes/study/sweeps.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "scenes/files/input_error.hpp"
#include "scenes/study/bed.hpp"
#include "scenes/study/box.hpp"
#include "scenes/study/impact.hpp"
#include "scenes/study/worlds.hpp"

namespace tinydem::study {

void Output::say(const std::string& line) {
  summary.push_back(line);
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

double timed(const std::function<void()>& f) {
  auto now = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
  };
  const double t0 = now();
  f();
  return now() - t0;
}

double wall_timed(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Rates calibrate(const Options& o) {
  Rates r;
  BedSpec bed = bed_for(o.quick);
  // The first 0.04 s of a bed: the lowest layers land. A whole run, most of
  // it in contact, costs about 1.5 times as much per step (measured).
  bed.duration = 0.04;
  const double steps = std::round(bed.duration / bed_reference_dt(bed));
  double t_bed = 0;
  const double wall = wall_timed([&] { t_bed = timed([&] { run_bed(bed); }); });
  r.bed = 1.5 * t_bed / (steps * bed.n);
  r.load = std::max(1.0, wall / t_bed);
  BoxSpec box;
  box.n = o.quick ? 100 : 200;
  box.dt = box_contact_time(box) / 30;
  box.duration = 300 * box.dt;
  const double t_box = timed([&] { run_box(box); });
  r.box = t_box / (300.0 * box.n);
  ImpactSpec impact;
  impact.material = bead_material();
  impact.dt = closed_contact_time(impact) / 50;
  r.impact = timed([&] {
               for (int k = 0; k < 5; ++k) run_impact(impact);
             }) / 5;
  return r;
}

const std::vector<std::string>& sweep_names() {
  static const std::vector<std::string> names = {"dt", "stiffness", "effects", "skin", "dials", "scenes"};
  return names;
}

Sweep make_sweep(const std::string& name, const Options& o, const Rates& r) {
  if (name == "dt") return dt_sweep(o, r);
  if (name == "stiffness") return stiffness_sweep(o, r);
  if (name == "effects") return effects_sweep(o, r);
  if (name == "skin") return skin_sweep(o, r);
  if (name == "dials") return dials_sweep(o, r);
  if (name == "scenes") return scenes_sweep(o, r);
  throw InputError("study: unknown sweep '" + name + "'");
}

}  // namespace tinydem::study
