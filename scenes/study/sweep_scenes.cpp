// The sweep of the rows on scene files (`tinydem study --only scenes`):
// runs scene_rows(), writes scenes.csv (one line per row and outcome, each
// compared with its reference row), and for the stiffness, orifice and dt
// rows their own tables, plots and findings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>

#include "scenes/scene_file/builtin_scenes.hpp"
#include "scenes/study/beverloo.hpp"
#include "scenes/study/plot.hpp"
#include "scenes/study/scene_rows.hpp"
#include "scenes/study/scene_run.hpp"
#include "scenes/study/sweeps.hpp"
#include "scenes/study/table.hpp"

namespace tinydem::study {

namespace {

constexpr double kHopperPacking = 0.6;  // assumed solid fraction of the beads in the hopper: rho_b = 0.6 rho

struct Result {
  double seconds = 0;
  std::vector<double> values;
  std::size_t particles = 0;
  std::string error;  // what the run threw, if it did
};

struct Rows {
  std::vector<SceneRow> rows;
  std::vector<Scene> scenes;
  std::vector<Result> results;
};

// Joined with " ; ": one CSV field.
std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (const std::string& p : parts) {
    std::string q = p;
    for (char& c : q)
      if (c == ',') c = ' ';
    s += (s.empty() ? "" : " ; ") + q;
  }
  return s;
}

// Text as one CSV field: commas and line breaks become spaces.
std::string field(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n') c = ' ';
  return s;
}

// The row that row k is compared with: the reference of its sweep and scene, else the first.
std::size_t reference_of(const std::vector<SceneRow>& rows, std::size_t k) {
  std::size_t first = k;
  for (std::size_t j = 0; j < rows.size(); ++j)
    if (rows[j].sweep == rows[k].sweep && rows[j].scene == rows[k].scene) {
      if (rows[j].reference) return j;
      first = std::min(first, j);
    }
  return first;
}

std::vector<std::size_t> rows_of(const Rows& r, const std::string& sweep) {
  std::vector<std::size_t> ks;
  for (std::size_t k = 0; k < r.rows.size(); ++k)
    if (r.rows[k].sweep == sweep) ks.push_back(k);
  return ks;
}

void finish_orifice(const Rows& r, Output& out) {
  const std::vector<std::size_t> ks = rows_of(r, "orifice");
  if (ks.empty()) return;
  const Scene& s = r.scenes[ks.front()];
  const double d = s.spawns.at(0).r_min + s.spawns.at(0).r_max;  // mean bead diameter
  const double rho_b = kHopperPacking * s.material.density, g = std::fabs(s.gravity.z);
  std::vector<double> D, W;
  for (std::size_t k : ks) {
    D.push_back(r.rows[k].param);
    W.push_back(r.results[k].values.at(0));
  }
  const BeverlooFit fit = fit_beverloo(D, W, rho_b, g, d);
  Table t{"scenes_orifice",
          {"D_m", "is_default", "rate_kg_s", "passed", "beverloo_C_fit_kg_s", "free_exponent_fit_kg_s", "cpu_s"},
          {}};
  double default_D = NAN;
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const std::size_t k = ks[i];
    if (r.rows[k].reference) default_D = D[i];
    t.add({num(D[i]), r.rows[k].reference ? "1" : "0", num(W[i]), num(r.results[k].values.at(1)),
           num(beverloo_rate(fit.C, rho_b, g, D[i], d)), num(fit.prefactor * std::pow(D[i] - 1.5 * d, fit.exponent)),
           num(r.results[k].seconds)});
  }
  out.files.push_back(t.write(out.dir));
  char line[400];
  std::snprintf(line, sizeof line,
                "scenes: funnel orifice: Beverloo W = C rho_b sqrt(g) (D - k d)^(5/2) with k = 1.5, d = %.4g m, rho_b = "
                "%.2g x %g kg/m^3: C = %.3g (%d orifices); with the exponent free: %.3g",
                d, kHopperPacking, s.material.density, fit.C, fit.points, fit.exponent);
  out.say(line);
  if (!out.gnuplot) return;
  char law[300];
  std::snprintf(law, sizeof law, "W(D) = D > %.17g ? %.17g * (D - %.17g)**2.5 : 1/0\n", 1.5 * d, fit.C * rho_b * std::sqrt(g),
                1.5 * d);
  char title[200];
  std::snprintf(title, sizeof title, "Beverloo, k = 1.5, fitted C = %.3g (rho_b = %.2g rho)", fit.C, kHopperPacking);
  plot(out, "scenes_orifice",
       "set title 'Funnel (quick form, " + std::to_string(s.spawns.at(0).count) + " beads of d = " + num(1000 * d) +
           " mm): discharge rate against the orifice diameter'\n"
           "set xlabel 'orifice diameter D (mm)'\nset ylabel 'discharge rate W (g/s)'\nset key inside top left box\n"
           "set xrange [0:*]\nset yrange [0:*]\nset samples 400\n" +
           std::string(law) + default_marker(1000 * default_D, "default orifice of funnel.toml") +
           "plot 'scenes_orifice.csv' using (1000*$1):(1000*$3) with points pointtype 7 pointsize 1.5 title "
           "'measured (rate over 20-80% of the discharge)', \\\n"
           "     [0:1000*" + num(1.15 * D.back()) + "] 1000*W(x/1000) with lines linewidth 2 title " + gp_quote(title) + "\n");
}

