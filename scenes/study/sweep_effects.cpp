// Sweep 3, effects: the settled bed with the scenes' effect set, and with one
// effect switched on or off at a time: what each costs in CPU time beside
// what it changes in the bed. Rows on scene files are in scenes/study/scene_rows.cpp.
#include <cmath>
#include <memory>

#include "scenes/study/bed.hpp"
#include "scenes/study/plot.hpp"
#include "scenes/study/sweeps.hpp"
#include "scenes/study/table.hpp"

namespace tinydem::study {

namespace {

constexpr unsigned kScenesSet = kRotation | kSliding | kRolling | kMesh;  // scenes/builtin/pour.toml
constexpr double kAirViscosity = 1.8e-5;  // Pa s

struct Config {
  std::string label;
  unsigned effects;
  double viscosity = 0;
};

// "rotation sliding": no commas inside a CSV field.
std::string effect_list(unsigned e) {
  std::string s = effects_to_string(e);
  for (char& c : s)
    if (c == ',') c = ' ';
  return s;
}

struct Row {
  Config config;
  double seconds = 0;
  BedResult r;
};

}  // namespace

Sweep effects_sweep(const Options& o, const Rates& rates) {
  auto rows = std::make_shared<std::vector<Row>>();
  const std::vector<Config> configs = {
      {"scenes' set", kScenesSet},
      {"+ twisting", kScenesSet | kTwisting},
      {"+ drag (air)", kScenesSet | kDrag, kAirViscosity},
      {"- rolling", kScenesSet & ~kRolling},
      {"- sliding", kScenesSet & ~kSliding},
      {"- rotation (and rolling)", kSliding | kMesh},
      {"none (frictionless)", kMesh},
      {"all (air drag)", kAllEffects, kAirViscosity},
  };
  for (const Config& c : configs) rows->push_back({c, 0, {}});
  const BedSpec bed = bed_for(o.quick);
  Sweep sw{"effects", "effects on and off", {}, {}};
  for (std::size_t k = 0; k < rows->size(); ++k) {
    BedSpec spec = bed;
    spec.effects = (*rows)[k].config.effects;
    spec.viscosity = (*rows)[k].config.viscosity;
    const double steps = spec.duration / bed_reference_dt(spec);
    const double weight = (spec.effects & kRotation) ? 1.0 : 0.6;  // no torques: cheaper steps
    sw.jobs.push_back({"settled bed, " + (*rows)[k].config.label, weight * rates.bed * steps * spec.n,
                       [rows, k, spec](const Progress& p) {
                         Row& row = (*rows)[k];
                         row.seconds = timed([&] { row.r = run_bed(spec, p); });
                       }});
  }
  sw.finish = [rows, bed](Output& out) {
    Table t{"effects",
            {"case", "label", "effects", "cpu_s", "cpu_change_percent", "packing_fraction", "change",
             "kinetic_over_mgR", "max_overlap_over_R", "ok"},
            {}};
    const Row& base = rows->front();
    for (const Row& row : *rows) {
      const double dw = 100 * (row.seconds / base.seconds - 1);
      const double dphi = row.r.packing_fraction - base.r.packing_fraction;
      t.add({"bed", row.config.label, effect_list(row.config.effects), num(row.seconds), num(dw),
             num(row.r.packing_fraction), num(dphi), num(row.r.kinetic), num(row.r.max_overlap), yes_no(row.r.ok)});
      char line[300];
      std::snprintf(line, sizeof line, "effects: bed, %s: %.2f s (%+.0f%%), packing fraction %.4f (%+.4f)",
                    row.config.label.c_str(), row.seconds, dw, row.r.packing_fraction, dphi);
      out.say(line);
    }
    out.files.push_back(t.write(out.dir));
    if (!out.gnuplot) return;
    plot(out, "effects",
         "set title 'Effects on and off: settled bed of " + std::to_string(bed.n) +
             " beads (first bar: the scenes'' set rotation sliding rolling, the default)'\n"
             "set style fill solid 0.5 border -1\nset boxwidth 0.6\nset xtics rotate by -30 left\n"
             "set bmargin 8\nset ylabel 'CPU time of the run (s, one thread = wall time when idle)'\n"
             "set y2label 'packing fraction - that of the scenes'' set'\nset y2tics\nset ytics nomirror\n"
             "set yrange [0:*]\nset xrange [-0.6:" +
             std::to_string(rows->size()) +
             "-0.4]\n"
             "plot 'effects.csv' using 0:\"cpu_s\":xtic(stringcolumn(\"label\")) with boxes title 'CPU time', \\\n"
             "     '' using 0:\"change\" axes x1y2 with points pointtype 7 pointsize 1.8 linecolor rgb 'red' title "
             "'change of the packing fraction (right axis)'\n");
  };
  return sw;
}

}  // namespace tinydem::study
