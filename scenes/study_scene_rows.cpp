// The table of study rows on scene files, and the sweep that runs them
// (`tinydem study --only scenes`). Rows of one scene and one sweep are
// compared with the first of them.
//
// HOOK for the scenes issue: when heap.toml, hourglass.toml, funnel.toml or
// marble_run.toml land, add their rows below, e.g.
//   {"effects", "heap", "- rolling", {"run.effects=[\"rotation\", \"sliding\"]"}, {heap_angle()}},
//   {"stiffness", "hourglass", "E = 1e6 Pa", {"material.young=1e6"}, {discharge_rate()}},
// with heap_angle() / discharge_rate() written next to packing_fraction_in()
// (an outcome reads the Simulation at the end of the run).
#include "study_scene_rows.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "cli.hpp"
#include "study_plot.hpp"
#include "study_sweeps.hpp"
#include "study_table.hpp"
#include "study_worlds.hpp"

namespace tinydem::study {

const std::vector<SceneRow>& scene_rows() {
  // pour.toml: 2000 beads poured into a 10 cm box; 1 s is enough for the stream
  // to end and the bed to settle (the scene runs 1.5 s for the movie).
  const std::vector<std::string> pour = {"run.duration=1.0", "run.frames=1"};
  auto with = [&](std::vector<std::string> base, const std::string& extra) {
    base.push_back(extra);
    return base;
  };
  const std::vector<SceneOutcome> pour_outcomes = {
      packing_fraction_in({{-0.04, -0.04, 0.0075}, {0.04, 0.04, 0.0125}}), bed_height_near(0, 0, 0.01)};
  static const std::vector<SceneRow> rows = {
      {"effects", "pour", "scenes' set (rotation sliding rolling)", pour, pour_outcomes},
      {"effects", "pour", "- rolling", with(pour, "run.effects=[\"rotation\", \"sliding\"]"), pour_outcomes},
      {"effects", "pour", "+ twisting", with(pour, "run.effects=[\"rotation\", \"sliding\", \"rolling\", \"twisting\"]"),
       pour_outcomes},
      {"effects", "pour", "- sliding", with(pour, "run.effects=[\"rotation\", \"rolling\"]"), pour_outcomes},
  };
  return rows;
}

SceneOutcome packing_fraction_in(const Box& region) {
  return {"packing fraction", [region](const Simulation& s) {
            return packing_fraction(s.world().particles(), region, kBeadRmin / 5);
          }};
}

SceneOutcome bed_height_near(double x, double y, double radius) {
  return {"bed height at the centre (m)", [=](const Simulation& s) {
            const Particles& p = s.world().particles();
            double top = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
              if (std::hypot(p.x[i].x - x, p.x[i].y - y) < radius) top = std::max(top, p.x[i].z + p.R[i]);
            return top;
          }};
}

SceneOutcome largest_overlap() {
  return {"largest overlap / R", [](const Simulation& s) { return s.world().energies().max_overlap_ratio; }};
}

SceneOutcome kinetic_energy() {
  return {"kinetic energy (J)", [](const Simulation& s) {
            const Energies e = s.world().energies();
            return e.kinetic + e.rotational;
          }};
}

namespace {

struct Result {
  double seconds = 0;
  std::vector<double> values;
  std::size_t particles = 0;
};

// Joined with " ": one CSV field.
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

}  // namespace

Sweep scenes_sweep(const Options& o, const Rates& rates) {
  std::vector<SceneRow> chosen;
  for (const SceneRow& r : scene_rows())
    if (r.quick || !o.quick) chosen.push_back(r);
  auto rows = std::make_shared<std::vector<SceneRow>>(chosen);
  auto results = std::make_shared<std::vector<Result>>(chosen.size());
  Sweep sw{"scenes", "rows on scene files", {}, {}};
  for (std::size_t k = 0; k < rows->size(); ++k) {
    const SceneRow& row = (*rows)[k];
    // Read now: a bad row is an input error before anything runs.
    const Scene scene = read_scene(resolve_scene(row.scene), row.overrides);
    const Simulation probe(scene);
    double beads = double(scene.particles.size());
    for (const SpawnSpec& sp : scene.spawns) beads += sp.count;  // poured over the run, but spawning costs too (measured)
    const double estimate = rates.bed * double(probe.total_steps()) * beads;
    sw.jobs.push_back({row.scene + ": " + row.label, estimate, [rows, results, k, scene](const Progress& p) {
                         Result& res = (*results)[k];
                         res.seconds = timed([&] {
                           Simulation sim(scene);
                           const std::int64_t total = sim.total_steps();
                           for (std::int64_t done = 0; done < total;) {
                             done = std::min(total, done + 500);
                             sim.advance_to(done);
                             p(double(done) / double(total));
                           }
                           res.particles = sim.world().particles().size();
                           for (const SceneOutcome& out : (*rows)[k].outcomes) res.values.push_back(out.measure(sim));
                         });
                       }});
  }
  sw.finish = [rows, results](Output& out) {
    Table t{"scenes",
            {"sweep", "scene", "label", "overrides", "outcome", "value", "change", "cpu_s", "cpu_change_percent",
             "particles"},
            {}};
    for (std::size_t k = 0; k < rows->size(); ++k) {
      const SceneRow& row = (*rows)[k];
      std::size_t first = k;  // the first row of the same sweep and scene
      for (std::size_t j = 0; j < k; ++j)
        if ((*rows)[j].sweep == row.sweep && (*rows)[j].scene == row.scene) {
          first = j;
          break;
        }
      const Result &r = (*results)[k], &base = (*results)[first];
      for (std::size_t q = 0; q < row.outcomes.size(); ++q) {
        const double change = r.values[q] - base.values[q];
        const double dw = 100 * (r.seconds / base.seconds - 1);
        t.add({row.sweep, row.scene, row.label, joined(row.overrides), row.outcomes[q].name, num(r.values[q]),
               num(change), num(r.seconds), num(dw), std::to_string(r.particles)});
        char line[300];
        std::snprintf(line, sizeof line, "scenes: %s, %s, %s: %s = %.5g (%+.3g), %.1f s (%+.0f%%)", row.sweep.c_str(),
                      row.scene.c_str(), row.label.c_str(), row.outcomes[q].name.c_str(), r.values[q], change,
                      r.seconds, dw);
        out.say(line);
      }
    }
    if (rows->empty()) out.say("scenes: no scene rows in this run (--quick runs only rows marked quick)");
    out.files.push_back(t.write(out.dir));
  };
  return sw;
}

}  // namespace tinydem::study