// The first outcome of each scene's seed rows: mean and range.
void finish_seeds(const Rows& r, Output& out) {
  std::map<std::string, std::vector<std::size_t>> by_scene;
  for (std::size_t k : rows_of(r, "seeds")) by_scene[r.rows[k].scene].push_back(k);
  for (const auto& [scene, ks] : by_scene) {
    double sum = 0, lo = INFINITY, hi = -INFINITY;
    for (std::size_t k : ks) {
      const double v = r.results[k].values.at(0);
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    const double mean = sum / double(ks.size());
    char line[300];
    std::snprintf(line, sizeof line, "scenes: seeds: %s, %s over %zu seeds: mean %.4g, from %.4g to %.4g (range %.2g%% of the mean)",
                  scene.c_str(), r.rows[ks[0]].outcomes[0].name.c_str(), ks.size(), mean, lo, hi, 100 * (hi - lo) / mean);
    out.say(line);
  }
}

// A table and plot of one outcome's change against the swept parameter, with the CPU time.
void finish_param_sweep(const Rows& r, Output& out, const std::string& sweep, const std::string& xlabel,
                        const std::string& title, const std::string& marker_text) {
  const std::vector<std::size_t> ks = rows_of(r, sweep);
  if (ks.empty()) return;
  Table t{"scenes_" + sweep, {"scene", "param", "is_reference", "outcome", "value", "change_percent", "cpu_s", "error"}, {}};
  std::vector<std::string> scenes;
  double ref_param = NAN;
  for (std::size_t k : ks) {
    const std::size_t ref = reference_of(r.rows, k);
    if (r.rows[k].reference) ref_param = r.rows[k].param;
    if (std::find(scenes.begin(), scenes.end(), r.rows[k].scene) == scenes.end()) scenes.push_back(r.rows[k].scene);
    const Result &res = r.results[k], &base = r.results[ref];
    const double v = res.values.at(0), v0 = base.values.at(0);
    t.add({field(r.rows[k].scene), num(r.rows[k].param), r.rows[k].reference ? "1" : "0", field(r.rows[k].outcomes[0].name), num(v),
           num(100 * (v / v0 - 1)), num(res.seconds), res.error.empty() ? "none" : "run failed"});
  }
  out.files.push_back(t.write(out.dir));
  if (!out.gnuplot) return;
  double ks_min = INFINITY, ks_max = -INFINITY;
  for (std::size_t k : ks) {
    ks_min = std::min(ks_min, r.rows[k].param);
    ks_max = std::max(ks_max, r.rows[k].param);
  }
  std::string lines, bands;
  int index = 0;
  const char* colours[] = {"#9400d3", "#009e73", "#56b4e9"};
  for (const std::string& scene : scenes) {
    std::string outcome;
    double v0 = NAN;
    for (std::size_t k : ks)
      if (r.rows[k].scene == scene) {
        outcome = r.rows[k].outcomes[0].name;
        v0 = r.results[reference_of(r.rows, k)].values.at(0);
      }
    // The range of the outcome over the seeds, as a change against the reference: a shaded band.
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k : rows_of(r, "seeds"))
      if (r.rows[k].scene == scene) {
        lo = std::min(lo, 100 * (r.results[k].values.at(0) / v0 - 1));
        hi = std::max(hi, 100 * (r.results[k].values.at(0) / v0 - 1));
      }
    const std::string colour = colours[index % 3];
    if (outcome.size() > 2 && outcome.back() == ')') outcome = outcome.substr(0, outcome.rfind(" ("));  // a change in %
    if (lo < hi)
      bands += "set object " + std::to_string(index + 1) + " rect from graph 0, first " + num(lo) +
               " to graph 1, first " + num(hi) + " behind fillcolor rgb '" + colour +
               "' fillstyle transparent solid 0.12 noborder\n";
    const std::string keep = "(strcol(1) eq '" + scene + "' ? ";
    lines += std::string(lines.empty() ? "plot " : ", \\\n     ") + "'scenes_" + sweep + ".csv' using 2:" + keep +
             "$6 : 1/0) with linespoints pointtype " + std::to_string(7 + 2 * index) + " linewidth 2 linecolor rgb '" +
             colour + "' title " +
             gp_quote(scene + ": change of the " + outcome + (lo < hi ? " (band: its range over the seeds)" : "")) +
             ", \\\n     '' using 2:" + keep + "$7 : 1/0) axes x1y2 with linespoints dashtype 2 pointtype " +
             std::to_string(6 + 2 * index) + " linecolor rgb '" + colour + "' title " +
             gp_quote(scene + ": CPU time (right axis)");
    ++index;
  }
  plot(out, "scenes_" + sweep,
       "set title " + gp_quote(title) +
           "\nset logscale x\nset format x '10^{%L}'\nset xrange [" + num(ks_min / 2) + ":" + num(2 * ks_max) +
           "]\nset xlabel " + gp_quote(xlabel) +
           "\nset ylabel 'change of the outcome against the default (%)'\n"
           "set y2label 'CPU time of the run (s, one thread)'\nset y2tics\nset ytics nomirror\nset logscale y2\n"
           "set key outside bottom center maxrows 3\nset bmargin 9\n" +
           default_marker(ref_param, marker_text) + bands + lines + "\n");
}

}  // namespace

Sweep scenes_sweep(const Options& o, const Rates& rates) {
  auto r = std::make_shared<Rows>();
  for (const SceneRow& row : scene_rows())
    if (row.quick || !o.quick) r->rows.push_back(row);
  r->results.resize(r->rows.size());
  Sweep sw{"scenes", "rows on scene files", {}, {}};
  for (std::size_t k = 0; k < r->rows.size(); ++k) {
    const SceneRow& row = r->rows[k];
    // Read now: a bad row is an input error before anything runs.
    r->scenes.push_back(read_scene(resolve_scene(row.scene), row.overrides, row.scene_quick));
    const Scene& scene = r->scenes.back();
    const Simulation probe(scene);
    double beads = double(scene.particles.size());
    for (const SpawnSpec& sp : scene.spawns) beads += sp.count;  // poured over the run, but spawning costs too (measured)
    const double estimate = rates.bed * double(probe.total_steps()) * beads;
    sw.jobs.push_back({row.scene + ": " + row.label, estimate, [r, k](const Progress& p) {
                         Result& res = r->results[k];
                         const std::vector<SceneOutcome>& outcomes = r->rows[k].outcomes;
                         res.seconds = timed([&] {
                           try {
                             run_scene(r->scenes[k], p, [&](const Simulation& sim, const Summary& summary) {
                               res.particles = sim.world().particles().size();
                               for (const SceneOutcome& out : outcomes) res.values.push_back(out.measure(sim, summary));
                             });
                           } catch (const std::exception& e) {
                             res.error = e.what();
                             res.values.assign(outcomes.size(), NAN);
                           }
                         });
                       }});
  }
  sw.finish = [r](Output& out) {
    Table t{"scenes",
            {"sweep", "scene", "label", "overrides", "quick_form", "param", "outcome", "value", "change", "cpu_s",
             "cpu_change_percent", "particles", "error"},
            {}};
    for (std::size_t k = 0; k < r->rows.size(); ++k) {
      const SceneRow& row = r->rows[k];
      const Result &res = r->results[k], &base = r->results[reference_of(r->rows, k)];
      if (!res.error.empty()) out.say("scenes: " + row.scene + ", " + row.label + ": the run failed: " + res.error);
      for (std::size_t q = 0; q < row.outcomes.size(); ++q) {
        const double change = res.values[q] - base.values[q];
        const double dw = 100 * (res.seconds / base.seconds - 1);
        t.add({row.sweep, field(row.scene), field(row.label), joined(row.overrides), yes_no(row.scene_quick),
               num(row.param), field(row.outcomes[q].name), num(res.values[q]), num(change), num(res.seconds), num(dw),
               std::to_string(res.particles), res.error.empty() ? "none" : field(res.error)});
        char line[400];
        std::snprintf(line, sizeof line, "scenes: %s, %s, %s: %s = %.5g (%+.3g), %.1f s (%+.0f%%)", row.sweep.c_str(),
                      row.scene.c_str(), row.label.c_str(), row.outcomes[q].name.c_str(), res.values[q], change,
                      res.seconds, dw);
        out.say(line);
      }
    }
    if (r->rows.empty()) out.say("scenes: no scene rows in this run (--quick runs only rows marked quick)");
    out.files.push_back(t.write(out.dir));
    finish_seeds(*r, out);
    finish_orifice(*r, out);
    finish_param_sweep(*r, out, "stiffness", "Young modulus E (Pa), dt scaled as E^{-2/5}",
                       "Softening the beads in the scenes (quick forms): heap angle and hourglass discharge rate",
                       "default E of the scenes");
    finish_param_sweep(*r, out, "dt", "time step dt (s)", "The time step on a bulk outcome: the heap's angle of repose (quick form)",
                       "default dt of heap.toml");
  };
  return sw;
}

}  // namespace tinydem::study
